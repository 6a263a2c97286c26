// The pass graph read from the manifest's slots, the twin of py_reference/pass_graph.py:
// a pass's inputs name the outputs of the passes it needs, and plan() decides which of
// them a frame runs (skip_when, passes_constant, identity_when). Pure functions of the
// parsed manifest, so Node runs them against the Python (tests/test_site_core.py).
import { historySlots, outputDivisor, producerOf } from "./manifest.js";
import { holds } from "./params.js";
import { atlasSize, gridOf } from "./froxel_grid.js";
import { tilesOutputSize } from "./shadow_tiles.js";
import { rowsOutputSize } from "./shadow_rows.js";

/** Slots a viewer can look at: every pass output but the display step's (display_pass). */
export function stages(manifest) {
  return Object.entries(manifest.passes)
    .filter(([name]) => name !== manifest.display_pass)
    .flatMap(([, p]) => p.outputs);
}

/** Whether a pass reads `slot` with these parameter values (the manifest's input_when). */
export function needs(manifest, passName, slot, values) {
  return holds(manifest.passes[passName].input_when?.[slot], values);
}

/** A pass's output size for full-resolution size [width, height]: its fixed size (the
 * shadow maps), its froxel grid's atlas, a shadow map's tiles' atlas (tiles_of) or its rows along
 * the epipolar slices (rows_of), else ceil(n / divisor) with the divisor its
 * output_divisor names, as Pass.output_size (pass_spec.py) sizes them (e.g. rays at quarter resolution,
 * 157x91 -> 40x23). */
export function outputSize(manifest, pass, values, [width, height]) {
  if (pass.size) {
    const n = manifest.constants[pass.size].value;
    return [n, n];
  }
  if (pass.grid) return atlasSize(...gridOf(pass.grid, values));
  if (pass.tiles_of) return tilesOutputSize(manifest, pass);
  if (pass.rows_of) return rowsOutputSize(manifest, pass, values, [width, height]);
  const divisor = outputDivisor(pass, values);
  if (!divisor)
    throw new Error(`no output divisor for ${pass.output_divisor.param} = ${values[pass.output_divisor.param]}`);
  return [Math.ceil(width / divisor), Math.ceil(height / divisor)];
}

/** The values with every option that the screen chooses replaced by its choice for a
 * full-resolution screen of [width, height], as choose_by_rays (pass_graph.py) does:
 * first a pass's option_by_rays (integration auto), the first of its choices where the
 * grid of rays at its divisor value `at` has at least least_rays of them (setting the
 * divisor's by_rays option to `at` too), else the second; then an output divisor's
 * by_rays (resolution auto), the first of its choices whose grid has at least least_rays
 * rays, else the last. */
export function chooseByRays(manifest, values, [width, height]) {
  const chosen = { ...values };
  const rays = (d) => Math.ceil(width / d) * Math.ceil(height / d);
  for (const pass of Object.values(manifest.passes)) {
    const rule = pass.option_by_rays;
    if (!rule || chosen[rule.param] !== rule.option) continue;
    const { param, values: divisors, by_rays: own } = pass.output_divisor;
    const first = rays(divisors[rule.at]) >= rule.least_rays;
    chosen[rule.param] = rule.choices[first ? 0 : 1];
    if (first && chosen[param] === own.option) chosen[param] = rule.at;
  }
  for (const pass of Object.values(manifest.passes)) {
    const { param, values: divisors, by_rays: rule } = pass.output_divisor ?? {};
    if (!rule || chosen[param] !== rule.option) continue;
    chosen[param] = rule.choices.find((c) => rays(divisors[c]) >= rule.least_rays) ?? rule.choices.at(-1);
  }
  return chosen;
}

/** Input slots of their own size, not the output's (_free_size in image_pass.py): data
 * textures, shadow maps, reduced-resolution results, froxel grids (and their histories)
 * and a shadow map's tiles and rows. */
export function freeSize(manifest, slot) {
  if (manifest.data?.[slot]) return true;
  const made = historySlots(manifest)[slot] ?? slot;
  return Object.values(manifest.passes).some(
    (p) => p.outputs.includes(made) && (p.size || p.output_divisor || p.grid || p.tiles_of || p.rows_of),
  );
}

const same = (a, b) => (Array.isArray(a) ? a.length === b.length && a.every((x, i) => x === b[i]) : a === b);

/** Whether these values make a pass's output a constant (the manifest's skip_when). */
export function skipped(manifest, passName, values) {
  const skip = manifest.passes[passName].skip_when;
  return !!skip && skip.any.some((condition) => Object.entries(condition).every(([k, v]) => same(values[k], v)));
}

// Black and opaque: adds no light and transmits everything (image_pass.py's black()).
const BLACK = [0, 0, 0, 1];

/** Whether the sun's projection {uv, w} leaves a pass that needs the light on screen
 * (the manifest's needs_light_on_screen) nothing to blur toward: a sun behind the camera
 * would throw rays the opposite way, and one so far aside that its screen position leaves
 * the named parameter's range (at 90 degrees it is at infinity) has none; screen space
 * has no answer, so the pass adds nothing. */
export function lightUnusable(manifest, passName, light) {
  const pass = manifest.passes[passName];
  const range = pass.params[pass.needs_light_on_screen.param];
  return light.w <= 0 || light.uv.some((c) => !(c >= range.min && c <= range.max));
}

/** A pass's output when its own values (or the sun) make it a constant, with why; null
 * when it must run (own_constant in pass_graph.py: skip_when first, then the light; then
 * what the runtime knows from earlier frames, knownBlack). */
function ownConstant(manifest, passName, values, light, shortcuts, knownBlack) {
  const pass = manifest.passes[passName];
  if (shortcuts && pass.kind === "image" && skipped(manifest, passName, values)) {
    return { value: pass.skip_when.output ?? BLACK, why: pass.skip_when.about };
  }
  if (pass.needs_light_on_screen && lightUnusable(manifest, passName, light())) {
    return { value: BLACK, why: "the sun is behind the camera or too far aside" };
  }
  const black = shortcuts && knownBlack ? knownBlack(passName) : null;
  return black ? { value: BLACK, why: black } : null;
}

/** The passes to run for `stage`, in order, and the slots known to be constant without
 * running anything, as plan() in pass_graph.py: walking back from the stage, a pass is
 * constant when its skip_when matches, when the sun gives it no light, or when it passes
 * on a constant input (passes_constant); the inputs of a constant pass are not visited,
 * so nothing that only it reads is drawn. `light()` is the sun's projection {uv, w},
 * asked only of a pass that needs it. With `shortcuts` false only the light rule (which
 * is what the pass means, not a saving) holds: every other pass the stage reads runs,
 * for holding each shortcut to the unskipped result. `knownBlack(pass)`, if given, is the
 * reason the runtime knows a pass's output is black where nothing here says so (the blur
 * of an occlusion map that a query found black: frame_loop.py finds that at run time on
 * the CPU), else null; a shortcut too.
 * Returns {order: [pass], constants: {slot: rgba}, why: {pass: reason}}. */
export function plan(manifest, stage, values, { light, shortcuts = true, knownBlack = null }) {
  const order = [];
  const constants = {};
  const why = {};
  const decided = {}; // pass -> its constant output, or null when it runs
  const histories = historySlots(manifest);
  const visit = (slot) => {
    if (manifest.data?.[slot] || slot in histories) return null; // no pass makes it
    const name = producerOf(manifest, slot);
    if (name in decided) return decided[name];
    const pass = manifest.passes[name];
    let constant = ownConstant(manifest, name, values, light, shortcuts, knownBlack);
    if (!constant && shortcuts && pass.passes_constant) {
      const passed = visit(pass.passes_constant);
      if (passed) constant = { value: passed, why: `passes on a constant ${pass.passes_constant}` };
    }
    if (constant) {
      decided[name] = constants[pass.outputs[0]] = constant.value;
      why[name] = constant.why;
      return constant.value;
    }
    for (const input of pass.inputs) {
      // input_with: read only while another input (visited first) is computed.
      if (needs(manifest, name, input, values) && !(waitsOn(manifest, name, input) in constants)) visit(input);
    }
    decided[name] = null;
    order.push(name);
    return null;
  };
  visit(stage);
  return { order, constants, why };
}

/** The slot that must be computed for a pass to read `slot` (the manifest's input_with),
 * or undefined. */
export function waitsOn(manifest, passName, slot) {
  return manifest.passes[passName].input_with?.[slot];
}
