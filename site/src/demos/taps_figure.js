// Figure: the taps that one pixel's radial blur reads, drawn over the occlusion map.
// Click or tap a pixel (or focus the picture and use the arrow keys) to choose it.
import { defaults } from "../gl/params.js";
import { manifest } from "../gl/shader_library.js";
import { paramControl } from "../ui/controls.js";
import { DemoView } from "./demo_view.js";
import { scenes } from "./scenes.js";

const SVG = "http://www.w3.org/2000/svg";
const REFERENCE_SAMPLES = manifest.constants.REFERENCE_SAMPLES.value;

/** Tap positions (uv) and weights of one pixel, as radial_blur.frag and
 * lib/radial_blur_sum.glsl walk them: per-tap scaling of the invariant mode, and no taps
 * past the point where tap_cutoff says the rest cannot show. */
export function tapsOf(uv, lightUv, values) {
  const { samples, density, mode } = values;
  let weight = values.weight;
  let decay = values.decay;
  if (mode === "invariant") {
    weight *= REFERENCE_SAMPLES / samples;
    decay **= REFERENCE_SAMPLES / samples;
  }
  let count = samples;
  if (values.tap_cutoff > 0 && decay < 1) {
    const needed = decay > 0 ? Math.ceil(Math.log(values.tap_cutoff) / Math.log(decay)) : 1;
    count = Math.min(Math.max(needed, 1), samples);
  }
  const delta = [((uv[0] - lightUv[0]) * density) / samples, ((uv[1] - lightUv[1]) * density) / samples];
  // As lib/radial_blur_sum.glsl: invariant taps sit in the middle of their part of the
  // ray (weighted for where they are) unless tap_placement says "end".
  const first = mode === "invariant" && values.tap_placement === "middle" ? 0.5 : 1;
  const taps = [];
  let illumination = first === 1 ? 1 : decay ** (1 - first);
  for (let i = 0; i < count; i += 1) {
    const at = first + i;
    taps.push({ uv: [uv[0] - at * delta[0], uv[1] - at * delta[1]], weight: illumination * weight });
    illumination *= decay;
  }
  return taps;
}

export function mountTaps(root, sceneName = "window_wall") {
  const view = root.querySelector(".demo-view");
  const caption = root.querySelector(".live");
  const values = { ...Object.assign({}, ...Object.keys(manifest.passes).map(defaults)), samples: 24 };
  let pixel = [0.2, 0.25];
  const overlay = document.createElementNS(SVG, "svg");
  overlay.setAttribute("class", "overlay");
  overlay.setAttribute("viewBox", "0 0 1 1");
  overlay.setAttribute("preserveAspectRatio", "none");
  overlay.setAttribute("aria-hidden", "true");
  const demo = new DemoView(view, {
    label: "The occlusion map of the window wall, with the taps of one pixel's ray toward the sun.",
    draw: (v, width, height) => {
      v.pipeline.compute(v.scenePasses, v.camera, values, "occlusion");
      v.pipeline.display("occlusion", values, [0, 0, width, height]);
      drawTaps(v.scenePasses.lightUv(v.camera));
    },
  });
  view.append(overlay);
  demo.setScene(scenes[sceneName]);

  function drawTaps(light) {
    overlay.replaceChildren();
    const taps = tapsOf(pixel, light.uv, values);
    const first = taps[0]?.weight || 1;
    const line = document.createElementNS(SVG, "line");
    Object.entries({ x1: pixel[0], y1: 1 - pixel[1], x2: light.uv[0], y2: 1 - light.uv[1], class: "ray" }).forEach(([k, x]) => line.setAttribute(k, x));
    overlay.append(line);
    for (const tap of taps) {
      const dot = document.createElementNS(SVG, "ellipse");
      const r = 0.004 + 0.008 * Math.sqrt(tap.weight / first);
      const aspect = demo.aspect();
      Object.entries({ cx: tap.uv[0], cy: 1 - tap.uv[1], rx: r / aspect, ry: r, class: "tap" }).forEach(([k, x]) => dot.setAttribute(k, x));
      overlay.append(dot);
    }
    const target = document.createElementNS(SVG, "circle");
    Object.entries({ cx: pixel[0], cy: 1 - pixel[1], r: 0.012, class: "pixel" }).forEach(([k, x]) => target.setAttribute(k, x));
    overlay.append(target);
    const last = taps.at(-1);
    caption.textContent = `Pixel at (${pixel.map((x) => x.toFixed(2)).join(", ")}): ${taps.length} taps walk ${(values.density * 100).toFixed(0)} % of the way to the sun at (${light.uv.map((x) => x.toFixed(2)).join(", ")}); the last tap counts ${(100 * last.weight / first).toFixed(1)} % as much as the first.`;
    root.dataset.taps = String(taps.length);
  }

  const choose = (event) => {
    const box = demo.canvas.getBoundingClientRect();
    pixel = [(event.clientX - box.left) / box.width, 1 - (event.clientY - box.top) / box.height];
    demo.requestRender();
  };
  demo.canvas.addEventListener("click", choose);
  demo.canvas.addEventListener("keydown", (event) => {
    const step = { ArrowLeft: [-0.02, 0], ArrowRight: [0.02, 0], ArrowUp: [0, 0.02], ArrowDown: [0, -0.02] }[event.key];
    if (!step) return;
    event.preventDefault();
    pixel = pixel.map((x, i) => Math.min(1, Math.max(0, x + step[i])));
    demo.requestRender();
  });
  const form = root.querySelector(".controls");
  for (const name of ["samples", "density", "decay", "mode"]) {
    form.append(paramControl(name, values[name], (n, v) => {
      values[n] = v;
      demo.requestRender();
    }).element);
  }
  return demo;
}
