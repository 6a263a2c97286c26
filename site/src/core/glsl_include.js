// The shader include resolver, the same algorithm as py_reference/glsl_include.py (a
// test holds the two to identical output): quoted relative includes, each file once per
// program, cycles and paths outside shaders/ are errors, no #version in shared files, and
// a line map back to (file, line). It works on a map of path -> text, so the browser
// (files bundled by Vite) and Node (files read from disk) share it.

const INCLUDE_LINE = /^\s*#\s*include\s+"([^"]+)"\s*(\/\/.*)?$/;
const ANY_INCLUDE = /^\s*#\s*include\b/;
const VERSION_LINE = /^\s*#\s*version\b/;
export const PRELUDE_FILE = "<prelude>";

export const DIALECT_HEADERS = {
  webgl2: ["#version 300 es", "precision highp float;", "precision highp int;", "precision highp sampler2D;"],
  gl330: ["#version 330 core"],
};

export class ShaderSourceError extends Error {}

function normalize(path) {
  const parts = [];
  for (const part of path.split("/")) {
    if (part === "" || part === ".") continue;
    if (part === ".." && parts.length && parts[parts.length - 1] !== "..") parts.pop();
    else parts.push(part);
  }
  return parts.join("/");
}

function dirname(path) {
  const i = path.lastIndexOf("/");
  return i < 0 ? "" : path.slice(0, i);
}

/** The file with its includes expanded; returns {text, lineMap: [[file, line], ...]}. */
export function flatten(files, entry) {
  const lines = [];
  const lineMap = [];
  const emitted = new Set();

  function expand(rel, stack) {
    if (stack.includes(rel)) {
      const chain = [...stack.slice(stack.indexOf(rel)), rel].join(" -> ");
      throw new ShaderSourceError(`shader include cycle: ${chain}`);
    }
    if (emitted.has(rel)) return;
    emitted.add(rel);
    if (!(rel in files)) {
      const where = stack.length ? ` (included from ${stack[stack.length - 1]})` : "";
      throw new ShaderSourceError(`cannot read shader ${rel}${where}`);
    }
    const text = files[rel].replace(/\r\n/g, "\n").replace(/\r/g, "\n");
    text.split("\n").forEach((line, index) => {
      const number = index + 1;
      if (VERSION_LINE.test(line)) {
        throw new ShaderSourceError(
          `${rel}:${number}: shared shader files carry no #version line; each runtime prepends its own`,
        );
      }
      const match = INCLUDE_LINE.exec(line);
      if (match) {
        const target = normalize(`${dirname(rel)}/${match[1]}`);
        if (target.startsWith("../") || target === ".." || match[1].startsWith("/")) {
          throw new ShaderSourceError(`${rel}:${number}: include '${match[1]}' leaves the shaders folder`);
        }
        expand(target, [...stack, rel]);
      } else if (ANY_INCLUDE.test(line)) {
        throw new ShaderSourceError(`${rel}:${number}: only #include "relative/path" is supported`);
      } else {
        lines.push(line);
        lineMap.push([rel, number]);
      }
    });
  }

  expand(normalize(entry), []);
  return { text: lines.join("\n"), lineMap };
}

/** Prelude plus flattened file: exactly what the compiler sees. */
export function buildSource(files, entry, dialect, defines) {
  const header = DIALECT_HEADERS[dialect];
  if (!header) throw new ShaderSourceError(`unknown GLSL dialect '${dialect}'`);
  const head = [...header, ...Object.entries(defines).map(([k, v]) => `#define ${k} ${v}`)];
  const body = flatten(files, entry);
  return {
    text: `${head.join("\n")}\n${body.text}`,
    lineMap: [...head.map((_, i) => [PRELUDE_FILE, i + 1]), ...body.lineMap],
  };
}

/** The [file, line] a compiler's line number (1-based) came from, or null; `offset`:
 * lines the driver got before our text (three.js writes its own version and defines). */
export function originOf(source, line, offset = 0) {
  return source.lineMap[line - offset - 1] ?? null;
}

/** A compiler log with each `0:LINE` (ANGLE, Mesa, glslang) as `file:line`. */
export function remapLog(source, log, offset = 0) {
  return log.replace(/(?<![\w.:])0:(\d+)/g, (whole, line) => {
    const origin = originOf(source, Number(line), offset);
    return origin ? `${origin[0]}:${origin[1]}` : whole;
  });
}
