// Runs the image passes (every pass of kind "image" in the manifest) on a full-screen quad
// with the shared shaders: fullscreen.vert ignores the camera, so any camera will do.
import { DataTexture, FloatType, Mesh, OrthographicCamera, PlaneGeometry, RGBAFormat, Scene } from "three";
import { manifest, passMaterial, isUniform, shaderFiles } from "./shader_library.js";
import { optionDefines, passParams } from "../core/manifest.js";
import { uniformValue } from "./params.js";
import { atlasTiles, gridOf } from "../core/froxel_grid.js";

export class ImagePasses {
  constructor(renderer, files = shaderFiles) {
    this.renderer = renderer;
    this.files = files; // the shader files its materials are built from
    this.camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
    this.quad = new Mesh(new PlaneGeometry(2, 2));
    this.quad.frustumCulled = false;
    this.scene = new Scene();
    this.scene.add(this.quad);
    this.materials = {};
    // Bound to inputs a pass's parameters make it skip (its shader never reads them).
    this.black = new DataTexture(new Float32Array([0, 0, 0, 1]), 1, 1, RGBAFormat, FloatType);
    this.black.needsUpdate = true;
    // A history with no frames in it (alpha 0), for the first frame of a held view.
    this.empty = new DataTexture(new Float32Array([0, 0, 0, 0]), 1, 1, RGBAFormat, FloatType);
    this.empty.needsUpdate = true;
  }

  /** The material of a pass's program (role) for these values: one per combination of
   * its options (enums are compiled in), built the first time it is drawn and kept. */
  material(passName, values, role = "main") {
    const key = `${passName}.${role} ${JSON.stringify(optionDefines(manifest, passName, values))}`;
    this.materials[key] ??= passMaterial(passName, role, { depthTest: false, depthWrite: false }, values, this.files);
    return this.materials[key];
  }

  /** Draw one pass into `target` (null: the canvas); inputs are textures by slot;
   * bindings (camera, lights) for the passes that read the scene. A pass's programs
   * other than main draw after it, over its output, where their vertex shaders put their
   * quads (the composite's near_light: a box around the light, or nothing). */
  run(passName, inputs, values, target, viewport = null, bindings = null) {
    const pass = manifest.passes[passName];
    const renderer = this.renderer;
    renderer.setRenderTarget(target);
    if (viewport) {
      renderer.setViewport(...viewport);
      renderer.setScissor(...viewport);
      renderer.setScissorTest(true);
    }
    const autoClear = renderer.autoClear;
    for (const role of Object.keys(pass.programs)) {
      const material = this.material(passName, values, role);
      this.setUniforms(passName, material, inputs, values, bindings);
      this.quad.material = material;
      renderer.autoClear = role === "main" && autoClear; // the others draw over main's output
      renderer.render(this.scene, this.camera);
    }
    renderer.autoClear = autoClear;
    if (viewport) renderer.setScissorTest(false);
  }

  /** A pass with a slice_sweep (froxel_integrate), as GLPasses._draw_sweep draws it:
   * main once per row of the atlas's tiles, front to back, into that row of one of two
   * atlases (carries) that take turns, each draw reading the other, which holds the
   * slice before the row; then the merge program over the whole of `target`. */
  runSweep(passName, inputs, values, target, carries, bindings) {
    const pass = manifest.passes[passName];
    const sweep = pass.slice_sweep;
    const [width, height, slices] = gridOf(pass.grid, values);
    const tiles = atlasTiles(slices);
    const main = this.material(passName, values, "main");
    this.setUniforms(passName, main, inputs, values, bindings);
    const renderer = this.renderer;
    const autoClear = renderer.autoClear;
    renderer.autoClear = false; // each draw writes its row alone; the rows before stay
    this.quad.material = main;
    for (let row = 0; row * tiles < slices; row += 1) {
      const out = carries[row % 2];
      out.viewport.set(0, row * height, tiles * width, height);
      out.scissor.copy(out.viewport);
      out.scissorTest = true;
      main.uniforms[sweep.carry].value = row === 0 ? this.black : carries[(row + 1) % 2].texture;
      main.uniforms[sweep.slice].value = row * tiles;
      renderer.setRenderTarget(out);
      renderer.render(this.scene, this.camera);
    }
    for (const out of carries) {
      out.viewport.set(0, 0, out.width, out.height);
      out.scissor.copy(out.viewport);
      out.scissorTest = false;
    }
    const merge = this.material(passName, values, sweep.merge);
    this.setUniforms(passName, merge, inputs, values, bindings);
    merge.uniforms[sweep.even].value = carries[0].texture;
    merge.uniforms[sweep.odd].value = carries[1].texture;
    this.quad.material = merge;
    renderer.setRenderTarget(target);
    renderer.render(this.scene, this.camera);
    renderer.autoClear = autoClear;
  }

  setUniforms(passName, material, inputs, values, bindings) {
    const pass = manifest.passes[passName];
    for (const slot of pass.inputs)
      if (slot in material.uniforms) material.uniforms[slot].value = inputs[slot] ?? this.black;
    for (const [name, param] of Object.entries(passParams(manifest, passName))) {
      if (isUniform(param)) material.uniforms[name].value = uniformValue(name, values[name]);
    }
    for (const [name, value] of Object.entries(bindings ?? {}))
      if (name in material.uniforms) material.uniforms[name].value = value;
  }

  dispose() {
    this.quad.geometry.dispose();
    this.black.dispose();
    this.empty.dispose();
    for (const m of Object.values(this.materials)) m.dispose();
  }
}
