// The orbit every demo's view has: drag to orbit about the scene's target, scroll or
// pinch to zoom (wheel_zoom.js), arrow keys to pan where asked, within the camera's
// limits (camera_limits.js), no damping (a frame is drawn only when something changes).
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { limitCamera } from "./camera_limits.js";

/** Orbit controls for `demo`'s camera about the scene's target; `place` ([x, y, z, tx, ty,
 * tz], an address's camera) puts the camera and target there first; `changed()` after
 * every move; `keys`: arrow keys pan (by `keyPanSpeed` pixels where given). */
export function orbitControls(demo, sceneJson, changed, { place = null, keys = false, keyPanSpeed } = {}) {
  const controls = new OrbitControls(demo.camera, demo.canvas);
  controls.target.fromArray(sceneJson.camera.target);
  if (place) {
    demo.camera.position.fromArray(place.slice(0, 3));
    controls.target.fromArray(place.slice(3));
  }
  controls.enableDamping = false;
  if (keys) controls.listenToKeyEvents(demo.canvas);
  if (keyPanSpeed) controls.keyPanSpeed = keyPanSpeed;
  controls.update();
  limitCamera(controls, demo.camera, demo.scenePasses);
  controls.addEventListener("change", () => changed());
  return controls;
}
