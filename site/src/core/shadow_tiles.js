// The layout of a shadow map's tiles (shaders/lib/shadow_tiles.glsl), as
// py_reference/shadow_tiles.py holds it: level L of 2^L x 2^L texels per tile, the levels
// side by side in one atlas, level 1 at the left.

/** A level's [width, height] in tiles for a map of [width, height] texels. */
export function levelSize([width, height], level) {
  return [Math.ceil(width / 2 ** level), Math.ceil(height / 2 ** level)];
}

/** The atlas's [width, height]: the levels' widths summed, level 1's height. */
export function atlasSize(mapSize, levels) {
  let width = 0;
  for (let level = 1; level <= levels; level += 1) width += levelSize(mapSize, level)[0];
  return [width, levelSize(mapSize, 1)[1]];
}

/** The size of the atlas a pass with tiles_of draws: of the map its input is, whose
 * producer has a fixed size (the manifest's loader checks that it does). */
export function tilesOutputSize(manifest, pass) {
  const map = Object.values(manifest.passes).find((p) => p.outputs.includes(pass.tiles_of.input) && p.size);
  const n = manifest.constants[map.size].value;
  return atlasSize([n, n], manifest.constants.SHADOW_TILE_LEVELS.value);
}
