// The pass lab: runs one image pass of shaders/ on float images handed in by a caller
// (the browser tests), and hands back the float render target. Rows are bottom-up, as GL
// stores them; values are base64 of little-endian float32 RGBA.
import { ClampToEdgeWrapping, DataTexture, FloatType, LinearFilter, RGBAFormat, WebGLRenderer } from "three";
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
  run(passName, inputs, values) {
    const textures = {};
    let size = null;
    for (const [slot, image] of Object.entries(inputs)) {
      const texture = new DataTexture(decode(image.data), image.width, image.height, RGBAFormat, FloatType);
      texture.minFilter = texture.magFilter = LinearFilter;
      texture.wrapS = texture.wrapT = ClampToEdgeWrapping;
      texture.needsUpdate = true;
      textures[slot] = texture;
      size = [image.width, image.height];
    }
    const target = makeTarget(renderer, size[0], size[1], false);
    passes.run(passName, textures, { ...defaults(passName), ...values }, target, [0, 0, size[0], size[1]]);
    const out = new Float32Array(size[0] * size[1] * 4);
    renderer.readRenderTargetPixels(target, 0, 0, size[0], size[1], out);
    target.dispose();
    for (const t of Object.values(textures)) t.dispose();
    return { width: size[0], height: size[1], data: encode(out) };
  },
};
document.body.dataset.ready = "true";
