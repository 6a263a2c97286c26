// The shared shader files and the manifest, bundled from shaders/ at build time (never
// copied), turned into three.js materials with the WebGL2 prelude.
import { GLSL3, RawShaderMaterial } from "three";
import { manifest } from "../bundled_manifest.js";
import { DIALECT_HEADERS, buildSource, remapLog } from "../core/glsl_include.js";
import { glslDefines, optionDefines, passParams } from "../core/manifest.js";

// The passes' files and lib/; the benchmark-only folders (peers/, polar_integral/) stay out.
const raw = import.meta.glob(["../../../shaders/*.{vert,frag}", "../../../shaders/lib/*.glsl"], {
  query: "?raw",
  import: "default",
  eager: true,
});
export const shaderFiles = Object.fromEntries(
  Object.entries(raw).map(([path, text]) => [path.replace(/^(\.\.\/)+shaders\//, ""), text]),
);
export { manifest };

// Uniforms an edit adds (the Shader Sandbox's sliders): shared by every material built
// while they are here, so moving a slider needs no rebuild.
export const extraUniforms = {};

const defines = glslDefines(manifest);
const THREE_BUILT_INS = new Set(["projectionMatrix", "viewMatrix", "modelMatrix"]);
const VERSION_LINE = DIALECT_HEADERS.webgl2[0];

/** Source for three.js: it writes the `#version 300 es` line itself (glslVersion GLSL3)
 * followed by its own #define lines, so the prelude's version line is left out here.
 * `options`: a pass's option #defines (optionDefines), after the manifest's. */
export function webglSource(file, options = {}, files = shaderFiles) {
  const source = buildSource(files, file, "webgl2", { ...defines, ...options });
  const lines = source.text.split("\n");
  if (lines[0] !== VERSION_LINE) throw new Error(`prelude of ${file} does not start with ${VERSION_LINE}`);
  return { text: lines.slice(1).join("\n"), source };
}

/** Whether a parameter reaches its shader as a uniform; an enum is compiled in instead. */
export const isUniform = (param) => param.type !== "enum";

/** A RawShaderMaterial for one program of a pass, built for the enum values among
 * `values` (they are compiled in: another option is another material), with a uniform
 * object for every other parameter it reads (reads_params_of included), input slot and
 * binding. `files`: the shader files to build from (the Shader Sandbox's edit of them, or
 * the bundled ones). */
export function passMaterial(passName, role, options = {}, values = {}, files = shaderFiles) {
  const pass = manifest.passes[passName];
  if (!pass) throw new Error(`unknown pass ${passName}`);
  const program = pass.programs[role];
  const compiledIn = optionDefines(manifest, passName, values);
  const vertex = webglSource(program.vertex, compiledIn, files);
  const fragment = webglSource(program.fragment, compiledIn, files);
  // three.js fills its own matrices itself; a uniform no program uses is ignored.
  const uniforms = {};
  const all = passParams(manifest, passName);
  const params = Object.keys(all).filter((name) => isUniform(all[name]));
  const names = [...params, ...pass.inputs, ...Object.keys(manifest.bindings)];
  for (const name of names) if (!THREE_BUILT_INS.has(name)) uniforms[name] = { value: null };
  for (const [name, uniform] of Object.entries(extraUniforms)) uniforms[name] ??= uniform;
  const material = new RawShaderMaterial({
    glslVersion: GLSL3,
    vertexShader: vertex.text,
    fragmentShader: fragment.text,
    uniforms,
    ...options,
  });
  material.name = `${passName}.${role}`;
  built.push({ vertex, fragment });
  return material;
}

const built = []; // every program text handed to three.js, to explain compile errors

/** A compile log of one of our shaders in original file:line terms. `compiledText` is
 * what the driver got: three.js's version and #define lines, then our text. */
export function explainShaderError(stage, log, compiledText) {
  const match = built.find((b) => compiledText.endsWith(b[stage].text));
  if (!match) return log;
  const { source, text } = match[stage];
  // Our text lacks the prelude's version line, so its line k is the source's line k + 1.
  return remapLog(source, log, compiledText.split("\n").length - text.split("\n").length - 1);
}
