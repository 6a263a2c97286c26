"""The drag's drawing scale (site/src/ui/motion_scale.js) under Node: the square root of
the budget over a full-size frame's time in whole steps, never below its floor, 1 while
frames fit, steady against one noisy measurement, and full size again once the view has
been held."""

from __future__ import annotations

import pytest
from support.node import run_node

MODULE = """
import { MotionScale, MOTION_BUDGET_MS, MIN_SCALE, SCALE_STEP, HOLD_MS } from './site/src/ui/motion_scale.js';
const out = { budget: MOTION_BUDGET_MS, floor: MIN_SCALE, step: SCALE_STEP, hold: HOLD_MS, cases: [] };
for (const [ms, scale] of [[100, 1], [800, 1], [200, 0.5], [100000, 1], [3200, 1]]) {
  const m = new MotionScale(() => {});
  m.measured(ms, scale);
  out.cases.push(m.movingScale());
}
out.unmeasured = new MotionScale(() => {}).movingScale();
// Four frames at 800 ms full size and one interval that read 50 ms: the median holds.
const steady = new MotionScale(() => {});
for (const ms of [800, 800, 50, 800, 800]) steady.measured(ms, 1);
out.steady = steady.movingScale();
// Moves, a second one before the first's hold ends: one full-size frame, after the second.
let settled = 0;
const m = new MotionScale(() => { settled += 1; });
m.measured(4000, 1);
out.moving = m.moved();
out.holdMs = m.holdMs();
const wait = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
await wait(out.holdMs / 2);
m.moved();
await wait(out.holdMs / 2 + 20);
out.settledBeforeSecondHold = settled;
await wait(out.holdMs / 2 + 50);
out.settledAfter = settled;
out.afterHold = m.scale;
// A control's change in the middle of a hold: full size at once, and no late settle.
const r = new MotionScale(() => { settled += 1; });
r.measured(4000, 1);
r.moved();
r.reset();
await wait(out.holdMs + 50);
out.settledAfterReset = settled;
out.resetScale = r.scale;
console.log(JSON.stringify(out));
"""


def test_the_scale_follows_the_budget_and_the_view_settles():
    out = run_node(MODULE, inline=True)
    budget, floor, step = out["budget"], out["floor"], out["step"]

    def stepped(scale):  # the largest whole step at or below it
        return max(floor, step * int(scale / step))

    # 100 ms fits; 800 ms full size: sqrt(budget / 800) = 0.5; 200 ms at half the width is
    # 800 ms at full size, the same; 100 s would be below the floor; 3200 ms gives 0.25.
    assert out["cases"] == pytest.approx([1.0, 0.5, 0.5, floor, stepped((budget / 3200) ** 0.5)])
    assert out["unmeasured"] == 1  # nothing measured yet: full size
    assert out["steady"] == 0.5  # one interval of 50 ms does not move the median
    assert out["moving"] == pytest.approx(stepped((budget / 4000) ** 0.5))
    # Held for two frames of the moving scale, or HOLD_MS if longer.
    assert out["holdMs"] == pytest.approx(max(out["hold"], 2 * 4000 * out["moving"] ** 2))
    assert out["settledBeforeSecondHold"] == 0 and out["settledAfter"] == 1 and out["afterHold"] == 1
    assert out["settledAfterReset"] == 1 and out["resetScale"] == 1
