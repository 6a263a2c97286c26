// The article page: mounts each live demo where the text has room for it.
import "katex/dist/katex.min.css";
import "./style.css";
import { mountPhase } from "./demos/phase_figure.js";
import { mountRaymarch } from "./demos/raymarch.js";
import { mountSandbox } from "./demos/sandbox.js";
import { mountTaps } from "./demos/taps_figure.js";
import { mountBenchmark } from "./demos/benchmark_figure.js";
import { mountTransmittance } from "./demos/transmittance_figure.js";
import { showStill, webgl2Available } from "./demos/demo_view.js";

const stills = {
  sandbox: "stills/window_wall.png",
  taps: "stills/window_wall_occlusion.png",
  raymarch: "stills/window_wall_fog.png",
};

function mountGl(id, mount, alt) {
  const root = document.getElementById(id);
  if (!root) return;
  if (!webgl2Available()) {
    showStill(root.querySelector(".demo-view"), stills[id], alt);
    root.querySelector(".controls")?.setAttribute("hidden", "");
    return;
  }
  mount(root);
}

mountGl("sandbox", mountSandbox, "The window wall scene with light shafts from the sun in its windows.");
mountGl("taps", mountTaps, "The occlusion map of the window wall: black walls, a bright sun in the upper middle window.");
mountGl("raymarch", mountRaymarch, "The window wall scene filled with fog: shafts of sunlight through the windows and a spot light's cone.");
mountTransmittance(document.getElementById("transmittance-figure"));
mountPhase(document.getElementById("phase-figure"));
mountBenchmark(document.getElementById("performance"));
