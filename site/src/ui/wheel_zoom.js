// The mouse wheel over a demo scrolls the page, as over an embedded map, until the reader
// engages the picture: a click or keyboard focus on it (undone when focus leaves), or
// Ctrl held with the wheel (as a trackpad's pinch arrives). Until then a wheel shows a
// hint over the picture saying how to zoom.
const HINT_MS = 1500;

export function wheelZoom(container, canvas, controls) {
  let engaged = false;
  let hintTimer = 0;
  const hint = document.createElement("p");
  hint.className = "wheel-hint";
  hint.hidden = true;
  hint.textContent = "Click the picture to zoom with the wheel, or hold Ctrl while scrolling";
  container.append(hint);
  const apply = () => {
    controls().enableZoom = engaged;
    container.dataset.zoom = engaged ? "engaged" : "page";
  };
  const engage = (on) => {
    engaged = on;
    if (on) hint.hidden = true;
    apply();
  };
  canvas.addEventListener("pointerdown", () => engage(true));
  canvas.addEventListener("focus", () => engage(true));
  canvas.addEventListener("blur", () => engage(false));
  // Capture on the container: this runs before the controls' own wheel listener on the canvas.
  container.addEventListener(
    "wheel",
    (event) => {
      if (event.ctrlKey) {
        controls().enableZoom = true; // this wheel zooms; preventDefault keeps the browser's page zoom out
        event.preventDefault();
        queueMicrotask(apply);
        return;
      }
      if (engaged) return;
      hint.hidden = false;
      clearTimeout(hintTimer);
      hintTimer = setTimeout(() => (hint.hidden = true), HINT_MS);
    },
    { capture: true, passive: false },
  );
  return { refresh: apply };
}
