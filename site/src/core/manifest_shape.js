// The manifest's shape, checked against shaders/manifest.schema.json (Ajv), apart from
// core/manifest.js so that a page reading the bundled manifest does not ship or run
// Ajv: compiling the schema took about 250 ms of the article's main thread on
// SwiftShader before its first demo could draw. The bundled manifest is checked when the
// site is built (vite.config.mjs); what is checked here at run time is a reader's edit
// (the Shader Sandbox's download) and, in Node, the tools' manifest.
import Ajv2020 from "ajv/dist/2020.js";
import { loadManifest } from "./manifest.js";

const validators = new WeakMap(); // schema object -> its compiled check, compiled once

/** The manifest's first shape problem against its schema, as the Python loader writes
 * one ("manifest: passes/scene/kind: ..."), or null. */
export function shapeProblem(raw, schema) {
  if (!validators.has(schema)) validators.set(schema, new Ajv2020({ allErrors: false, strict: false }).compile(schema));
  const validate = validators.get(schema);
  if (validate(raw)) return null;
  const [error] = validate.errors;
  const where = error.instancePath.replace(/^\//, "") || "(top)";
  return `manifest: ${where}: ${error.message}`;
}

/** loadManifest's manifest, its shape checked first (an Error with shapeProblem's message
 * otherwise). */
export function checkedManifest(raw, schema) {
  const problem = shapeProblem(raw, schema);
  if (problem) throw new Error(problem);
  return loadManifest(raw);
}
