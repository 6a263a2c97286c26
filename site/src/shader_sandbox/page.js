// The Shader Sandbox page: a pass's GLSL (its entry shaders and every lib/ file they
// include) in a code editor, beside a live preview that runs the same pipeline as the
// article's sandbox. Edits recompile as the reader types; one that does not compile is
// reported at its own file and line and the last program that compiled keeps drawing.
// A difference view compares the edited output with the unedited one.
import "../style.css";
import { EditorView } from "codemirror";
import { DemoView } from "../demos/demo_view.js";
import { sceneNames, scenes } from "../demos/scenes.js";
import { Pipeline } from "../gl/pipeline.js";
import { ScenePasses } from "../gl/scene_passes.js";
import { manifest, shaderFiles } from "../gl/shader_library.js";
import { defaults, params } from "../gl/params.js";
import { stages } from "../core/pass_graph.js";
import { orbitControls } from "../ui/orbit_controls.js";
import { wheelZoom } from "../ui/wheel_zoom.js";
import { checkEveryProgram } from "./check_program.js";
import { showDifference } from "./difference.js";
import { downloadFolder } from "./download.js";
import { editSliders, passSliders } from "./edit_sliders.js";
import { passFiles } from "./pass_files.js";
import { editorState } from "./editor_state.js";
import { sayViewingLink } from "./link_notice.js";
import { showProblemsIn } from "./problems_view.js";
import { Edits, MAX_FILE } from "./edits.js";

const DEBOUNCE_MS = 400;
const IMAGE_STAGES = stages(manifest).filter((s) => !["depth", "sun_shadow", "spot_shadow"].includes(s));
const FOG_PASSES = new Set(["volumetric", "volumetric_upsample", "temporal"]);

/** A <select> of `names` (shown by `label`), `chosen` selected, `changed(name)` on a change. */
function picker(select, names, chosen, changed, label = (name) => name) {
  for (const name of names) select.add(new Option(label(name), name));
  select.value = chosen;
  select.addEventListener("change", () => changed(select.value));
}

export function mountShaderSandbox(root) {
  const $ = (selector) => root.querySelector(selector);
  const notice = $(".notice");
  const problemsList = $(".problems");
  const status = $(".status");
  const edits = new Edits(shaderFiles);
  const fromLink = new URLSearchParams(location.hash.slice(1)).get("edits");
  // A link pasted over this page's own address changes only its fragment: open it anew.
  window.addEventListener("hashchange", () => {
    if (new URLSearchParams(location.hash.slice(1)).has("edits")) location.reload();
  });
  const said = fromLink ? edits.fromLink(fromLink) : edits.load();
  const say = (text, ...buttons) => {
    notice.hidden = false;
    notice.replaceChildren(text, ...buttons);
  };
  if (said) say(said);
  else if (edits.viewingLink)
    sayViewingLink(edits, say, () => {
      goodFiles = edits.files();
      openFile(passFiles(edits.files(), passName)[0]);
      check();
    });

  let goodFiles = edits.files(); // the last set that compiled: what the preview draws
  let drawnFiles = null; // the last set that drew a frame
  let problems = [];
  let passName = "radial_blur";
  let file = null;
  let stage = "composite";
  let sceneName = "window_wall";
  const values = Object.assign({}, ...Object.keys(manifest.passes).map(defaults));
  const previewValues = () => ({ ...values, method: FOG_PASSES.has(passName) ? "both" : values.method });

  // -- the preview: the edited pipeline drawn, the unedited one read for the difference
  let unedited = null;
  let uneditedScene = null;
  let controls = null;
  const diffCanvas = $(".difference canvas");
  const diffValue = $(".difference output");
  const demo = new DemoView($(".demo-view"), {
    label: "Preview of the edited shaders",
    files: () => goodFiles,
    draw: (v, width, height) => {
      const gl = v.renderer.getContext();
      const shown = previewValues();
      unedited ??= new Pipeline(v.renderer);
      unedited.resize(width, height);
      uneditedScene ??= new ScenePasses(scenes[sceneName]);
      uneditedScene.sun.direction.copy(v.scenePasses.sun.direction);
      unedited.compute(uneditedScene, v.camera, shown, stage);
      unedited.display(stage, shown, [0, 0, width, height]);
      const before = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, before);
      const ran = v.pipeline.compute(v.scenePasses, v.camera, shown, stage);
      v.pipeline.display(stage, shown, [0, 0, width, height]);
      const after = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, after);
      root.dataset.difference = String(showDifference(diffCanvas, diffValue, before, after, width, height));
      const drawing = goodFiles;
      // A set that survives two animation frames without losing the context has drawn.
      requestAnimationFrame(() =>
        requestAnimationFrame(() => {
          if (!v.contextLost && goodFiles === drawing) {
            drawnFiles = drawing;
            root.dataset.drawn = String(Object.keys(drawing).filter((f) => drawing[f] !== shaderFiles[f]).length);
          }
        }),
      );
      status.textContent =
        `Showing the ${stage} of the ${scenes[sceneName].name} scene with ${edits.count} edited ` +
        `file${edits.count === 1 ? "" : "s"}${problems.length ? " (the last version that compiled)" : ""}; passes run: ${ran.join(", ")}.`;
      v.canvas.setAttribute("aria-label", status.textContent);
    },
  });

  function rebuildEdited() {
    const view = demo;
    view.pipeline.dispose();
    view.pipeline = new Pipeline(view.renderer, { files: goodFiles });
    view.scenePasses.dispose();
    const direction = view.scenePasses.sun.direction.clone();
    view.scenePasses = new ScenePasses(scenes[sceneName], { files: goodFiles });
    view.scenePasses.sun.direction.copy(direction);
    view.requestRender();
  }

  demo.canvas.addEventListener("webglcontextlost", () => {
    if (drawnFiles && goodFiles !== drawnFiles) {
      goodFiles = drawnFiles;
      say(
        "The GPU stopped while drawing your latest edit (an endless loop, or too much work for one frame), " +
          "so the page restarted it and went back to the last version that drew a frame.",
      );
    }
  });
  demo.canvas.addEventListener("webglcontextrestored", () => {
    unedited = null;
    uneditedScene = null;
    rebuildEdited();
  });

  // -- the editor
  let checkTimer = 0;
  const editor = new EditorView({ parent: $(".editor") });
  const stateFor = (f) =>
    editorState(edits.text(f), {
      refuse: (length) =>
        say(
          `That change would make ${file} ${length} characters long, more than the ${MAX_FILE} the editor ` +
            "takes for one file; it was not made.",
        ),
      changed: (text) => {
        edits.set(file, text);
        tabs();
        clearTimeout(checkTimer);
        checkTimer = setTimeout(check, DEBOUNCE_MS);
      },
    });

  function openFile(f) {
    file = f;
    editor.setState(stateFor(f));
    tabs();
    showProblems();
  }

  function tabs() {
    const bar = $(".tabs");
    const list = passFiles(edits.files(), passName);
    bar.replaceChildren(
      ...list.map((f) => {
        const tab = Object.assign(document.createElement("button"), {
          type: "button",
          textContent: f + (f in edits.changed ? " *" : ""),
        });
        tab.setAttribute("role", "tab");
        tab.setAttribute("aria-selected", String(f === file));
        tab.dataset.file = f;
        tab.addEventListener("click", () => openFile(f));
        return tab;
      }),
    );
  }

  /** Every program the preview may run, checked with the browser's compiler. */
  function check() {
    const files = edits.files();
    problems = checkEveryProgram(demo.renderer.getContext(), files, previewValues());
    root.dataset.problems = String(problems.length);
    showProblems();
    if (!problems.length) {
      goodFiles = files;
      sliders();
      rebuildEdited();
    } else {
      demo.requestRender(); // the status says the preview is the last version that compiled
    }
  }

  function showProblems() {
    showProblemsIn(problemsList, $(".problems-title"), problems, editor, file, (p) => {
      openFile(p.file);
      const line = editor.state.doc.line(Math.min(p.line, editor.state.doc.lines));
      editor.dispatch({ selection: { anchor: line.from }, scrollIntoView: true });
      editor.focus();
    });
  }

  // -- controls: pass, scene, stage, the pass's parameters, the edit's own sliders
  // The picker names the passes; what the chosen one does is said in full beneath it.
  const meaning = $(".pass-meaning");
  meaning.textContent = manifest.passes[passName].meaning ?? "";
  picker($("#pass-picker"), Object.keys(manifest.passes), passName, (name) => {
    passName = name;
    meaning.textContent = manifest.passes[passName].meaning ?? "";
    openFile(passFiles(edits.files(), passName)[0]);
    sliders();
    demo.requestRender();
  });
  picker($("#scene-picker"), sceneNames, sceneName, loadScene, (name) => scenes[name].name);
  picker($("#stage-picker"), IMAGE_STAGES, stage, (name) => {
    stage = name;
    demo.requestRender();
  });

  function sliders() {
    const box = $(".pass-controls");
    const rows = passSliders(passName, values, (n) => {
      if (params[n].type === "enum")
        check(); // another option is another program: check it first
      else demo.requestRender();
    });
    rows.push(...editSliders(goodFiles, passFiles(goodFiles, passName), () => demo.requestRender()));
    box.replaceChildren(...rows);
  }

  function loadScene(name) {
    sceneName = name;
    demo.setScene(scenes[name]);
    uneditedScene?.dispose();
    uneditedScene = null;
    controls?.dispose();
    controls = orbitControls(demo, scenes[name], () => demo.requestRender());
    wheel.refresh();
  }
  const wheel = wheelZoom($(".demo-view"), demo.canvas, () => controls);

  // -- reset, share, download
  $("button.reset-file").addEventListener("click", () => {
    edits.reset(file);
    openFile(file);
    check();
  });
  $("button.reset-all").addEventListener("click", () => {
    edits.reset();
    openFile(passFiles(edits.files(), passName)[0]);
    check();
  });
  $("button.share").addEventListener("click", async () => {
    const out = $(".share-result");
    try {
      const link = `${location.origin}${location.pathname}#edits=${edits.link()}`;
      history.replaceState(null, "", link);
      out.textContent = `Link to these edits (also in the address bar): ${link.length} characters.`;
      await navigator.clipboard?.writeText(link).catch(() => {});
    } catch (error) {
      out.textContent = `No link: ${error.message}.`;
    }
  });
  $("button.download").addEventListener("click", () => {
    const problem = downloadFolder(edits.changed);
    if (problem) $(".share-result").textContent = `No download: ${problem}.`;
  });

  // A hook for the browser tests: the same edit a reader types, through the editor.
  window.shaderSandbox = {
    edit(f, text) {
      if (f !== file) openFile(f);
      editor.dispatch({ changes: { from: 0, to: editor.state.doc.length, insert: text } });
    },
    checkNow: () => {
      clearTimeout(checkTimer);
      check();
    },
    text: (f) => edits.text(f),
  };

  openFile(passFiles(edits.files(), passName)[0]);
  loadScene(sceneName);
  sliders();
  if (edits.count) check();
}
