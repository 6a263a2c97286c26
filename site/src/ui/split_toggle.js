// The split view's button: it pins the settings of the moment to the right half of the
// picture, and labels the halves on the picture itself, so that a glance says which is which.
import { toggleButton } from "./controls.js";

/** The button; `toggled(on)` after each press. The labels go into `view`. */
export function splitToggle(view, toggled) {
  const halves = ["live: the settings below", "pinned"].map((text, i) =>
    Object.assign(document.createElement("span"), {
      className: `split-label ${i ? "right" : "left"}`,
      textContent: text,
      hidden: true,
    }),
  );
  view.append(...halves);
  const button = toggleButton("Pin these settings to the right half", (pressed) => {
    button.textContent = pressed ? "Unpin the right half" : "Pin these settings to the right half";
    for (const label of halves) label.hidden = !pressed;
    toggled(pressed);
  });
  return button;
}
