// Figure: run time against error, drawn from the benchmark's committed results
// (benchmark/results.json, written by `python -m py_reference bench`). One panel at a
// time: a family (screen space or ray marching), a scene and a size; each method's
// settings as points, log-log: the 99th percentile of HDR-FLIP against the converged look
// (what shows rings and blocks), filled where the case looks converged (results.json's
// looks_converged bounds), the Pareto front joined, the machine it was measured on
// underneath, the legend as a list under it (a colour and a shape per method) and the
// front as a folded table. A point's method, setting, time and error show on hover, on a
// tap, and on keyboard focus (the arrow keys step through the points, fastest first).
// The table under it comes from the same file.
import results from "../../../benchmark/results.json";
import { prepareCanvas } from "../ui/canvas2d.js";
import { announcer } from "../ui/announcer.js";
import { drawMarker, markerSwatch } from "../ui/markers.js";

// Each method keeps one colour and one shape in every panel: ten colours that stay apart
// on the dark page (Okabe and Ito's, lightened, and three more) and nine shapes, so no two
// methods of fewer than ninety share both, and a reader who cannot tell two colours apart
// still tells the shapes.
const COLOURS = [
  "#f0b040",
  "#66c2ff",
  "#2fc08f",
  "#f0e442",
  "#5a8fe0",
  "#ff7a45",
  "#e08fc2",
  "#f2f2f2",
  "#a6a6a6",
  "#b39cff",
];
const SHAPES = ["circle", "square", "triangle", "diamond", "down", "cross", "plus", "star", "hexagon"];
const METHODS = [...new Set(results.records.map((r) => r.method))];
const styleOf = (method) => {
  const i = METHODS.indexOf(method);
  return { colour: COLOURS[i % COLOURS.length], shape: SHAPES[i % SHAPES.length] };
};

const FAMILY_NAMES = { screen: "screen space", march: "ray marching" };

/** Indices of the points (time, error) on the Pareto front, fastest first (as pareto.py). */
export function paretoFront(points) {
  const order = points.map((_, i) => i).sort((a, b) => points[a][0] - points[b][0] || points[a][1] - points[b][1]);
  const front = [];
  let best = Infinity;
  for (const i of order) {
    if (points[i][1] < best) {
      front.push(i);
      best = points[i][1];
    }
  }
  return front;
}

function groupKey(r) {
  return `${r.family}|${r.scene}|${r.width}x${r.height}`;
}

/** root: the section holding the figure and the targets table. */
export function mountBenchmark(root) {
  const canvas = root.querySelector("figure canvas");
  const select = root.querySelector("figure select");
  const say = announcer(root.querySelector("figure .live"));
  const machine = root.querySelector("figure .machine");
  const legend = Object.assign(document.createElement("ul"), { className: "legend" });
  const tip = Object.assign(document.createElement("p"), { className: "point-tip", hidden: true });
  const tipSay = announcer(tip);
  canvas.after(legend);
  canvas.parentElement.append(tip);
  const frontTable = document.createElement("details");
  frontTable.className = "front";
  const frontSummary = document.createElement("summary");
  const table = document.createElement("table");
  table.innerHTML = "<thead><tr><th>setting</th><th>time</th><th>HDR-FLIP p99</th></tr></thead><tbody></tbody>";
  const frontRows = table.querySelector("tbody");
  frontTable.append(frontSummary, table);
  legend.after(frontTable);
  canvas.tabIndex = 0;
  let drawn = []; // {x, y, record}, fastest first
  let focused = -1;
  const keys = [...new Set(results.records.map(groupKey))];
  for (const key of keys) {
    const [family, scene, size] = key.split("|");
    select.append(new Option(`${FAMILY_NAMES[family]}: ${scene}, ${size}`, key));
  }
  select.value = keys.find((k) => k.startsWith("screen|window_wall|1280")) ?? keys[0];
  const m = results.machine;
  machine.textContent =
    `Measured ${results.generated.slice(0, 10)} on ${m.cpu} (${m.cpus} cores) with ${m.gl_renderer}, ` +
    `clock: ${m.clock.replaceAll("_", " ")}; each ratio the median of ${results.pairs} pairs with the baseline. ` +
    (results.calibration.ns_per_tap === null
      ? "The cost of one bilinear tap was not measured in this run."
      : `One bilinear tap cost ${results.calibration.ns_per_tap.toPrecision(3)} ns.`);
  fillTargets(root.querySelector("table.targets tbody")); // not the front's table inside the figure
  select.addEventListener("change", () => {
    focused = -1;
    tip.hidden = true;
    draw();
  });
  new ResizeObserver(draw).observe(canvas);

  function show(index) {
    const point = drawn[index];
    if (!point) return;
    const r = point.record;
    tipSay(
      `${r.method}, ${r.setting}: ${r.time_ratio.toPrecision(3)} times the baseline's time ` +
        `(${r.time_ratio_low.toPrecision(3)} to ${r.time_ratio_high.toPrecision(3)}; ${r.time_ms_median.toPrecision(3)} ms); ` +
        `HDR-FLIP mean ${r.flip.toPrecision(2)}, 99th percentile ${r.flip_p99.toPrecision(2)}` +
        `${r.looks_converged ? ": looks converged" : ""}${r.frames > 1 ? ` (after ${r.frames} frames of a held view)` : ""}.`,
    );
    tip.hidden = false;
    const left = Math.min(point.x + canvas.offsetLeft + 10, canvas.offsetLeft + canvas.clientWidth - tip.offsetWidth);
    tip.style.left = `${Math.max(canvas.offsetLeft, left)}px`;
    tip.style.top = `${point.y + canvas.offsetTop + 12}px`;
    tip.dataset.index = String(index);
  }
  // The nearest point to a pointer: within 10 px of a mouse, 24 px of a finger.
  function pointAt(event) {
    const box = canvas.getBoundingClientRect();
    const [mx, my] = [event.clientX - box.left, event.clientY - box.top];
    let best = -1;
    let bestDistance = event.pointerType === "touch" ? 24 : 10;
    drawn.forEach((p, i) => {
      const d = Math.hypot(p.x - mx, p.y - my);
      if (d < bestDistance) [best, bestDistance] = [i, d];
    });
    return best;
  }
  canvas.addEventListener("pointermove", (event) => {
    if (event.pointerType === "touch") return; // a finger reads a point by tapping it
    const best = pointAt(event);
    if (best >= 0) show(best);
    else if (focused < 0) tip.hidden = true;
  });
  canvas.addEventListener("pointerdown", (event) => {
    const best = pointAt(event);
    if (best >= 0) show(best);
    else tip.hidden = true;
  });
  canvas.addEventListener(
    "pointerleave",
    (event) => event.pointerType !== "touch" && focused < 0 && (tip.hidden = true),
  );
  canvas.addEventListener("focus", () => show((focused = Math.max(focused, 0))));
  canvas.addEventListener("blur", () => {
    focused = -1;
    tip.hidden = true;
  });
  canvas.addEventListener("keydown", (event) => {
    const step = { ArrowRight: 1, ArrowDown: 1, ArrowLeft: -1, ArrowUp: -1 }[event.key];
    if (!step || !drawn.length) return;
    event.preventDefault();
    focused = (Math.max(focused, 0) + step + drawn.length) % drawn.length;
    show(focused);
  });

  function draw() {
    const records = results.records.filter((r) => groupKey(r) === select.value && r.flip_p99 !== null);
    const bound = results.looks_converged;
    const { context: g, width: w, height: h } = prepareCanvas(canvas);
    const pad = { left: 66, right: 14, top: 12, bottom: 40 };
    const times = records.map((r) => r.time_ratio);
    const errors = [...records.map((r) => r.flip_p99), bound.flip_p99];
    const span = (values) => [Math.log10(Math.min(...values)) - 0.1, Math.log10(Math.max(...values)) + 0.1];
    const [tx0, tx1] = span(times);
    const [ey0, ey1] = span(errors);
    const x = (t) => pad.left + ((w - pad.left - pad.right) * (Math.log10(t) - tx0)) / (tx1 - tx0);
    const y = (e) => h - pad.bottom - ((h - pad.top - pad.bottom) * (Math.log10(e) - ey0)) / (ey1 - ey0);
    g.font = "12px sans-serif";
    g.strokeStyle = "#3a4654";
    g.fillStyle = "#c8d0d8";
    // Ticks at 1, 2 and 5 of each decade; a label only where it clears the one before (at
    // 390 px they ran together).
    let clear = -Infinity;
    const labels = []; // [left, right] of each tick label drawn, for the layout's record
    for (let p = Math.floor(tx0); p <= tx1; p += 1) {
      for (const m of [1, 2, 5]) {
        const t = m * 10 ** p;
        if (Math.log10(t) < tx0 || Math.log10(t) > tx1) continue;
        g.beginPath();
        g.moveTo(x(t), pad.top);
        g.lineTo(x(t), h - pad.bottom);
        g.stroke();
        const label = `${Number(t.toPrecision(1))}x`;
        const half = g.measureText(label).width / 2;
        if (x(t) - half < clear + 6) continue;
        g.fillText(label, x(t) - half, h - pad.bottom + 16);
        clear = x(t) + half;
        labels.push([x(t) - half, clear]);
      }
    }
    for (let p = Math.ceil(ey0); p <= ey1; p += 1) {
      g.beginPath();
      g.moveTo(pad.left, y(10 ** p));
      g.lineTo(w - pad.right, y(10 ** p));
      g.stroke();
      g.fillText(`1e${p}`, 26, y(10 ** p) + 4); // right of the rotated axis title
    }
    g.fillText("time, as a ratio to the baseline (log)", w / 2 - 100, h - 8);
    g.save();
    g.translate(14, h / 2 + 60);
    g.rotate(-Math.PI / 2);
    g.fillText("HDR-FLIP, 99th percentile (log)", 0, 0);
    g.restore();
    g.strokeStyle = "#98a2ae";
    g.setLineDash([5, 4]);
    g.beginPath();
    g.moveTo(pad.left, y(bound.flip_p99));
    g.lineTo(w - pad.right, y(bound.flip_p99));
    g.stroke();
    g.setLineDash([]);
    const front = paretoFront(records.map((r) => [r.time_ratio, r.flip_p99])).map((i) => records[i]);
    g.strokeStyle = "#e8edf2";
    g.beginPath();
    front.forEach((r, i) => (i ? g.lineTo(x(r.time_ratio), y(r.flip_p99)) : g.moveTo(x(r.time_ratio), y(r.flip_p99))));
    g.stroke();
    const methods = [...new Set(records.map((r) => r.method))];
    drawn = [...records]
      .sort((a, b) => a.time_ratio - b.time_ratio)
      .map((r) => ({ x: x(r.time_ratio), y: y(r.flip_p99), record: r }));
    for (const r of records) drawMarker(g, styleOf(r.method), x(r.time_ratio), y(r.flip_p99), r.looks_converged);
    // What was drawn where, in CSS pixels (read by the browser tests): the axis labels and the points.
    canvas.dataset.layout = JSON.stringify({ labels, points: drawn.map((d) => [d.x, d.y]) });
    legend.replaceChildren(
      ...methods.map((method) => {
        const item = document.createElement("li");
        item.append(markerSwatch(styleOf(method)), method);
        return item;
      }),
    );
    // The front as a table of its own, folded under the figure; the caption says little.
    frontRows.replaceChildren(
      ...front.map((r) => {
        const row = document.createElement("tr");
        for (const text of [
          `${r.method}, ${r.setting}`,
          `${r.time_ratio.toPrecision(2)}x`,
          r.flip_p99.toPrecision(2),
        ]) {
          row.append(Object.assign(document.createElement("td"), { textContent: text }));
        }
        return row;
      }),
    );
    frontSummary.textContent = `The Pareto front of this panel: ${front.length} settings, fastest first`;
    const converged = records
      .filter((r) => r.looks_converged && r.frames === 1)
      .sort((a, b) => a.time_ratio - b.time_ratio)[0];
    const fastest = converged
      ? ` The fastest that looks converged in one frame: ${converged.method}, ${converged.setting} (${converged.time_ratio.toPrecision(2)}x).`
      : " None looks converged in one frame.";
    const text = `${records.length} settings of ${methods.length} methods; filled points look converged (mean FLIP at most ${bound.flip}, 99th percentile at most ${bound.flip_p99}).${fastest}`;
    canvas.setAttribute("role", "img");
    say(text);
    canvas.setAttribute(
      "aria-label",
      `Error against time for ${select.selectedOptions[0].text}; focus and use the arrow keys ` +
        `to read each point. ${text}`,
    );
  }
}

function fillTargets(body) {
  for (const t of results.targets) {
    const row = document.createElement("tr");
    // best: the fastest single-frame case that looks converged (none for most ray-marching groups).
    // The speed-up is the median of the pairs' ratios with its interval; a drifted group's is no finding.
    const speedup = t.speedup
      ? `${t.speedup.toPrecision(3)} times (${t.speedup_low.toPrecision(3)} to ${t.speedup_high.toPrecision(3)})` +
        (t.drifted ? ", drifted: not a finding" : "")
      : "-";
    const cells = [
      `${FAMILY_NAMES[t.family]}`,
      `${t.scene}, ${t.width}x${t.height}`,
      t.best ?? "none in one frame",
      speedup,
    ];
    for (const text of cells) {
      const cell = document.createElement("td");
      cell.textContent = text;
      row.append(cell);
    }
    body.append(row);
  }
}
