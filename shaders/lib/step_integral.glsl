// Integral of the transmittance over one march step of length dt through a medium of
// extinction sigmaT (per channel): (1 - exp(-sigmaT dt)) / sigmaT (Hillaire 2015).
// In float32, 1 - exp(-x) keeps only a relative precision of about 6e-8 / x: every digit
// is gone as x -> 0, and at x = 1e-3 it is still 6e-5 (a thin fog's usual step). So
// below x = 0.1 the Taylor series dt (1 - x/2 + x^2/6 - x^3/24 + x^4/120) takes over;
// its truncation error, x^5/720, is under 1.4e-8 there, and above 0.1 the closed
// form's cancellation costs at most 6e-7: about 1e-6 relative for any x once the ulps of
// exp and the division are added (measured 1.2e-6 at x = 0.1).
// stepTransmittance: exp(-sigmaT dt), which a caller that needs it anyway (to dim what
// lies beyond the step) passes in rather than have it computed twice.
// Needs: nothing.
// Options: none.
vec3 stepIntegral(vec3 sigmaT, float dt, vec3 stepTransmittance) {
    vec3 x = sigmaT * dt;
    vec3 series = dt * (1.0 - x * (1.0 / 2.0 - x * (1.0 / 6.0 - x * (1.0 / 24.0 - x / 120.0))));
    vec3 exact = (1.0 - stepTransmittance) / max(sigmaT, vec3(1e-30));
    return mix(exact, series, vec3(lessThan(x, vec3(0.1))));
}

vec3 stepIntegral(vec3 sigmaT, float dt) {
    return stepIntegral(sigmaT, dt, exp(-sigmaT * dt));
}
