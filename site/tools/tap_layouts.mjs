// Prints the taps figure's tap layouts (site/src/gl/tap_layout.js) for cases read as JSON
// from stdin, for tests/test_site_tap_layout.py to hold against the Python reference.
// Each case: {values, rho, offset, c, zone} or {noise: [x, y]}.
import { readFileSync } from "node:fs";
import { checkedManifest } from "../src/core/manifest_shape.js";
import { interleavedGradientNoise, tapLayout } from "../src/gl/tap_layout.js";

const read = (file) => JSON.parse(readFileSync(new URL(`../../shaders/${file}`, import.meta.url), "utf8"));
const manifest = checkedManifest(read("manifest.json"), read("manifest.schema.json"));
const cases = JSON.parse(readFileSync(0, "utf8"));
const out = cases.map((c) =>
  c.noise ? interleavedGradientNoise(...c.noise) : tapLayout(manifest, c.values, c.rho, c.offset, c.c, c.zone),
);
process.stdout.write(JSON.stringify(out));
