// The Shader Sandbox page: a pass's GLSL (its entry shaders and every lib/ file they
// include) in a code editor, beside a live preview that runs the same pipeline as the
// article's sandbox. Edits recompile as the reader types; one that does not compile is
// reported at its own file and line and the last program that compiled keeps drawing.
// A difference view compares the edited output with the unedited one.
import "../style.css";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { EditorView, basicSetup } from "codemirror";
import { EditorState } from "@codemirror/state";
import { cpp } from "@codemirror/lang-cpp";
import { setDiagnostics } from "@codemirror/lint";
import { zipSync, strToU8 } from "fflate";
import { DemoView } from "../demos/demo_view.js";
import { sceneNames, scenes } from "../demos/scenes.js";
import { Pipeline } from "../gl/pipeline.js";
import { ScenePasses } from "../gl/scene_passes.js";
import { extraUniforms, manifest, shaderFiles, useShaderFiles } from "../gl/shader_library.js";
import { flatten } from "../core/glsl_include.js";
import { glslDefines, optionDefines, shapeProblem } from "../core/manifest.js";
import schema from "../../../shaders/manifest.schema.json";
import { defaults, params } from "../gl/params.js";
import { stages } from "../core/pass_graph.js";
import { paramControl, rangeControl } from "../ui/controls.js";
import { limitCamera } from "../ui/camera_limits.js";
import { wheelZoom } from "../ui/wheel_zoom.js";
import { checkProgram } from "./check_program.js";
import { Edits, MAX_FILE } from "./edits.js";
import { allShaderFiles } from "./shader_folder.js";

const DEBOUNCE_MS = 400;
// `uniform float NAME; // slider MIN MAX [DEFAULT]` in an edited file gives NAME a slider.
const SLIDER_COMMENT = /^\s*uniform\s+float\s+(\w+)\s*;\s*\/\/\s*slider\s+(-?[\d.]+)\s+(-?[\d.]+)(?:\s+(-?[\d.]+))?/;
/** Why the harness would refuse this manifest text (not JSON, or not of the schema's shape), or null. */
function manifestProblem(text) {
  try {
    return shapeProblem(JSON.parse(text), schema);
  } catch (error) {
    return `manifest.json is not JSON (${error.message})`;
  }
}

const IMAGE_STAGES = stages(manifest).filter((s) => !["depth", "sun_shadow", "spot_shadow"].includes(s));
const FOG_PASSES = new Set(["volumetric", "volumetric_upsample", "temporal"]);

/** The files a pass's programs read, entry files first, in include order. */
export function passFiles(files, passName) {
  const seen = [];
  for (const program of Object.values(manifest.passes[passName].programs)) {
    for (const entry of [program.fragment, program.vertex]) {
      if (!seen.includes(entry)) seen.push(entry);
      try {
        for (const [file] of flatten(files, entry).lineMap) if (!seen.includes(file)) seen.push(file);
      } catch {
        // a broken include: the files found so far; the check reports the problem
      }
    }
  }
  return seen;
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
  else if (edits.viewingLink) sayViewingLink();

  // A shared link is shown over the reader's own edits, which stay saved; one click takes either.
  function sayViewingLink() {
    const own = edits.ownCount();
    const keep = Object.assign(document.createElement("button"), {
      type: "button",
      className: "keep-link",
      textContent: own ? "Keep the link's edits (they replace my own)" : "Keep the link's edits",
    });
    const back = Object.assign(document.createElement("button"), {
      type: "button",
      className: "back-to-own",
      textContent: own ? "Back to my own edits" : "Back to the unedited shaders",
    });
    keep.addEventListener("click", () => {
      edits.keepLink();
      say("The link's edits are now your own, saved in this browser.");
    });
    back.addEventListener("click", () => {
      const problem = edits.backToOwn();
      history.replaceState(null, "", location.pathname);
      goodFiles = edits.files();
      openFile(passFiles(edits.files(), passName)[0]);
      check();
      say(problem ?? (own ? "Back to your own edits." : "Back to the unedited shaders."));
    });
    say(
      `You are looking at the edits of a shared link (${edits.count} file${edits.count === 1 ? "" : "s"}). ` +
        (own ? `Your own saved edits (${own} file${own === 1 ? "" : "s"}) are kept: ` : "") +
        "nothing is saved in this browser while you look, and what you change here stays in this page. ",
      keep,
      " ",
      back,
    );
  }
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
    draw: (v, width, height) => {
      const gl = v.renderer.getContext();
      const shown = previewValues();
      unedited ??= new Pipeline(v.renderer);
      unedited.resize(width, height);
      uneditedScene ??= new ScenePasses(scenes[sceneName]);
      uneditedScene.sun.direction.copy(v.scenePasses.sun.direction);
      useShaderFiles(null);
      unedited.compute(uneditedScene, v.camera, shown, stage);
      unedited.display(stage, shown, [0, 0, width, height]);
      const before = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, before);
      useShaderFiles(goodFiles);
      const ran = v.pipeline.compute(v.scenePasses, v.camera, shown, stage);
      v.pipeline.display(stage, shown, [0, 0, width, height]);
      const after = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, after);
      useShaderFiles(null);
      showDifference(before, after, width, height);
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

  function showDifference(before, after, width, height) {
    const context = diffCanvas.getContext("2d");
    diffCanvas.width = width;
    diffCanvas.height = height;
    const image = context.createImageData(width, height);
    let largest = 0;
    for (let y = 0; y < height; y += 1) {
      for (let x = 0; x < width; x += 1) {
        const from = ((height - 1 - y) * width + x) * 4; // GL rows are bottom-up
        const to = (y * width + x) * 4;
        let d = 0;
        for (let c = 0; c < 3; c += 1) d = Math.max(d, Math.abs(after[from + c] - before[from + c]));
        largest = Math.max(largest, d);
        const shown = Math.min(255, d * 8); // eight times brighter, so small changes show
        image.data.set([shown, shown, shown, 255], to);
      }
    }
    context.putImageData(image, 0, 0);
    diffValue.textContent = `${largest} of 255`;
    root.dataset.difference = String(largest);
  }

  function rebuildEdited() {
    const view = demo;
    view.pipeline.dispose();
    view.pipeline = new Pipeline(view.renderer);
    view.scenePasses.dispose();
    const direction = view.scenePasses.sun.direction.clone();
    view.scenePasses = new ScenePasses(scenes[sceneName]);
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
  const darkTheme = EditorView.theme(
    {
      "&": { backgroundColor: "#0b0e13", color: "#d9dee5", height: "32rem" },
      ".cm-content": { caretColor: "#ffc870" },
      ".cm-gutters": { backgroundColor: "#171c24", color: "#98a2ae", border: "none" },
      ".cm-activeLine": { backgroundColor: "#171c2480" },
      ".cm-scroller": { fontFamily: "ui-monospace, 'DejaVu Sans Mono', monospace", fontSize: "0.85rem" },
    },
    { dark: true },
  );
  let checkTimer = 0;
  const editor = new EditorView({ parent: $(".editor") });
  const stateFor = (f) =>
    EditorState.create({
      doc: edits.text(f),
      extensions: [
        basicSetup,
        cpp(),
        darkTheme,
        EditorState.changeFilter.of((tr) => {
          // A file past the editor's bound is refused before it is checked or compiled.
          if (tr.newDoc.length <= MAX_FILE) return true;
          say(
            `That change would make ${file} ${tr.newDoc.length} characters long, more than the ${MAX_FILE} the editor ` +
              "takes for one file; it was not made.",
          );
          return false;
        }),
        EditorView.updateListener.of((update) => {
          if (!update.docChanged) return;
          edits.set(file, update.state.doc.toString());
          tabs();
          clearTimeout(checkTimer);
          checkTimer = setTimeout(check, DEBOUNCE_MS);
        }),
      ],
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
    const gl = demo.renderer.getContext();
    const files = edits.files();
    const shown = previewValues();
    const found = [];
    for (const [name, pass] of Object.entries(manifest.passes)) {
      const defines = { ...glslDefines(manifest), ...optionDefines(manifest, name, shown) };
      for (const program of Object.values(pass.programs)) {
        for (const p of checkProgram(gl, files, program, defines, params)) {
          if (!found.some((q) => q.file === p.file && q.line === p.line && q.message === p.message)) found.push(p);
        }
      }
    }
    problems = found;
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
    problemsList.replaceChildren(
      ...problems.map((p) => {
        const item = document.createElement("li");
        const link = Object.assign(document.createElement("a"), { href: "#", textContent: `${p.file}:${p.line}` });
        link.addEventListener("click", (event) => {
          event.preventDefault();
          openFile(p.file);
          const line = editor.state.doc.line(Math.min(p.line, editor.state.doc.lines));
          editor.dispatch({ selection: { anchor: line.from }, scrollIntoView: true });
          editor.focus();
        });
        item.append(link, `: ${p.message}`);
        return item;
      }),
    );
    $(".problems-title").hidden = !problems.length;
    const doc = editor.state.doc;
    const here = problems
      .filter((p) => p.file === file)
      .map((p) => {
        const line = doc.line(Math.min(Math.max(p.line, 1), doc.lines));
        return { from: line.from, to: line.to, severity: "error", message: p.message };
      });
    editor.dispatch(setDiagnostics(editor.state, here));
  }

  // -- controls: pass, scene, stage, the pass's parameters, the edit's own sliders
  // The picker names the passes; what the chosen one does is said in full beneath it.
  const passPicker = $("#pass-picker");
  const passMeaning = $(".pass-meaning");
  for (const name of Object.keys(manifest.passes)) passPicker.add(new Option(name, name));
  passPicker.value = passName;
  passMeaning.textContent = manifest.passes[passName].meaning ?? "";
  passPicker.addEventListener("change", () => {
    passName = passPicker.value;
    passMeaning.textContent = manifest.passes[passName].meaning ?? "";
    openFile(passFiles(edits.files(), passName)[0]);
    sliders();
    demo.requestRender();
  });
  const scenePicker = $("#scene-picker");
  for (const name of sceneNames) scenePicker.add(new Option(scenes[name].name, name));
  scenePicker.value = sceneName;
  scenePicker.addEventListener("change", () => loadScene(scenePicker.value));
  const stagePicker = $("#stage-picker");
  for (const s of IMAGE_STAGES) stagePicker.add(new Option(s, s));
  stagePicker.value = stage;
  stagePicker.addEventListener("change", () => {
    stage = stagePicker.value;
    demo.requestRender();
  });

  function sliders() {
    const box = $(".pass-controls");
    const rows = [];
    for (const name of Object.keys(manifest.passes[passName].params)) {
      const p = params[name];
      if (p.from_scene || !["float", "int", "enum"].includes(p.type)) continue;
      rows.push(
        paramControl(name, values[name], (n, v) => {
          values[n] = v;
          if (params[n].type === "enum")
            check(); // another option is another program: check it first
          else demo.requestRender();
        }).element,
      );
    }
    for (const f of passFiles(goodFiles, passName)) {
      for (const line of (goodFiles[f] ?? "").split("\n")) {
        const match = SLIDER_COMMENT.exec(line);
        if (!match) continue;
        const [, name, low, high, start] = match;
        extraUniforms[name] ??= { value: Number(start ?? low) };
        rows.push(
          rangeControl(
            {
              name: `edit-${name}`,
              label: `${name} (your uniform)`,
              min: low,
              max: high,
              step: (Number(high) - Number(low)) / 100,
              value: extraUniforms[name].value,
              unit: "",
              meaning: `from the comment on its declaration in ${f}`,
            },
            (v) => {
              extraUniforms[name].value = v;
              demo.requestRender();
            },
          ).element,
        );
      }
    }
    box.replaceChildren(...rows);
  }

  function loadScene(name) {
    sceneName = name;
    demo.setScene(scenes[name]);
    uneditedScene?.dispose();
    uneditedScene = null;
    controls?.dispose();
    controls = new OrbitControls(demo.camera, demo.canvas);
    controls.target.fromArray(scenes[name].camera.target);
    controls.enableDamping = false;
    controls.update();
    limitCamera(controls, demo.camera, demo.scenePasses);
    wheel.refresh();
    controls.addEventListener("change", () => demo.requestRender());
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
    const folder = allShaderFiles();
    for (const [f, text] of Object.entries(edits.changed)) folder[f] = text;
    // The harness loads the folder as it is (--shaders DIR): a manifest it would refuse is
    // not offered, and the reason is shown where the share link goes.
    const problem = manifestProblem(folder["manifest.json"]);
    if (problem) {
      $(".share-result").textContent = `No download: ${problem}.`;
      return;
    }
    const zip = zipSync(Object.fromEntries(Object.entries(folder).map(([f, text]) => [`shaders/${f}`, strToU8(text)])));
    const url = URL.createObjectURL(new Blob([zip], { type: "application/zip" }));
    const a = Object.assign(document.createElement("a"), { href: url, download: "shaders.zip" });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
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
