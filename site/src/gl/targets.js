// Render targets for the passes: float32 where the context can render to it and filter
// it (EXT_color_buffer_float, OES_texture_float_linear), else half float, which WebGL2
// always filters. Either way the HDR values of the demos (up to ~1e4) fit.
import { FloatType, HalfFloatType, LinearFilter, RGBAFormat, WebGLRenderTarget } from "three";

export function floatType(renderer) {
  const ext = renderer.extensions;
  return ext.has("EXT_color_buffer_float") && ext.has("OES_texture_float_linear") ? FloatType : HalfFloatType;
}

export function makeTarget(renderer, width, height, depth) {
  return new WebGLRenderTarget(width, height, {
    type: floatType(renderer),
    format: RGBAFormat,
    minFilter: LinearFilter,
    magFilter: LinearFilter,
    depthBuffer: depth,
    generateMipmaps: false,
  });
}

/** Target `low` blitted onto `full` with linear filtering, its destination rectangle
 * `divisor` times its size (clipped to `full`): full-resolution pixel x then samples low
 * texel coordinate (x + 0.5) / divisor. */
export function stretch(renderer, low, full, divisor) {
  const { state, properties } = renderer;
  const gl = renderer.getContext();
  renderer.setRenderTarget(full); // three.js makes its framebuffer on first use
  state.bindFramebuffer(gl.READ_FRAMEBUFFER, properties.get(low).__webglFramebuffer);
  state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, properties.get(full).__webglFramebuffer);
  const [w, h] = [low.width, low.height];
  gl.blitFramebuffer(0, 0, w, h, 0, 0, w * divisor, h * divisor, gl.COLOR_BUFFER_BIT, gl.LINEAR);
  // Unbound through three.js's state, as its own copyTextureToTexture leaves them, so
  // that its cache of the bindings stays true.
  state.bindFramebuffer(gl.READ_FRAMEBUFFER, null);
  state.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
}
