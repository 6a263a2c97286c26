// The geometry passes (scene colour, occlusion, depth and the shadow maps: every pass of
// kind "geometry" in the manifest) for a scene (scene_model.js): the same primitives,
// transforms and tessellation as py_reference/scene.py and meshes.py, drawn with the
// shared shaders, then the background quad at the far plane behind them.
import {
  BoxGeometry,
  CylinderGeometry,
  DoubleSide,
  LessEqualDepth,
  MathUtils,
  Matrix3,
  Mesh,
  PlaneGeometry,
  Scene,
  SphereGeometry,
  Vector3,
} from "three";
import tessellation from "../../../scenes/format/tessellation.json";
import { manifest, passMaterial, isUniform, shaderFiles } from "./shader_library.js";
import { uniformValue } from "./params.js";
import { SCALE, SceneModel } from "./scene_model.js";

export { makeCamera } from "./scene_model.js";

const UNIT_GEOMETRY = {
  box: () => new BoxGeometry(1, 1, 1),
  sphere: () => new SphereGeometry(1, tessellation.sphere_width_segments, tessellation.sphere_height_segments),
  cylinder: () => new CylinderGeometry(1, 1, 1, tessellation.cylinder_radial_segments),
  plane: () => new PlaneGeometry(1, 1),
};

export class ScenePasses extends SceneModel {
  /** `files`: the shader files its materials are built from (default the bundled ones). */
  constructor(sceneJson, { files = shaderFiles } = {}) {
    super(sceneJson);
    this.files = files;
    this.geometries = {};
    this.scenes = {}; // built on first use, per geometry pass
  }

  geometry(type) {
    this.geometries[type] ??= UNIT_GEOMETRY[type]();
    return this.geometries[type];
  }

  /** The pass's primitives, and its background (null if it has none) apart: drawn with
   * a call of its own, so that a caller can bracket that draw alone (an occlusion query). */
  build(passName) {
    const geometry = new Scene();
    for (const p of this.json.primitives) {
      const material = passMaterial(passName, "geometry", { side: DoubleSide }, {}, this.files);
      const mesh = new Mesh(this.geometry(p.type), material);
      mesh.position.fromArray(p.position);
      const r = p.rotation_deg ?? [0, 0, 0];
      mesh.rotation.set(MathUtils.degToRad(r[0]), MathUtils.degToRad(r[1]), MathUtils.degToRad(r[2]), "XYZ");
      mesh.scale.fromArray(SCALE[p.type](p));
      mesh.updateMatrixWorld();
      if (material.uniforms.worldNormalMatrix) {
        material.uniforms.worldNormalMatrix.value = new Matrix3().getNormalMatrix(mesh.matrixWorld);
      }
      if (material.uniforms.albedo) material.uniforms.albedo.value = new Vector3().fromArray(p.color);
      mesh.matrixAutoUpdate = false;
      geometry.add(mesh);
    }
    let background = null;
    if (manifest.passes[passName].programs.background) {
      // Sky and sun: drawn after the primitives, at depth 1, passing LEQUAL only where
      // nothing was drawn.
      background = new Scene();
      const quad = new Mesh(
        new PlaneGeometry(2, 2),
        passMaterial(passName, "background", { depthFunc: LessEqualDepth, depthWrite: false }, {}, this.files),
      );
      quad.frustumCulled = false;
      background.add(quad);
    }
    return { geometry, background };
  }

  /** What a drawing of a geometry pass depends on besides its parameter values and its
   * size, as a string: the scene, the camera it is seen from and every binding (the sun's
   * direction, colour and size among them). Equal keys and values draw equal images. */
  drawKey(passName, camera) {
    const pass = manifest.passes[passName];
    const view = this.passCamera(pass, camera);
    return JSON.stringify([
      this.id,
      passName,
      view?.matrixWorldInverse.elements,
      view?.projectionMatrix.elements,
      this.bindings(camera),
    ]);
  }

  /** Draw a geometry pass into `target` with the scene's sun and the given values.
   * `aroundBackground` ({begin, end}, optional) brackets the background's draw alone. */
  render(renderer, passName, camera, values, target, aroundBackground = null) {
    this.scenes[passName] ??= this.build(passName);
    const { geometry, background } = this.scenes[passName];
    const pass = manifest.passes[passName];
    const bindings = this.bindings(camera);
    const view = this.passCamera(pass, camera);
    const setUniforms = (object) => {
      const uniforms = object.material?.uniforms;
      if (!uniforms) return;
      for (const [name, value] of Object.entries(bindings)) if (name in uniforms) uniforms[name].value = value;
      for (const [name, param] of Object.entries(pass.params)) {
        if (isUniform(param)) uniforms[name].value = uniformValue(name, values[name]);
      }
    };
    geometry.traverse(setUniforms);
    background?.traverse(setUniforms);
    renderer.setRenderTarget(target);
    // A pass with a background covers every pixel; where its background discards (the
    // occlusion map's black), the clear stands for it: opaque black, as in gl_passes.py.
    renderer.setClearColor(0x000000, background ? 1 : 0);
    renderer.clear(true, true, false);
    const autoClear = renderer.autoClear;
    renderer.autoClear = false; // the background is depth-tested against the primitives
    try {
      renderer.render(geometry, view);
      if (background) {
        aroundBackground?.begin();
        try {
          renderer.render(background, view);
        } finally {
          aroundBackground?.end();
        }
      }
    } finally {
      renderer.autoClear = autoClear;
    }
  }

  dispose() {
    for (const g of Object.values(this.geometries)) g.dispose();
    for (const { geometry, background } of Object.values(this.scenes)) {
      geometry.traverse((o) => o.material?.dispose());
      background?.traverse((o) => {
        o.material?.dispose();
        o.geometry?.dispose(); // the quad's own; the primitives' are shared, above
      });
    }
  }
}
