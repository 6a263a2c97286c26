// How long a frame takes, honestly. gl.finish() returns at once in Chromium (the GPU
// process runs the commands later), so wall time around a draw measures only the
// JavaScript. Where the browser has EXT_disjoint_timer_query_webgl2 a timer query gives
// the GPU's own time, a frame or more later; otherwise the time from one presented frame
// to the next: between consecutive frames while the demo draws continuously, or, for a
// frame drawn alone, from its start to the next animation frame. Either way the time
// of a frame is known only after it: onMeasured(ms), when given, hears of each, so that a
// frame drawn alone (nothing accumulating after it) still gets its time shown. A frame
// may carry a tag (what it was drawn with); `tag` is the measured frame's, since the time
// that arrives is often an earlier frame's than the one just drawn.
export class FrameTimer {
  constructor(gl, onMeasured = null) {
    this.gl = gl;
    this.onMeasured = onMeasured;
    this.watching = false;
    this.ext = gl.getExtension("EXT_disjoint_timer_query_webgl2");
    this.kind = this.ext ? "GPU time (timer query)" : "time between presented frames";
    this.pending = [];
    this.lastStart = 0;
    this.lastMs = null;
    this.lastTag = null; // the tag of the frame lastMs measured
    this.startTag = null; // the tag of the frame started at lastStart
  }

  /** Call as a frame's drawing starts; returns end(), to call when it is issued. */
  begin(tag = null) {
    const start = performance.now();
    // A frame that follows the last within ~1.5 of its interval is drawn continuously:
    // the interval is the last frame's time.
    const interval = start - this.lastStart;
    if (!this.ext && this.lastStart && this.lastMs !== null && interval < 1.5 * this.lastMs + 50) {
      this.lastMs = interval;
      this.lastTag = this.startTag;
    }
    this.lastStart = start;
    this.startTag = tag;
    let query = null;
    if (this.ext) {
      query = this.gl.createQuery();
      if (query) this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, query);
    }
    return () => {
      if (query) {
        this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
        this.pending.push({ query, tag });
      } else if (!this.ext) {
        requestAnimationFrame((now) => {
          if (this.lastStart !== start) return; // a later frame has measured it
          this.lastMs = now - start;
          this.lastTag = tag;
          this.onMeasured?.(this.lastMs);
        });
      }
      this.poll();
      if (query) this.watch();
    };
  }

  /** Polls the pending queries once an animation frame until none is left. */
  watch() {
    if (this.watching) return;
    this.watching = true;
    const tick = () => {
      const before = this.lastMs;
      this.poll();
      if (this.lastMs !== before) this.onMeasured?.(this.lastMs);
      if (this.pending.length) requestAnimationFrame(tick);
      else this.watching = false;
    };
    requestAnimationFrame(tick);
  }

  poll() {
    if (!this.ext) return;
    const gl = this.gl;
    const disjoint = gl.getParameter(this.ext.GPU_DISJOINT_EXT);
    this.pending = this.pending.filter(({ query, tag }) => {
      if (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) return true;
      if (!disjoint) {
        this.lastMs = gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6;
        this.lastTag = tag;
      }
      gl.deleteQuery(query);
      return false;
    });
  }

  /** The latest measured frame time in ms, or null before the first has come. */
  get ms() {
    return this.lastMs;
  }

  /** The tag given to begin() by the frame that `ms` measured. */
  get tag() {
    return this.lastTag;
  }
}
