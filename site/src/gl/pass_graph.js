// The pass graph read from the manifest's slots, as py_reference/pass_graph.py does:
// a pass's inputs name the outputs of the passes it needs.
import { manifest } from "./shader_library.js";

export const DISPLAY_PASS = "display";

/** Slots that carry a slot of the previous frame (e.g. history -> volumetric). */
export const historySlots = Object.assign({}, ...Object.values(manifest.passes).map((p) => p.history ?? {}));

export function producerOf(slot) {
  const entry = Object.entries(manifest.passes).find(([, p]) => p.outputs.includes(slot));
  if (!entry) throw new Error(`no pass produces slot ${slot}`);
  return entry[0];
}

/** Slots a viewer can look at: every pass output but the display step's. */
export const stages = Object.entries(manifest.passes)
  .filter(([name]) => name !== DISPLAY_PASS)
  .flatMap(([, p]) => p.outputs);

/** Whether a pass reads `slot` with these parameter values (the manifest's input_when). */
export function needs(passName, slot, values) {
  const condition = manifest.passes[passName].input_when?.[slot];
  return !condition || Object.entries(condition).every(([name, allowed]) => allowed.includes(values[name]));
}

/** Names of the passes needed for `slot`, each after those it reads from; with `values`,
 * inputs those values do not read are left out. Data slots (files) and history slots
 * (the previous frame) have no pass. */
export function passesFor(slot, values = null) {
  const order = [];
  (function visit(s) {
    if (manifest.data?.[s] || s in historySlots) return;
    const name = producerOf(s);
    for (const input of manifest.passes[name].inputs) if (!values || needs(name, input, values)) visit(input);
    if (!order.includes(name)) order.push(name);
  })(slot);
  return order;
}

const same = (a, b) => (Array.isArray(a) ? a.length === b.length && a.every((x, i) => x === b[i]) : a === b);

/** Whether these values make a pass's output a constant (the manifest's skip_when). */
export function skipped(passName, values) {
  const skip = manifest.passes[passName].skip_when;
  return !!skip && skip.any.some((condition) => Object.entries(condition).every(([k, v]) => same(values[k], v)));
}
