// What the Shader Sandbox says over a shared link's edits: the reader's own edits stay
// saved, and one click takes either the link's or their own.

/** Says so with `say(text, ...buttons)`; `backToOwn()` redraws once the reader's own
 * edits are back (the address then loses the link). */
export function sayViewingLink(edits, say, backToOwn) {
  const own = edits.ownCount();
  const button = (className, textContent) =>
    Object.assign(document.createElement("button"), { type: "button", className, textContent });
  const keep = button("keep-link", own ? "Keep the link's edits (they replace my own)" : "Keep the link's edits");
  const back = button("back-to-own", own ? "Back to my own edits" : "Back to the unedited shaders");
  keep.addEventListener("click", () => {
    edits.keepLink();
    say("The link's edits are now your own, saved in this browser.");
  });
  back.addEventListener("click", () => {
    const problem = edits.backToOwn();
    history.replaceState(null, "", location.pathname);
    backToOwn();
    say(problem ?? (own ? "Back to your own edits." : "Back to the unedited shaders."));
  });
  say(
    `You are looking at the edits of a shared link (${edits.count} file${edits.count === 1 ? "" : "s"}). ` +
      (own ? `Your own saved edits (${own} file${own === 1 ? "" : "s"}) are kept: ` : "") +
      "nothing is saved in this browser while you look, and what you change here stays in this page. ",
    keep,
    " ",
    back,
  );
}
