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
