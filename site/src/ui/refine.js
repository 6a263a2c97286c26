// Refining a held view: the demos draw a frame on each change, and while nothing changes
// they go on drawing frames with jittered taps into the composite's accumulation (its
// accumulate option) until accumulate_frames frames are in the mean, then stop. Any
// change (a control, the camera, the sun) starts again from one frame of the reader's
// own settings, which the jittered frames then join.
export class Refinement {
  constructor(enabled = true) {
    this.enabled = enabled;
    this.sinceChange = 0;
    this.active = false;
  }

  /** Something changed: the next frame starts a new view. */
  reset(pipeline) {
    this.sinceChange = 0;
    pipeline.cut();
  }

  /** The values to draw the next frame with. Jitter moves only invariant taps. */
  values(pipeline, scenePasses, camera, values) {
    this.active =
      this.enabled && values.mode === "invariant" && this.sinceChange > 0 && pipeline.isHeld(scenePasses, camera);
    return this.active ? { ...values, tap_placement: "jittered", accumulate: "on" } : values;
  }

  /** After a frame: whether to draw another one. */
  more(pipeline, values) {
    this.sinceChange += 1;
    return (
      this.enabled && values.mode === "invariant" && (!this.active || pipeline.heldFrames < values.accumulate_frames)
    );
  }

  /** A phrase for a status line: how far the mean has come. */
  describe(pipeline, values) {
    if (!this.active) return "";
    const n = pipeline.heldFrames;
    return n < values.accumulate_frames
      ? `refining the held view: ${n} of ${values.accumulate_frames} frames`
      : `refined: the mean of ${n} frames`;
  }
}
