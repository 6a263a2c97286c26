// The scene files of scenes/, bundled at build time.
const files = import.meta.glob("../../../scenes/*.json", { import: "default", eager: true });
export const scenes = Object.fromEntries(
  Object.entries(files).map(([path, json]) => [
    path
      .split("/")
      .pop()
      .replace(/\.json$/, ""),
    json,
  ]),
);
export const sceneNames = Object.keys(scenes).sort();
