// The sandbox: a scene from scenes/ orbited with OrbitControls, the screen-space passes
// from shaders/, sliders from the manifest, a pass inspector, a split view against pinned
// settings, and the whole state in the URL.
import { Color, LinearSRGBColorSpace } from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { defaults, params } from "../gl/params.js";
import { manifest } from "../gl/shader_library.js";
import { stages } from "../core/pass_graph.js";
import { foldedGroup, paramControl, presetControl, rangeControl, toggleButton } from "../ui/controls.js";
import { createSway, sunAngles, sunDirection, sunInView, visibleSway } from "../ui/sun_motion.js";
import { claimAddressOnUse, ownSearch, readUrl, writeUrl } from "../ui/url_state.js";
import { Refinement } from "../ui/refine.js";
import { announcer } from "../ui/announcer.js";
import { limitCamera } from "../ui/camera_limits.js";
import { wheelZoom } from "../ui/wheel_zoom.js";
import { FrameBudget } from "../ui/frame_budget.js";
import { FrameTimer } from "../gl/frame_timer.js";
import { DemoView, reducedMotion } from "./demo_view.js";
import { sceneNames, scenes } from "./scenes.js";

// Parameters that get controls, pass by pass (null: every one of the pass); those the
// manifest marks from_scene (light_uv, light_radius) are projected from the sun instead,
// and the sequence's (frame) is the pipeline's own counter.
// Of the composite only what goes with the blur's rays (their upsample, the near-light box,
// how many frames a held view averages): the method stays screen here (the ray-marching
// demo has the fog), and accumulation is the "Refine a held view" button's.
const SLIDERS = {
  radial_blur: null,
  composite: ["rays_upsample", "denoise_taps", "near_light_radius", "accumulate_frames"],
  occlusion: null,
  display: null,
};
// The few controls shown first; the rest are folded under "More settings".
const ESSENTIAL = new Set(["samples", "tap_spacing", "rays_resolution", "exposure", "decay", "density"]);
// Looks to start from, as the address would hold them (the Games page links the same way).
export const PRESETS = [
  { label: "Defaults: converged in one frame", query: "" },
  { label: "GPU Gems 3: 64 classic taps", query: "mode=classic&samples=64&rays_resolution=full" },
  { label: "Cheap: 16 jittered taps, refined while held", query: "samples=16&tap_placement=jittered" },
  { label: "Long soft rays", query: "decay=0.99&density=1&exposure=0.05" },
  { label: "Short punchy rays", query: "decay=0.94&weight=0.4&exposure=0.1" },
];
const DERIVED = new Set(
  Object.values(params)
    .filter((p) => p.from_scene || p.pass === "sequence")
    .map((p) => p.name),
);
const STAGE_LABELS = { composite: "composite", occlusion: "occlusion map", rays: "rays alone", scene: "scene alone" };
// The screen-space stages; the ray-marching stages join with their own demo.
const SANDBOX_STAGES = stages(manifest).filter((s) => s in STAGE_LABELS);
const SWAY_DEGREES = 12; // the widest sway either way of where the sun was

export function mountSandbox(root) {
  const view = root.querySelector(".demo-view");
  const form = root.querySelector(".controls");
  const notice = root.querySelector(".notice");
  const say = announcer(root.querySelector(".status"));
  // Every pass's defaults: the composite's method, say, has no slider here yet but must
  // have its value (screen space: the ray-marching demo is not on this page yet).
  const allDefaults = Object.assign({}, ...Object.keys(manifest.passes).map(defaults));
  const state = readUrl(ownSearch("#sandbox"), { scenes: sceneNames, stages: SANDBOX_STAGES });
  claimAddressOnUse(root, "#sandbox");
  if (state.notices.length) {
    notice.hidden = false;
    notice.textContent = `Some settings in the address were not valid and use their defaults: ${state.notices.join("; ")}.`;
  }
  const values = { ...allDefaults, ...state.values };
  let sceneName = state.scene ?? (sceneNames.includes("window_wall") ? "window_wall" : sceneNames[0]);
  let stage = state.stage ?? "composite";
  let pinned = null;
  let controls;

  const refine = new Refinement();
  const budget = new FrameBudget();
  const divisors = manifest.passes.radial_blur.output_divisor.values;
  // What a frame's cost scales with: the blur's taps, samples per ray times rays.
  const work = (v, [w, h] = demo.pipeline.size) =>
    v.samples * Math.ceil(w / divisors[v.rays_resolution]) * Math.ceil(h / divisors[v.rays_resolution]);
  let timer = null;
  let drawn = null; // the values of the last frame drawn, to go back to
  const ask = root.querySelector(".ask");
  const demo = new DemoView(view, {
    label: "Interactive god-ray sandbox: drag to orbit, scroll or pinch to zoom, arrow keys to pan.",
    draw: (v, width, height) => {
      if (root.dataset.asking === "true") return; // the picture drawn last stays until the reader answers
      timer ??= new FrameTimer(v.renderer.getContext());
      if (timer.ms !== null && drawn) budget.record(timer.ms, work(drawn, [width, height]) * (pinned ? 2 : 1));
      const end = timer.begin();
      drawn = { ...values };
      const full = [0, 0, width, height];
      refine.enabled = refineButton.getAttribute("aria-pressed") === "true" && !pinned && stage === "composite";
      const frameValues = refine.values(v.pipeline, v.scenePasses, v.camera, values);
      const ran = v.pipeline.compute(v.scenePasses, v.camera, frameValues, stage);
      const notRun = v.pipeline.lastSkipped; // before the pinned half's frame replaces it
      if (pinned) {
        const half = Math.floor(width / 2);
        v.pipeline.display(stage, values, [0, 0, half, height]);
        v.pipeline.compute(v.scenePasses, v.camera, pinned, stage);
        v.pipeline.display(stage, pinned, [half, 0, width - half, height]);
      } else {
        v.pipeline.display(stage, frameValues, full);
      }
      const refining = refine.describe(v.pipeline, values);
      root.dataset.refined = String(refine.active ? v.pipeline.heldFrames : 0);
      const more = refine.more(v.pipeline, values);
      root.dataset.settled = String(!more); // nothing more to draw until something changes
      if (more) v.requestRender();
      const light = v.pipeline.lastLight;
      root.dataset.lightUv = light ? light.uv.join(",") : "";
      v.canvas.setAttribute(
        "aria-label",
        `${scenes[sceneName].name} scene, showing the ${STAGE_LABELS[stage]}${
          pinned ? " (left: the live settings, right: the pinned ones)" : ""
        }. Drag to orbit, click then scroll or pinch to ` + "zoom, arrow keys to pan.",
      );
      say(
        !light
          ? `Showing the ${STAGE_LABELS[stage]}.`
          : light.w <= 0
            ? "The sun is behind the camera: screen-space rays have nothing to blur toward, so none are added."
            : `Showing the ${STAGE_LABELS[stage]}; the sun is at screen position (${light.uv.map((x) => x.toFixed(2)).join(", ")})${
                light.uv.some((x) => x < 0 || x > 1)
                  ? ", off screen: its rays fade as only the sky near the frame's edge is blurred"
                  : ""
              }. Passes run: ${ran.join(", ") || "none"}${
                notRun.length ? `; not run: ${notRun.join("; ")}` : ""
              }${refining ? `; ${refining}` : ""}.`,
      );
      root.dataset.passes = ran.join(",");
      end();
    },
  });

  function saveUrl() {
    const c = demo.camera;
    const t = controls.target;
    writeUrl({
      scene: sceneName,
      stage,
      values,
      defaults: allDefaults,
      sun: [azimuth.input.value, elevation.input.value].map(Number),
      camera: [c.position.x, c.position.y, c.position.z, t.x, t.y, t.z],
      anchor: "#sandbox",
    });
  }
  let saveTimer = 0;
  const changed = () => {
    if (budget.needsConsent(work(values))) {
      const seconds = budget.predict(work(values)) / 1000;
      ask.querySelector("span").textContent =
        `These settings could take up to ${seconds.toPrecision(2)} s a frame in this ` +
        "browser, and the page would not respond while one draws.";
      ask.hidden = false;
      root.dataset.asking = "true";
      return;
    }
    ask.hidden = true;
    root.dataset.asking = "false";
    root.dataset.settled = "false"; // until the frames this change asks for are drawn
    refine.reset(demo.pipeline);
    demo.requestRender();
    clearTimeout(saveTimer);
    saveTimer = setTimeout(saveUrl, 150);
  };

  // Scene picker and inspector.
  const picker = document.createElement("select");
  picker.id = "sandbox-scene";
  for (const name of sceneNames) picker.add(new Option(scenes[name].name, name));
  picker.value = sceneName;
  const pickerRow = document.createElement("div");
  pickerRow.className = "control";
  pickerRow.append(
    Object.assign(document.createElement("label"), { htmlFor: picker.id, textContent: "scene" }),
    picker,
  );
  const inspector = document.createElement("fieldset");
  inspector.className = "inspector";
  inspector.append(Object.assign(document.createElement("legend"), { textContent: "Show" }));
  for (const s of SANDBOX_STAGES) {
    const label = document.createElement("label");
    const radio = Object.assign(document.createElement("input"), {
      type: "radio",
      name: "stage",
      value: s,
      checked: s === stage,
    });
    radio.addEventListener("change", () => {
      stage = s;
      changed();
    });
    label.append(radio, ` ${STAGE_LABELS[s]}`);
    inspector.append(label);
  }
  form.append(pickerRow, inspector);

  // Sun direction and colour (scene properties, not shader parameters).
  const [az0, el0] = state.sun ?? sunAngles(scenes[sceneName].sun.direction);
  const azimuth = rangeControl(
    {
      name: "sun-azimuth",
      label: "sun azimuth",
      min: -180,
      max: 180,
      step: 0.5,
      value: az0,
      unit: "°",
      meaning: "compass direction of the sun, 0 straight ahead of the scene's camera",
    },
    () => setSunByHand(),
  );
  const elevation = rangeControl(
    {
      name: "sun-elevation",
      label: "sun elevation",
      min: -30,
      max: 90,
      step: 0.5,
      value: el0,
      unit: "°",
      meaning: "height of the sun above the horizon",
    },
    () => setSunByHand(),
  );
  const colour = Object.assign(document.createElement("input"), { type: "color", id: "sun-colour" });
  const colourRow = document.createElement("div");
  colourRow.className = "control";
  colourRow.append(
    Object.assign(document.createElement("label"), { htmlFor: colour.id, textContent: "sun colour" }),
    colour,
  );
  colour.addEventListener("input", () => applySun());
  // A sun the reader places stays where it was put: a moving sun stops, and says so.
  function setSunByHand() {
    if (sway.running) {
      setPlaying(false);
      notice.hidden = false;
      notice.textContent =
        "The sun stopped moving so that it stays where you set it; “Move the sun” sways it again from there.";
    }
    applySun();
  }
  function applySun() {
    const passes = demo.scenePasses;
    passes.sun.direction.copy(sunDirection(+azimuth.input.value, +elevation.input.value));
    const c = new Color(colour.value); // sRGB from the picker, stored linear
    passes.sun.color.set(c.r, c.g, c.b);
    changed();
  }
  form.append(azimuth.element, elevation.element);

  // One control per shader parameter, straight from the manifest: the essential few
  // first, the rest folded.
  const setters = {};
  const more = foldedGroup();
  for (const [passName, names] of Object.entries(SLIDERS)) {
    for (const name of names ?? Object.keys(defaults(passName))) {
      if (DERIVED.has(name)) continue;
      const control = paramControl(name, values[name], (n, v) => {
        values[n] = v;
        changed();
      });
      setters[name] = control.set;
      (ESSENTIAL.has(name) ? form : more.body).append(control.element);
    }
  }
  more.body.append(colourRow);
  form.append(more.element);

  // Presets: each a query as the address holds it, applied over the defaults.
  pickerRow.after(
    presetControl(
      "sandbox-preset",
      PRESETS,
      (preset) => {
        const chosen = readUrl(preset.query, { scenes: sceneNames, stages: SANDBOX_STAGES });
        Object.assign(values, allDefaults, chosen.values);
        for (const [name, set] of Object.entries(setters)) set(values[name]);
        changed();
      },
      form,
    ),
  );

  // Split view, sun animation, reset.
  const buttons = document.createElement("div");
  buttons.className = "buttons";
  // Labels on the picture itself, so that a glance says which half is which.
  const halves = ["live: the settings below", "pinned"].map((text, i) =>
    Object.assign(document.createElement("span"), {
      className: `split-label ${i ? "right" : "left"}`,
      textContent: text,
      hidden: true,
    }),
  );
  view.append(...halves);
  const split = toggleButton("Pin these settings to the right half", (pressed) => {
    pinned = pressed ? { ...values } : null;
    split.textContent = pinned ? "Unpin the right half" : "Pin these settings to the right half";
    root.dataset.split = pinned ? "on" : "off";
    for (const label of halves) label.hidden = !pinned;
    changed();
  });
  const play = Object.assign(document.createElement("button"), { type: "button" });
  // The sun sways around where it was when the motion started, so it stays in view.
  // Within the arc where the sun stays on screen and unblocked (the window wall's sun would
  // spend nearly half a wider sway behind the wall, and its rays with it).
  const sway = createSway({
    amplitude: SWAY_DEGREES,
    speed: 0.4,
    isVisible: () => demo.visible,
    onAzimuth: (a) => {
      azimuth.set(a.toFixed(1));
      applySun();
    },
  });
  const setPlaying = (on) => {
    if (on) {
      const elevationNow = +elevation.input.value;
      const boxes = demo.scenePasses
        .primitiveBoxes()
        .filter((b) => b.type !== "plane")
        .map((b) => b.box);
      demo.camera.updateMatrixWorld();
      const arc = visibleSway(+azimuth.input.value, SWAY_DEGREES, (a) =>
        sunInView(
          demo.camera,
          boxes,
          sunDirection(a, elevationNow),
          demo.scenePasses.json.sun.angular_diameter_deg / 2,
        ),
      );
      sway.start(+azimuth.input.value, arc);
      root.dataset.sway = arc ? `${arc.centre.toFixed(1)} ± ${arc.amplitude.toFixed(1)}` : `any, ± ${SWAY_DEGREES}`;
    } else sway.stop();
    play.textContent = on ? "Pause the sun" : "Move the sun";
    play.setAttribute("aria-pressed", String(on));
  };
  play.addEventListener("click", () => setPlaying(!sway.running));
  const reset = Object.assign(document.createElement("button"), { type: "button", textContent: "Reset to defaults" });
  reset.addEventListener("click", () => {
    Object.assign(values, allDefaults);
    for (const [name, set] of Object.entries(setters)) set(values[name]);
    loadScene(sceneName, true);
  });
  const refineButton = toggleButton("Refine a held view", () => changed(), true);
  refineButton.title = "While nothing changes, keep drawing frames with jittered taps and average them";
  buttons.append(split, play, reset, refineButton);
  // First in the form, next to the view they act on: the view draws only while on screen,
  // and below every slider a press would scroll it out of sight (see raymarch.js).
  form.prepend(buttons);

  function loadScene(name, resetView) {
    sceneName = name;
    const json = scenes[name];
    demo.setScene(json);
    if (resetView || !state.sun) {
      const [a, e] = sunAngles(json.sun.direction);
      azimuth.set(a);
      elevation.set(e);
    }
    colour.value = `#${new Color().setRGB(...json.sun.color, LinearSRGBColorSpace).getHexString()}`;
    controls?.dispose();
    controls = new OrbitControls(demo.camera, demo.canvas);
    controls.target.fromArray(json.camera.target);
    if (!resetView && state.camera) {
      demo.camera.position.fromArray(state.camera.slice(0, 3));
      controls.target.fromArray(state.camera.slice(3));
      state.camera = null;
    }
    controls.enableDamping = false; // no motion after the hand stops: renders only on change
    controls.listenToKeyEvents(demo.canvas);
    controls.keyPanSpeed = 20;
    controls.update();
    limitCamera(controls, demo.camera, demo.scenePasses);
    wheel.refresh();
    controls.addEventListener("change", changed);
    state.sun = null;
    applySun();
  }
  const wheel = wheelZoom(view, demo.canvas, () => controls);
  picker.addEventListener("change", () => loadScene(picker.value, true));
  ask.querySelector("button.go").addEventListener("click", () => {
    budget.allow(work(values));
    changed();
  });
  ask.querySelector("button.back").addEventListener("click", () => {
    Object.assign(values, drawn);
    for (const [name, set] of Object.entries(setters)) set(values[name]);
    changed();
  });
  loadScene(sceneName, false);
  // Motion only for those who have not asked for less: otherwise start still.
  setPlaying(!reducedMotion());
  return demo;
}
