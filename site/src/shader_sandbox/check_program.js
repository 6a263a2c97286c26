// Whether a program of edited files builds, asked of the browser's own GLSL compiler
// before the edit goes to the preview, so that a broken edit never replaces the last
// program that drew. Errors come back at their own file and line, through the include
// resolver's line map (the same map the Python resolver makes; a test holds them equal).
import { ShaderSourceError, buildSource, originOf } from "../core/glsl_include.js";
import { glslDefines, optionDefines } from "../core/manifest.js";
import { params } from "../gl/params.js";
import { manifest } from "../bundled_manifest.js";

const LOG_LINE = /^(?:ERROR|WARNING):\s*0:(\d+):\s*(.*)$/;

/** The resolver's message at the file and line it is about: its own `file:line:` prefix,
 * or for a missing file or a cycle, the #include line that reaches for it. */
function placeSourceError(files, entry, message) {
  const at = /^([^:\s]+):(\d+): (.*)$/.exec(message);
  if (at) return { file: at[1], line: Number(at[2]), message: at[3] };
  const missing = /^cannot read shader (\S+) \(included from (\S+)\)$/.exec(message);
  const cycle = /^shader include cycle: (.*)$/.exec(message);
  let target = null;
  let from = null;
  if (missing) [, target, from] = missing;
  if (cycle) {
    const chain = cycle[1].split(" -> "); // a -> b -> a: b's include of a closes it
    [from, target] = chain.slice(-2);
  }
  if (from && from in files) {
    const name = target.split("/").pop();
    const index = files[from].split("\n").findIndex((l) => /^\s*#\s*include\b/.test(l) && l.includes(name));
    if (index >= 0) return { file: from, line: index + 1, message };
  }
  return { file: entry, line: 1, message };
}

const UNIFORM = /^\s*uniform\s+(\w+)\s+(\w+)\s*(?:\[[^\]]*\])?\s*;/;

/** A uniform named as a manifest parameter must have its type; an enum is compiled in
 * (a #define), never a uniform. The driver would take either silently. */
function uniformProblems(source, manifestParams) {
  const found = [];
  source.text.split("\n").forEach((text, i) => {
    const match = UNIFORM.exec(text);
    const param = match && manifestParams[match[2]];
    if (!param) return;
    const [file, line] = source.lineMap[i];
    if (param.type === "enum") {
      found.push({
        file,
        line,
        message: `${match[2]} is an option of the manifest, compiled in as #define ${match[2].toUpperCase()}; it cannot be a uniform`,
      });
    } else if (match[1] !== param.type) {
      found.push({
        file,
        line,
        message: `uniform ${match[2]} is declared ${match[1]}, but the manifest's ${match[2]} is a ${param.type}`,
      });
    }
  });
  return found;
}

/** [{file, line, message}] of the problems with `program` ({vertex, fragment}) built from
 * `files` with `defines`; empty when it compiles and links. */
export function checkProgram(gl, files, program, defines, manifestParams = {}) {
  const problems = [];
  const shaders = [];
  for (const [stage, type] of [
    ["vertex", gl.VERTEX_SHADER],
    ["fragment", gl.FRAGMENT_SHADER],
  ]) {
    let source;
    try {
      source = buildSource(files, program[stage], "webgl2", defines);
    } catch (error) {
      if (!(error instanceof ShaderSourceError)) throw error;
      problems.push(placeSourceError(files, program[stage], error.message));
      continue;
    }
    const typed = uniformProblems(source, manifestParams);
    if (typed.length) {
      problems.push(...typed);
      continue;
    }
    const shader = gl.createShader(type);
    gl.shaderSource(shader, source.text);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      for (const entry of (gl.getShaderInfoLog(shader) ?? "").split("\n")) {
        const match = LOG_LINE.exec(entry.trim());
        if (!match) continue;
        const [file, line] = originOf(source, Number(match[1])) ?? [program[stage], 1];
        problems.push({ file, line, message: match[2] });
      }
      if (!problems.length)
        problems.push({ file: program[stage], line: 1, message: gl.getShaderInfoLog(shader) || "does not compile" });
    }
    shaders.push(shader);
  }
  if (!problems.length && shaders.length === 2) {
    const linked = gl.createProgram();
    for (const s of shaders) gl.attachShader(linked, s);
    gl.linkProgram(linked);
    if (!gl.getProgramParameter(linked, gl.LINK_STATUS)) {
      problems.push({ file: program.fragment, line: 1, message: `does not link: ${gl.getProgramInfoLog(linked)}` });
    }
    gl.deleteProgram(linked);
  }
  for (const s of shaders) gl.deleteShader(s);
  return problems;
}

/** The values with an option the screen chooses (integration and resolution auto:
 * chooseByRays) set to each of its choices in turn: the preview may be drawn at any size. */
function everyChoice(values) {
  let sets = [values];
  for (const pass of Object.values(manifest.passes)) {
    const rule = pass.option_by_rays;
    if (!rule || values[rule.param] !== rule.option) continue;
    const { param, by_rays: own } = pass.output_divisor;
    sets = sets.flatMap((v) => [
      { ...v, [rule.param]: rule.choices[0], ...(v[param] === own.option ? { [param]: rule.at } : {}) },
      { ...v, [rule.param]: rule.choices[1] },
    ]);
  }
  for (const pass of Object.values(manifest.passes)) {
    const divisor = pass.output_divisor;
    const rule = divisor?.by_rays;
    sets = sets.flatMap((v) =>
      rule && v[divisor.param] === rule.option ? rule.choices.map((c) => ({ ...v, [divisor.param]: c })) : [v],
    );
  }
  return sets;
}

/** Every program the preview may run with these values (each pass's, with its option
 * #defines, at any size), checked with the browser's compiler: their problems, each once. */
export function checkEveryProgram(gl, files, values) {
  const found = [];
  for (const [name, pass] of Object.entries(manifest.passes)) {
    const checked = new Set(); // a pass that reads no chosen option has one program for all of them
    for (const chosen of everyChoice(values)) {
      const defines = { ...glslDefines(manifest), ...optionDefines(manifest, name, chosen) };
      const key = JSON.stringify(defines);
      if (checked.has(key)) continue;
      checked.add(key);
      for (const program of Object.values(pass.programs)) {
        for (const p of checkProgram(gl, files, program, defines, params)) {
          if (!found.some((q) => q.file === p.file && q.line === p.line && q.message === p.message)) found.push(p);
        }
      }
    }
  }
  return found;
}
