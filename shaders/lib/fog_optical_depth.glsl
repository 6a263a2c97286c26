// Optical depth of the fog's height profile in closed form, per unit of extinction: the
// density of fog_density.glsl without its noise, rho(y) = exp(-h max(y, 0)) up to the
// layer's top (nothing above it). Three uses, one form: the sun's light on its way in
// (the column above a point over the sun direction's vertical component: the layer is
// infinite across, so a sun at or below the horizon reaches no point inside it), a
// segment toward the spot light, and a view ray.
// Every integral of exp(-h y) over a height span [y0, y0 + dy] is written as
// exp(-h y0) dy phi(h dy), phi(x) = (1 - exp(-x)) / x, so that short spans keep their
// digits (phi through expm1.glsl, its series below x = 1e-4: error x^2 / 6 < 2e-9), and
// a segment is cut where it crosses the ground and the top, in its own length, so that a
// nearly level one divides no small difference of heights.
// Needs: expm1.glsl.
// Options: none.
#include "expm1.glsl"

// (1 - exp(-x)) / x for x of either sign (a ray that descends sees the density grow); 1
// at 0. Below |x| = 1e-4 the series 1 - x/2, its error x^2 / 6.
float fogPhi(float x) {
    return abs(x) < 1e-4 ? 1.0 - 0.5 * x : -expm1(-x) / x;
}

// Integral of rho over heights [y, fogTop]: the column above a point (0 at or above the top).
float fogColumn(float y, float fogTop, float heightFalloff) {
    if (y >= fogTop) {
        return 0.0;
    }
    float y0 = max(y, 0.0);
    float above = exp(-heightFalloff * y0) * (fogTop - y0) * fogPhi(heightFalloff * (fogTop - y0));
    return above + max(-y, 0.0);  // below the ground the density is that of the ground
}

// Integral of rho along the segment from a to b (per unit length of path).
float fogSegmentDepth(vec3 a, vec3 b, float fogTop, float heightFalloff) {
    vec3 offset = b - a;
    float len = length(offset);
    if (len <= 0.0) {
        return 0.0;
    }
    float m = offset.y / len;  // height gained per unit of path
    // Where along the segment it is below the ground, inside the layer, above its top.
    float sGround = 0.0, sTop = 0.0;  // the inside part is [sLow, sHigh]
    float below = 0.0;
    float sLow = 0.0, sHigh = 0.0;
    if (abs(m) * len < 1e-6 * max(abs(fogTop), 1.0)) {
        // Level: one region for the whole of it.
        if (a.y < 0.0) {
            below = len;
        } else if (a.y < fogTop) {
            sHigh = len;
        }
    } else {
        sGround = clamp(-a.y / m, 0.0, len);
        sTop = clamp((fogTop - a.y) / m, 0.0, len);
        sLow = min(sGround, sTop);
        sHigh = max(sGround, sTop);
        below = m > 0.0 ? sGround : len - sGround;
    }
    float inside = sHigh - sLow;
    if (inside <= 0.0) {
        return below;
    }
    // From the inside part's lower end, where its density is highest.
    float yLow = max(a.y + m * (m > 0.0 ? sLow : sHigh), 0.0);
    return below + exp(-heightFalloff * yLow) * inside * fogPhi(heightFalloff * abs(m) * inside);
}

// The fog the sun's light crosses from the layer's top down to p, per unit of
// extinction: the column above p over the sun direction's vertical component (toSun
// unit). At or below the horizon the path through the infinitely wide layer has no end:
// 1e30, which any extinction turns into no light at all.
float sunPathDepth(vec3 p, vec3 toSun, float fogTop, float heightFalloff) {
    float column = fogColumn(p.y, fogTop, heightFalloff);
    if (column <= 0.0) {
        return 0.0;
    }
    return toSun.y > 1e-6 ? column / toSun.y : 1e30;
}

// Transmittance of the sun's light from the layer's top down to p, per channel. A
// channel that does not attenuate (sigmaT 0) passes all.
vec3 sunTransmittance(vec3 p, vec3 toSun, vec3 sigmaT, float fogTop, float heightFalloff) {
    float path = sunPathDepth(p, toSun, fogTop, heightFalloff);
    return path <= 0.0 ? vec3(1.0) : exp(-sigmaT * path);
}
