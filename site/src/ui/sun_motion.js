// The sun as the demos move it: compass angles to and from a direction, and a sway that
// swings the azimuth back and forth around a centre while its demo is on screen.
import { Ray, Vector3 } from "three";

const DEG = Math.PI / 180;

/** [azimuth, elevation] in degrees of a direction toward the sun; azimuth 0 is -Z. */
export function sunAngles(direction) {
  const d = new Vector3().fromArray(direction).normalize();
  return [Math.atan2(d.x, -d.z) / DEG, Math.asin(d.y) / DEG];
}

export function sunDirection(azimuth, elevation) {
  const a = azimuth * DEG;
  const e = elevation * DEG;
  return new Vector3(Math.sin(a) * Math.cos(e), Math.sin(e), -Math.cos(a) * Math.cos(e));
}

/** onAzimuth(degrees) each frame while running: centre + amplitude * sin(phase), the
 * phase advancing `speed` radians a second, and only while isVisible(). start(from, arc)
 * sways around `from`, or within arc ({centre, amplitude}) where one is given. */
export function createSway({ amplitude: widest, speed, isVisible, onAzimuth }) {
  let running = false;
  let last = 0;
  let phase = 0;
  let centre = 0;
  let amplitude = widest;
  function tick(time) {
    if (!running) return;
    if (last && isVisible()) {
      phase += ((time - last) / 1000) * speed;
      onAzimuth(centre + amplitude * Math.sin(phase));
    }
    last = time;
    requestAnimationFrame(tick);
  }
  return {
    get running() {
      return running;
    },
    start(from, arc = null) {
      if (running) return;
      running = true;
      last = 0;
      centre = arc ? arc.centre : from;
      amplitude = arc ? arc.amplitude : widest;
      // Start where the sun is: the phase whose azimuth is `from`.
      phase = amplitude > 0 ? Math.asin(Math.max(-1, Math.min(1, (from - centre) / amplitude))) : 0;
      requestAnimationFrame(tick);
    },
    stop() {
      running = false;
    },
  };
}

/** Whether the sun in `direction` is on screen and at least half its disc (of angular
 * radius `radius`, in degrees) is unblocked by the boxes (primitives' boxes, as
 * ScenePasses.primitiveBoxes gives: a little more than their shapes, so "visible" errs
 * on the side of hidden). The disc is sampled at DISC_SAMPLES points of a sunflower
 * spiral, which no thin bar across the disc lines up with. */
const DISC_SAMPLES = 24;
const GOLDEN_ANGLE = Math.PI * (3 - Math.sqrt(5));

export function sunInView(camera, boxes, direction, radius = 0) {
  const centre = direction.clone().normalize();
  const forward = camera.getWorldDirection(new Vector3());
  if (forward.dot(centre) <= 0) return false;
  const onScreen = camera.position
    .clone()
    .addScaledVector(centre, (camera.near + camera.far) / 2)
    .project(camera);
  if (Math.abs(onScreen.x) > 0.92 || Math.abs(onScreen.y) > 0.92) return false;
  const side = new Vector3(0, 1, 0).cross(centre);
  if (side.lengthSq() < 1e-8) side.set(1, 0, 0);
  side.normalize();
  const up = centre.clone().cross(side);
  const spread = Math.tan(radius * DEG);
  let clear = 0;
  for (let k = 0; k < DISC_SAMPLES; k += 1) {
    const r = spread * Math.sqrt((k + 0.5) / DISC_SAMPLES);
    const a = k * GOLDEN_ANGLE;
    const d = centre
      .clone()
      .addScaledVector(side, r * Math.cos(a))
      .addScaledVector(up, r * Math.sin(a))
      .normalize();
    if (!boxes.some((box) => new Ray(camera.position, d).intersectsBox(box))) clear += 1;
  }
  return clear >= DISC_SAMPLES / 2;
}

/** The widest sway, at most `amplitude` either way, that keeps the sun visible: the run of
 * azimuths around `azimuth` (in STEP degree steps) where visible(a) holds, as
 * {centre, amplitude}; null when the sun is not visible at `azimuth` itself. */
export function visibleSway(azimuth, amplitude, visible, step = 0.5) {
  if (!visible(azimuth)) return null;
  let low = azimuth;
  let high = azimuth;
  while (low - step >= azimuth - amplitude && visible(low - step)) low -= step;
  while (high + step <= azimuth + amplitude && visible(high + step)) high += step;
  return { centre: (low + high) / 2, amplitude: (high - low) / 2 };
}

/** The arc about `azimuth` (at most `amplitude` degrees either way, at `elevation`) over
 * which the sun stays on `demo`'s screen and unblocked by its scene's primitives (ground
 * planes aside), as visibleSway gives it. */
export function swayInView(demo, azimuth, elevation, amplitude) {
  const boxes = demo.scenePasses
    .primitiveBoxes()
    .filter((b) => b.type !== "plane")
    .map((b) => b.box);
  demo.camera.updateMatrixWorld();
  const radius = demo.scenePasses.json.sun.angular_diameter_deg / 2;
  return visibleSway(azimuth, amplitude, (a) => sunInView(demo.camera, boxes, sunDirection(a, elevation), radius));
}
