// Where one pixel's radial-blur taps lie and what each weighs: the JS twin of
// tap_layout in py_reference/reference/radial_blur.py (lib/radial_blur_rays.glsl and the
// sums it calls), for the taps figure. A tap is (s, weight): s its fraction of the ray
// (0 at the pixel, 1 where the ray ends, `density` of the way to the light); weight
// includes exposure and is 0 past the tap cutoff. A test holds this to the Python.

const GOLDEN = (manifest) => manifest.constants.GOLDEN_RATIO_FRACTION.value;

/** Interleaved gradient noise of a pixel centre, as lib/interleaved_gradient_noise.glsl
 * (in float32, as the shader computes it). */
export function interleavedGradientNoise(x, y) {
  const f = Math.fround;
  const fract = (v) => f(v - Math.floor(v));
  const inner = fract(f(f(f(x) * f(0.06711056)) + f(f(y) * f(0.00583715))));
  return fract(f(f(52.9829189) * inner));
}

/** Where in its part of the ray the first tap lies, for an output pixel centre (x, y). */
export function firstOffset(manifest, values, x, y) {
  if (values.mode === "classic" || values.tap_placement === "end") return 1;
  if (values.tap_placement === "jittered") {
    const v = interleavedGradientNoise(x, y) + values.frame * GOLDEN(manifest);
    return 1 - (v - Math.floor(v));
  }
  return 0.5;
}

/** c of the graded spacing: grading_radius, widened by how far outside the image the light lies. */
export function gradingRadius(values, aspect) {
  const [u, v] = values.light_uv;
  const out = [Math.max(-u, u - 1, 0) * aspect, Math.max(-v, v - 1, 0)];
  return values.grading_radius + Math.hypot(...out);
}

/** The disc zone's radius: light_radius and one texel of an image `height` tall. */
export function zoneRadius(values, height) {
  return values.light_radius > 0 ? values.light_radius + 1 / height : 0;
}

function cutoffS(manifest, values) {
  const { tap_cutoff: cutoff, decay } = values;
  if (cutoff <= 0 || decay >= 1) return 1;
  return decay > 0 ? Math.log2(cutoff) / (manifest.constants.REFERENCE_SAMPLES.value * Math.log2(decay)) : 0;
}

function zones(rho, reach, c, zone, densityInZone, count) {
  const before = Math.min(reach, rho);
  const outside = Math.min(Math.max(rho - zone, 0), before);
  const inside = before - outside;
  const beyond = reach - before;
  const discBeyond = Math.min(beyond, zone);
  const low = rho - before;
  return [
    { start: rho, s0: 0, length: Math.log1p(outside / (rho - outside + c)), w: 1, side: 1 },
    { start: rho - outside, s0: outside / reach, length: Math.log1p(inside / (low + c)), w: densityInZone, side: 1 },
    { start: 0, s0: before / reach, length: Math.log1p(discBeyond / c), w: densityInZone, side: -1 },
    {
      start: discBeyond,
      s0: (before + discBeyond) / reach,
      length: Math.log1p((beyond - discBeyond) / (discBeyond + c)),
      w: 1,
      side: -1,
    },
  ].slice(0, count);
}

function gradedTau(r, rho, c, zs) {
  const t1 = zs[0].length;
  const t2 = t1 + zs[1].length * zs[1].w;
  if (r >= zs[1].start) return Math.log1p((rho - r) / (Math.max(r, 0) + c));
  if (r >= 0) return t1 + zs[1].w * Math.log1p((zs[1].start - r) / (Math.max(r, 0) + c));
  const [z2, z3] = zs.length === 4 ? zs.slice(2) : [{ length: 0, w: 1 }, { start: 0 }];
  if (-r <= z3.start) return t2 + z2.w * Math.log1p(-r / c);
  return t2 + z2.length * z2.w + Math.log1p((-r - z3.start) / (z3.start + c));
}

/** The taps of one pixel: rho its distance from the light in image heights, offset its
 * firstOffset, c and zone from gradingRadius and zoneRadius. */
export function tapLayout(manifest, values, rho, offset, c, zone) {
  const R = manifest.constants.REFERENCE_SAMPLES.value;
  const { samples, density, decay, exposure } = values;
  const taps = [];
  if (values.mode === "invariant" && values.tap_spacing === "graded") {
    rho = Math.max(rho, 1e-4 * c); // radialBlurGradedSum's floor
    const reach = Math.max(density * rho, 1e-4 * c);
    const zs = zones(rho, reach, c, zone, values.disc_tap_density, density > 1 ? 4 : 2);
    const total = zs.reduce((sum, z) => sum + z.length * z.w, 0);
    const step = total / samples;
    const cut = cutoffS(manifest, values);
    const taken =
      cut < 1 ? Math.min(Math.max(Math.ceil(gradedTau(rho - cut * reach, rho, c, zs) / step), 1), samples) : samples;
    let begin = 0;
    let first = 0;
    zs.forEach((z, index) => {
      const end = begin + z.length * z.w;
      const last = index < zs.length - 1 ? Math.max(Math.ceil(end / step - offset - 1e-3), first) : samples;
      for (let k = first; k < Math.min(last, samples); k += 1) {
        const a = z.start + c;
        const p = -z.side * Math.expm1((-z.side * ((k + offset) * step - begin)) / z.w);
        const s = z.s0 + (a * p) / reach;
        const ds = (a * (1 - z.side * p)) / (z.w * reach);
        const decayed = decay > 0 ? decay ** (R * s) : s === 0 ? 1 : 0;
        taps.push({ s, weight: k < taken ? ((values.weight * R * decayed * ds * total) / samples) * exposure : 0 });
      }
      first = last;
      begin = end;
    });
    return taps;
  }
  let weight = values.weight;
  let tapDecay = decay;
  if (values.mode === "invariant") {
    weight *= R / samples;
    tapDecay **= R / samples;
  }
  let count = samples;
  if (values.tap_cutoff > 0 && tapDecay < 1) {
    count =
      tapDecay > 0 ? Math.min(Math.max(Math.ceil(Math.log(values.tap_cutoff) / Math.log(tapDecay)), 1), samples) : 1;
  }
  const firstDecay = offset === 1 ? 0 : offset;
  for (let k = 0; k < samples; k += 1) {
    taps.push({ s: (k + offset) / samples, weight: k < count ? weight * tapDecay ** (k + firstDecay) * exposure : 0 });
  }
  return taps;
}

/** The taps of the pixel at uv in an image of `size` (width, height), its centre (x, y)
 * in pixels for the jitter: each with its uv, as the blur reads it. */
export function tapsAt(manifest, values, uv, size, pixel) {
  const [width, height] = size;
  const rho = Math.hypot((uv[0] - values.light_uv[0]) * (width / height), uv[1] - values.light_uv[1]);
  const offset = firstOffset(manifest, values, pixel[0], pixel[1]);
  const layout = tapLayout(
    manifest,
    values,
    rho,
    offset,
    gradingRadius(values, width / height),
    zoneRadius(values, height),
  );
  const to = [values.density * (values.light_uv[0] - uv[0]), values.density * (values.light_uv[1] - uv[1])];
  return layout.map((t) => ({ ...t, uv: [uv[0] + t.s * to[0], uv[1] + t.s * to[1]] }));
}
