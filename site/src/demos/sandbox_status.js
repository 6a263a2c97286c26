// What the sandbox says of its picture: the canvas's label (what it shows, how to move
// it) and the status line (the sun on screen, the passes run and why the others were not).

/** {label, text(ran, notRun, refining)} for a frame of `scene` showing `stage` (its
 * label), split when `pinned`, with the sun's projection `light` ({uv, w}, or null). */
export function sandboxStatus({ scene, stage, pinned, light }) {
  const label =
    `${scene} scene, showing the ${stage}${pinned ? " (left: the live settings, right: the pinned ones)" : ""}. ` +
    "Drag to orbit, click then scroll or pinch to zoom, arrow keys to pan.";
  const text = (ran, notRun, refining) => {
    if (!light) return `Showing the ${stage}.`;
    if (light.w <= 0)
      return "The sun is behind the camera: screen-space rays have nothing to blur toward, so none are added.";
    const where = light.uv.map((x) => x.toFixed(2)).join(", ");
    const off = light.uv.some((x) => x < 0 || x > 1)
      ? ", off screen: its rays fade as only the sky near the frame's edge is blurred"
      : "";
    const skipped = notRun.length ? `; not run: ${notRun.join("; ")}` : "";
    return (
      `Showing the ${stage}; the sun is at screen position (${where})${off}. ` +
      `Passes run: ${ran.join(", ") || "none"}${skipped}${refining ? `; ${refining}` : ""}.`
    );
  };
  return { label, text };
}
