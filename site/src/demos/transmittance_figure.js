// Figure: one ray through uniform, evenly lit fog, losing and gaining light. The light of
// the background that gets through is the Beer-Lambert transmittance T(d) = exp(-sigma_t
// d); the fog's own glow, light scattered into the ray, gains as G (1 - T(d)), where G,
// the glow of a deep enough bank of it, is sigma_s / sigma_t times the sunlight scattered
// toward the eye. Sliders for sigma_t and G; drawn in 2D, with a text alternative that
// says what the curves show.
import { prepareCanvas } from "../ui/canvas2d.js";
import { rangeControl } from "../ui/controls.js";
import { announcer } from "../ui/announcer.js";

const MAX_DISTANCE = 10; // metres shown on the axis

export function mountTransmittance(root) {
  const canvas = root.querySelector("canvas");
  const say = announcer(root.querySelector(".live"));
  let sigma = 0.5;
  let glow = 0.6;
  const control = rangeControl(
    {
      name: "sigma-t",
      label: "extinction σt",
      min: 0,
      max: 2,
      step: 0.01,
      value: sigma,
      unit: " /m",
      meaning: "how much light the medium removes per metre, by absorption and out-scattering",
    },
    (v) => {
      sigma = v;
      draw();
    },
  );
  const glowControl = rangeControl(
    {
      name: "fog-glow",
      label: "glow of the lit fog G",
      min: 0,
      max: 2,
      step: 0.01,
      value: glow,
      unit: "",
      meaning: "how bright a deep bank of this fog looks where the sun lights it, against a background of 1",
    },
    (v) => {
      glow = v;
      draw();
    },
  );
  root.querySelector(".controls").append(control.element, glowControl.element);

  const legend = Object.assign(document.createElement("ul"), { className: "legend" });
  canvas.after(legend);

  function draw() {
    const { context: g, width: w, height: h } = prepareCanvas(canvas);
    const pad = 36;
    const x = (d) => pad + ((w - 2 * pad) * d) / MAX_DISTANCE;
    const top = Math.max(1, glow) * 1.05;
    const y = (t) => h - pad - ((h - 2 * pad) * t) / top;
    g.strokeStyle = "#8899aa";
    g.fillStyle = "#c8d0d8";
    g.font = "12px sans-serif";
    g.beginPath();
    g.moveTo(x(0), y(top));
    g.lineTo(x(0), y(0));
    g.lineTo(x(MAX_DISTANCE), y(0));
    g.stroke();
    for (let d = 0; d <= MAX_DISTANCE; d += 2) g.fillText(`${d} m`, x(d) - 8, y(0) + 16);
    g.fillText("1", pad - 12, y(1) + 4);
    g.fillText("0", pad - 12, y(0) + 4);
    const curves = [
      ["#ffc870", "background that gets through, T", (t) => t],
      ["#7fc8ff", "glow gained, G (1 - T)", (t) => glow * (1 - t)],
      ["#e8edf2", "what the eye receives", (t) => t + glow * (1 - t)],
    ];
    g.lineWidth = 2;
    curves.forEach(([colour, , value]) => {
      g.strokeStyle = colour;
      g.beginPath();
      for (let i = 0; i <= 200; i += 1) {
        const d = (MAX_DISTANCE * i) / 200;
        const v = value(Math.exp(-sigma * d));
        if (i === 0) g.moveTo(x(d), y(v));
        else g.lineTo(x(d), y(v));
      }
      g.stroke();
    });
    g.lineWidth = 1;
    // The legend is a list under the plot: drawn into it, on a phone it covered the curves.
    legend.replaceChildren(
      ...curves.map(([colour, label]) => {
        const item = document.createElement("li");
        const swatch = Object.assign(document.createElement("span"), { className: "swatch" });
        swatch.style.background = colour;
        item.append(swatch, label);
        return item;
      }),
    );
    const half = sigma > 0 ? Math.log(2) / sigma : Infinity;
    const text =
      sigma > 0
        ? `With σt = ${sigma.toFixed(2)} per metre, half the background's light is gone after ${half.toFixed(2)} m and ${(100 * Math.exp(-sigma * MAX_DISTANCE)).toFixed(1)} % is left after ${MAX_DISTANCE} m, while the fog's own glow rises toward ${glow.toFixed(2)}: what the eye receives tends from 1 to ${glow.toFixed(2)}.`
        : "With σt = 0 nothing is absorbed or scattered: the background's light all gets through, and the fog adds no glow.";
    canvas.setAttribute("aria-label", `Plot of light along one ray through fog against distance. ${text}`);
    say(text);
  }
  new ResizeObserver(draw).observe(canvas);
  draw();
}
