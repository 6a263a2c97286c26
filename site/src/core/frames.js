// What one frame does around its plan, decided in one place: the twin of
// py_reference/frames.py (its docstring says what a record holds), held to it under Node
// by tests/test_frames_parity.py. gl/pipeline.js draws what a record says and decides
// nothing of its own, except what only a drawn image shows (the occlusion queries, which
// tell plan() instead). Pure functions of the parsed manifest.
import { historySlots, passParams } from "./manifest.js";
import { needs, waitsOn } from "./pass_graph.js";
import { holds } from "./params.js";

// The cameras whose maps depend on a light and the geometry alone: kept while both hold.
export const LIGHT_CAMERAS = ["sun", "spot"];

/** Slots whose previous frame a history slot carries (e.g. volumetric). */
export function historySources(manifest) {
  return new Set(Object.values(historySlots(manifest)));
}

/** The target a pass writing `slot` draws into this frame: by parity for a history
 * source, else the slot's own; the other parity (or the spare) when that one holds a
 * history this frame reads. */
export function targetName(slot, parity, sources, taken) {
  let name = sources.has(slot) ? `${slot}:${parity}` : slot;
  if (taken.has(name)) name = sources.has(slot) ? `${slot}:${1 - parity}` : `${slot}:spare`;
  return name;
}

const sameList = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);

/** The input slot a pass's output equals with these values (its identity_when): by
 * values (of any pass: names are unique), or when every input it would add is a known
 * constant that adds nothing (`constants` from plan()); null when it must be drawn. */
export function identityInput(manifest, passName, values, constants) {
  const identity = manifest.passes[passName].identity_when;
  if (!identity) return null;
  if ((identity.values ?? []).some((condition) => holds(condition, values))) return identity.input;
  if (!identity.constants) return null;
  const addsNothing = ([slot, value]) =>
    !needs(manifest, passName, slot, values) || (slot in constants && sameList(constants[slot], value));
  return Object.entries(identity.constants).every(addsNothing) ? identity.input : null;
}

/** Whether a pass's output moves with the frame number (reads_frame_when; absent: always). */
export function readsFrame(pass, values) {
  const when = pass.reads_frame_when;
  if (when === undefined) return true;
  if (when === false) return false;
  return Object.keys(when).length > 0 && holds(when, values);
}

/** What a froxel grid depends on besides its inputs: the camera, the lights and the
 * geometry, and its values (the frame number only where it moves the jitter). */
function gridKey(manifest, passName, values, view) {
  const pass = manifest.passes[passName];
  const own = Object.keys(passParams(manifest, passName))
    .sort()
    .filter((name) => name !== "frame" || readsFrame(pass, values))
    .map((name) => [name, JSON.stringify(values[name])]);
  return JSON.stringify([view.camera, view.sun, view.spot, own]);
}

/** The inputs a grid reads as the images they are: a target and the frame it was drawn in. */
function signature(inputs, drawn) {
  return JSON.stringify(Object.entries(inputs).map(([slot, at]) => [slot, at, drawn[at.target ?? at.history] ?? null]));
}

/** The record of one frame (py_reference/frames.py frame_record). `values`: every
 * parameter's value (names are unique); `planned`: plan()'s {order, constants};
 * `view`: {camera, sun, spot} keys (spot null: the scene has none); `previous`: the
 * record of the frame before (null: none, e.g. a new size), whose histories are read
 * only when `sameShot` (a cut starts a new shot; what it kept stays). `shortcuts`
 * false: no identity is taken (every pass the plan keeps is drawn), for holding each
 * shortcut to the unskipped frame. */
export function frameRecord(
  manifest,
  stage,
  values,
  planned,
  view,
  previous,
  frame,
  sameShot = true,
  shortcuts = true,
) {
  const histories = historySlots(manifest);
  const sources = historySources(manifest);
  const { order, constants } = planned;
  const continues = previous !== null && sameShot; // the history of the frame before is read
  const carried = continues ? previous.history : {};
  const lightsHeld = continues && LIGHT_CAMERAS.every((light) => previous.view[light] === view[light]);
  const held = lightsHeld && previous.view.camera === view.camera;
  const taken = new Set(Object.values(carried).flatMap((at) => ("target" in at ? [at.target] : [])));
  const kept = { ...(previous?.kept ?? {}) };
  const drawn = { ...(previous?.drawn ?? {}) };
  const parity = frame % 2;
  const at = {}; // slot -> its location this frame
  const steps = [];
  // The target a runtime that binds textures fills with the colour (as its pass would draw).
  const constant = (slot) => ({
    constant: [...constants[slot]],
    of: slot,
    target: targetName(slot, parity, sources, taken),
  });

  for (const name of order) {
    const pass = manifest.passes[name];
    const out = pass.outputs[0];
    const target = targetName(out, parity, sources, taken);
    const step = { pass: name, do: "draw", target, inputs: {} };
    steps.push(step);
    if (pass.kind === "geometry") {
      const light = LIGHT_CAMERAS.includes(pass.camera) ? pass.camera : null;
      if (light && view[light] === null) {
        Object.assign(step, { do: "absent", target: null });
        at[out] = { black: true };
        continue;
      }
      at[out] = { target };
      if (light && kept[out]?.key === view[light] && kept[out].target === target) {
        step.do = "keep";
        continue;
      }
      drawn[target] = frame;
      if (light) kept[out] = { key: view[light], target };
      continue;
    }
    const identity = shortcuts ? identityInput(manifest, name, values, constants) : null;
    if (identity !== null) {
      // e.g. no rays and no fog: the scene itself; a froxel grid: no per-pixel history
      Object.assign(step, { do: "identity", target: null, input: identity });
      at[out] = at[identity] ?? constant(identity);
      continue;
    }
    for (const slot of pass.inputs) {
      if (!needs(manifest, name, slot, values)) continue;
      if (waitsOn(manifest, name, slot) in constants) {
        step.inputs[slot] = { black: true }; // not made (see plan); what it serves is the constant
      } else if (manifest.data?.[slot]) {
        step.inputs[slot] = { data: slot };
      } else if (slot in histories) {
        const restarted = (pass.held_view_history && !held) || (pass.light_history && !lightsHeld);
        let location = restarted ? null : (carried[histories[slot]] ?? null);
        if (location !== null && !("constant" in location)) location = { history: location.target };
        step.inputs[slot] = location ?? { empty: true };
      } else if (slot in constants) {
        step.inputs[slot] = constant(slot);
      } else {
        step.inputs[slot] = at[slot];
      }
    }
    // Whether this pass reads a history this frame (its shader's historyValid): not on a
    // new shot, nor where a rule above started its history again.
    step.history_valid =
      continues && !Object.entries(step.inputs).some(([slot, loc]) => slot in histories && "empty" in loc);
    step.from_scene = Object.entries(passParams(manifest, name))
      .filter(([, p]) => p.from_scene)
      .map(([n]) => n)
      .sort();
    step.bindings = !!(pass.needs_scene || pass.grid);
    if (pass.black_when_black) step.black_when_black = pass.black_when_black.input;
    if (pass.grid || pass.tiles_of) {
      // A grid, or a shadow map's tiles (a function of the map alone): kept while what
      // it was drawn from holds.
      const key = pass.grid ? gridKey(manifest, name, values, view) : "[]";
      const inputs = signature(step.inputs, drawn);
      const blends = continues && Object.entries(step.inputs).some(([s, loc]) => s in histories && !("empty" in loc));
      const heldGrid = kept[out];
      if (heldGrid && !blends && heldGrid.key === key && heldGrid.inputs === inputs) {
        Object.assign(step, { do: "keep", target: heldGrid.target });
        at[out] = { target: heldGrid.target };
        continue;
      }
      kept[out] = { key, inputs, target };
    }
    drawn[target] = frame;
    at[out] = { target };
  }
  for (const slot of Object.keys(constants)) at[slot] ??= constant(slot);
  const history = Object.fromEntries([...sources].sort().flatMap((s) => (s in at ? [[s, at[s]]] : [])));
  return {
    frame,
    view: { ...view },
    held,
    history_valid: continues,
    steps,
    slots: at,
    stage: at[stage] ?? null,
    history,
    kept,
    drawn,
  };
}
