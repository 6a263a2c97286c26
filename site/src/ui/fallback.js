// Where a browser has no WebGL2: a still image rendered by the harness in place of a
// demo, with a one-line reason. Kept apart from the demos so that the page can decide
// without loading three.js.
let available = null; // asked once per page: each probe made a context of its own

export function webgl2Available() {
  if (available === null) {
    try {
      const gl = document.createElement("canvas").getContext("webgl2");
      available = !!gl;
      gl?.getExtension("WEBGL_lose_context")?.loseContext(); // the demos make their own
    } catch {
      available = false;
    }
  }
  return available;
}

export function showStill(container, still, alt) {
  container.replaceChildren();
  const img = document.createElement("img");
  img.src = still;
  img.alt = alt;
  img.className = "still";
  const reason = document.createElement("p");
  reason.className = "reason";
  reason.textContent = "WebGL2 is not available in this browser, so this is a still image rendered by the harness.";
  container.append(img, reason);
  container.dataset.fallback = "still";
}
