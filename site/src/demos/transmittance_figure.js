// Figure: Beer-Lambert transmittance T(d) = exp(-sigma_t d) against distance, with a
// sigma_t slider. Drawn in 2D; the text alternative says what the curve shows.
import { prepareCanvas } from "../ui/canvas2d.js";
import { rangeControl } from "../ui/controls.js";

const MAX_DISTANCE = 10; // metres shown on the axis

export function mountTransmittance(root) {
  const canvas = root.querySelector("canvas");
  const caption = root.querySelector(".live");
  let sigma = 0.5;
  const control = rangeControl({ name: "sigma-t", label: "extinction σt", min: 0, max: 2, step: 0.01, value: sigma, unit: " /m",
    meaning: "how much light the medium removes per metre, by absorption and out-scattering" }, (v) => {
    sigma = v;
    draw();
  });
  root.querySelector(".controls").append(control.element);

  function draw() {
    const { context: g, width: w, height: h } = prepareCanvas(canvas);
    const pad = 36;
    const x = (d) => pad + ((w - 2 * pad) * d) / MAX_DISTANCE;
    const y = (t) => h - pad - (h - 2 * pad) * t;
    g.strokeStyle = "#8899aa";
    g.fillStyle = "#c8d0d8";
    g.font = "12px sans-serif";
    g.beginPath();
    g.moveTo(x(0), y(1.05));
    g.lineTo(x(0), y(0));
    g.lineTo(x(MAX_DISTANCE), y(0));
    g.stroke();
    for (let d = 0; d <= MAX_DISTANCE; d += 2) g.fillText(`${d} m`, x(d) - 8, y(0) + 16);
    g.fillText("T = 1", 2, y(1) + 4);
    g.fillText("0", pad - 12, y(0) + 4);
    g.strokeStyle = "#ffc870";
    g.lineWidth = 2;
    g.beginPath();
    for (let i = 0; i <= 200; i += 1) {
      const d = (MAX_DISTANCE * i) / 200;
      const t = Math.exp(-sigma * d);
      if (i === 0) g.moveTo(x(d), y(t));
      else g.lineTo(x(d), y(t));
    }
    g.stroke();
    g.lineWidth = 1;
    const half = sigma > 0 ? Math.log(2) / sigma : Infinity;
    const text = sigma > 0
      ? `With σt = ${sigma.toFixed(2)} per metre, half the light is gone after ${half.toFixed(2)} m and ${(100 * Math.exp(-sigma * MAX_DISTANCE)).toFixed(1)} % is left after ${MAX_DISTANCE} m.`
      : "With σt = 0 nothing is absorbed or scattered: the transmittance stays 1 at every distance.";
    canvas.setAttribute("aria-label", `Plot of transmittance against distance. ${text}`);
    caption.textContent = text;
  }
  new ResizeObserver(draw).observe(canvas);
  draw();
}
