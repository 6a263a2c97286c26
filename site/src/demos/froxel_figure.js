// Figure: a froxel grid over the view frustum, seen from above. The eye at the left
// looks right; the frustum is cut into columns (wedges, evenly across the screen) and
// slices (view depths: the first from the eye to froxel_near, the others spaced
// exponentially to max_distance, by the same rule the shaders use, froxel_grid.js). A
// shaft of sunlight crosses the view between two occluders; each cell whose sample
// point lies in it is lit, which is all the grid knows of the shaft. Sliders for the
// slice count and the near slice (the manifest's), and for the columns drawn.
import { prepareCanvas } from "../ui/canvas2d.js";
import { paramControl, rangeControl } from "../ui/controls.js";
import { announcer } from "../ui/announcer.js";
import { defaults } from "../gl/params.js";
import { boundaryDepth } from "../core/froxel_grid.js";

const HALF_ANGLE = (30 * Math.PI) / 180; // of the frustum seen from above
// The shaft: sunlight crossing the view at an angle, between two occluders, in metres.
const SHAFT = { at: 22, width: 4, slope: 0.7 };

export function mountFroxels(root) {
  const canvas = root.querySelector("canvas");
  const say = announcer(root.querySelector(".live"));
  const values = defaults("volumetric");
  let columns = 12;
  const form = root.querySelector(".controls");
  for (const name of ["froxel_slices", "froxel_near"]) {
    form.append(
      paramControl(name, values[name], (n, v) => {
        values[n] = v;
        draw();
      }).element,
    );
  }
  form.append(
    rangeControl(
      {
        name: "froxel-columns",
        label: "columns drawn",
        min: 2,
        max: 40,
        step: 1,
        value: columns,
        unit: "",
        meaning: "columns across this top view (the default grid has 160 across the screen)",
      },
      (v) => {
        columns = v;
        draw();
      },
    ).element,
  );

  // Whether a point (depth x, across y, metres) lies in the shaft.
  const inShaft = (x, y) => Math.abs(x - SHAFT.at - SHAFT.slope * y) < SHAFT.width / 2;

  function draw() {
    const { context: g, width: w, height: h } = prepareCanvas(canvas);
    const far = values.max_distance;
    const slices = values.froxel_slices;
    const near = Math.min(values.froxel_near, far / 2);
    const pad = 24;
    const scale = (w - 2 * pad) / far;
    const eye = [pad, h / 2];
    const across = Math.min(Math.tan(HALF_ANGLE), (h / 2 - pad) / (far * scale)); // fit the frustum's height
    const at = (depth, lateral) => [eye[0] + depth * scale, eye[1] - lateral * scale];
    const edge = (depth, c) => ((2 * c) / columns - 1) * depth * across; // lateral offset of column boundary c
    let lit = 0;
    for (let k = 0; k < slices; k += 1) {
      const z0 = boundaryDepth(k, slices, near, far);
      const z1 = boundaryDepth(k + 1, slices, near, far);
      const zc = boundaryDepth(k + 0.5, slices, near, far);
      for (let c = 0; c < columns; c += 1) {
        const y = edge(zc, c + 0.5);
        const on = inShaft(zc, y);
        lit += on;
        g.fillStyle = on ? "rgba(255, 200, 112, 0.55)" : "rgba(127, 200, 255, 0.06)";
        g.beginPath();
        g.moveTo(...at(z0, edge(z0, c)));
        g.lineTo(...at(z1, edge(z1, c)));
        g.lineTo(...at(z1, edge(z1, c + 1)));
        g.lineTo(...at(z0, edge(z0, c + 1)));
        g.closePath();
        g.fill();
      }
    }
    // The shaft itself, as the light would draw it.
    g.strokeStyle = "#ffc870";
    g.setLineDash([5, 4]);
    for (const side of [-1, 1]) {
      g.beginPath();
      const lateral = far * across;
      g.moveTo(...at(SHAFT.at + (side * SHAFT.width) / 2 - SHAFT.slope * lateral, -lateral));
      g.lineTo(...at(SHAFT.at + (side * SHAFT.width) / 2 + SHAFT.slope * lateral, lateral));
      g.stroke();
    }
    g.setLineDash([]);
    // Slice and column boundaries.
    g.strokeStyle = "rgba(200, 208, 216, 0.5)";
    g.beginPath();
    for (let k = 1; k <= slices; k += 1) {
      const z = boundaryDepth(k, slices, near, far);
      g.moveTo(...at(z, edge(z, 0)));
      g.lineTo(...at(z, edge(z, columns)));
    }
    for (let c = 0; c <= columns; c += 1) {
      g.moveTo(...eye);
      g.lineTo(...at(far, edge(far, c)));
    }
    g.stroke();
    g.fillStyle = "#e8edf2";
    g.beginPath();
    g.arc(...eye, 4, 0, 2 * Math.PI);
    g.fill();
    g.font = "12px sans-serif";
    g.fillText("eye", eye[0] - 8, eye[1] + 18);
    g.fillText(`${far} m`, at(far, 0)[0] - 30, h - 6);
    g.fillStyle = "#ffc870";
    g.fillText("sunlight between two occluders", w - pad - 200, 14);
    const last = far - boundaryDepth(slices - 1, slices, near, far);
    const mid =
      boundaryDepth(Math.round(slices / 2) + 1, slices, near, far) -
      boundaryDepth(Math.round(slices / 2), slices, near, far);
    const text =
      `${slices} slices from the eye to ${far} m: the first ends at ${near} m, a middle one is ${mid.toFixed(2)} m deep, ` +
      `the last ${last.toFixed(1)} m. ${lit} of the ${slices * columns} cells drawn have their sample in the shaft; ` +
      "the grid knows the shaft only through them, so its edges are as sharp as a cell.";
    canvas.setAttribute("aria-label", `Top view of a froxel grid over the view frustum. ${text}`);
    say(text);
  }
  new ResizeObserver(draw).observe(canvas);
  draw();
}
