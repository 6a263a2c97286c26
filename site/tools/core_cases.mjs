// Runs the site's core (src/core/: parameter checks, option #defines, the planner) on
// cases read as JSON from stdin and prints each result, or its error's message, as JSON;
// tests/test_site_core.py holds them to py_reference/manifest.py, params.py and pass_graph.py, and the frames
// to frames.py (tests/test_frames_parity.py).
// A case: {call: "check", name, value} | {call: "parse", name, text} |
// {call: "optionDefines", pass, values} | {call: "chooseByRays", values, screen} |
// {call: "plan", stage, values, light: {uv, w}, screen} |
// {call: "frames", stage, screen, frames: [{values, light, view, sameShot}]}: a sequence's records
// (screen: [width, height], for the options it chooses: resolution auto).
import { readFileSync } from "node:fs";
import { defaults, optionDefines, param } from "../src/core/manifest.js";
import { checkedManifest } from "../src/core/manifest_shape.js";
import { check, parse } from "../src/core/params.js";
import { chooseByRays, plan } from "../src/core/pass_graph.js";
import { frameRecord } from "../src/core/frames.js";

const read = (file) => JSON.parse(readFileSync(new URL(`../../shaders/${file}`, import.meta.url), "utf8"));
const manifest = checkedManifest(read("manifest.json"), read("manifest.schema.json"));
const every = Object.assign({}, ...Object.keys(manifest.passes).map((name) => defaults(manifest, name)));

const calls = {
  check: ({ name, value }) => check(param(manifest, name), value),
  parse: ({ name, text }) => parse(param(manifest, name), text),
  optionDefines: ({ pass, values }) => optionDefines(manifest, pass, values),
  chooseByRays: ({ values, screen }) => chooseByRays(manifest, { ...every, ...values }, screen),
  plan: ({ stage, values, light, screen }) => {
    const all = chooseByRays(manifest, { ...every, ...values }, screen);
    const { order, constants } = plan(manifest, stage, all, { light: () => light });
    return { order, constants };
  },
  frames: ({ stage, screen, frames }) => {
    let previous = null;
    return frames.map(({ values, light, view, sameShot }, frame) => {
      const all = chooseByRays(manifest, { ...every, ...values, frame }, screen);
      previous = frameRecord(
        manifest,
        stage,
        all,
        plan(manifest, stage, all, { light: () => light }),
        view,
        previous,
        frame,
        sameShot,
      );
      return previous;
    });
  },
};

const cases = JSON.parse(readFileSync(0, "utf8"));
const out = cases.map((c) => {
  try {
    return { value: calls[c.call](c) };
  } catch (error) {
    return { error: error.message };
  }
});
process.stdout.write(JSON.stringify(out));
