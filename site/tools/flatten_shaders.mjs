// Prints, as JSON, every shader file of shaders/ flattened by the site's JS resolver in
// both dialects, with its line map, and each pass's option #defines for its defaults and
// for each enum option alone. tests/test_site_include_resolver.py compares them with the
// Python resolver's and Pass.option_defines.
import { readFileSync, readdirSync, statSync } from "node:fs";
import { join, relative } from "node:path";
import { fileURLToPath } from "node:url";
import { buildSource } from "../src/core/glsl_include.js";
import { glslDefines, optionDefines, passParams } from "../src/core/manifest.js";
import { checkedManifest } from "../src/core/manifest_shape.js";
import { chooseByRays } from "../src/core/pass_graph.js";

const shaders = fileURLToPath(new URL("../../shaders/", import.meta.url));
const files = {};
(function walk(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) walk(path);
    else if (/\.(glsl|vert|frag)$/.test(name))
      files[relative(shaders, path).split("\\").join("/")] = readFileSync(path, "utf8");
  }
})(shaders);

const read = (file) => JSON.parse(readFileSync(join(shaders, file), "utf8"));
const manifest = checkedManifest(read("manifest.json"), read("manifest.schema.json"));
const defines = glslDefines(manifest);
const flattened = {};
for (const entry of Object.keys(files).sort()) {
  flattened[entry] = {};
  for (const dialect of ["webgl2", "gl330"]) flattened[entry][dialect] = buildSource(files, entry, dialect, defines);
}
// A program is compiled for a screen: an option the screen chooses (resolution auto) as
// its choice at the benchmark's smaller size, 640x360 (as tests/test_shader_compile.py).
const SCREEN = [640, 360];
const options = {};
for (const passName of Object.keys(manifest.passes)) {
  const params = passParams(manifest, passName);
  const defaults = Object.fromEntries(Object.entries(params).map(([k, p]) => [k, p.default]));
  const settled = (values) => chooseByRays(manifest, values, SCREEN);
  options[passName] = [{ values: settled(defaults), defines: optionDefines(manifest, passName, settled(defaults)) }];
  for (const [name, param] of Object.entries(params)) {
    if (param.type !== "enum") continue;
    for (const option of param.options) {
      const values = settled({ ...defaults, [name]: option });
      options[passName].push({ values, defines: optionDefines(manifest, passName, values) });
    }
  }
}
process.stdout.write(JSON.stringify({ files: flattened, options }));
