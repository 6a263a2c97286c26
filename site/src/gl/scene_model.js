// A scene file of scenes/ as the passes see it, in three.js terms: the view camera, the
// sun and the spot light with their shadow cameras, the scene-wide bindings of the
// manifest, the keys that say when a shadow map is stale, and the sun on screen; the same
// numbers as py_reference/scene.py. No drawing: scene_passes.js draws the geometry passes.
import { Box3, MathUtils, Matrix4, OrthographicCamera, PerspectiveCamera, Quaternion, Euler, Vector3 } from "three";
import derived from "../../../scenes/format/shapes_and_shadows.json";
import { LIGHT_CAMERAS } from "../core/frames.js";
import { manifest } from "../bundled_manifest.js";

// As py_reference/scene.py, from the same file: the unit shapes' extents, the spot
// shadow camera's margin and near plane.
const UNIT_EXTENT = derived.unit_half_extent;
const SPOT_SHADOW_MARGIN_DEG = derived.spot_shadow_margin_deg;
const SPOT_SHADOW_NEAR = derived.spot_shadow_near;
const anyUp = (d) => (Math.abs(d.clone().normalize().y) > 0.99 ? new Vector3(1, 0, 0) : new Vector3(0, 1, 0));
export const SCALE = {
  box: (p) => p.size,
  sphere: (p) => [p.radius, p.radius, p.radius],
  cylinder: (p) => [p.radius, p.height, p.radius],
  plane: (p) => [p.size[0], p.size[1], 1],
};

export function makeCamera(sceneJson, aspect) {
  const c = sceneJson.camera;
  const camera = new PerspectiveCamera(c.fov_y_deg, aspect, c.near, c.far);
  camera.position.fromArray(c.position);
  camera.up.fromArray(c.up ?? [0, 1, 0]);
  camera.lookAt(new Vector3().fromArray(c.target));
  camera.updateMatrixWorld();
  return camera;
}

/** Screen UV of a direction at infinity and its clip w, as camera.screen_position. */
function screenPosition(d, camera) {
  const v = [d.x, d.y, d.z, 0];
  const m = camera.projectionMatrix.clone().multiply(camera.matrixWorldInverse).elements;
  const row = (i) => m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * v[3];
  const x = row(0),
    y = row(1),
    w = row(3);
  return { uv: [(x / w) * 0.5 + 0.5, (y / w) * 0.5 + 0.5], w };
}

export class SceneModel {
  constructor(sceneJson) {
    this.id = SceneModel.count = (SceneModel.count ?? 0) + 1; // tells shadow maps of two loads apart
    this.json = sceneJson;
    this.sun = {
      direction: new Vector3().fromArray(sceneJson.sun.direction).normalize(),
      color: new Vector3().fromArray(sceneJson.sun.color),
      intensity: sceneJson.sun.intensity,
      angularDiameter: sceneJson.sun.angular_diameter_deg,
    };
    this.skyColor = new Vector3().fromArray(sceneJson.sky_color);
    const spot = sceneJson.spot_lights?.[0];
    this.spot = spot && {
      position: new Vector3().fromArray(spot.position),
      direction: new Vector3().fromArray(spot.target).sub(new Vector3().fromArray(spot.position)).normalize(),
      color: new Vector3().fromArray(spot.color),
      intensity: spot.intensity,
      coneAngle: spot.cone_angle_deg,
      range: spot.range,
    };
    this.bounds = this.computeBounds();
  }

  /** Each primitive's world box ({type, box}): its unit shape's box transformed. */
  primitiveBoxes() {
    return this.json.primitives.map((p) => {
      const e = UNIT_EXTENT[p.type];
      const m = new Matrix4().compose(
        new Vector3().fromArray(p.position),
        new Quaternion().setFromEuler(new Euler(...(p.rotation_deg ?? [0, 0, 0]).map(MathUtils.degToRad), "XYZ")),
        new Vector3().fromArray(SCALE[p.type](p)),
      );
      const box = new Box3();
      for (const x of [-e, e])
        for (const y of [-e, e]) for (const z of [-e, e]) box.expandByPoint(new Vector3(x, y, z).applyMatrix4(m));
      return { type: p.type, box };
    });
  }

  /** Bounds of every primitive's unit-shape box, as Scene.bounds in the harness. */
  computeBounds() {
    if (!this.json.primitives.length) return [new Vector3(-1, -1, -1), new Vector3(1, 1, 1)];
    const all = new Box3();
    for (const { box } of this.primitiveBoxes()) all.union(box);
    return [all.min, all.max];
  }

  /** A light's shadow camera, made again only when the light changed (lightKey). */
  lightCamera(which) {
    const key = this.lightKey(which);
    this.cameras ??= {};
    if (this.cameras[which]?.key !== key) {
      this.cameras[which] = { key, camera: which === "sun" ? this.sunCamera() : this.spotCamera() };
    }
    return this.cameras[which].camera;
  }

  /** The sun's orthographic shadow camera over the scene's bounds (Scene.sun_shadow_camera). */
  sunCamera() {
    const [low, high] = this.bounds;
    const centre = low.clone().add(high).multiplyScalar(0.5);
    const radius = Math.max(high.clone().sub(low).length() / 2, 1e-3);
    const camera = new OrthographicCamera();
    camera.position.copy(centre).addScaledVector(this.sun.direction, 2 * radius);
    camera.up.copy(anyUp(this.sun.direction));
    camera.lookAt(centre);
    camera.updateMatrixWorld();
    const seen = [];
    for (const x of [low.x, high.x])
      for (const y of [low.y, high.y])
        for (const z of [low.z, high.z]) {
          seen.push(new Vector3(x, y, z).applyMatrix4(camera.matrixWorldInverse));
        }
    const pad = 1e-3 * radius;
    const xs = seen.map((v) => v.x),
      ys = seen.map((v) => v.y),
      zs = seen.map((v) => v.z);
    camera.left = Math.min(...xs) - pad;
    camera.right = Math.max(...xs) + pad;
    camera.bottom = Math.min(...ys) - pad;
    camera.top = Math.max(...ys) + pad;
    camera.near = Math.max(-Math.max(...zs) - pad, 1e-3);
    camera.far = -Math.min(...zs) + pad;
    camera.updateProjectionMatrix();
    return camera;
  }

  /** The spot light's perspective shadow camera (Scene.spot_shadow_camera). */
  spotCamera() {
    if (!this.spot) return null;
    const s = this.spot;
    const camera = new PerspectiveCamera(2 * (s.coneAngle + SPOT_SHADOW_MARGIN_DEG), 1, SPOT_SHADOW_NEAR, s.range);
    camera.position.copy(s.position);
    camera.up.copy(anyUp(s.direction));
    camera.lookAt(s.position.clone().add(s.direction));
    camera.updateMatrixWorld();
    return camera;
  }

  /** Scene-wide bindings of the manifest for a view camera (Scene.bindings). */
  bindings(camera) {
    const sun = this.lightCamera("sun");
    const spot = this.lightCamera("spot");
    const s = this.spot;
    return {
      projectionMatrixInverse: camera.projectionMatrixInverse,
      viewProjectionMatrix: new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse),
      cameraMatrixWorld: camera.matrixWorld,
      cameraPosition: new Vector3().setFromMatrixPosition(camera.matrixWorld),
      sunDirection: this.sun.direction,
      sunAngularDiameter: this.sun.angularDiameter,
      sunColor: this.sun.color,
      sunIntensity: this.sun.intensity,
      skyColor: this.skyColor,
      sunShadowViewMatrix: sun.matrixWorldInverse,
      sunShadowProjectionMatrix: sun.projectionMatrix,
      spotPosition: s ? s.position : new Vector3(),
      spotDirection: s ? s.direction : new Vector3(0, -1, 0),
      spotColor: s ? s.color : new Vector3(),
      spotIntensity: s ? s.intensity : 0,
      spotConeAngle: s ? s.coneAngle : 0,
      spotShadowViewMatrix: spot ? spot.matrixWorldInverse : new Matrix4(),
      spotShadowProjectionMatrix: spot ? spot.projectionMatrix : new Matrix4(),
      previousViewMatrix: camera.matrixWorldInverse,
      previousProjectionMatrix: camera.projectionMatrix,
      historyValid: 0,
    };
  }

  /** What a light's shadow map depends on, as a string: it changes when the light does
   * (the geometry of a ScenePasses never changes). */
  lightKey(which) {
    if (which === "sun") return `${this.id}:sun:${this.sun.direction.toArray().join(",")}`;
    const s = this.spot;
    return s
      ? `${this.id}:spot:${s.position.toArray()}:${s.direction.toArray()}:${s.coneAngle}:${s.range}`
      : `${this.id}:spot:none`;
  }

  hasCamera(which) {
    return which !== "spot" || !!this.spot;
  }

  /** The camera a geometry pass draws from: its light's shadow camera, or the view's. */
  passCamera(pass, camera) {
    return LIGHT_CAMERAS.includes(pass.camera) ? this.lightCamera(pass.camera) : camera;
  }

  /** Screen UV of the sun and its clip w (<= 0: behind the camera), as scene.light_uv. */
  lightUv(camera) {
    return screenPosition(this.sun.direction, camera);
  }

  /** The sun disc's radius on screen in image heights, as scene.light_radius: the
   * farthest of the manifest's SUN_RIM_POINTS points of its rim from its projected
   * centre; 0 when any of it is behind the camera. */
  lightRadius(camera) {
    const centre = this.lightUv(camera);
    if (centre.w <= 0) return 0;
    const d = this.sun.direction.clone().normalize();
    const across = new Vector3()
      .crossVectors(d, Math.abs(d.y) > 0.99 ? new Vector3(1, 0, 0) : new Vector3(0, 1, 0))
      .normalize();
    const other = new Vector3().crossVectors(across, d);
    const half = ((this.sun.angularDiameter / 2) * Math.PI) / 180;
    let radius = 0;
    const points = manifest.constants.SUN_RIM_POINTS.value;
    for (let k = 0; k < points; k += 1) {
      const phi = (2 * Math.PI * k) / points;
      const rim = d
        .clone()
        .multiplyScalar(Math.cos(half))
        .addScaledVector(across, Math.sin(half) * Math.cos(phi))
        .addScaledVector(other, Math.sin(half) * Math.sin(phi));
      const point = screenPosition(rim, camera);
      if (point.w <= 0) return 0;
      radius = Math.max(radius, Math.hypot((point.uv[0] - centre.uv[0]) * camera.aspect, point.uv[1] - centre.uv[1]));
    }
    return radius;
  }

  /** The value of a from_scene parameter (the manifest marks them), as scene.from_scene. */
  fromScene(name, camera) {
    if (name === "light_uv") return this.lightUv(camera).uv;
    if (name === "light_radius") return this.lightRadius(camera);
    throw new Error(`the scene has no value for parameter ${name}`);
  }
}
