// One frame of the god-ray pass graph in three.js, as py_reference/pass_graph.py runs it:
// the passes a stage needs with these values, into float targets, then the display step
// onto the canvas. It keeps the previous frame's output of any slot that a history slot
// carries (temporal accumulation), with that frame's camera.
import { Color, Matrix4 } from "three";
import { ImagePasses } from "./image_passes.js";
import { DISPLAY_PASS, historySlots, needs, passesFor, skipped } from "./pass_graph.js";
import { blueNoiseTexture } from "./data_textures.js";
import { manifest } from "./shader_library.js";
import { makeTarget } from "./targets.js";

const HISTORY_SOURCES = new Set(Object.values(historySlots));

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
    if (pass.size) {
      const n = manifest.constants[pass.size].value;
      return [n, n];
    }
    const divisor = pass.output_divisor ? pass.output_divisor.values[values[pass.output_divisor.param]] : 1;
    return this.size.map((n) => Math.ceil(n / divisor));
  }

  /** Forget the history: the next frame starts a new shot (a camera cut). */
  cut() {
    this.previous = null;
  }

  /** Compute `stage` (a slot) for the camera and values; returns the passes it ran.
   * `shot` names what is being looked at; history carries over only within one shot. */
  compute(scenePasses, camera, values, stage, shot = scenePasses) {
    const ran = [];
    const parity = this.frame % 2;
    const history = this.previous && this.previous.shot === shot ? this.previous : null;
    const bindings = scenePasses.bindings(camera);
    if (history) Object.assign(bindings, history.bindings, { historyValid: 1 });
    const frameValues = { ...values, frame: this.frame };
    this.produced = {};
    for (const passName of passesFor(stage, frameValues)) {
      const pass = manifest.passes[passName];
      const slot = pass.outputs[0];
      const key = HISTORY_SOURCES.has(slot) ? `${slot}:${parity}` : slot;
      if (pass.kind === "geometry") {
        if (!scenePasses.hasCamera(pass.camera)) {
          this.produced[slot] = this.images.black; // e.g. no spot light: nothing reads it
          ran.push(`${passName} (skipped: no such light)`);
          continue;
        }
        const out = this.target(key, this.sizeOf(pass, frameValues), true);
        // A shadow map depends on its light and the geometry alone: drawn again only when
        // either changed (targets are per size, so a new target also has no key).
        const lightKey = pass.camera === "sun" || pass.camera === "spot" ? scenePasses.lightKey(pass.camera) : null;
        if (lightKey && this.shadowKeys[slot]?.key === lightKey && this.shadowKeys[slot].target === out) {
          this.produced[slot] = out.texture;
          ran.push(`${passName} (kept)`);
          continue;
        }
        scenePasses.render(this.renderer, passName, camera, frameValues, out);
        if (lightKey) this.shadowKeys[slot] = { key: lightKey, target: out };
        this.produced[slot] = out.texture;
        ran.push(passName);
        continue;
      }
      const out = this.target(key, this.sizeOf(pass, frameValues), false);
      if (skipped(passName, frameValues)) {
        const [r, g, b, a] = pass.skip_when.output;
        this.renderer.setRenderTarget(out);
        this.renderer.setClearColor(new Color(r, g, b), a); // e.g. exposure 0: no rays at all
        this.renderer.clear(true, false, false);
        this.produced[slot] = out.texture;
        ran.push(`${passName} (skipped)`);
        continue;
      }
      let passValues = frameValues;
      if ("light_uv" in pass.params) {
        const light = scenePasses.lightUv(camera);
        this.lastLight = light;
        const range = pass.params.light_uv;
        if (light.w <= 0 || light.uv.some((c) => !(c >= range.min && c <= range.max))) {
          // Sun behind the camera, or so far aside that its screen position leaves the
          // manifest's light_uv range: screen space has no answer, so it adds nothing
          // rather than rays thrown the wrong way (the harness does the same).
          this.renderer.setRenderTarget(out);
          this.renderer.setClearColor(0x000000, 1);
          this.renderer.clear(true, false, false);
          this.produced[slot] = out.texture;
          ran.push(`${passName} (skipped: sun behind the camera)`);
          continue;
        }
        passValues = { ...frameValues, light_uv: light.uv };
      }
      const inputs = {};
      for (const input of pass.inputs) {
        if (!needs(passName, input, frameValues)) continue;
        if (manifest.data?.[input]) inputs[input] = blueNoiseTexture();
        else if (input in historySlots) inputs[input] = history?.textures[historySlots[input]];
        else inputs[input] = this.produced[input];
      }
      this.images.run(passName, inputs, passValues, out, null, pass.needs_scene ? bindings : null);
      this.produced[slot] = out.texture;
      ran.push(passName);
    }
    const textures = {};
    for (const slot of HISTORY_SOURCES) if (this.produced[slot]) textures[slot] = this.produced[slot];
    this.previous = {
      shot,
      textures,
      bindings: { previousViewMatrix: new Matrix4().copy(camera.matrixWorldInverse), previousProjectionMatrix: new Matrix4().copy(camera.projectionMatrix) },
    };
    this.frame += 1;
    return ran;
  }

  /** Display step of a computed stage onto the canvas, in a viewport if given. */
  display(stage, values, viewport = null) {
    const slot = manifest.passes[DISPLAY_PASS].inputs[0];
    this.images.run(DISPLAY_PASS, { [slot]: this.produced[stage] }, values, null, viewport);
  }

  dispose() {
    for (const t of Object.values(this.targets)) t.dispose();
    this.images.dispose();
  }
}
