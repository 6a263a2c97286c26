// One frame of the screen-space god-ray graph in three.js: the passes a stage needs,
// into float targets, then the display step onto the canvas.
import { ImagePasses } from "./image_passes.js";
import { DISPLAY_PASS, needs, passesFor, producerOf } from "./pass_graph.js";
import { manifest } from "./shader_library.js";
import { makeTarget } from "./targets.js";

export class Pipeline {
  constructor(renderer) {
    this.renderer = renderer;
    this.images = new ImagePasses(renderer);
    this.targets = {};
    this.size = [0, 0];
    this.lastLight = null;
  }

  resize(width, height) {
    if (this.size[0] === width && this.size[1] === height) return;
    for (const t of Object.values(this.targets)) t.dispose();
    this.targets = {};
    this.size = [width, height];
  }

  target(slot) {
    const kind = manifest.passes[producerOf(slot)].kind;
    this.targets[slot] ??= makeTarget(this.renderer, this.size[0], this.size[1], kind === "geometry");
    return this.targets[slot];
  }

  /** Compute `stage` (a slot) for the camera and values; returns what was run. */
  compute(scenePasses, camera, values, stage) {
    const ran = [];
    for (const passName of passesFor(stage, values)) {
      const pass = manifest.passes[passName];
      const out = this.target(pass.outputs[0]);
      if (pass.kind === "geometry") {
        scenePasses.render(this.renderer, passName, camera, values, out);
      } else if ("light_uv" in pass.params) {
        const light = scenePasses.lightUv(camera);
        this.lastLight = light;
        if (light.w <= 0) {
          // Sun behind the camera: screen space has no answer, so it adds nothing rather
          // than rays thrown to the opposite side (the harness does the same).
          this.renderer.setRenderTarget(out);
          this.renderer.setClearColor(0x000000, 1);
          this.renderer.clear(true, false, false);
          ran.push(`${passName} (skipped: sun behind the camera)`);
          continue;
        }
        this.images.run(passName, this.inputsOf(passName, values), { ...values, light_uv: light.uv }, out);
      } else {
        this.images.run(passName, this.inputsOf(passName, values), values, out);
      }
      ran.push(passName);
    }
    return ran;
  }

  inputsOf(passName, values) {
    const inputs = {};
    for (const slot of manifest.passes[passName].inputs) if (needs(passName, slot, values)) inputs[slot] = this.target(slot).texture;
    return inputs;
  }

  /** Display step of a computed stage onto the canvas, in a viewport if given. */
  display(stage, values, viewport = null) {
    const slot = manifest.passes[DISPLAY_PASS].inputs[0];
    this.images.run(DISPLAY_PASS, { [slot]: this.target(stage).texture }, values, null, viewport);
  }

  dispose() {
    for (const t of Object.values(this.targets)) t.dispose();
    this.images.dispose();
  }
}
