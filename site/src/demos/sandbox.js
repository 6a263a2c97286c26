// The sandbox: a scene from scenes/ orbited with OrbitControls, the screen-space passes
// from shaders/, sliders from the manifest, a pass inspector, a split view against pinned
// settings, and the whole state in the URL.
import { Color, LinearSRGBColorSpace } from "three";
import { defaults } from "../gl/params.js";
import { manifest } from "../gl/shader_library.js";
import { labelledSelect, presetControl, radioGroup, toggleButton } from "../ui/controls.js";
import { parameterControls } from "../ui/parameter_form.js";
import { splitToggle } from "../ui/split_toggle.js";
import { createSway, sunAngles, sunDirection, swayInView } from "../ui/sun_motion.js";
import { sunAngleControls, sunColourControl } from "../ui/sun_controls.js";
import { sandboxStatus } from "./sandbox_status.js";
import {
  DERIVED,
  ESSENTIAL,
  PRESETS,
  SANDBOX_STAGES,
  SLIDERS,
  STAGE_LABELS,
  SWAY_DEGREES,
} from "./sandbox_settings.js";
import { claimAddressOnUse, ownSearch, readUrl, writeUrl } from "../ui/url_state.js";
import { Refinement } from "../ui/refine.js";
import { announcer } from "../ui/announcer.js";
import { orbitControls } from "../ui/orbit_controls.js";
import { wheelZoom } from "../ui/wheel_zoom.js";
import { FrameBudget } from "../ui/frame_budget.js";
import { FrameTimer } from "../gl/frame_timer.js";
import { DemoView, reducedMotion } from "./demo_view.js";
import { sceneNames, scenes } from "./scenes.js";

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
      const status = sandboxStatus({ scene: scenes[sceneName].name, stage: STAGE_LABELS[stage], pinned, light });
      v.canvas.setAttribute("aria-label", status.label);
      say(status.text(ran, notRun, refining));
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
  const { row: pickerRow, select: picker } = labelledSelect(
    "sandbox-scene",
    "scene",
    sceneNames,
    sceneName,
    (n) => scenes[n].name,
  );
  const inspector = radioGroup(
    "Show",
    "stage",
    SANDBOX_STAGES,
    stage,
    (s) => STAGE_LABELS[s],
    (s) => {
      stage = s;
      changed();
    },
  );
  inspector.className = "inspector";
  form.append(pickerRow, inspector);

  // Sun direction and colour (scene properties, not shader parameters).
  const [az0, el0] = state.sun ?? sunAngles(scenes[sceneName].sun.direction);
  const { azimuth, elevation } = sunAngleControls("sun", az0, el0, () => setSunByHand());
  const { row: colourRow, input: colour } = sunColourControl("sun-colour", () => applySun());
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
  const names = Object.entries(SLIDERS).flatMap(([passName, some]) => some ?? Object.keys(defaults(passName)));
  const { more, setAll } = parameterControls(
    names.filter((name) => !DERIVED.has(name)),
    values,
    () => changed(),
    { form, essential: ESSENTIAL },
  );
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
        setAll();
        changed();
      },
      form,
    ),
  );

  // Split view, sun animation, reset.
  const buttons = document.createElement("div");
  buttons.className = "buttons";
  const split = splitToggle(view, (on) => {
    pinned = on ? { ...values } : null;
    root.dataset.split = on ? "on" : "off";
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
      const arc = swayInView(demo, +azimuth.input.value, +elevation.input.value, SWAY_DEGREES);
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
    setAll();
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
    const place = resetView ? null : state.camera;
    state.camera = null;
    controls = orbitControls(demo, json, changed, { place, keys: true, keyPanSpeed: 20 });
    wheel.refresh();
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
    setAll();
    changed();
  });
  loadScene(sceneName, false);
  // Motion only for those who have not asked for less: otherwise start still.
  setPlaying(!reducedMotion());
  return demo;
}
