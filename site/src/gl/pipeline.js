// One frame of the god-ray pass graph in three.js: plan() says which passes a stage
// needs with these values, core/frames.js says what each does this frame (draw, keep,
// hand on an input) and into which target, and this draws exactly that into float
// targets, then the display step onto the canvas. py_reference/frame_loop.py draws the
// same records in the harness. Nothing about histories, kept maps or target parity is
// decided here.
import { Matrix4 } from "three";
import { ImagePasses } from "./image_passes.js";
import { chooseByRays, outputSize, plan } from "../core/pass_graph.js";
import { frameRecord } from "../core/frames.js";
import { blueNoiseTexture } from "./data_textures.js";
import { OcclusionQueries } from "./occlusion_queries.js";
import { manifest } from "./shader_library.js";
import { producerOf as producerIn } from "../core/manifest.js";
import { makeTarget, stretch } from "./targets.js";
import { gridProblem } from "../core/froxel_grid.js";
import { rowsProblem } from "../core/shadow_rows.js";

const producerOf = (slot) => producerIn(manifest, slot);
// Passes whose output is black when an input slot's colour is black everywhere (the
// manifest's black_when_black: the blur sums taps of its occlusion map). That map's
// drawing is bracketed by an occlusion query (occlusion_queries.js); once one has
// answered "black" for this frame's key, the pass is planned as a constant and the map,
// which nothing else then reads, is not drawn either. frame_loop.py skips the pass at
// draw time instead, seeing the map on the CPU.
const BLACK_WHEN_BLACK = Object.fromEntries(
  Object.entries(manifest.passes)
    .filter(([, pass]) => pass.black_when_black)
    .map(([name, pass]) => [name, pass.black_when_black.input]),
);
const QUERIED = new Set(Object.values(BLACK_WHEN_BLACK).map(producerOf));
// Why a step drew nothing, for lastSkipped.
const NOT_DRAWN = {
  absent: () => "no such light",
  identity: (step) => `its output is its ${step.input}`,
  keep: (step) =>
    manifest.passes[step.pass].grid || manifest.passes[step.pass].tiles_of
      ? "kept from an earlier frame: nothing it depends on changed"
      : "kept from an earlier frame",
};

/** What a frame's camera sees, as a string (the record's camera key). */
function cameraKey(camera) {
  return [...camera.matrixWorld.elements, ...camera.projectionMatrix.elements].join(",");
}

/** The keys frameRecord compares from frame to frame: the camera, and each light with
 * the geometry (a scene's lightKey holds its id); spot null where there is none. */
function viewOf(scenePasses, camera) {
  return {
    camera: cameraKey(camera),
    sun: scenePasses.lightKey("sun"),
    spot: scenePasses.hasCamera("spot") ? scenePasses.lightKey("spot") : null,
  };
}

/** A pass's target this browser cannot draw: a froxel grid whose atlas is larger than
 * the largest texture or whose first slice is not in front of its far end (the message
 * says which grids fit), or the sun's shadow rows of more epipolar slices than the
 * largest texture is high (it says which slice gap fits). */
export class FitError extends Error {}

export class Pipeline {
  /** `files`: the shader files to build from (default the bundled ones). */
  constructor(renderer, { files } = {}) {
    this.renderer = renderer;
    this.images = new ImagePasses(renderer, files);
    this.targets = {};
    this.size = [0, 0];
    this.lastLight = null;
    this.produced = {};
    this.producedTargets = {};
    this.frame = 0;
    this.record = null; // the last frame's record (core/frames.js), null after a new size
    this.shot = null; // what the last frame looked at; history carries over only within one shot
    this.previousBindings = null; // the last frame's camera matrices, for reprojecting its history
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
    this.record = null; // a new size: nothing drawn before fits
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
    this.shot = null;
  }

  /** Whether a frame of this camera would hold the last one's view (same shot, camera and
   * sun), so that its accumulation goes on: the demos pick the next frame's values by it. */
  isHeld(scenePasses, camera, shot = scenePasses) {
    if (camera.parent === null && camera.matrixWorldAutoUpdate) camera.updateMatrixWorld();
    const view = viewOf(scenePasses, camera);
    return (
      this.record !== null &&
      this.shot === shot &&
      this.record.view.camera === view.camera &&
      this.record.view.sun === view.sun
    );
  }

  /** Compute `stage` (a slot) for the camera and values; returns the passes it ran
   * (also in lastRun; lastSkipped says why the others of the stage did not run).
   * `shot` names what is being looked at; history carries over only within one shot. */
  compute(scenePasses, camera, values, stage, shot = scenePasses) {
    // As renderer.render does: the occlusion map's key and the sun's projection are then
    // of the matrices the frame draws with, never stale ones.
    if (camera.parent === null && camera.matrixWorldAutoUpdate) camera.updateMatrixWorld();
    // An option the screen chooses (resolution auto) is chosen once, here, for every pass.
    const frame = { scenePasses, camera, values: chooseByRays(manifest, { ...values, frame: this.frame }, this.size) };
    this.lastValues = frame.values;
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
    const planned = plan(manifest, stage, frame.values, { light, shortcuts: this.shortcuts, knownBlack });
    const record = frameRecord(
      manifest,
      stage,
      frame.values,
      planned,
      viewOf(scenePasses, camera),
      this.record,
      this.frame,
      this.shot === shot,
      this.shortcuts,
    );
    frame.record = record;
    frame.bindings = scenePasses.bindings(camera);
    if (record.history_valid) Object.assign(frame.bindings, this.previousBindings, { historyValid: 1 });
    this.heldFrames = record.held ? this.heldFrames + 1 : 1;
    this.filled = new Set(); // constant targets filled this frame
    this.produced = {};
    this.producedTargets = {};
    this.lastRun = [];
    this.lastSkipped = Object.entries(planned.why).map(([name, reason]) => `${name} (${reason})`);
    for (const step of record.steps) this.run(step, frame);
    if (record.stage) this.setProduced(stage, record.stage, frame);
    this.record = record;
    this.shot = shot;
    this.previousBindings = {
      previousViewMatrix: new Matrix4().copy(camera.matrixWorldInverse),
      previousProjectionMatrix: new Matrix4().copy(camera.projectionMatrix),
    };
    this.frame += 1;
    return this.lastRun;
  }

  /** One step of the record: drawn, or why not (lastSkipped). */
  run(step, frame) {
    const pass = manifest.passes[step.pass];
    const slot = pass.outputs[0];
    if (pass.grid) {
      const problem = gridProblem(pass.grid, frame.values, this.maxTextureSize);
      if (problem) throw new FitError(problem);
    }
    if (pass.rows_of) {
      const problem = rowsProblem(this.sizeOf(pass, frame.values), this.size, this.maxTextureSize);
      if (problem) throw new FitError(problem);
    }
    if (step.do !== "draw") {
      if (step.do === "absent")
        this.produced[slot] = this.images.black; // nothing reads it
      else this.setProduced(slot, frame.record.slots[slot], frame);
      this.lastSkipped.push(`${step.pass} (${NOT_DRAWN[step.do](step)})`);
      return;
    }
    const size = this.sizeOf(pass, frame.values);
    const out = this.target(step.target, size, pass.kind === "geometry");
    if (pass.kind === "geometry") {
      const query = this.shortcuts && QUERIED.has(step.pass) ? this.queries.around(frame.drawKey(step.pass)) : null;
      frame.scenePasses.render(this.renderer, step.pass, frame.camera, frame.values, out, query);
    } else {
      const inputs = Object.fromEntries(
        Object.entries(step.inputs).map(([input, at]) => [input, this.textureAt(at, frame)]),
      );
      // Values the manifest marks from_scene (light_uv, light_radius) are the scene's sun
      // as this camera sees it; a pass in the plan with a light_uv has a usable light.
      const values = step.from_scene.length
        ? {
            ...frame.values,
            ...Object.fromEntries(step.from_scene.map((n) => [n, frame.scenePasses.fromScene(n, frame.camera)])),
          }
        : frame.values;
      // The frame's bindings, and whether this pass reads its history (core/frames.js).
      const bindings = step.bindings ? { ...frame.bindings, historyValid: step.history_valid ? 1 : 0 } : null;
      if (pass.slice_sweep) {
        const carries = [0, 1].map((n) => this.target(`${slot}:carry ${n}`, size, false));
        this.images.runSweep(step.pass, inputs, values, out, carries, bindings);
      } else {
        this.images.run(step.pass, inputs, values, out, null, bindings);
      }
    }
    this.produced[slot] = out.texture;
    this.producedTargets[slot] = out;
    this.lastRun.push(step.pass);
  }

  /** The texture at a record's location (core/frames.js): a target drawn or kept, the
   * previous frame's target, a constant filled into its target, the data, or black or an
   * empty history for what is not made. */
  textureAt(at, frame) {
    if ("target" in at && !("constant" in at)) return this.targets[at.target].texture;
    if ("history" in at) return this.targets[at.history].texture;
    if ("constant" in at) return this.fill(at, frame).texture;
    if ("data" in at) return blueNoiseTexture();
    return "empty" in at ? this.images.empty : this.images.black;
  }

  /** The slot's output this frame is the one at `at` (a kept target, an identity's input). */
  setProduced(slot, at, frame) {
    this.produced[slot] = this.textureAt(at, frame);
    const name = at.target ?? null;
    this.producedTargets[slot] = name ? this.targets[name] : undefined;
  }

  /** What a geometry pass's image depends on, as a string: equal keys, equal images. */
  drawKey(passName, { scenePasses, camera, values }) {
    const pass = manifest.passes[passName];
    const own = Object.keys(pass.params).map((name) => values[name]);
    return JSON.stringify([scenePasses.drawKey(passName, camera), own, this.sizeOf(pass, values)]);
  }

  /** A constant location's target, filled with its colour at its pass's size, once a
   * frame. clearBufferfv writes the exact floats: setClearColor would premultiply by alpha. */
  fill(at, frame) {
    const out = this.target(at.target, this.sizeOf(manifest.passes[producerOf(at.of)], frame.values), false);
    if (!this.filled.has(at.target)) {
      this.renderer.setRenderTarget(out);
      const gl = this.renderer.getContext();
      gl.clearBufferfv(gl.COLOR, 0, at.constant);
      this.filled.add(at.target);
    }
    return out;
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
    stretch(this.renderer, low, full, divisor);
    return full.texture;
  }

  dispose() {
    for (const t of Object.values(this.targets)) t.dispose();
    this.images.dispose();
    this.queries.dispose();
  }
}
