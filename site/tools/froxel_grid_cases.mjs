// Prints, as JSON, the site's froxel grid layout and size check (src/core/froxel_grid.js)
// for the cases given as JSON on standard input ([{values, maxSize}], values by
// parameter name); tests/test_site_froxel_grid.py holds them to py_reference/froxel_grid.py.
import { readFileSync } from "node:fs";
import { checkedManifest } from "../src/core/manifest_shape.js";
import { atlasSize, atlasTiles, gridOf, gridProblem } from "../src/core/froxel_grid.js";

const read = (file) => JSON.parse(readFileSync(new URL(`../../shaders/${file}`, import.meta.url), "utf8"));
const manifest = checkedManifest(read("manifest.json"), read("manifest.schema.json"));
const grid = Object.values(manifest.passes).find((p) => p.grid).grid;
const cases = JSON.parse(readFileSync(0, "utf8"));
const out = cases.map(({ values, maxSize }) => {
  const [width, height, slices] = gridOf(grid, values);
  return {
    tiles: atlasTiles(slices),
    atlas: atlasSize(width, height, slices),
    problem: gridProblem(grid, values, maxSize),
  };
});
process.stdout.write(JSON.stringify(out));
