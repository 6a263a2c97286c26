// The manifest (shaders/manifest.json) read in JavaScript, the twin of
// py_reference/manifest.py: parameters by name, their checks and their messages, the
// #defines of constants and options, output divisors. Pure functions of the parsed
// manifest, importing neither three.js nor Vite, so Node runs them against the Python
// (tests/test_site_core.py). The manifest is validated by the Python loader, which
// every test run goes through; nothing here repeats a value from it.

export const SEQUENCE = "sequence"; // the pass of sequence_params (frame), which every pass reads
export const VECTOR_SIZES = { vec2: 2, vec3: 3 };
// How a number is written in the address and the fields, as on the command line
// (NUMBER_TEXT in py_reference/manifest.py): decimal, with an optional exponent.
export const NUMBER_TEXT = /^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$/;

const withoutAbout = (object) => Object.entries(object ?? {}).filter(([name]) => name !== "about");

const byName = new WeakMap();

/** Every parameter by its (globally unique) name, each with its name and its pass
 * ("sequence" for sequence_params) attached: Manifest.params. */
export function paramsByName(manifest) {
  if (!byName.has(manifest)) {
    byName.set(
      manifest,
      Object.fromEntries([
        ...withoutAbout(manifest.sequence_params).map(([name, spec]) => [name, { ...spec, name, pass: SEQUENCE }]),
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
  const shared = pass.reads_params_of ? manifest.passes[pass.reads_params_of.pass].params : {};
  return Object.fromEntries(withoutAbout({ ...manifest.sequence_params, ...shared, ...pass.params }));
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

const isNumber = (x) => typeof x === "number";

/** A value as the messages write it, the same text as shown() in py_reference/manifest.py:
 * strings quoted as JSON, lists in brackets, numbers as JavaScript writes them. */
export function shown(value) {
  if (value === null || value === undefined) return "null";
  if (typeof value === "string") return JSON.stringify(value);
  if (Array.isArray(value)) return `[${value.map(shown).join(", ")}]`;
  if (typeof value === "object")
    return `{${Object.entries(value)
      .map(([k, v]) => `${JSON.stringify(k)}: ${shown(v)}`)
      .join(", ")}}`;
  return String(value);
}

/** The value if it is valid for the parameter `p` (from paramsByName), else an Error
 * with Param.check's message. */
export function check(p, value) {
  const where = `parameter ${p.name}`;
  if (p.type === "enum") {
    if (typeof value !== "string" || !p.options.includes(value))
      throw new Error(`${where}: ${shown(value)} is not one of ${p.options.join(", ")}`);
    return value;
  }
  let parts;
  if (p.type in VECTOR_SIZES) {
    const size = VECTOR_SIZES[p.type];
    if (!Array.isArray(value) || value.length !== size || !value.every(isNumber)) {
      throw new Error(`${where}: needs ${size} comma-separated numbers, got ${shown(value)}`);
    }
    parts = value;
  } else if (p.type === "int") {
    if (!Number.isInteger(value)) throw new Error(`${where}: ${shown(value)} is not an integer`);
    parts = [value];
  } else {
    if (!isNumber(value)) throw new Error(`${where}: ${shown(value)} is not a number`);
    parts = [value];
  }
  for (const x of parts) {
    if (!Number.isFinite(x)) throw new Error(`${where}: ${shown(value)} is not finite`);
    if (!(x >= p.min && x <= p.max))
      throw new Error(`${where}: ${shown(value)} is outside its range [${shown(p.min)}, ${shown(p.max)}]`);
  }
  return value;
}

/** Text (the address, a form field) to a checked value: Param.parse. */
export function parse(p, text) {
  const where = `parameter ${p.name}`;
  if (p.type === "enum") return check(p, text);
  if (p.type in VECTOR_SIZES) {
    const size = VECTOR_SIZES[p.type];
    const parts = text.split(",");
    if (parts.length !== size || !parts.every((t) => NUMBER_TEXT.test(t))) {
      throw new Error(`${where}: needs ${size} comma-separated numbers, got ${shown(text)}`);
    }
    return check(p, parts.map(Number));
  }
  if (!NUMBER_TEXT.test(text)) throw new Error(`${where}: ${shown(text)} is not a number`);
  return check(p, Number(text));
}

/** A value as text that parse() reads back. */
export function format(value) {
  return Array.isArray(value) ? value.join(",") : String(value);
}

/** What the GL uniform receives: an enum becomes its option index (Param.uniform_value). */
export function uniformValue(p, value) {
  return p.type === "enum" ? p.options.indexOf(value) : value;
}

/** GLSL #defines from the manifest: constants, then each enum option's index and its
 * default's (MODE_DEFAULT) (Manifest.glsl_defines). A float constant stays a float literal: JSON gives
 * JavaScript 1.0 as 1, which GLSL would read as an int. */
export function glslDefines(manifest) {
  const defines = {};
  for (const [name, spec] of Object.entries(manifest.constants ?? {})) {
    defines[name] = spec.type === "float" && Number.isInteger(spec.value) ? spec.value.toFixed(1) : spec.value;
  }
  for (const pass of [
    { params: Object.fromEntries(withoutAbout(manifest.sequence_params)) },
    ...Object.values(manifest.passes),
  ]) {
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
 * capitals (MODE 1), the output divisor as OUTPUT_DIVISOR, and the divisor of an input
 * made by the pass whose values it reads (RAYS_DIVISOR). */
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
  const other = pass.reads_params_of ? manifest.passes[pass.reads_params_of.pass] : null;
  if (other?.output_divisor) {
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
  if (!withoutAbout(d.only_when).every(([name, allowed]) => allowed.includes(values[name]))) return 1;
  return d.values[values[d.param]];
}
