// Runs the image passes (radial_blur, composite, display) on a full-screen quad with the
// shared shaders: fullscreen.vert ignores the camera, so any camera will do.
import { DataTexture, FloatType, Mesh, OrthographicCamera, PlaneGeometry, RGBAFormat, Scene } from "three";
import { manifest, passMaterial } from "./shader_library.js";
import { uniformValue } from "./params.js";

export class ImagePasses {
  constructor(renderer) {
    this.renderer = renderer;
    this.camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
    this.quad = new Mesh(new PlaneGeometry(2, 2));
    this.quad.frustumCulled = false;
    this.scene = new Scene();
    this.scene.add(this.quad);
    this.materials = {};
    // Bound to inputs a pass's parameters make it skip (its shader never reads them).
    this.black = new DataTexture(new Float32Array([0, 0, 0, 1]), 1, 1, RGBAFormat, FloatType);
    this.black.needsUpdate = true;
  }

  material(passName) {
    this.materials[passName] ??= passMaterial(passName, "main", { depthTest: false, depthWrite: false });
    return this.materials[passName];
  }

  /** Draw one pass into `target` (null: the canvas); inputs are textures by slot;
   * bindings (camera, lights) for the passes that read the scene. */
  run(passName, inputs, values, target, viewport = null, bindings = null) {
    const pass = manifest.passes[passName];
    const material = this.material(passName);
    for (const slot of pass.inputs) material.uniforms[slot].value = inputs[slot] ?? this.black;
    for (const name of Object.keys(pass.params)) material.uniforms[name].value = uniformValue(name, values[name]);
    for (const [name, value] of Object.entries(bindings ?? {})) if (name in material.uniforms) material.uniforms[name].value = value;
    this.quad.material = material;
    const renderer = this.renderer;
    renderer.setRenderTarget(target);
    if (viewport) {
      renderer.setViewport(...viewport);
      renderer.setScissor(...viewport);
      renderer.setScissorTest(true);
    }
    renderer.render(this.scene, this.camera);
    if (viewport) renderer.setScissorTest(false);
  }

  dispose() {
    this.quad.geometry.dispose();
    this.black.dispose();
    for (const m of Object.values(this.materials)) m.dispose();
  }
}
