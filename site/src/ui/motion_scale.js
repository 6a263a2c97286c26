// A demo that follows a drag: while the camera moves it draws fewer pixels, as many as a
// frame budget allows, and the browser stretches them to the canvas; once the view has
// been held for a moment it is drawn again at full size. A frame's cost on a software
// renderer follows its pixels (the maps a moving camera keeps, the shadow maps and the
// sun's tiles, are not drawn again), so the scale is the square root of the budget over
// what a full-size frame costs.
export const MOTION_BUDGET_MS = 200; // five frames a second while the reader drags, if every cost followed the pixels
export const MIN_SCALE = 0.25; // a sixteenth of the pixels, at most that coarse
export const SCALE_STEP = 0.125; // scales are whole eighths: a drag does not resize the targets every frame
export const HOLD_MS = 250; // a view held this long (or two moving frames, if longer) is drawn at full size

// Node (the unit test) has no animation frames: the next turn of its event loop stands in.
const nextFrame = globalThis.requestAnimationFrame ?? ((callback) => setTimeout(callback, 0));
const ESTIMATES = 5; // full-size frame times kept: the scale follows their median, not one noisy interval

export class MotionScale {
  /** `settled()` is called when a held view wants its full-size frame. */
  constructor(settled, budgetMs = MOTION_BUDGET_MS) {
    this.settled = settled;
    this.budgetMs = budgetMs;
    this.scale = 1; // of the drawing buffer's width and height, for the next frames
    this.estimates = []; // what a full-size frame costs, from the last frames measured
    this.timer = 0;
    this.moves = 0; // counts calls of moved(): a pending hold checks none came after it
  }

  /** A frame drawn at `scale` took `ms` (the FrameTimer's time, and the scale that frame
   * was tagged with: the time that arrives is often an earlier frame's). */
  measured(ms, scale) {
    if (!(ms > 0 && scale > 0)) return;
    this.estimates.push(ms / (scale * scale));
    if (this.estimates.length > ESTIMATES) this.estimates.shift();
  }

  /** What a full-size frame costs: the median of the last estimates, null before any. */
  get fullMs() {
    if (!this.estimates.length) return null;
    const sorted = [...this.estimates].sort((a, b) => a - b);
    return sorted[(sorted.length - 1) >> 1];
  }

  /** The scale a moving view would be drawn at: 1 while frames fit the budget, else the
   * largest whole step whose pixels fit it, never below MIN_SCALE. */
  movingScale() {
    const fullMs = this.fullMs;
    if (fullMs === null || fullMs <= this.budgetMs) return 1;
    const fits = Math.sqrt(this.budgetMs / fullMs);
    return Math.max(MIN_SCALE, Math.floor(fits / SCALE_STEP) * SCALE_STEP);
  }

  /** How long a view must be held to count as held: pointer moves arrive between frames,
   * so a drag drawn slower than HOLD_MS must not count its own frames as pauses. Two of
   * the frames the moving scale is expected to take. */
  holdMs() {
    const fullMs = this.fullMs ?? 0;
    return Math.max(HOLD_MS, 2 * fullMs * this.scale * this.scale);
  }

  /** The camera moved: draw at the moving scale until it has been held. */
  moved() {
    this.scale = this.movingScale();
    this.moves += 1;
    clearTimeout(this.timer);
    if (this.scale < 1) {
      const moves = this.moves;
      // A browser hands pointer moves to the page just before an animation frame, so a
      // move made while a long frame ran may still be waiting when the timer fires: look
      // again at the next animation frame, after such moves have been handled.
      this.timer = setTimeout(
        () =>
          nextFrame(() => {
            if (this.moves !== moves) return; // moved meanwhile; that move's own hold is pending
            this.scale = 1;
            this.settled();
          }),
        this.holdMs(),
      );
    }
    return this.scale;
  }

  /** The view changed another way (a control): the next frame at full size. */
  reset() {
    clearTimeout(this.timer);
    this.moves += 1;
    this.scale = 1;
  }
}
