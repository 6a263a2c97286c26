// A shader parameter's value, the twin of py_reference/params.py: check one against the
// manifest's declaration, parse it from text (the address, a field), write it in a
// message, hand it to a uniform, and say whether a condition on values holds. Pure
// functions, importing nothing, so Node runs them against the Python.

export const SEQUENCE = "sequence"; // the pass of sequence_params (frame), which every pass reads
export const VECTOR_SIZES = { vec2: 2, vec3: 3 };
// How a number is written in the address and the fields, as on the command line
// (NUMBER_TEXT in py_reference/params.py): decimal, with an optional exponent.
export const NUMBER_TEXT = /^\s*[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$/;

/** Whether a condition on parameter values holds: every parameter it names has one of
 * the values it allows ({param: [allowed...]}; the empty condition holds). The one
 * reading of input_when, only_when, reads_frame_when and identity_when's values. */
export function holds(condition, values) {
  return Object.entries(condition ?? {}).every(([name, allowed]) => allowed.includes(values[name]));
}

const isNumber = (x) => typeof x === "number";

/** A value as the messages write it, the same text as shown() in py_reference/params.py:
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
