// The files the Shader Sandbox opens for a pass: its programs' entry shaders and every
// lib/ file they include.
import { flatten } from "../core/glsl_include.js";
import { manifest } from "../bundled_manifest.js";

/** The files a pass's programs read, entry files first, in include order. */
export function passFiles(files, passName) {
  const seen = [];
  for (const program of Object.values(manifest.passes[passName].programs)) {
    for (const entry of [program.fragment, program.vertex]) {
      if (!seen.includes(entry)) seen.push(entry);
      try {
        for (const [file] of flatten(files, entry).lineMap) if (!seen.includes(file)) seen.push(file);
      } catch {
        // a broken include: the files found so far; the check reports the problem
      }
    }
  }
  return seen;
}
