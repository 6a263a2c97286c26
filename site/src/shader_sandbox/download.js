// The Shader Sandbox's download: every file of shaders/ with the reader's edits, as a zip
// the harness takes as it is (`--shaders DIR`). A manifest it would refuse is not offered.
import { zipSync, strToU8 } from "fflate";
import { shapeProblem } from "../core/manifest_shape.js";
import schema from "../../../shaders/manifest.schema.json";
import { allShaderFiles } from "./shader_folder.js";

/** Why the harness would refuse this manifest text (not JSON, or not of the schema's shape), or null. */
export function manifestProblem(text) {
  try {
    return shapeProblem(JSON.parse(text), schema);
  } catch (error) {
    return `manifest.json is not JSON (${error.message})`;
  }
}

/** Offers shaders.zip with the `changed` files in place of the bundled ones; returns why
 * not (and offers nothing) when its manifest would be refused, else null. */
export function downloadFolder(changed) {
  const folder = { ...allShaderFiles(), ...changed };
  const problem = manifestProblem(folder["manifest.json"]);
  if (problem) return problem;
  const zip = zipSync(Object.fromEntries(Object.entries(folder).map(([f, text]) => [`shaders/${f}`, strToU8(text)])));
  const url = URL.createObjectURL(new Blob([zip], { type: "application/zip" }));
  const a = Object.assign(document.createElement("a"), { href: url, download: "shaders.zip" });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
  return null;
}
