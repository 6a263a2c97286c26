// A WebGL2 view of the god-ray pipeline inside a page: it renders only on demand and
// only while on screen, caps the pixel ratio, follows its size, survives a lost context,
// (the still image where WebGL2 is missing is ui/fallback.js's).
import { FIRST_FRAME_EVENT } from "../ui/lazy_mount.js";
import { LinearSRGBColorSpace, WebGLRenderer } from "three";
import { Pipeline } from "../gl/pipeline.js";
import { ScenePasses, makeCamera } from "../gl/scene_passes.js";
import { explainShaderError } from "../gl/shader_library.js";

export const MAX_PIXEL_RATIO = 2;
export const reducedMotion = () => window.matchMedia("(prefers-reduced-motion: reduce)").matches;

export class DemoView {
  /** draw(view) renders one frame; it is called only when something changed. */
  /** `files()`: the shader files its pipeline and scene are built from (default the bundled ones). */
  constructor(container, { draw, label, files = () => undefined }) {
    this.files = files;
    this.container = container;
    this.drawFrame = draw;
    this.canvas = document.createElement("canvas");
    this.canvas.setAttribute("role", "img");
    this.canvas.setAttribute("aria-label", label);
    this.canvas.tabIndex = 0;
    container.prepend(this.canvas);
    this.visible = false;
    this.dirty = true;
    this.frames = 0;
    this.contextLost = false;
    this.drawScale = 1; // of the drawing buffer against the canvas's size on the page
    this.createRenderer();
    this.canvas.addEventListener("webglcontextlost", (event) => {
      event.preventDefault(); // lets the browser restore it
      this.contextLost = true;
      this.container.dataset.context = "lost";
    });
    this.canvas.addEventListener("webglcontextrestored", () => {
      // three.js starts its GL state afresh and re-creates every target, texture and
      // program on first use, so one redraw brings the demo back without a reload.
      this.contextLost = false;
      this.container.dataset.context = "restored";
      this.requestRender();
    });
    new ResizeObserver(() => this.requestRender()).observe(container);
    new IntersectionObserver((entries) => {
      this.visible = entries.some((e) => e.isIntersecting);
      if (this.visible) this.requestRender();
    }).observe(container);
  }

  createRenderer() {
    this.renderer = new WebGLRenderer({
      canvas: this.canvas,
      antialias: false,
      alpha: false,
      preserveDrawingBuffer: true,
    });
    this.renderer.outputColorSpace = LinearSRGBColorSpace; // the display pass encodes sRGB itself
    this.renderer.autoClear = false;
    this.renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
      for (const [stage, shader] of [
        ["vertex", vertexShader],
        ["fragment", fragmentShader],
      ]) {
        const log = gl.getShaderInfoLog(shader);
        if (!log) continue;
        console.error(
          `${stage} shader does not compile: ${explainShaderError(stage, log, gl.getShaderSource(shader))}`,
        );
      }
    };
    this.pipeline = new Pipeline(this.renderer, { files: this.files() });
  }

  setScene(json) {
    this.scenePasses?.dispose();
    this.scenePasses = new ScenePasses(json, { files: this.files() });
    this.camera = makeCamera(json, this.aspect());
    this.requestRender();
  }

  aspect() {
    const { clientWidth: w, clientHeight: h } = this.canvas;
    return w > 0 && h > 0 ? w / h : 16 / 9;
  }

  requestRender() {
    this.dirty = true;
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.frame();
    });
  }

  frame() {
    if (!this.dirty || !this.visible || this.contextLost) return;
    this.dirty = false;
    // drawScale < 1 while a demo's view moves (ui/motion_scale.js): fewer pixels, stretched.
    const ratio = Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO) * this.drawScale;
    const width = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.renderer.setPixelRatio(1);
      this.renderer.setSize(width, height, false);
    }
    this.pipeline.resize(width, height);
    if (this.camera) {
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
      this.camera.updateMatrixWorld();
    }
    this.drawFrame(this, width, height);
    this.frames += 1;
    this.container.dataset.frames = String(this.frames);
    if (this.frames === 1) {
      this.container.dataset.firstFrameMs = performance.now().toFixed(0);
      this.container.dispatchEvent(new Event(FIRST_FRAME_EVENT, { bubbles: true })); // ui/lazy_mount.js waits for it
    }
  }
}
