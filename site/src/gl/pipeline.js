// One frame of the god-ray pass graph in three.js, as py_reference/pass_graph.py runs it:
// the passes plan() says a stage needs with these values, into float targets, then the
// display step onto the canvas. It keeps the previous frame's output of any slot that a
// history slot carries (temporal accumulation), with that frame's camera.
import { Matrix4 } from "three";
import { ImagePasses } from "./image_passes.js";
import { identityInput, needs, outputSize, plan, waitsOn } from "../core/pass_graph.js";
import { blueNoiseTexture } from "./data_textures.js";
import { OcclusionQueries } from "./occlusion_queries.js";
import { manifest } from "./shader_library.js";
import { historySlots as historySlotsOf, passParams, producerOf as producerIn } from "../core/manifest.js";
import { makeTarget } from "./targets.js";
import { gridProblem } from "../core/froxel_grid.js";

const historySlots = historySlotsOf(manifest);
const producerOf = (slot) => producerIn(manifest, slot);
const HISTORY_SOURCES = new Set(Object.values(historySlots));
// Passes whose output is black when an input slot's colour is black everywhere (the
// manifest's black_when_black: the blur sums taps of its occlusion map). That map's
// drawing is bracketed by an occlusion query (occlusion_queries.js); once one has
// answered "black" for this frame's key, the pass is planned as a constant and the map,
// which nothing else then reads, is not drawn either. pass_graph.py skips the pass in
// render_slots, seeing the map on the CPU.
const BLACK_WHEN_BLACK = Object.fromEntries(
  Object.entries(manifest.passes)
    .filter(([, pass]) => pass.black_when_black)
    .map(([name, pass]) => [name, pass.black_when_black.input]),
);
const QUERIED = new Set(Object.values(BLACK_WHEN_BLACK).map(producerOf));

/** What a frame sees, as a string: camera matrices and the sun's direction. */
function viewKey(scenePasses, camera) {
  const d = scenePasses.sun.direction;
  return [...camera.matrixWorld.elements, ...camera.projectionMatrix.elements, d.x, d.y, d.z].join(",");
}

/** A froxel grid this browser cannot draw (its atlas is larger than the largest
 * texture, or its first slice is not in front of its far end): the message says which
 * grids fit. */
export class GridError extends Error {}

export class Pipeline {
  constructor(renderer) {
    this.renderer = renderer;
    this.images = new ImagePasses(renderer);
    this.targets = {};
    this.size = [0, 0];
    this.lastLight = null;
    this.produced = {};
    this.frame = 0;
    this.previous = null; // {camera matrices, textures by slot, shot}
    this.shadowKeys = {}; // shadow-map slot -> what it was drawn for
    this.gridKeys = {}; // froxel grid slot -> {key, inputs, target} of the frame that drew it
    this.lastRun = []; // names of the passes the last frame drew, for the tests and the inspector
    this.lastSkipped = []; // "pass (why)" for those of its stage it did not draw
    this.heldFrames = 0; // frames in a row, this one included, that held one view
    this.queries = new OcclusionQueries(renderer.getContext());
    // The largest texture a froxel grid's atlas may be: the context's; a test may plan
    // for a smaller device (WebGL2 promises only 2048).
    this.maxTextureSize = renderer.capabilities.maxTextureSize;
    // false: no shortcut (skip_when, passes_constant, identity_when), every pass the stage
    // reads is drawn; for tests that compare each shortcut with the unskipped frame.
    this.shortcuts = true;
  }

  resize(width, height) {
    if (this.size[0] === width && this.size[1] === height) return;
    for (const t of Object.values(this.targets)) t.dispose();
    this.targets = {};
    this.size = [width, height];
    this.previous = null; // a new size is a cut
  }

  target(key, [width, height], depth) {
    const t = this.targets[key];
    if (t && t.width === width && t.height === height) return t;
    t?.dispose();
    this.targets[key] = makeTarget(this.renderer, width, height, depth);
    return this.targets[key];
  }

  sizeOf(pass, values) {
    return outputSize(manifest, pass, values, this.size);
  }

  /** Forget the history: the next frame starts a new shot (a camera cut). */
  cut() {
    this.previous = null;
  }

  /** Whether a frame of this camera would hold the last one's view (same shot, camera and
   * sun), so that its accumulation goes on: the demos pick the next frame's values by it. */
  isHeld(scenePasses, camera, shot = scenePasses) {
    if (camera.parent === null && camera.matrixWorldAutoUpdate) camera.updateMatrixWorld();
    return this.previous !== null && this.previous.shot === shot && this.previous.view === viewKey(scenePasses, camera);
  }

  /** Compute `stage` (a slot) for the camera and values; returns the passes it ran
   * (also in lastRun; lastSkipped says why the others of the stage did not run).
   * `shot` names what is being looked at; history carries over only within one shot. */
  compute(scenePasses, camera, values, stage, shot = scenePasses) {
    // As renderer.render does: the occlusion map's key and the sun's projection are then
    // of the matrices the frame draws with, never stale ones.
    if (camera.parent === null && camera.matrixWorldAutoUpdate) camera.updateMatrixWorld();
    const history = this.previous && this.previous.shot === shot ? this.previous : null;
    const bindings = scenePasses.bindings(camera);
    if (history) Object.assign(bindings, history.bindings, { historyValid: 1 });
    // A held view (camera and sun as the frame before) keeps the histories that nothing
    // reprojects (held_view_history: the composite's accumulation), as pass_graph.same_view.
    const view = viewKey(scenePasses, camera);
    const held = history !== null && history.view === view;
    this.heldFrames = held ? this.heldFrames + 1 : 1;
    const frame = {
      scenePasses,
      camera,
      bindings,
      history,
      held,
      values: { ...values, frame: this.frame },
      parity: this.frame % 2,
    };
    const light = () => (this.lastLight = scenePasses.lightUv(camera));
    const keys = {};
    frame.drawKey = (passName) => (keys[passName] ??= this.drawKey(passName, frame));
    this.queries.poll();
    const knownBlack = (passName) => {
      const slot = BLACK_WHEN_BLACK[passName];
      return slot && this.queries.black(frame.drawKey(producerOf(slot)))
        ? `its ${slot} map is black: an occlusion query of an earlier frame with the same view found nothing bright`
        : null;
    };
    const { order, constants, why } = plan(manifest, stage, frame.values, {
      light,
      shortcuts: this.shortcuts,
      knownBlack,
    });
    frame.constants = constants;
    this.produced = {};
    this.producedTargets = {};
    this.lastRun = [];
    this.lastSkipped = Object.entries(why).map(([name, reason]) => `${name} (${reason})`);
    for (const passName of order) {
      if (manifest.passes[passName].kind === "geometry") this.drawGeometry(passName, frame);
      else this.drawImage(passName, frame);
    }
    // A constant is filled in only where something reads it: the display step, or the
    // next frame's history (the temporal pass of a constant is that constant).
    for (const slot of [stage, ...HISTORY_SOURCES])
      if (slot in constants && !this.produced[slot]) this.fill(slot, frame);
    const textures = {};
    for (const slot of HISTORY_SOURCES) if (this.produced[slot]) textures[slot] = this.produced[slot];
    this.previous = {
      shot,
      view,
      textures,
      bindings: {
        previousViewMatrix: new Matrix4().copy(camera.matrixWorldInverse),
        previousProjectionMatrix: new Matrix4().copy(camera.projectionMatrix),
      },
    };
    this.frame += 1;
    return this.lastRun;
  }

  /** Render target of a slot this frame: history sources alternate between two, so that
   * the previous frame's stays readable. */
  slotTarget(passName, { values, parity }, depth) {
    const slot = manifest.passes[passName].outputs[0];
    let key = HISTORY_SOURCES.has(slot) ? `${slot}:${parity}` : slot;
    // Never a target the previous frame's history is read from: a kept froxel grid may sit
    // in this frame's parity, and a pass that was an identity (the temporal pass with the
    // blend off) handed on another slot's target as the frame's output, its history.
    const held = new Set(Object.values(this.previous?.textures ?? {}));
    if (this.targets[key] && held.has(this.targets[key].texture)) {
      key = HISTORY_SOURCES.has(slot) ? `${slot}:${1 - parity}` : `${slot}:spare`;
    }
    return this.target(key, this.sizeOf(manifest.passes[passName], values), depth);
  }

  /** What a geometry pass's image depends on, as a string: equal keys, equal images. */
  drawKey(passName, { scenePasses, camera, values }) {
    const pass = manifest.passes[passName];
    const own = Object.keys(pass.params).map((name) => values[name]);
    return JSON.stringify([scenePasses.drawKey(passName, camera), own, this.sizeOf(pass, values)]);
  }

  setProduced(slot, target) {
    this.produced[slot] = target.texture;
    this.producedTargets[slot] = target;
    if (this.gridKeys[slot] && !this.gridKeys[slot].target) this.gridKeys[slot].target = target;
  }

  drawGeometry(passName, frame) {
    const pass = manifest.passes[passName];
    const slot = pass.outputs[0];
    const { scenePasses, camera, values } = frame;
    if (!scenePasses.hasCamera(pass.camera)) {
      this.produced[slot] = this.images.black; // e.g. no spot light: nothing reads it
      this.lastSkipped.push(`${passName} (no such light)`);
      return;
    }
    const out = this.slotTarget(passName, frame, true);
    // A shadow map depends on its light and the geometry alone: drawn again only when
    // either changed (targets are per size, so a new target also has no key).
    const lightKey = pass.camera === "sun" || pass.camera === "spot" ? scenePasses.lightKey(pass.camera) : null;
    if (lightKey && this.shadowKeys[slot]?.key === lightKey && this.shadowKeys[slot].target === out) {
      this.setProduced(slot, out);
      this.lastSkipped.push(`${passName} (kept from an earlier frame)`);
      return;
    }
    const query = this.shortcuts && QUERIED.has(passName) ? this.queries.around(frame.drawKey(passName)) : null;
    scenePasses.render(this.renderer, passName, camera, values, out, query);
    if (lightKey) this.shadowKeys[slot] = { key: lightKey, target: out };
    this.setProduced(slot, out);
    this.lastRun.push(passName);
  }

  drawImage(passName, frame) {
    const pass = manifest.passes[passName];
    const slot = pass.outputs[0];
    const { values, constants, history } = frame;
    if (pass.grid) {
      const problem = gridProblem(pass.grid, values, this.maxTextureSize);
      if (problem) throw new GridError(problem);
    }
    const identity = this.shortcuts ? identityInput(manifest, passName, values, constants) : null;
    if (identity) {
      this.produced[slot] = this.produced[identity]; // e.g. no rays, no fog: the scene itself
      this.producedTargets[slot] = this.producedTargets[identity];
      this.lastSkipped.push(`${passName} (its output is its ${identity})`);
      return;
    }
    const inputs = {};
    for (const input of pass.inputs) {
      if (!needs(manifest, passName, input, values)) continue;
      // Not made this frame (see plan): bound to black, never to an earlier frame's image.
      if (waitsOn(manifest, passName, input) in constants) continue;
      if (input in constants && !this.produced[input]) this.fill(input, frame);
      if (manifest.data?.[input]) inputs[input] = blueNoiseTexture();
      else if (input in historySlots) {
        // An absent history is empty (alpha 0: no frames); the temporal pass reads historyValid.
        const kept = pass.held_view_history && !frame.held ? null : history?.textures[historySlots[input]];
        inputs[input] = kept ?? this.images.empty;
      } else inputs[input] = this.produced[input];
    }
    // Parameters the manifest marks from_scene (light_uv, light_radius) are the scene's
    // sun as this camera sees it. A pass in the plan with a light_uv has a usable light
    // (plan() asked already). (The composite reads the blur's values, light_uv among
    // them, for its near-light box.)
    const derived = Object.entries(passParams(manifest, passName)).filter(([, p]) => p.from_scene);
    const passValues = derived.length
      ? {
          ...values,
          ...Object.fromEntries(derived.map(([name]) => [name, frame.scenePasses.fromScene(name, frame.camera)])),
        }
      : values;
    if (pass.grid && this.keepGrid(passName, frame, inputs)) return;
    const out = this.slotTarget(passName, frame, false);
    const bindings = pass.needs_scene ? frame.bindings : null;
    if (pass.slice_sweep) {
      const size = this.sizeOf(pass, values);
      const carries = [0, 1].map((n) => this.target(`${slot}:carry ${n}`, size, false));
      this.images.runSweep(passName, inputs, passValues, out, carries, bindings);
    } else {
      this.images.run(passName, inputs, passValues, out, null, bindings);
    }
    this.setProduced(slot, out);
    this.lastRun.push(passName);
  }

  /** Whether a froxel grid pass keeps its output of the frame before, as _grid in
   * py_reference/pass_graph.py: only when nothing it depends on changed (the camera, the
   * lights, the geometry, its values, the frame number where it moves the jitter, its
   * inputs) and it blended in no history (a blend moves it on every frame). Records this
   * frame's key either way. */
  keepGrid(passName, frame, inputs) {
    const pass = manifest.passes[passName];
    const slot = pass.outputs[0];
    const { values, scenePasses, camera } = frame;
    const when = pass.reads_frame_when;
    const readsFrame =
      when === undefined ||
      (when !== false &&
        Object.entries(when)
          .filter(([k]) => k !== "about")
          .every(([k, allowed]) => allowed.includes(values[k])));
    const own = Object.keys(passParams(manifest, passName))
      .filter((n) => n !== "frame" || readsFrame)
      .map((n) => values[n]);
    const key = JSON.stringify([
      viewKey(scenePasses, camera),
      scenePasses.lightKey("sun"),
      scenePasses.lightKey("spot"),
      own,
    ]);
    const blends =
      Object.keys(inputs).some((s) => s in historySlots && inputs[s] !== this.images.empty) && frame.history !== null;
    const held = this.gridKeys[slot];
    const same =
      held &&
      !blends &&
      held.key === key &&
      Object.keys(inputs).length === Object.keys(held.inputs).length &&
      Object.entries(inputs).every(([s, t]) => held.inputs[s] === t);
    if (same) {
      this.setProduced(slot, held.target);
      this.lastSkipped.push(`${passName} (kept from an earlier frame: nothing it depends on changed)`);
      return true;
    }
    // The target this frame draws into is recorded once drawn (setProduced).
    this.gridKeys[slot] = { key, inputs: { ...inputs }, target: null };
    return false;
  }

  /** A constant slot as an image of its pass's size, for a pass or the display to read.
   * clearBufferfv writes the exact floats: setClearColor would premultiply by alpha. */
  fill(slot, frame) {
    const out = this.slotTarget(producerOf(slot), frame, false);
    this.renderer.setRenderTarget(out);
    const gl = this.renderer.getContext();
    gl.clearBufferfv(gl.COLOR, 0, frame.constants[slot]);
    this.setProduced(slot, out);
  }

  /** Display step of a computed stage onto the canvas, in a viewport if given. */
  display(stage, values, viewport = null) {
    const slot = manifest.passes[manifest.display_pass].inputs[0];
    this.images.run(manifest.display_pass, { [slot]: this.atFullSize(stage) }, values, null, viewport);
  }

  /** The stage's texture at the canvas size. The display pass reads texel for texel (its
   * output has its input's size), so a stage made at a reduced resolution (the rays at
   * half or quarter) would fill only the bottom-left 1/divisor^2 of the canvas. It is
   * stretched here with a linear blit onto a full-size target, its destination rectangle
   * divisor times the low size (clipped to the target): full-resolution pixel x then
   * samples low texel coordinate (x + 0.5) / divisor, where the composite's bilinear
   * upsample samples too (lib/upsample_rays.glsl), so "rays alone" shows what the
   * bilinear composite adds. Viewing only; no pass reads it. */
  atFullSize(stage) {
    const low = this.producedTargets[stage];
    const [width, height] = this.size;
    if (!low || low.width >= width || low.height >= height) return this.produced[stage];
    const divisor = Math.ceil(width / low.width); // ceil(W / d) texels: the d that size implies (viewing only)
    const full = this.target(`${stage}:full size`, this.size, false);
    const { state, properties } = this.renderer;
    const gl = this.renderer.getContext();
    this.renderer.setRenderTarget(full); // three.js makes its framebuffer on first use
    state.bindFramebuffer(gl.READ_FRAMEBUFFER, properties.get(low).__webglFramebuffer);
    state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, properties.get(full).__webglFramebuffer);
    gl.blitFramebuffer(
      0,
      0,
      low.width,
      low.height,
      0,
      0,
      low.width * divisor,
      low.height * divisor,
      gl.COLOR_BUFFER_BIT,
      gl.LINEAR,
    );
    // Unbound through three.js's state, as its own copyTextureToTexture leaves them, so
    // that its cache of the bindings stays true.
    state.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
    state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
    return full.texture;
  }

  dispose() {
    for (const t of Object.values(this.targets)) t.dispose();
    this.images.dispose();
    this.queries.dispose();
  }
}
