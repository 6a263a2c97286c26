// The site is built from site/ and reads the shared shader files and scenes from the
// repository root, so they are never copied. Equations in the HTML ($$...$$ for display,
// \( ... \) inline) are typeset here, at build time, by KaTeX: no math JavaScript ships.
import { defineConfig } from "vite";
import { fileURLToPath } from "node:url";
import katex from "katex";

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

export default defineConfig({
  root,
  base: "./",
  plugins: [katexAtBuildTime()],
  build: {
    outDir: `${repo}/dist`,
    emptyOutDir: true,
    rollupOptions: { input: { main: `${root}/index.html`, passes: `${root}/passes.html` } },
  },
  server: { fs: { allow: [repo] } },
});
