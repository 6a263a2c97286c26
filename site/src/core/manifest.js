// The manifest (shaders/manifest.json) loaded once in JavaScript, the twin of
// py_reference/manifest.py: the prose ("about") taken out of every map that mixes it
// with entries, and what the runtimes read of it: parameters by name, the #defines of
// constants and options, output divisors. Its shape against shaders/manifest.schema.json
// is core/manifest_shape.js's (Ajv, kept out of the pages). Pure functions, importing
// neither three.js nor Vite, so Node runs them against the Python
// (tests/test_site_core.py); nothing here repeats a value from the manifest.
import { SEQUENCE, check, holds, shown } from "./params.js";

const withoutAbout = (object) =>
  object && Object.fromEntries(Object.entries(object).filter(([name]) => name !== "about"));
const mapEach = (object, f) => Object.fromEntries(Object.entries(object ?? {}).map(([k, v]) => [k, f(v)]));

/** The manifest with the prose taken out of its maps: the sections of constants,
 * bindings, data and parameters, and each pass's conditions, input_with, grid,
 * slice_sweep, tiles_of and rows_of. A rule's own prose (skip_when.about, the planner's reason)
 * stays. Its shape must have been checked (manifest_shape.js checkedManifest; the site's
 * bundled manifest when the site was built). */
export function loadManifest(raw) {
  const pass = (spec) => {
    const out = { ...spec, params: withoutAbout(spec.params) };
    if (spec.input_when) out.input_when = mapEach(spec.input_when, withoutAbout);
    for (const key of ["input_with", "grid", "slice_sweep", "tiles_of", "rows_of"])
      if (spec[key]) out[key] = withoutAbout(spec[key]);
    // {"as": other}: that pass's divisor (the Python loader refuses one that names none).
    const divisor = spec.output_divisor?.as ? raw.passes[spec.output_divisor.as].output_divisor : spec.output_divisor;
    if (divisor)
      out.output_divisor = divisor.only_when ? { ...divisor, only_when: withoutAbout(divisor.only_when) } : divisor;
    if (spec.reads_frame_when) out.reads_frame_when = withoutAbout(spec.reads_frame_when);
    if (spec.identity_when?.values)
      out.identity_when = { ...spec.identity_when, values: spec.identity_when.values.map(withoutAbout) };
    return out;
  };
  return {
    ...raw,
    constants: withoutAbout(raw.constants),
    sequence_params: withoutAbout(raw.sequence_params),
    bindings: withoutAbout(raw.bindings),
    data: withoutAbout(raw.data),
    passes: mapEach(raw.passes, pass),
  };
}

const byName = new WeakMap();

/** Every parameter by its (globally unique) name, each with its name and its pass
 * ("sequence" for sequence_params) attached: Manifest.params. */
export function paramsByName(manifest) {
  if (!byName.has(manifest)) {
    byName.set(
      manifest,
      Object.fromEntries([
        ...Object.entries(manifest.sequence_params).map(([name, spec]) => [name, { ...spec, name, pass: SEQUENCE }]),
        ...Object.entries(manifest.passes).flatMap(([passName, pass]) =>
          Object.entries(pass.params).map(([name, spec]) => [name, { ...spec, name, pass: passName }]),
        ),
      ]),
    );
  }
  return byName.get(manifest);
}

/** A parameter by name, or an Error naming every one there is: Manifest.param. */
export function param(manifest, name) {
  const all = paramsByName(manifest);
  if (!Object.hasOwn(all, name))
    throw new Error(`unknown parameter ${shown(name)}; known: ${Object.keys(all).sort().join(", ")}`);
  return all[name];
}

/** Every parameter a pass's programs read: the sequence's (frame), those of the pass
 * it reads the values of (reads_params_of) and its own: Pass.all_params. */
export function passParams(manifest, passName) {
  const pass = manifest.passes[passName];
  const shared = {};
  for (const read of pass.reads_params_of ?? []) {
    for (const [name, param] of Object.entries(manifest.passes[read.pass].params))
      if (!read.params || read.params.includes(name)) shared[name] = param;
  }
  return { ...manifest.sequence_params, ...shared, ...pass.params };
}

/** The defaults of every parameter a pass's programs read: Manifest.defaults. */
export function defaults(manifest, passName) {
  return Object.fromEntries(
    Object.entries(passParams(manifest, passName)).map(([k, p]) => [k, structuredClone(p.default)]),
  );
}

/** Slots that carry a slot of the previous frame (e.g. history -> volumetric). */
export function historySlots(manifest) {
  return Object.assign({}, ...Object.values(manifest.passes).map((p) => p.history ?? {}));
}

/** The pass that writes `slot`. */
export function producerOf(manifest, slot) {
  const entry = Object.entries(manifest.passes).find(([, p]) => p.outputs.includes(slot));
  if (!entry) throw new Error(`no pass produces slot ${shown(slot)}`);
  return entry[0];
}

/** GLSL #defines from the manifest: constants, then each enum option's index and its
 * default's (MODE_DEFAULT) (Manifest.glsl_defines). A float constant stays a float literal: JSON gives
 * JavaScript 1.0 as 1, which GLSL would read as an int. */
export function glslDefines(manifest) {
  const defines = {};
  for (const [name, spec] of Object.entries(manifest.constants ?? {})) {
    defines[name] = spec.type === "float" && Number.isInteger(spec.value) ? spec.value.toFixed(1) : spec.value;
  }
  for (const pass of [{ params: manifest.sequence_params }, ...Object.values(manifest.passes)]) {
    for (const [name, p] of Object.entries(pass.params)) {
      if (p.type !== "enum") continue;
      p.options.forEach((option, i) => {
        defines[`${name}_${option}`.toUpperCase()] = i;
      });
      defines[`${name.toUpperCase()}_DEFAULT`] = p.options.indexOf(p.default); // a lib/ chunk's #ifndef fallback
    }
  }
  return defines;
}

/** The #defines that pick a pass's program for these values, as Pass.option_defines
 * (which says why enums are compiled in): each enum's option index under its name in
 * capitals (MODE 1), the output divisor as OUTPUT_DIVISOR, the divisor of an input
 * made by the pass whose values it reads (RAYS_DIVISOR), and for a rows_of pass the
 * divisor of the march whose lines it follows (LINES_DIVISOR). */
export function optionDefines(manifest, passName, values) {
  const pass = manifest.passes[passName];
  const defines = {};
  for (const [name, p] of Object.entries(passParams(manifest, passName))) {
    if (p.type !== "enum") continue;
    if (!Object.hasOwn(values ?? {}, name))
      throw new Error(`pass ${passName}: no value for its option ${shown(name)}, which picks its program`);
    defines[name.toUpperCase()] = p.options.indexOf(check({ ...p, name }, values[name]));
  }
  if (pass.output_divisor) defines.OUTPUT_DIVISOR = outputDivisor(pass, values);
  if (pass.rows_of) defines.LINES_DIVISOR = outputDivisor(manifest.passes[pass.rows_of.lines_of], values);
  for (const read of pass.reads_params_of ?? []) {
    const other = manifest.passes[read.pass];
    if (!other.output_divisor) continue;
    for (const slot of other.outputs)
      if (pass.inputs.includes(slot)) defines[`${slot.toUpperCase()}_DIVISOR`] = outputDivisor(other, values);
  }
  return defines;
}

/** How many times smaller than the screen a pass's output is: its output_divisor's value
 * for these values, or 1 where its only_when does not hold (a froxel grid is read at full
 * resolution): Pass.divisor. */
export function outputDivisor(pass, values) {
  const d = pass.output_divisor;
  if (!d) return 1;
  const value = values[d.param];
  // An option the screen chooses (resolution auto): chooseByRays (pass_graph.js) replaces
  // it first, and before only_when, whose own values it may choose too (integration auto).
  if (!Object.hasOwn(d.values, value))
    throw new Error(`parameter ${d.param}: ${shown(value)} names no divisor; the screen's size chooses one`);
  return holds(d.only_when, values) ? d.values[value] : 1;
}
