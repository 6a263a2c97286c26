// A reader's edits of the shader files: the edited text of each changed file, over the
// bundled ones. They survive a reload (local storage) and travel in a link (deflated and
// base64url-encoded in the address's #edits=), tagged with a fingerprint of the files
// they were made against, so that a link from another version of the site is noticed.
// A shared link is a view of someone else's edits: it never replaces the reader's own
// saved ones unless the reader keeps it. What a link or an edit may hold is bounded
// before anything is parsed or compiled: a crafted link cannot freeze the page.
import { deflateSync, inflateSync, strFromU8, strToU8 } from "fflate";

const STORAGE_KEY = "god-rays-shader-edits";
export const MAX_LINK = 8000; // characters of an address that browsers and chat programs keep
// The largest shipped file is about 7.5 KB and the whole folder about 71 KB: a file may
// grow to MAX_FILE characters, and a link may inflate to MAX_INFLATED bytes, before it is
// refused. fflate stops writing at the size of the buffer it is given.
export const MAX_FILE = 65536;
export const MAX_INFLATED = 262144;

/** A short fingerprint of a set of files (FNV-1a over names and texts). */
export function fingerprint(files) {
  let h = 0x811c9dc5;
  for (const name of Object.keys(files).sort()) {
    for (const c of `${name}\u0000${files[name]}\u0000`) h = Math.imul(h ^ c.charCodeAt(0), 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, "0");
}

export class Edits {
  constructor(original) {
    this.original = original;
    this.version = fingerprint(original);
    this.changed = {};
  }

  text(file) {
    return this.changed[file] ?? this.original[file];
  }

  set(file, text) {
    if (text.length > MAX_FILE) throw new Error(tooLong(file, text.length));
    if (text === this.original[file]) delete this.changed[file];
    else this.changed[file] = text;
    this.save();
  }

  reset(file = null) {
    if (file === null) this.changed = {};
    else delete this.changed[file];
    this.save();
  }

  /** The whole set as the resolver takes it. */
  files() {
    return { ...this.original, ...this.changed };
  }

  get count() {
    return Object.keys(this.changed).length;
  }

  /** True while the edits shown are a shared link's: nothing is saved over the reader's own. */
  get viewingLink() {
    return this.shared !== undefined;
  }

  save() {
    if (this.viewingLink) return; // a link's edits live in the page until the reader keeps them
    try {
      localStorage.setItem(STORAGE_KEY, JSON.stringify({ version: this.version, changed: this.changed }));
    } catch {
      // storage full or refused: the edit lives on in the page only
    }
  }

  /** Restore saved edits; returns a notice, or null. */
  load() {
    let saved;
    try {
      saved = JSON.parse(localStorage.getItem(STORAGE_KEY) ?? "null");
    } catch {
      return "The edits saved in this browser could not be read; starting from the unedited shaders.";
    }
    if (!saved) return null;
    return this.adopt(saved, "saved in this browser");
  }

  adopt(saved, where) {
    if (!saved || typeof saved.changed !== "object" || saved.changed === null) {
      return `The edits ${where} are not in a form this page reads; showing the unedited shaders.`;
    }
    const unknown = Object.keys(saved.changed).filter(
      (f) => !(f in this.original) || typeof saved.changed[f] !== "string",
    );
    if (unknown.length)
      return `The edits ${where} name files this site does not have (${unknown.join(", ")}); showing the unedited shaders.`;
    if (saved.version !== this.version) {
      return `The edits ${where} were made against another version of the shaders; showing the unedited shaders.`;
    }
    const large = Object.keys(saved.changed).find((f) => saved.changed[f].length > MAX_FILE);
    if (large)
      return `The edits ${where} hold ${tooLong(large, saved.changed[large].length)}; showing the unedited shaders.`;
    this.changed = { ...saved.changed };
    return null;
  }

  /** Keep the shared link's edits as the reader's own (they replace the saved ones). */
  keepLink() {
    delete this.shared;
    this.save();
  }

  /** Leave the shared link's edits for the reader's own saved ones. */
  backToOwn() {
    delete this.shared;
    this.changed = {};
    return this.load();
  }

  /** How many files the reader's own saved edits change (0 when none or unreadable). */
  ownCount() {
    try {
      return Object.keys(JSON.parse(localStorage.getItem(STORAGE_KEY) ?? "null")?.changed ?? {}).length;
    } catch {
      return 0;
    }
  }

  /** The edits as the #edits= part of a link; throws when it would be too long. */
  link() {
    const packed = deflateSync(strToU8(JSON.stringify({ version: this.version, changed: this.changed })), { level: 9 });
    let binary = "";
    for (const byte of packed) binary += String.fromCharCode(byte);
    const encoded = btoa(binary).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
    if (encoded.length > MAX_LINK) {
      throw new Error(
        `these edits make a link of ${encoded.length} characters, more than the ${MAX_LINK} an address ` +
          "reliably keeps; download the shader folder instead",
      );
    }
    return encoded;
  }

  /** Show the edits of a link's #edits= part, over the reader's own (kept, not replaced);
   *  returns a notice, or null. */
  fromLink(encoded) {
    if (encoded.length > MAX_LINK) {
      return (
        `The shared link's edits are ${encoded.length} characters long, more than the ${MAX_LINK} a link ` +
        "of this page holds; showing the unedited shaders."
      );
    }
    let saved;
    try {
      const binary = atob(encoded.replace(/-/g, "+").replace(/_/g, "/"));
      // One byte more than allowed: a result that fills the buffer was cut, so it is too large.
      const out = inflateSync(
        Uint8Array.from(binary, (c) => c.charCodeAt(0)),
        { out: new Uint8Array(MAX_INFLATED + 1) },
      );
      if (out.length > MAX_INFLATED) {
        return (
          `The shared link's edits unpack to more than ${MAX_INFLATED / 1024} KB, far more than the whole shader ` +
          "folder; showing the unedited shaders."
        );
      }
      saved = JSON.parse(strFromU8(out));
    } catch {
      return "The shared link's edits are damaged and cannot be read; showing the unedited shaders.";
    }
    const refused = this.adopt(saved, "in the shared link");
    if (!refused) this.shared = encoded;
    return refused;
  }
}

function tooLong(file, length) {
  return `${file} at ${length} characters, more than the ${MAX_FILE} the editor takes for one file`;
}
