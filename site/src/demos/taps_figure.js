// Figure: the taps that one pixel's radial blur reads, drawn over the occlusion map or
// over the picture they make, with the few controls that decide where the taps go and
// what becomes of their error: how many, graded or even spacing, middle or jittered
// placement, the radial denoise, and the accumulation of a held view. Click or tap a
// pixel (or focus the picture and use the arrow keys) to choose it.
import { defaults } from "../gl/params.js";
import { manifest } from "../gl/shader_library.js";
import { tapsAt } from "../gl/tap_layout.js";
import { paramControl, toggleButton } from "../ui/controls.js";
import { Refinement } from "../ui/refine.js";
import { DemoView } from "./demo_view.js";
import { scenes } from "./scenes.js";
import { announcer } from "../ui/announcer.js";

const SVG = "http://www.w3.org/2000/svg";
const CONTROLS = ["samples", "tap_spacing", "tap_placement", "rays_upsample"];
const VIEWS = { occlusion: "the occlusion map", composite: "the picture" };

export function mountTaps(root, sceneName = "window_wall") {
  const view = root.querySelector(".demo-view");
  const say = announcer(root.querySelector(".live"));
  const values = { ...Object.assign({}, ...Object.keys(manifest.passes).map(defaults)), samples: 16 };
  let pixel = [0.2, 0.25];
  let stage = "occlusion";
  const refine = new Refinement(false);
  let accumulating = false; // the button's state; only the picture accumulates
  const overlay = document.createElementNS(SVG, "svg");
  overlay.setAttribute("class", "overlay");
  overlay.setAttribute("aria-hidden", "true");
  const demo = new DemoView(view, {
    label: "The window wall, with the taps of one pixel's ray toward the sun.",
    draw: (v, width, height) => {
      refine.enabled = accumulating && stage === "composite";
      const frameValues = refine.values(v.pipeline, v.scenePasses, v.camera, values);
      v.pipeline.compute(v.scenePasses, v.camera, frameValues, stage);
      v.pipeline.display(stage, frameValues, [0, 0, width, height]);
      drawTaps(v, frameValues, [width, height]);
      if (refine.more(v.pipeline, values)) v.requestRender();
    },
  });
  view.append(overlay);
  demo.setScene(scenes[sceneName]);

  function drawTaps(v, frameValues, size) {
    const sun = Object.fromEntries(["light_uv", "light_radius"].map((n) => [n, v.scenePasses.fromScene(n, v.camera)]));
    const shown = { ...frameValues, ...sun, frame: v.pipeline.frame - 1 };
    // The pixel centre the blur's jitter sees: at the rays' resolution.
    const divisor = manifest.passes.radial_blur.output_divisor.values[values.rays_resolution];
    const centre = pixel.map((x, i) => Math.floor((x * size[i]) / divisor) + 0.5);
    const taps = tapsAt(manifest, shown, pixel, size, centre).filter((t) => t.weight > 0);
    const first = Math.max(...taps.map((t) => t.weight), 1e-30);
    // Drawn in pixels of the view so that a circle is round whatever its shape.
    const [w, h] = [view.clientWidth || 1, view.clientHeight || 1];
    overlay.setAttribute("viewBox", `0 0 ${w} ${h}`);
    overlay.replaceChildren();
    const at = (uv) => [uv[0] * w, (1 - uv[1]) * h];
    const line = document.createElementNS(SVG, "line");
    const [x1, y1] = at(pixel);
    const [x2, y2] = at(shown.light_uv);
    Object.entries({ x1, y1, x2, y2, class: "ray" }).forEach(([k, x]) => line.setAttribute(k, x));
    overlay.append(line);
    for (const tap of taps) {
      const [cx, cy] = at(tap.uv);
      const dot = document.createElementNS(SVG, "circle");
      Object.entries({ cx, cy, r: 1.5 + 4 * Math.sqrt(tap.weight / first), class: "tap" }).forEach(([k, x]) =>
        dot.setAttribute(k, x),
      );
      overlay.append(dot);
    }
    const target = document.createElementNS(SVG, "circle");
    const [px, py] = at(pixel);
    Object.entries({ cx: px, cy: py, r: 7, class: "pixel" }).forEach(([k, x]) => target.setAttribute(k, x));
    overlay.append(target);
    const spacing =
      values.mode === "invariant" && values.tap_spacing === "graded"
        ? "closer together toward the sun"
        : "evenly spaced";
    const refined = refine.describe(v.pipeline, values);
    say(
      `Pixel at (${pixel.map((x) => x.toFixed(2)).join(", ")}): ${taps.length} taps, ${spacing}, walk ${(values.density * 100).toFixed(0)} % of the way to the sun at (${shown.light_uv.map((x) => x.toFixed(2)).join(", ")}); showing ${VIEWS[stage]}${refined ? `, ${refined}` : ""}.`,
    );
    root.dataset.taps = String(taps.length);
  }

  const changed = () => {
    refine.reset(demo.pipeline);
    demo.requestRender();
  };
  const choose = (event) => {
    const box = demo.canvas.getBoundingClientRect();
    pixel = [(event.clientX - box.left) / box.width, 1 - (event.clientY - box.top) / box.height];
    demo.requestRender(); // the picture is the same: only the taps move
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
  const viewRow = document.createElement("div");
  viewRow.className = "control";
  const viewSelect = Object.assign(document.createElement("select"), { id: "taps-view", name: "view" });
  for (const [key, label] of Object.entries(VIEWS)) viewSelect.add(new Option(label, key));
  viewSelect.addEventListener("input", () => {
    stage = viewSelect.value;
    changed();
  });
  viewRow.append(
    Object.assign(document.createElement("label"), { htmlFor: viewSelect.id, textContent: "show" }),
    viewSelect,
  );
  form.append(viewRow);
  for (const name of CONTROLS) {
    form.append(
      paramControl(name, values[name], (n, v) => {
        values[n] = v;
        changed();
      }).element,
    );
  }
  const accumulate = toggleButton("Accumulate while the view holds", (pressed) => {
    accumulating = pressed;
    changed();
  });
  form.append(accumulate);
  return demo;
}
