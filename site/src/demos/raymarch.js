// The ray-marching demo: the same scenes with the volumetric passes of shaders/, every
// fog parameter and optimisation as a control (from the manifest), the frame time, and
// a side-by-side with screen space while the sun moves off screen.
import { defaults } from "../gl/params.js";
import { manifest } from "../gl/shader_library.js";
import { presetControl, rangeControl, toggleButton } from "../ui/controls.js";
import { parameterControls } from "../ui/parameter_form.js";
import { createSway, sunAngles, sunDirection } from "../ui/sun_motion.js";
import { DemoView, reducedMotion } from "./demo_view.js";
import { FitError, Pipeline } from "../gl/pipeline.js";
import { FrameTimer } from "../gl/frame_timer.js";
import { announcer } from "../ui/announcer.js";
import { orbitControls } from "../ui/orbit_controls.js";
import { MotionScale } from "../ui/motion_scale.js";
import { wheelZoom } from "../ui/wheel_zoom.js";
import { scenes } from "./scenes.js";
import { claimAddressOnUse, ownSearch, readUrl, writeUrl } from "../ui/url_state.js";

// Parameters with controls here, pass by pass; `frame` is the pipeline's own counter.
const CONTROLLED = {
  volumetric: [
    "integration",
    "sigma_s",
    "sigma_a",
    "g",
    "steps",
    "spot_steps",
    "fog_top",
    "height_falloff",
    "noise_amount",
    "noise_scale",
    "max_distance",
    "transmittance_cutoff",
    "step_integration",
    "jitter",
    "resolution",
    "spot_light",
    "sun_transmittance",
    "march_view",
    "froxel_width",
    "froxel_height",
    "froxel_slices",
    "froxel_near",
    "froxel_history",
    "froxel_blend",
  ],
  volumetric_upsample: ["upsample"],
  temporal: ["temporal", "temporal_blend"],
  composite: ["method"],
};
// The few controls shown first; the rest are folded under "More settings".
const ESSENTIAL = new Set([
  "integration",
  "sigma_s",
  "g",
  "steps",
  "spot_steps",
  "resolution",
  "temporal",
  "froxel_slices",
  "froxel_history",
  "method",
]);
// Controls that mean something under some integrations only: the march's (which the
// spans keep, for the spot light and for fog with noise, and the epipolar samples too),
// the lines' own, and the grid's (its own history replaces the per-pixel one). The others
// are hidden meanwhile.
const MARCHED = ["auto", "per_pixel", "spans", "epipolar"];
const GRID = ["froxel"];
const ONLY_UNDER = {
  epipolar_slice_gap: ["auto", "epipolar"],
  spot_steps: ["auto", "spans", "epipolar"],
  steps: MARCHED,
  transmittance_cutoff: MARCHED,
  resolution: MARCHED,
  upsample: MARCHED,
  temporal: MARCHED,
  temporal_blend: MARCHED,
  froxel_width: GRID,
  froxel_height: GRID,
  froxel_slices: GRID,
  froxel_near: GRID,
  froxel_history: GRID,
  froxel_blend: GRID,
};
/** Whether the frames after a change should go on drawing: a history is accumulating. */
const accumulates = (v) => (v.integration === "froxel" ? v.froxel_history === "on" : v.temporal === "on");
const SETTLE_FRAMES = 32;
// Looks to start from: values over the defaults (named from the manifest's, not retyped).
const FROXEL = defaults("volumetric");
const GRID_SIZE = `${FROXEL.froxel_width}x${FROXEL.froxel_height}x${FROXEL.froxel_slices}`;
const PRESETS = [
  { label: "Defaults", values: {} },
  { label: "Thin haze, long shafts", values: { sigma_s: [0.02, 0.02, 0.02], sigma_a: [0.002, 0.002, 0.002], g: 0.8 } },
  { label: "Thick fog", values: { sigma_s: [0.25, 0.25, 0.25], sigma_a: [0.02, 0.02, 0.02], g: 0.4 } },
  {
    label: "Cheap: 16 steps at half resolution, averaged over frames",
    values: { integration: "per_pixel", steps: 16, resolution: "half", temporal: "on" },
  },
  { label: "Marched: the sun sampled at each of the steps", values: { integration: "per_pixel" } },
  {
    label: "Epipolar: the sun in spans at samples along lines from its point, a third's rays",
    values: { integration: "epipolar", resolution: "third" },
  },
  { label: `Froxel grid: ${GRID_SIZE} cells`, values: { integration: "froxel" } },
  {
    // Unreal's volumetric fog blends 0.9 of the last frame (r.VolumetricFog.HistoryWeight).
    label: `Froxel grid, ${GRID_SIZE}, with its history (${+(1 - FROXEL.froxel_blend).toFixed(3)} of the last frame)`,
    values: { integration: "froxel", froxel_history: "on" },
  },
  {
    label: "Coarse froxel grid: 80x45x32 (16 px columns at 1280x720)",
    values: { integration: "froxel", froxel_width: 80, froxel_height: 45, froxel_slices: 32 },
  },
];

const ANCHOR = "#raymarch"; // the address is this demo's when its fragment names it

export function mountRaymarch(root, sceneName = "window_wall") {
  const view = root.querySelector(".demo-view");
  const notice = root.querySelector(".notice");
  const form = root.querySelector(".controls");
  const say = announcer(root.querySelector(".status"));
  const values = Object.assign({}, ...Object.keys(manifest.passes).map(defaults), { method: "both" });
  let compare = false;
  let settle = SETTLE_FRAMES; // the first frames accumulate as after any change
  let timer = null;
  let screenHalf = null; // compare mode's screen-space half: a pipeline, and so a history, of its own
  const json = scenes[sceneName];

  function drawViews(v, width, height) {
    if (compare) {
      const half = Math.floor(width / 2);
      screenHalf ??= new Pipeline(v.renderer);
      screenHalf.resize(width, height);
      screenHalf.compute(v.scenePasses, v.camera, { ...values, method: "screen" }, "composite");
      screenHalf.display("composite", values, [0, 0, half, height]);
      v.pipeline.compute(v.scenePasses, v.camera, { ...values, method: "volumetric" }, "composite", v.scenePasses);
      v.pipeline.display("composite", values, [half, 0, width - half, height]);
    } else {
      // The steps view shows the march's own output: the fraction of steps taken.
      const stage = values.march_view === "steps" ? "volumetric" : "composite";
      v.pipeline.compute(v.scenePasses, v.camera, values, stage, v.scenePasses);
      v.pipeline.display(stage, { ...values, tonemap: values.march_view === "steps" ? "clamp" : values.tonemap }, [
        0,
        0,
        width,
        height,
      ]);
    }
  }

  // The frame time and where the sun is, for the last view drawn. A frame's time comes
  // after it (FrameTimer), so a frame drawn alone is reported again once it is measured.
  let shown = null;
  let drawnScale = 1; // the drawing scale of the last frame drawn (MotionScale)
  function report() {
    if (!shown) return;
    const ms = timer.ms;
    const measuredScale = timer.tag ?? 1; // the scale of the frame that `ms` timed
    if (ms !== null) motion.measured(ms, measuredScale);
    root.dataset.drawScale = String(drawnScale);
    root.dataset.frameMs = ms === null ? "" : ms.toFixed(1);
    root.dataset.frameClock = timer.kind;
    const light = shown.scenePasses.lightUv(shown.camera);
    const where =
      light.w <= 0 ? "behind the camera" : light.uv.some((x) => x < 0 || x > 1) ? "off screen" : "on screen";
    shown.canvas.setAttribute(
      "aria-label",
      `${
        compare ? "Left, screen-space rays; right, ray-marched fog" : "Ray-marched fog"
      } in the window wall scene, the sun ${where}. Drag to orbit, click then scroll or pinch to zoom.`,
    );
    const scaled =
      ms !== null && measuredScale < 1
        ? `, at ${Math.round(100 * measuredScale)} % of the width while the view moves`
        : "";
    // integration and resolution auto: what the pipeline chose for this frame's size
    // (chooseByRays), said where either is auto.
    const { integration: how, resolution: chosen } = shown.pipeline.lastValues ?? {};
    root.dataset.marchIntegration = how ?? "";
    root.dataset.marchResolution = chosen ?? "";
    const chose = values.integration === "auto" ? `${how} (auto), ` : "";
    const auto =
      chosen && values.integration !== "froxel" && (chose || values.resolution === "auto")
        ? `; ${chose}marched at ${chosen} resolution${values.resolution === "auto" ? " (auto)" : ""}`
        : "";
    say(
      `Frame ${ms === null ? "being measured" : `${ms.toFixed(1)} ms`} (${timer.kind}${scaled})${auto}; the sun is ${where}.${
        compare ? " Left: screen-space rays. Right: ray-marched fog." : ""
      }`,
    );
  }

  const demo = new DemoView(view, {
    label: "Ray-marched fog in the window wall scene, lit by the sun through the windows and by a spot light.",
    draw: (v, width, height) => {
      timer ??= new FrameTimer(v.renderer.getContext(), report);
      const end = timer.begin(v.drawScale);
      try {
        drawViews(v, width, height);
      } catch (error) {
        if (!(error instanceof FitError)) throw error;
        end();
        root.dataset.fitProblem = error.message;
        say(`Not drawn: ${error.message}.`);
        return;
      }
      delete root.dataset.fitProblem;
      end();
      shown = v;
      drawnScale = v.drawScale;
      report();
      if (accumulates(values) && settle > 0) {
        settle -= 1;
        v.requestRender(); // let the jittered frames accumulate, then stop
      }
    },
  });

  // While the camera moves, fewer pixels if a frame would not fit the budget; the held view
  // is then drawn at full size (issue 23, item 15: a drag that the picture follows).
  const motion = new MotionScale(() => {
    demo.drawScale = 1;
    demo.requestRender();
  });
  let saveTimer = 0;
  const changed = ({ cut = false, moving = false } = {}) => {
    if (moving) demo.drawScale = motion.moved();
    else {
      motion.reset();
      demo.drawScale = 1;
    }
    if (cut) demo.pipeline.cut();
    settle = SETTLE_FRAMES;
    demo.requestRender();
    clearTimeout(saveTimer);
    saveTimer = setTimeout(saveUrl, 150);
  };
  // This demo's state in the address (written only while the address is this demo's).
  function saveUrl() {
    const c = demo.camera;
    const t = controls.target;
    writeUrl({
      scene: sceneName,
      stage: "composite",
      values,
      defaults: defaultValues,
      sun: [+azimuth.input.value, elevation],
      camera: [c.position.x, c.position.y, c.position.z, t.x, t.y, t.z],
      anchor: ANCHOR,
    });
  }

  const names = Object.values(CONTROLLED).flat();
  const { more, rows, setters, setAll } = parameterControls(
    names,
    values,
    (n) => {
      if (n === "integration") showRelevant();
      changed();
    },
    { form, essential: ESSENTIAL },
  );
  function showRelevant() {
    for (const [name, under] of Object.entries(ONLY_UNDER)) {
      if (rows[name]) rows[name].hidden = !under.includes(values.integration);
    }
  }

  const [baseAzimuth, elevation] = sunAngles(json.sun.direction);
  const azimuth = rangeControl(
    {
      name: "fog-sun-azimuth",
      label: "sun azimuth",
      min: -180,
      max: 180,
      step: 0.5,
      value: baseAzimuth,
      unit: "°",
      meaning: "turn the sun; past about 35° it leaves the screen, and screen space loses it",
    },
    (a) => setSun(a),
  );
  function setSun(a) {
    demo.scenePasses.sun.direction.copy(sunDirection(a, elevation));
    // No cut here: the fog's histories are of one light (the manifest's light_history),
    // and the frame loop (core/frames.js) starts them again when the sun moves.
    changed();
  }
  const defaultValues = { ...values };
  form.prepend(
    presetControl(
      "raymarch-preset",
      PRESETS,
      (preset) => {
        Object.assign(values, defaultValues, preset.values);
        setAll();
        showRelevant();
        changed({ cut: true });
      },
      form,
    ),
  );
  form.append(azimuth.element, more.element);
  // The address, when it is this demo's (#raymarch: the Games page's looks, or a link a
  // reader shared): its values for this demo's controls, validated as the sandbox's are,
  // and a notice of what was not valid or not a setting here.
  const state = readUrl(ownSearch(ANCHOR), { scenes: Object.keys(scenes), stages: [] });
  const notices = [...state.notices];
  for (const [name, value] of Object.entries(state.values)) {
    if (!(name in setters)) {
      notices.push(`"${name}" is not a setting of this demo; ignored`);
      continue;
    }
    values[name] = value;
    setters[name](value);
  }
  if (notices.length) {
    notice.hidden = false;
    notice.textContent = `Some settings in the address were not valid and use their defaults: ${notices.join("; ")}.`;
  }
  showRelevant();

  const buttons = document.createElement("div");
  buttons.className = "buttons";
  const side = toggleButton("Compare with screen space", (pressed) => {
    compare = pressed;
    root.dataset.compare = compare ? "on" : "off";
    changed({ cut: true });
  });
  const sweep = Object.assign(document.createElement("button"), {
    type: "button",
    textContent: "Sweep the sun off screen",
  });
  const sway = createSway({
    amplitude: 70,
    speed: 0.5,
    isVisible: () => demo.visible,
    onAzimuth: (a) => {
      azimuth.set(a.toFixed(1));
      setSun(a);
    },
  });
  sweep.addEventListener("click", () => {
    if (sway.running) sway.stop();
    else sway.start(baseAzimuth);
    sweep.textContent = sway.running ? "Stop the sun" : "Sweep the sun off screen";
    sweep.setAttribute("aria-pressed", String(sway.running));
  });
  sweep.setAttribute("aria-pressed", "false");
  buttons.append(side, sweep);
  // First in the form, just under the view: the view draws only while it is on screen, and
  // at the end of the (long) form pressing Compare scrolled the view out of sight, so the
  // comparison it asked for was not drawn until one scrolled back.
  form.prepend(buttons);

  demo.setScene(json);
  // The history is reprojected when the camera moves, not cut.
  const controls = orbitControls(demo, json, () => changed({ moving: true }), { place: state.camera, keys: true });
  if (state.sun) {
    azimuth.set(state.sun[0]);
    setSun(state.sun[0]);
  }
  claimAddressOnUse(root, ANCHOR);
  wheelZoom(view, demo.canvas, () => controls).refresh();
  root.dataset.motion = reducedMotion() ? "reduced" : "allowed";
  return demo;
}
