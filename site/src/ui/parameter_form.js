// A demo's controls for shader parameters, one per parameter straight from the manifest
// (paramControl, vectorControl for a vec3): the essential few in the form, the rest in a
// folded group. Every control writes its demo's values and then says what changed.
import { foldedGroup, paramControl, vectorControl } from "./controls.js";
import { params } from "../gl/params.js";

/** Controls of `names` into `form` (those in `essential`) or the returned folded group
 * `more`, each writing `values[name]` and then calling `changed(name)`. Returns {more,
 * rows: element by name, setAll(): every control shown at its value in `values`}. */
export function parameterControls(names, values, changed, { form, essential }) {
  const more = foldedGroup();
  const rows = {};
  const setters = {};
  for (const name of names) {
    const control = (params[name].type === "vec3" ? vectorControl : paramControl)(name, values[name], (n, v) => {
      values[n] = v;
      changed(n);
    });
    setters[name] = control.set;
    rows[name] = control.element;
    (essential.has(name) ? form : more.body).append(control.element);
  }
  const setAll = () => {
    for (const [name, set] of Object.entries(setters)) set(values[name]);
  };
  return { more, rows, setters, setAll };
}
