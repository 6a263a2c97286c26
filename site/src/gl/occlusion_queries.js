// Whether an occlusion map is black, learnt without reading it back (no stall): an
// occlusion query (ANY_SAMPLES_PASSED_CONSERVATIVE) around the draw of the map's
// background alone, whose black fragments discard (occlusion_sky.frag), counts only the
// pixels that can be bright; the occluders are black anyway. The answer comes a frame or
// more later, so it is kept by the key of what the map was drawn for (the scene, camera,
// sun, the pass's values and size): a later frame with the same key knows the map is
// black without drawing it. A conservative query may answer "some" for none (the blur
// then runs, as it would without a query), never "none" for some.
const KEPT = 16; // answers kept, oldest dropped first (the sandbox's split view asks two keys a frame)

export class OcclusionQueries {
  constructor(gl) {
    this.gl = gl;
    this.pending = []; // {key, query}, in the order asked
    this.answers = new Map(); // key -> whether any sample passed
    // A lost context's queries are gone: a restored context would call them another's.
    this.forget = () => (this.pending = []);
    gl.canvas.addEventListener?.("webglcontextlost", this.forget);
  }

  /** Take in the answers that have come (a query of a lost context answers null). */
  poll() {
    const gl = this.gl;
    this.pending = this.pending.filter(({ key, query }) => {
      const available = gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE);
      if (available === null) return false;
      if (!available) return true;
      this.remember(key, !!gl.getQueryParameter(query, gl.QUERY_RESULT));
      gl.deleteQuery(query);
      return false;
    });
  }

  remember(key, anyPassed) {
    this.answers.delete(key); // re-inserted as the newest
    this.answers.set(key, anyPassed);
    if (this.answers.size > KEPT) this.answers.delete(this.answers.keys().next().value);
  }

  /** Whether a query has answered that the map drawn for `key` is black. */
  black(key) {
    return this.answers.get(key) === false;
  }

  /** {begin, end} to bracket the background's draw of a map for `key` with a query; null
   * where one has answered for that key or is on its way (the map is the same). */
  around(key) {
    if (this.answers.has(key) || this.pending.some((p) => p.key === key)) return null;
    const gl = this.gl;
    let query = null;
    return {
      begin: () => {
        query = gl.createQuery(); // null on a lost context: then nothing is asked
        if (query) gl.beginQuery(gl.ANY_SAMPLES_PASSED_CONSERVATIVE, query);
      },
      end: () => {
        if (!query) return;
        gl.endQuery(gl.ANY_SAMPLES_PASSED_CONSERVATIVE);
        this.pending.push({ key, query });
      },
    };
  }

  dispose() {
    this.gl.canvas.removeEventListener?.("webglcontextlost", this.forget);
    for (const { query } of this.pending) this.gl.deleteQuery(query);
    this.pending = [];
    this.answers.clear();
  }
}
