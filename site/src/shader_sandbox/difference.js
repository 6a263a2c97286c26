// The Shader Sandbox's difference view: the edited frame against the unedited one, each
// pixel the largest of its three channels' differences, shown eight times brighter.

/** Draws the difference of two RGBA frames read from GL (rows bottom-up) into `canvas`,
 * writes the largest in `output` and returns it (of 255). */
export function showDifference(canvas, output, before, after, width, height) {
  const context = canvas.getContext("2d");
  canvas.width = width;
  canvas.height = height;
  const image = context.createImageData(width, height);
  let largest = 0;
  for (let y = 0; y < height; y += 1) {
    for (let x = 0; x < width; x += 1) {
      const from = ((height - 1 - y) * width + x) * 4; // GL rows are bottom-up
      const to = (y * width + x) * 4;
      let d = 0;
      for (let c = 0; c < 3; c += 1) d = Math.max(d, Math.abs(after[from + c] - before[from + c]));
      largest = Math.max(largest, d);
      const shown = Math.min(255, d * 8); // eight times brighter, so small changes show
      image.data.set([shown, shown, shown, 255], to);
    }
  }
  context.putImageData(image, 0, 0);
  output.textContent = `${largest} of 255`;
  return largest;
}
