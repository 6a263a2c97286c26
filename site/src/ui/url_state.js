// Shareable state: parameter values, scene, stage and camera in the URL's query string.
// Values read back are checked against the manifest; anything invalid falls back to its
// default, and the caller shows the returned notices.
import { params, parse, format } from "../gl/params.js";

export function readUrl(search, { scenes, stages }) {
  const query = new URLSearchParams(search);
  const state = { values: {}, notices: [] };
  for (const [key, text] of query) {
    if (key === "scene") {
      if (scenes.includes(text)) state.scene = text;
      else state.notices.push(`scene "${text}" is not one of ${scenes.join(", ")}`);
    } else if (key === "stage") {
      if (stages.includes(text)) state.stage = text;
      else state.notices.push(`stage "${text}" is not one of ${stages.join(", ")}`);
    } else if (key === "camera" || key === "sun") {
      const numbers = text.split(",").map(Number);
      const size = key === "camera" ? 6 : 2;
      if (numbers.length === size && numbers.every(Number.isFinite)) state[key] = numbers;
      else state.notices.push(`${key} needs ${size} numbers`);
    } else if (key in params) {
      try {
        state.values[key] = parse(key, text);
      } catch (error) {
        state.notices.push(`${error.message}; using the default`);
      }
    } else {
      state.notices.push(`unknown setting "${key}" ignored`);
    }
  }
  return state;
}

// One address, one demo's state: the address belongs to the demo whose anchor it carries
// (a bare one with settings, as older links were, to the sandbox; a bare one without, to
// none, so that merely opening the article leaves its address alone), and a reader's hand
// on a demo's controls or picture moves it there. Only the owner reads or writes it, so a
// demo that draws on by itself (a swaying sun) never overwrites another's link.
const DEMOS = ["#sandbox", "#raymarch"];
let owner =
  typeof location === "undefined"
    ? null
    : DEMOS.includes(location.hash)
      ? location.hash
      : !location.hash && location.search
        ? "#sandbox"
        : null;

/** The query of the address if it belongs to the demo at `anchor`, else an empty one. */
export function ownSearch(anchor) {
  return owner === anchor ? location.search : "";
}

/** The address follows the reader to this demo as soon as they use it. */
export function claimAddressOnUse(root, anchor) {
  for (const type of ["input", "change", "pointerdown", "wheel", "keydown"]) {
    root.addEventListener(type, () => (owner = anchor), { capture: true });
  }
}

/** The address of a demo's state: its settings as the query, the demo's own anchor as
 *  the fragment, so that a shared link opens at the demo and not at the page's top. A
 *  demo that does not own the address writes nothing. */
export function writeUrl({ scene, stage, values, defaults, camera, sun, anchor }) {
  if (owner !== anchor) return;
  const query = new URLSearchParams();
  query.set("scene", scene);
  if (stage !== "composite") query.set("stage", stage);
  for (const [name, value] of Object.entries(values)) {
    if (format(name, value) !== format(name, defaults[name])) query.set(name, format(name, value));
  }
  if (sun) query.set("sun", sun.map((x) => +x.toFixed(2)).join(","));
  if (camera) query.set("camera", camera.map((x) => +x.toFixed(3)).join(","));
  history.replaceState(null, "", `${location.pathname}?${query}${anchor}`);
}
