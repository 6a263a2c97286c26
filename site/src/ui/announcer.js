// A demo's status changes every frame while the sun moves, and a screen reader would read
// every change of a live region. So the visible text changes at once, and a hidden live
// region beside it gets only a text that has held for SETTLE_MS: a settled state, at most
// once per SETTLE_MS.
export const SETTLE_MS = 1000;

/** say(text) for `element` (which loses its own aria-live): shows the text, and announces it
 * once it has held for SETTLE_MS. The first text, what a figure or demo shows as the page
 * loads, is only shown: it is part of the page, read with it, and nothing the reader did
 * changed it (five figures and demos announcing themselves at load were five
 * interruptions). */
export function announcer(element) {
  element.removeAttribute("aria-live");
  const live = document.createElement("span");
  live.className = "sr-only";
  live.setAttribute("aria-live", "polite");
  element.after(live);
  let timer = 0;
  let first = true;
  return (text) => {
    if (element.textContent === text) return;
    element.textContent = text;
    if (first) {
      first = false;
      return;
    }
    clearTimeout(timer);
    timer = setTimeout(() => {
      if (live.textContent !== text) live.textContent = text;
    }, SETTLE_MS);
  };
}
