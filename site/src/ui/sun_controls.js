// The sun as a reader sets it: azimuth and elevation sliders and a colour (scene
// properties, not shader parameters; sun_motion.js turns the angles into a direction).
import { rangeControl } from "./controls.js";

/** {azimuth, elevation} range controls named `${prefix}-azimuth` and `${prefix}-elevation`,
 * starting at (az, el) degrees, calling `moved()` on input. */
export function sunAngleControls(prefix, az, el, moved) {
  const azimuth = rangeControl(
    {
      name: `${prefix}-azimuth`,
      label: "sun azimuth",
      min: -180,
      max: 180,
      step: 0.5,
      value: az,
      unit: "°",
      meaning: "compass direction of the sun, 0 straight ahead of the scene's camera",
    },
    moved,
  );
  const elevation = rangeControl(
    {
      name: `${prefix}-elevation`,
      label: "sun elevation",
      min: -30,
      max: 90,
      step: 0.5,
      value: el,
      unit: "°",
      meaning: "height of the sun above the horizon",
    },
    moved,
  );
  return { azimuth, elevation };
}

/** A labelled colour input (sRGB, as the picker gives it): {row, input}; `picked()` on input. */
export function sunColourControl(id, picked) {
  const input = Object.assign(document.createElement("input"), { type: "color", id });
  const row = document.createElement("div");
  row.className = "control";
  row.append(Object.assign(document.createElement("label"), { htmlFor: id, textContent: "sun colour" }), input);
  input.addEventListener("input", () => picked());
  return { row, input };
}
