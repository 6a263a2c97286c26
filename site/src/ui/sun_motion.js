// The sun as the demos move it: compass angles to and from a direction, and a sway that
// swings the azimuth back and forth around a centre while its demo is on screen.
import { Vector3 } from "three";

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
 * phase advancing `speed` radians a second, and only while isVisible(). */
export function createSway({ amplitude, speed, isVisible, onAzimuth }) {
  let running = false;
  let last = 0;
  let phase = 0;
  let centre = 0;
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
    start(from) {
      if (running) return;
      running = true;
      last = 0;
      phase = 0;
      centre = from;
      requestAnimationFrame(tick);
    },
    stop() {
      running = false;
    },
  };
}
