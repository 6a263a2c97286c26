// KaTeX writes each formula twice at build time: HTML that shows, and MathML, hidden, for
// assistive technology. The MathML is kept out of the page's first layouts (style.css
// hides every .katex-mathml without data-shown) and shown here, a batch per idle moment,
// once the demo the page opened at has drawn: laying out the article's 139 hidden MathML
// trees took about 220 ms of SwiftShader's first frame at #sandbox (Chromium lays out
// the partly parsed page several times while it parses it).
import { afterFirstFrame } from "./lazy_mount.js";

const BATCH = 48; // trees per idle moment: a few ms of layout each

const idle = (callback) =>
  "requestIdleCallback" in window ? requestIdleCallback(callback, { timeout: 100 }) : setTimeout(callback, 16);

export function showMathmlAfterFirstFrame(root = document) {
  afterFirstFrame().then(() => {
    const hidden = [...root.querySelectorAll(".katex-mathml:not([data-shown])")];
    const next = () => {
      for (const element of hidden.splice(0, BATCH)) element.dataset.shown = "";
      if (hidden.length) idle(next);
    };
    idle(next);
  });
}
