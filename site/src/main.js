// The article page: mounts each live demo where the text has room for it. The WebGL demos,
// the figures and the performance figure are mounted, and load their code (three.js, the
// shaders, the benchmark's results), only as the reader comes near them (ui/lazy_mount.js),
// so the page itself stays light and a demo the page opens at is drawn first.
import "katex/dist/katex.min.css";
import "./style.css";
import { mountPhase } from "./demos/phase_figure.js";
import { mountTransmittance } from "./demos/transmittance_figure.js";
import { mountFroxels } from "./demos/froxel_figure.js";
import { showStill, webgl2Available } from "./ui/fallback.js";
import { mountWhenNear } from "./ui/lazy_mount.js";
import { showMathmlAfterFirstFrame } from "./ui/deferred_mathml.js";

const stills = {
  sandbox: "stills/window_wall.png",
  taps: "stills/window_wall_occlusion.png",
  raymarch: "stills/window_wall_fog.png",
};
function mountGl(id, load, alt) {
  const root = document.getElementById(id);
  if (!root) return;
  if (!webgl2Available()) {
    showStill(root.querySelector(".demo-view"), stills[id], alt);
    root.querySelector(".controls")?.setAttribute("hidden", "");
    return;
  }
  mountWhenNear(root, () => load().then((mount) => mount(root)), { demo: true });
}

mountGl(
  "sandbox",
  () => import("./demos/sandbox.js").then((m) => m.mountSandbox),
  "The window wall scene with light shafts from the sun in its windows.",
);
mountGl(
  "taps",
  () => import("./demos/taps_figure.js").then((m) => m.mountTaps),
  "The occlusion map of the window wall: black walls, a bright sun in the upper middle window.",
);
mountGl(
  "raymarch",
  () => import("./demos/raymarch.js").then((m) => m.mountRaymarch),
  "The window wall scene filled with fog: shafts of sunlight through the windows and a spot light's cone.",
);
// An older shared link of the sandbox carried its settings but no #sandbox: open it there.
if (new URLSearchParams(location.search).has("scene") && !location.hash) {
  document.getElementById("sandbox")?.scrollIntoView();
}
for (const [id, mount] of [
  ["transmittance-figure", mountTransmittance],
  ["phase-figure", mountPhase],
  ["froxel-figure", mountFroxels],
]) {
  const figure = document.getElementById(id);
  mountWhenNear(figure, () => mount(figure));
}
const performance = document.getElementById("performance");
mountWhenNear(performance, () => import("./demos/benchmark_figure.js").then((m) => m.mountBenchmark(performance)));
showMathmlAfterFirstFrame();
