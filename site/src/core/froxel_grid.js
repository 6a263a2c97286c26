// The froxel grid's layout (shaders/lib/froxel_grid.glsl), as py_reference/froxel_grid.py
// holds it: how its slices tile a 2D atlas, and whether the atlas fits the browser's
// largest texture (with the largest grids that do, when it does not).

/** Tiles along each side of the atlas: the smallest integer whose square holds every slice. */
export function atlasTiles(slices) {
  let tiles = 1;
  while (tiles * tiles < slices) tiles += 1;
  return tiles;
}

export function atlasSize(width, height, slices) {
  const tiles = atlasTiles(slices);
  return [width * tiles, height * Math.ceil(slices / tiles)];
}

/** View depth of slice boundary b in [0, slices] (lib/froxel_grid.glsl): slice 0 from
 * the eye to `near`, the rest exponential from there to `far`. */
export function boundaryDepth(b, slices, near, far) {
  return b <= 1 ? b * near : near * (far / near) ** ((b - 1) / (slices - 1));
}

const SIZE_ROLES = ["width", "height", "slices"];

/** [columns across, columns up, slices] from the parameters a pass's `grid` names. */
export function gridOf(grid, values) {
  return SIZE_ROLES.map((role) => values[grid[role]]);
}

/** Why a grid cannot be drawn here, or null: its first slice must end in front of its
 * far end, and its atlas must fit the largest texture (maxSize). */
export function gridProblem(grid, values, maxSize) {
  if (!(values[grid.near] < values[grid.far])) {
    return `parameter ${grid.near} (${values[grid.near]}) must be less than ${grid.far} (${values[grid.far]}): the grid's first slice ends there`;
  }
  const [width, height, slices] = gridOf(grid, values);
  const atlas = atlasSize(width, height, slices);
  if (Math.max(...atlas) <= maxSize) return null;
  const fits = (w, h, s) => Math.max(...atlasSize(w, h, s)) <= maxSize;
  let fewer = null;
  for (let s = slices - 1; s >= 2 && fewer === null; s -= 1) if (fits(width, height, s)) fewer = s;
  const scale = maxSize / Math.max(...atlas);
  let smaller = [Math.max(2, Math.floor(width * scale)), Math.max(2, Math.floor(height * scale))];
  while (!fits(...smaller, slices) && Math.min(...smaller) > 2) smaller = smaller.map((n) => Math.max(2, n - 1));
  const options = [];
  if (fewer !== null) options.push(`${grid.slices} ${fewer} at ${width}x${height}`);
  if (fits(...smaller, slices)) options.push(`${smaller[0]}x${smaller[1]} columns at ${slices} slices`);
  return (
    `froxel grid ${width}x${height}x${slices} needs a ${atlas[0]}x${atlas[1]} texture atlas, larger than this ` +
    `browser's largest texture (${maxSize}); the largest that fit: ${options.join(" or ") || "none"}`
  );
}
