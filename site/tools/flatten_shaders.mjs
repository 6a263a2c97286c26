// Prints, as JSON, every shader file of shaders/ flattened by the site's JS resolver in
// both dialects, with its line map. tests/test_site_include_resolver.py compares it with
// the Python resolver's output.
import { readFileSync, readdirSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { buildSource, glslDefines } from "../src/gl/glsl_include.js";

const shaders = fileURLToPath(new URL("../../shaders/", import.meta.url));
const files = {};
(function walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (/\.(glsl|vert|frag)$/.test(name)) files[relative(shaders, path).split("\\").join("/")] = readFileSync(path, "utf8");
  }
})(shaders);

const manifest = JSON.parse(readFileSync(join(shaders, "manifest.json"), "utf8"));
const defines = glslDefines(manifest);
const out = {};
for (const entry of Object.keys(files).sort()) {
  out[entry] = {};
  for (const dialect of ["webgl2", "gl330"]) out[entry][dialect] = buildSource(files, entry, dialect, defines);
}
process.stdout.write(JSON.stringify(out));
