// The manifest the site is built with, loaded once (core/manifest.js loadManifest: its
// prose out of its maps). Its shape was checked against shaders/manifest.schema.json when
// the site was built (vite.config.mjs), so no reader's browser compiles the schema again.
// Every page module reads this one object; it pulls in neither three.js nor the shaders,
// so the article's 2D figures can read the parameters too.
import raw from "../../shaders/manifest.json";
import { loadManifest } from "./core/manifest.js";

export const manifest = loadManifest(raw);
