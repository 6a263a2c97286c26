// The site is built from site/ and reads the shared shader files and scenes from the
// repository root, so they are never copied. Equations in the HTML ($$...$$ for display,
// \( ... \) inline) are typeset here, at build time, by KaTeX: no math JavaScript ships.
import { defineConfig } from "vite";
import { readFileSync } from "node:fs";
import { basename } from "node:path";
import { fileURLToPath } from "node:url";
import katex from "katex";
import { shapeProblem } from "./src/core/manifest_shape.js";

const root = fileURLToPath(new URL(".", import.meta.url));
const repo = fileURLToPath(new URL("..", import.meta.url));

function decodeEntities(tex) {
  return tex.replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&");
}

function katexAtBuildTime() {
  return {
    name: "katex-at-build-time",
    transformIndexHtml(html) {
      const render = (tex, displayMode) =>
        katex.renderToString(decodeEntities(tex.trim()), { displayMode, throwOnError: true, strict: "error" });
      return html
        .replace(/\$\$([\s\S]+?)\$\$/g, (_, tex) => render(tex, true))
        .replace(/\\\(([\s\S]+?)\\\)/g, (_, tex) => render(tex, false));
    },
  };
}

// One navigation bar, written once in site/nav.html: each page has <!-- site-nav --> where
// it goes, and its own link is marked as the current page. The pass lab (passes.html)
// is the browser tests' page and stays out of it.
const PAGES = ["index", "games", "shader_sandbox"];

function siteNav() {
  return {
    name: "site-nav",
    transformIndexHtml(html, context) {
      const page = basename(context.filename, ".html");
      if (!PAGES.includes(page)) return html; // the pass lab, a test page, is not the reader's
      const nav = readFileSync(`${root}/nav.html`, "utf8").replace(
        `data-page="${page}"`,
        `data-page="${page}" aria-current="page"`,
      );
      if (!html.includes("<!-- site-nav -->")) throw new Error(`${page}.html has no <!-- site-nav --> placeholder`);
      return html.replace("<!-- site-nav -->", nav.trim());
    },
  };
}

// The article's benchmark figures: where the text writes {{bench.NAME}}, the build puts
// results.json's figures[NAME], and where it writes {{orbit.NAME}}, orbit.json's (the
// moving-camera study, `bench-orbit --out benchmark/orbit.json`); py_reference/bench
// derives each figure from its run (figures.py, orbit_study.py), so no sentence quotes a
// number that the committed results do not hold. A name the results lack fails the build.
const FIGURE_SOURCES = {
  bench: { file: "results.json", remake: "py_reference/bench/figures.py; `bench --rewrite --out benchmark`" },
  orbit: { file: "orbit.json", remake: "py_reference/bench/orbit_study.py; `bench-orbit --out benchmark/orbit.json`" },
};

function escapeHtml(text) {
  return text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

function benchmarkFiguresInText() {
  return {
    name: "benchmark-figures-in-text",
    transformIndexHtml(html, context) {
      const loaded = {};
      return html.replace(/\{\{(bench|orbit)\.([a-z0-9_]+)\}\}/g, (_, source, name) => {
        const { file, remake } = FIGURE_SOURCES[source];
        loaded[source] ??= JSON.parse(readFileSync(`${repo}/benchmark/${file}`, "utf8")).figures ?? {};
        if (!(name in loaded[source])) {
          throw new Error(
            `${basename(context.filename)} quotes {{${source}.${name}}}, which benchmark/${file}'s ` +
              `figures do not hold (${remake})`,
          );
        }
        return escapeHtml(String(loaded[source][name]));
      });
    },
  };
}

// The performance figure reads benchmark/results.json; the page ships only the fields it
// draws (site/src/demos/benchmark_figure.js), times and errors to four significant
// digits: a third of the file's weight.
const FIGURE_FIELDS = [
  "family",
  "scene",
  "width",
  "height",
  "method",
  "setting",
  "time_ratio",
  "time_ratio_low",
  "time_ratio_high",
  "time_ms_median",
  "flip",
  "flip_p99",
  "rmse",
  "looks_converged",
  "frames",
];

function benchmarkForTheFigure() {
  const round = (v) => (typeof v === "number" && !Number.isInteger(v) ? Number(v.toPrecision(4)) : v);
  return {
    name: "benchmark-for-the-figure",
    enforce: "pre",
    transform(code, id) {
      if (!id.endsWith("/benchmark/results.json")) return null;
      const results = JSON.parse(code);
      const records = results.records.map((r) => Object.fromEntries(FIGURE_FIELDS.map((f) => [f, round(r[f])])));
      const { generated, machine, repeats, pairs, calibration, targets, looks_converged } = results;
      const shipped = { generated, machine, repeats, pairs, calibration, targets, looks_converged, records };
      return { code: JSON.stringify(shipped), map: null };
    },
  };
}

// The bundled manifest's shape, checked here once against shaders/manifest.schema.json
// (the Python loader's message on failure), so that the pages load it unchecked and ship
// no schema compiler (src/bundled_manifest.js). In the dev server too: each reload of
// the manifest passes through here.
function manifestShapeAtBuildTime() {
  return {
    name: "manifest-shape-at-build-time",
    enforce: "pre",
    transform(code, id) {
      if (!id.endsWith("/shaders/manifest.json")) return null;
      const schema = JSON.parse(readFileSync(`${repo}/shaders/manifest.schema.json`, "utf8"));
      const problem = shapeProblem(JSON.parse(code), schema);
      if (problem) this.error(`shaders/manifest.json: ${problem}`);
      return null;
    },
  };
}

export default defineConfig({
  root,
  base: "./",
  plugins: [
    siteNav(),
    benchmarkFiguresInText(),
    katexAtBuildTime(),
    manifestShapeAtBuildTime(),
    benchmarkForTheFigure(),
  ],
  build: {
    outDir: `${repo}/dist`,
    emptyOutDir: true,
    rollupOptions: {
      input: { ...Object.fromEntries(PAGES.map((p) => [p, `${root}/${p}.html`])), passes: `${root}/passes.html` },
    },
  },
  server: { fs: { allow: [repo] } },
});
