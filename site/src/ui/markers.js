// Markers for a scatter plot on a 2D canvas: a shape (circle, square, triangle, down,
// diamond, hexagon, star, cross, plus) in a colour, filled or outlined, so that a reader
// who cannot tell two colours apart still tells the series apart by shape.

/** Trace one marker's outline at (x, y), about 2r across. */
function markerPath(g, shape, x, y, r) {
  g.beginPath();
  const polygon = (corners, turn = 0) => {
    for (let k = 0; k < corners; k += 1) {
      const a = turn + (2 * Math.PI * k) / corners;
      g[k ? "lineTo" : "moveTo"](x + r * Math.sin(a), y - r * Math.cos(a));
    }
    g.closePath();
  };
  if (shape === "circle") g.arc(x, y, r, 0, 2 * Math.PI);
  else if (shape === "square") g.rect(x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
  else if (shape === "triangle") polygon(3);
  else if (shape === "down") polygon(3, Math.PI);
  else if (shape === "diamond") polygon(4);
  else if (shape === "hexagon") polygon(6);
  else if (shape === "star") {
    for (let k = 0; k < 10; k += 1) {
      const a = (Math.PI * k) / 5;
      const q = k % 2 ? 0.45 * r : 1.15 * r;
      g[k ? "lineTo" : "moveTo"](x + q * Math.sin(a), y - q * Math.cos(a));
    }
    g.closePath();
  } else {
    const d = shape === "cross" ? 0.8 * r : r; // cross: an x; plus: a +
    const lines =
      shape === "cross"
        ? [
            [-d, -d, d, d],
            [-d, d, d, -d],
          ]
        : [
            [-d, 0, d, 0],
            [0, -d, 0, d],
          ];
    for (const [x0, y0, x1, y1] of lines) {
      g.moveTo(x + x0, y + y0);
      g.lineTo(x + x1, y + y1);
    }
  }
}

/** A marker: filled where the case looks converged, an outline where it does not (the
 *  two line shapes are drawn thick or thin instead). */
export function drawMarker(g, { colour, shape }, x, y, filled, r = 4.5) {
  markerPath(g, shape, x, y, r);
  g.strokeStyle = colour;
  g.fillStyle = colour;
  if (shape === "cross" || shape === "plus") {
    g.lineWidth = filled ? 2.6 : 1.2;
    g.stroke();
  } else if (filled) g.fill();
  else {
    g.lineWidth = 1.4;
    g.stroke();
  }
  g.lineWidth = 1;
}

/** A legend's swatch: the marker on a small canvas of its own. */
export function markerSwatch(style) {
  const c = Object.assign(document.createElement("canvas"), { className: "swatch-marker", width: 28, height: 28 });
  const g = c.getContext("2d");
  g.scale(2, 2);
  drawMarker(g, style, 7, 7, true, 5);
  c.setAttribute("aria-hidden", "true");
  return c;
}
