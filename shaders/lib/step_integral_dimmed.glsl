// Integral over one march step of length dt of exp(-(tau0 + rate s)) ds, s in [0, dt],
// per channel: the sun's light dimmed on both legs of its path, from the layer's top
// down to the step (optical depth tau0 where the step starts) and from there to the eye.
// Along a view ray of vertical component d_y the sun's path to a point shortens by
// d_y / L_y per unit of view path (L_y the sun direction's vertical component), so the
// two depths change together at rate sigma_t rho (1 - d_y / L_y): exact over a step of
// homogeneous fog, and over an exponential profile with rho at the step's sample. The
// rate is negative where the ray climbs toward the sun more steeply than the sun's own
// ray (the light arriving along it grows), so unlike stepIntegral it takes either sign.
// Written as (exp(-tau0) - exp(-(tau0 + rate dt))) / rate, one exponent each, so that a
// dense column (tau0 large) gives 0 and never 0 x inf; below |rate dt| = 0.1 the series
// of stepIntegral (step_integral.glsl) times exp(-tau0), its truncation under 1.4e-8.
// Needs: nothing.
// Options: none.
vec3 stepIntegralDimmed(vec3 rate, float dt, vec3 tau0) {
    vec3 x = rate * dt;
    vec3 start = exp(-tau0);
    vec3 series = start * dt * (1.0 - x * (1.0 / 2.0 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x / 120.0))));
    vec3 safeRate = mix(rate, vec3(1.0), vec3(lessThan(abs(x), vec3(0.1))));  // never 0 where it divides
    vec3 exact = (start - exp(-(tau0 + x))) / safeRate;
    return mix(exact, series, vec3(lessThan(abs(x), vec3(0.1))));
}
