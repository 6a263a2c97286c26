// The site is built from site/ and reads the shared shader files and scenes from the
// repository root, so they are never copied.
import { defineConfig } from "vite";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL(".", import.meta.url));
const repo = fileURLToPath(new URL("..", import.meta.url));

export default defineConfig({
  root,
  base: "./",
  build: { outDir: `${repo}/dist`, emptyOutDir: true },
  server: { fs: { allow: [repo] } },
});
