// Figure: a polar plot of the Henyey-Greenstein phase function with a g slider. Uses the
// float-stable form of BRIEF section 3: denominator (1 - g)^2 + 2 g (1 - cos theta),
// with d * sqrt(d) for the 3/2 power.
import { prepareCanvas } from "../ui/canvas2d.js";
import { rangeControl } from "../ui/controls.js";
import { announcer } from "../ui/announcer.js";

export function henyeyGreenstein(g, cosTheta) {
  const d = (1 - g) * (1 - g) + 2 * g * (1 - cosTheta);
  return (1 - g * g) / (4 * Math.PI * d * Math.sqrt(d));
}

export function mountPhase(root) {
  const canvas = root.querySelector("canvas");
  const say = announcer(root.querySelector(".live"));
  let g = 0.6;
  const control = rangeControl(
    {
      name: "hg-g",
      label: "anisotropy g",
      min: -0.95,
      max: 0.95,
      step: 0.01,
      value: g,
      unit: "",
      meaning: "mean cosine of the scattering angle: 0 scatters evenly, positive forward, negative back",
    },
    (v) => {
      g = v;
      draw();
    },
  );
  root.querySelector(".controls").append(control.element);

  function draw() {
    const { context: c, width: w, height: h } = prepareCanvas(canvas);
    const cx = w / 2;
    const cy = h / 2;
    // Log radius: the forward lobe at g = 0.95 is ~10^5 times the backward value.
    const values = Array.from({ length: 361 }, (_, i) => henyeyGreenstein(g, Math.cos((i * Math.PI) / 180)));
    const top = Math.log10(Math.max(...values));
    const bottom = top - 3.5;
    const radius = (v) => ((Math.max(Math.log10(v), bottom) - bottom) / (top - bottom)) * (Math.min(w / 2, h / 2) - 12);
    c.strokeStyle = "#556677";
    for (const r of [0.25, 0.5, 0.75, 1]) {
      c.beginPath();
      c.arc(cx, cy, r * (Math.min(w / 2, h / 2) - 12), 0, 2 * Math.PI);
      c.stroke();
    }
    c.fillStyle = "#c8d0d8";
    c.font = "12px sans-serif";
    c.fillText("light travels →", 8, h - 8);
    c.strokeStyle = "#7fd0ff";
    c.lineWidth = 2;
    c.beginPath();
    values.forEach((v, i) => {
      const a = (i * Math.PI) / 180;
      const px = cx + radius(v) * Math.cos(a);
      const py = cy - radius(v) * Math.sin(a);
      if (i === 0) c.moveTo(px, py);
      else c.lineTo(px, py);
    });
    c.stroke();
    c.lineWidth = 1;
    const ratioFB = values[0] / values[180];
    const text = `g = ${g.toFixed(2)}: light is scattered straight ahead ${ratioFB >= 1 ? ratioFB.toPrecision(3) + " times as often as straight back" : (1 / ratioFB).toPrecision(3) + " times less often than straight back"} (radius on a log scale).`;
    canvas.setAttribute("aria-label", `Polar plot of the Henyey-Greenstein phase function. ${text}`);
    say(text);
  }
  new ResizeObserver(draw).observe(canvas);
  draw();
}
