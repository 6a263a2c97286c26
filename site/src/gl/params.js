// The parameters of the bundled manifest, by name: core/params.js's checks bound to
// shaders/manifest.json for the pages' controls and address. The manifest from
// bundled_manifest.js, not through shader_library.js: the article's 2D figures use these
// controls and must not pull in three.js and the shaders with them.
import { manifest } from "../bundled_manifest.js";
import * as core from "../core/manifest.js";
import * as values from "../core/params.js";

/** Every parameter by its (globally unique) name, with its name and pass attached. */
export const params = core.paramsByName(manifest);

/** The defaults of every parameter a pass's programs read (reads_params_of included). */
export const defaults = (passName) => core.defaults(manifest, passName);

/** The value if valid for the parameter, else throws an Error saying why. */
export const check = (name, value) => values.check(core.param(manifest, name), value);

/** Text (from a URL or a form field) to a checked value. */
export const parse = (name, text) => values.parse(core.param(manifest, name), text);

export const format = (name, value) => values.format(value);

/** What the GL uniform receives: an enum becomes its option index. */
export const uniformValue = (name, value) => values.uniformValue(params[name], value);
