// The layout of the sun's shadow map along the epipolar slices (shaders/lib/shadow_rows.glsl),
// as py_reference/shadow_rows.py holds it: one texture row per slice, its columns two to
// a texel, then levels 2 to SHADOW_ROW_LEVELS of its min/max tree, two nodes to a texel.
import { outputDivisor } from "./manifest.js";

/** (slices, samples per slice) of a target of [w, h] texels for a screen of [w, h]
 * pixels, slices about sliceGap pixels apart along the border (epipolarLayout). */
export function epipolarLayout([width, height], [targetWidth, targetHeight], sliceGap) {
  const texels = targetWidth * targetHeight;
  const slices = Math.min(Math.max(Math.ceil((2 * (width + height)) / Math.max(sliceGap, 1e-3)), 1), texels);
  return [slices, Math.floor(texels / slices)];
}

/** The rows' [width, height] for the lines of a screen of [w, h] pixels whose samples
 * fill the target of `divisor` (the march's), slices sliceGap apart, of a map of [w, h]
 * with a tree of `levels` levels: a row's texels wide, a slice's texture row each. */
export function rowsSize([width, height], divisor, sliceGap, [mapWidth, mapHeight], levels) {
  const samples = Math.max(mapWidth, mapHeight);
  let across = Math.ceil(samples / 2); // the columns, two to a texel
  for (let level = 2; level <= levels; level += 1) across += Math.ceil(Math.ceil(samples / 2 ** level) / 2);
  const target = [Math.ceil(width / divisor), Math.ceil(height / divisor)];
  return [across, epipolarLayout([width, height], target, sliceGap)[0]];
}

/** The size of the rows a pass with rows_of draws for a screen of [w, h] with these
 * values (Pass.output_size). */
export function rowsOutputSize(manifest, pass, values, size) {
  const map = Object.values(manifest.passes).find((p) => p.outputs.includes(pass.rows_of.input) && p.size);
  const n = manifest.constants[map.size].value;
  const divisor = outputDivisor(manifest.passes[pass.rows_of.lines_of], values);
  return rowsSize(size, divisor, values.epipolar_slice_gap, [n, n], manifest.constants.SHADOW_ROW_LEVELS.value);
}

/** Why rows of `size` for a screen of [w, h] cannot be drawn where textures are at most
 * maxSize across, or null (rows_problem in py_reference/shadow_rows.py, the same words). */
export function rowsProblem(size, [width, height], maxSize) {
  if (!maxSize || Math.max(...size) <= maxSize) return null;
  if (size[0] > maxSize)
    return (
      `the sun's shadow rows are ${size[0]} texels long (the shadow map's side in columns, two to a ` +
      `texel, and their tree), more than this GPU's largest texture (${maxSize})`
    );
  const least = Math.ceil(((2 * (width + height)) / maxSize) * 2) / 2;
  return (
    `the sun's shadow rows would be ${size[0]}x${size[1]} texels (a row for each of ` +
    `${size[1]} epipolar slices), more than this GPU's largest texture (${maxSize}): set ` +
    `epipolar_slice_gap to ${least} or more at ${width}x${height}`
  );
}
