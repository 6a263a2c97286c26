// The pass lab: runs one image pass of shaders/ on float images handed in by a caller
// (the browser tests), or a whole frame of the site's pipeline on a scene, and hands back
// the float render target. Rows are bottom-up, as GL stores them; values are base64 of
// little-endian float32 RGBA.
import {
  ClampToEdgeWrapping,
  DataTexture,
  DataUtils,
  FloatType,
  HalfFloatType,
  LinearFilter,
  RGBAFormat,
  WebGLRenderTarget,
  WebGLRenderer,
} from "three";
import { ImagePasses } from "./gl/image_passes.js";
import { defaults } from "./gl/params.js";
import { chooseByRays, freeSize, outputSize, plan } from "./core/pass_graph.js";
import { Pipeline } from "./gl/pipeline.js";
import { ScenePasses, makeCamera } from "./gl/scene_passes.js";
import { manifest } from "./gl/shader_library.js";
import { makeTarget, floatType } from "./gl/targets.js";

const canvas = document.querySelector("canvas");
const renderer = new WebGLRenderer({ canvas, antialias: false });
renderer.autoClear = false;
const passes = new ImagePasses(renderer);
const allDefaults = Object.assign({}, ...Object.keys(manifest.passes).map(defaults));

function decode(base64) {
  const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

function encode(floats) {
  const bytes = new Uint8Array(floats.buffer);
  let text = "";
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

window.passLab = {
  info() {
    const gl = renderer.getContext();
    const debug = gl.getExtension("WEBGL_debug_renderer_info");
    return {
      webgl2: gl instanceof WebGL2RenderingContext,
      floatTargets: floatType(renderer) === FloatType,
      renderer: debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    };
  },
  /** One pass; with {half: true} inputs and output are half float, as the site's
   * targets are where a context cannot filter float32. */
  run(passName, inputs, values, { half = false } = {}) {
    const textures = {};
    const full = new Set(); // sizes of the full-resolution inputs
    for (const [slot, image] of Object.entries(inputs)) {
      const floats = decode(image.data);
      const texture = half
        ? new DataTexture(
            Uint16Array.from(floats, (x) => DataUtils.toHalfFloat(x)),
            image.width,
            image.height,
            RGBAFormat,
            HalfFloatType,
          )
        : new DataTexture(floats, image.width, image.height, RGBAFormat, FloatType);
      texture.minFilter = texture.magFilter = LinearFilter;
      texture.wrapS = texture.wrapT = ClampToEdgeWrapping;
      texture.needsUpdate = true;
      textures[slot] = texture;
      if (!freeSize(manifest, slot)) full.add(`${image.width}x${image.height}`);
    }
    // The output is the full-resolution inputs' size over the pass's own divisor, as
    // run_image_pass in image_pass.py has it: not any input's size, since the composite
    // reads rays at a reduced resolution and the blur may write them at one.
    if (full.size !== 1)
      throw new Error(`${passName}: full-resolution inputs must be one size, not ${[...full].join(", ") || "none"}`);
    const [width, height] = [...full][0].split("x").map(Number);
    const own = chooseByRays(manifest, { ...defaults(passName), ...values }, [width, height]);
    const size = outputSize(manifest, manifest.passes[passName], own, [width, height]);
    const target = half
      ? new WebGLRenderTarget(size[0], size[1], { type: HalfFloatType, format: RGBAFormat, depthBuffer: false })
      : makeTarget(renderer, size[0], size[1], false);
    passes.run(passName, textures, own, target, [0, 0, size[0], size[1]]);
    const out = read(target);
    target.dispose();
    for (const t of Object.values(textures)) t.dispose();
    return out;
  },
  /** One frame of the site's pipeline: `stage` of a scene (its JSON) seen from its own
   * camera at width x height, with the manifest's defaults under `values`. A fresh
   * pipeline each time: no history, no shadow map kept from an earlier call. With
   * {shortcuts: false} it draws every pass the stage reads (see Pipeline.shortcuts);
   * {maxTextureSize} plans froxel grids for a device with that largest texture.
   * Returns the passes it ran and the stage's float image. */
  frame(sceneJson, stage, values, { width, height, shortcuts = true, maxTextureSize = null }) {
    const scenePasses = new ScenePasses(sceneJson);
    const camera = makeCamera(sceneJson, width / height);
    const pipeline = new Pipeline(renderer);
    pipeline.resize(width, height);
    pipeline.shortcuts = shortcuts;
    if (maxTextureSize) pipeline.maxTextureSize = maxTextureSize; // plan as for a smaller device
    pipeline.compute(scenePasses, camera, { ...allDefaults, ...values }, stage);
    const result = {
      ran: pipeline.lastRun,
      notRun: pipeline.lastSkipped,
      image: read(pipeline.producedTargets[stage]),
    };
    pipeline.dispose();
    scenePasses.dispose();
    return result;
  },
  /** The site's plan of `stage` for a scene seen from its own camera at width x height
   * (core/pass_graph.js plan(), nothing drawn): the passes in order and the slots known to be
   * constant, for holding the planner to py_reference/pass_graph.py's. */
  plan(sceneJson, stage, values, { width, height }) {
    const scenePasses = new ScenePasses(sceneJson);
    const camera = makeCamera(sceneJson, width / height);
    camera.updateMatrixWorld();
    const { order, constants } = plan(
      manifest,
      stage,
      chooseByRays(manifest, { ...allDefaults, ...values }, [width, height]),
      { light: () => scenePasses.lightUv(camera) },
    );
    scenePasses.dispose();
    return { order, constants };
  },
  /** The scene-wide uniforms the site binds for a scene seen from its own camera at
   * width x height (ScenePasses.bindings and the camera's matrices, which three.js binds
   * itself), matrices as rows, for holding them to Scene.bindings in py_reference/scene.py. */
  bindings(sceneJson, { width, height }) {
    const scenePasses = new ScenePasses(sceneJson);
    const camera = makeCamera(sceneJson, width / height);
    camera.updateMatrixWorld();
    const bound = {
      ...scenePasses.bindings(camera),
      viewMatrix: camera.matrixWorldInverse,
      projectionMatrix: camera.projectionMatrix,
    };
    scenePasses.dispose();
    const plain = (v) =>
      v?.isMatrix4
        ? [0, 1, 2, 3].map((r) => [0, 1, 2, 3].map((c) => v.elements[c * 4 + r]))
        : v?.isVector3
          ? v.toArray()
          : v;
    return Object.fromEntries(Object.entries(bound).map(([name, value]) => [name, plain(value)]));
  },
  /** Frames that learn from earlier ones (the occlusion queries): open() a pipeline on a
   * scene and keep it, step() one frame of it per call, close() it. One at a time. Each
   * step is a task of its own, as a browser's frames are: a query's answer can come only
   * after the task that asked it. `sun` turns the sun first (a direction, normalised here).
   * step returns what frame() does. */
  open(sceneJson, { width, height }) {
    this.close();
    const scenePasses = new ScenePasses(sceneJson);
    const pipeline = new Pipeline(renderer);
    pipeline.resize(width, height);
    session = { scenePasses, pipeline, camera: makeCamera(sceneJson, width / height) };
  },
  step(stage, values, { sun = null } = {}) {
    const { scenePasses, pipeline, camera } = session;
    if (sun) scenePasses.sun.direction.fromArray(sun).normalize();
    pipeline.compute(scenePasses, camera, { ...allDefaults, ...values }, stage);
    return { ran: pipeline.lastRun, notRun: pipeline.lastSkipped, image: read(pipeline.producedTargets[stage]) };
  },
  close() {
    session?.pipeline.dispose();
    session?.scenePasses.dispose();
    session = null;
  },
};
let session = null; // the pipeline open() keeps

/** A render target's pixels as {width, height, data}, in float32 whether it holds
 * float32 or half floats. */
function read(target) {
  const { width, height } = target;
  let out = new Float32Array(width * height * 4);
  if (target.texture.type === HalfFloatType) {
    const raw = new Uint16Array(width * height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, width, height, raw);
    out = Float32Array.from(raw, (h) => DataUtils.fromHalfFloat(h));
  } else {
    renderer.readRenderTargetPixels(target, 0, 0, width, height, out);
  }
  return { width, height, data: encode(out) };
}
document.body.dataset.ready = "true";
