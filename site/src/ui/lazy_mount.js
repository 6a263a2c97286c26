// What the article mounts as the reader comes near it: the WebGL demos, the 2D figures and
// the benchmark's figure. One observer sees them all, so that when the page opens at a demo
// (a shared link, #sandbox) that demo is loaded first and the others near it wait for its
// first frame: on a software GPU each demo's code, context and first shaders take a few
// hundred milliseconds of the page's one thread, and the reader is looking at one of them.
const NEAR = "100% 0px"; // a screen's height ahead
export const FIRST_FRAME_EVENT = "demo-first-frame"; // DemoView's, bubbling from the demo
const FIRST_FRAME_WAIT_MS = 4000; // a demo that never draws (no context, an error) holds nothing back for longer

const loads = new Map(); // element -> { load, demo }
let firstFrame = null; // once a demo in view is loading: its first frame, or the wait's end

function inView(rect) {
  return rect.bottom > 0 && rect.top < window.innerHeight && rect.right > 0 && rect.left < window.innerWidth;
}

function drawn(element) {
  return new Promise((resolve) => {
    element.addEventListener(FIRST_FRAME_EVENT, resolve, { once: true });
    setTimeout(resolve, FIRST_FRAME_WAIT_MS);
  });
}

let observer = null; // made by the first mountWhenNear: DemoView imports this file for its event's name only

function arrived(entries) {
  const near = entries.filter((e) => e.isIntersecting && loads.has(e.target));
  const first = near.filter((e) => loads.get(e.target).demo && inView(e.boundingClientRect));
  for (const { target } of first) {
    firstFrame ??= drawn(target);
    start(target);
  }
  for (const { target } of near) {
    if (!loads.has(target)) continue;
    const later = firstFrame;
    if (later) later.then(() => start(target));
    else start(target);
  }
}

function start(element) {
  const entry = loads.get(element);
  if (!entry) return;
  loads.delete(element);
  observer?.unobserve(element);
  // data-mounted says it is there (tests wait for it; a reader's scroll reaches it later)
  Promise.resolve(entry.load()).then(() => (element.dataset.mounted = "true"));
}

/** Calls `load()` once `element` comes within a screen of the view. `demo`: a WebGL demo,
 * which goes first when it is in view as the page opens. */
export function mountWhenNear(element, load, { demo = false } = {}) {
  if (!element) return;
  loads.set(element, { load, demo });
  element.dataset.mounted = "pending"; // "true" once load() has mounted it
  // The demo the address opens at is in view: start it now rather than at the observer's
  // first report, which comes after a layout of the whole page.
  if (demo && element.id && location.hash === `#${element.id}`) {
    firstFrame ??= drawn(element);
    start(element);
    return;
  }
  observer ??= new IntersectionObserver(arrived, { rootMargin: NEAR });
  observer.observe(element);
}

/** Resolves once the page has painted and the demo in view as it opened (if any) has drawn
 * its first frame (or the wait for it ended): the time for work the reader does not see. */
export function afterFirstFrame() {
  const painted = new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  // By the second animation frame the observer has reported what is in view, so a demo
  // there has set firstFrame.
  return painted.then(() => firstFrame);
}
