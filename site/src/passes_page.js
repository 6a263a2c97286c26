// The pass lab: runs one image pass of shaders/ on float images handed in by a caller
// (the browser tests), and hands back the float render target. Rows are bottom-up, as GL
// stores them; values are base64 of little-endian float32 RGBA.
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
import { makeTarget, floatType } from "./gl/targets.js";

const canvas = document.querySelector("canvas");
const renderer = new WebGLRenderer({ canvas, antialias: false });
renderer.autoClear = false;
const passes = new ImagePasses(renderer);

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
    let size = null;
    for (const [slot, image] of Object.entries(inputs)) {
      const floats = decode(image.data);
      const texture = half
        ? new DataTexture(Uint16Array.from(floats, (x) => DataUtils.toHalfFloat(x)), image.width, image.height, RGBAFormat, HalfFloatType)
        : new DataTexture(floats, image.width, image.height, RGBAFormat, FloatType);
      texture.minFilter = texture.magFilter = LinearFilter;
      texture.wrapS = texture.wrapT = ClampToEdgeWrapping;
      texture.needsUpdate = true;
      textures[slot] = texture;
      size = [image.width, image.height];
    }
    const target = half
      ? new WebGLRenderTarget(size[0], size[1], { type: HalfFloatType, format: RGBAFormat, depthBuffer: false })
      : makeTarget(renderer, size[0], size[1], false);
    passes.run(passName, textures, { ...defaults(passName), ...values }, target, [0, 0, size[0], size[1]]);
    let out = new Float32Array(size[0] * size[1] * 4);
    if (half) {
      const raw = new Uint16Array(size[0] * size[1] * 4);
      renderer.readRenderTargetPixels(target, 0, 0, size[0], size[1], raw);
      out = Float32Array.from(raw, (h) => DataUtils.fromHalfFloat(h));
    } else {
      renderer.readRenderTargetPixels(target, 0, 0, size[0], size[1], out);
    }
    target.dispose();
    for (const t of Object.values(textures)) t.dispose();
    return { width: size[0], height: size[1], data: encode(out) };
  },
};
document.body.dataset.ready = "true";
