// The Shader Sandbox's sliders: the pass's own parameters, and those an edit declares
// for itself. `uniform float NAME; // slider MIN MAX [DEFAULT]` in an edited file gives
// NAME a slider, its value shared by every material built while it is there
// (extraUniforms), so that moving it needs no rebuild.
import { extraUniforms } from "../gl/shader_library.js";
import { paramControl, rangeControl } from "../ui/controls.js";
import { params } from "../gl/params.js";
import { manifest } from "../bundled_manifest.js";

const SLIDER_COMMENT = /^\s*uniform\s+float\s+(\w+)\s*;\s*\/\/\s*slider\s+(-?[\d.]+)\s+(-?[\d.]+)(?:\s+(-?[\d.]+))?/;

/** The slider rows of the uniforms declared so in `names` of `files`; `moved()` after each move. */
export function editSliders(files, names, moved) {
  const rows = [];
  for (const f of names) {
    for (const line of (files[f] ?? "").split("\n")) {
      const match = SLIDER_COMMENT.exec(line);
      if (!match) continue;
      const [, name, low, high, start] = match;
      extraUniforms[name] ??= { value: Number(start ?? low) };
      rows.push(
        rangeControl(
          {
            name: `edit-${name}`,
            label: `${name} (your uniform)`,
            min: low,
            max: high,
            step: (Number(high) - Number(low)) / 100,
            value: extraUniforms[name].value,
            unit: "",
            meaning: `from the comment on its declaration in ${f}`,
          },
          (v) => {
            extraUniforms[name].value = v;
            moved();
          },
        ).element,
      );
    }
  }
  return rows;
}

/** A control for each of a pass's own parameters a reader sets (not those from the
 * scene), writing `values` and then calling `changed(name)`. */
export function passSliders(passName, values, changed) {
  const rows = [];
  for (const name of Object.keys(manifest.passes[passName].params)) {
    const p = params[name];
    if (p.from_scene || !["float", "int", "enum"].includes(p.type)) continue;
    rows.push(
      paramControl(name, values[name], (n, v) => {
        values[n] = v;
        changed(n);
      }).element,
    );
  }
  return rows;
}
