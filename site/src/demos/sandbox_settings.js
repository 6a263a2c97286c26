// What the sandbox offers: which parameters get controls (and which come first), the
// looks to start from, the stages it shows and how far the sun sways.
import { params } from "../gl/params.js";
import { manifest } from "../bundled_manifest.js";
import { stages } from "../core/pass_graph.js";

// Parameters that get controls, pass by pass (null: every one of the pass); those the
// manifest marks from_scene (light_uv, light_radius) are projected from the sun instead,
// and the sequence's (frame) is the pipeline's own counter.
// Of the composite only what goes with the blur's rays (their upsample, the near-light box,
// how many frames a held view averages): the method stays screen here (the ray-marching
// demo has the fog), and accumulation is the "Refine a held view" button's.
export const SLIDERS = {
  radial_blur: null,
  composite: ["rays_upsample", "denoise_taps", "near_light_radius", "accumulate_frames"],
  occlusion: null,
  display: null,
};
// The few controls shown first; the rest are folded under "More settings".
export const ESSENTIAL = new Set(["samples", "tap_spacing", "rays_resolution", "exposure", "decay", "density"]);
// Looks to start from, as the address would hold them (the Games page links the same way).
export const PRESETS = [
  { label: "Defaults: converged in one frame", query: "" },
  { label: "GPU Gems 3: 64 classic taps", query: "mode=classic&samples=64&rays_resolution=full" },
  { label: "Cheap: 16 jittered taps, refined while held", query: "samples=16&tap_placement=jittered" },
  { label: "Long soft rays", query: "decay=0.99&density=1&exposure=0.05" },
  { label: "Short punchy rays", query: "decay=0.94&weight=0.4&exposure=0.1" },
];
export const DERIVED = new Set(
  Object.values(params)
    .filter((p) => p.from_scene || p.pass === "sequence")
    .map((p) => p.name),
);
export const STAGE_LABELS = {
  composite: "composite",
  occlusion: "occlusion map",
  rays: "rays alone",
  scene: "scene alone",
};
// The screen-space stages; the ray-marching stages join with their own demo.
export const SANDBOX_STAGES = stages(manifest).filter((s) => s in STAGE_LABELS);
export const SWAY_DEGREES = 12; // the widest sway either way of where the sun was
