// The manifest the site is built with, loaded once (core/manifest.js loadManifest: its
// shape checked against shaders/manifest.schema.json, its prose out of its maps). Every
// page module reads this one object; it pulls in neither three.js nor the shaders, so the
// article's 2D figures can read the parameters too.
import raw from "../../shaders/manifest.json";
import schema from "../../shaders/manifest.schema.json";
import { loadManifest } from "./core/manifest.js";

export const manifest = loadManifest(raw, schema);
