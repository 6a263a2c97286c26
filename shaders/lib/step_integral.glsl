// Integral of the transmittance over one march step of length dt through a medium of
// extinction sigmaT (per channel): (1 - exp(-sigmaT dt)) / sigmaT (Hillaire 2015). As
// x = sigmaT dt -> 0 the division loses every digit in float32, so below x = 1e-3 the
// series dt (1 - x/2 + x^2/6) takes over (its truncation error, x^3/24, is under 1e-10).
vec3 stepIntegral(vec3 sigmaT, float dt) {
    vec3 x = sigmaT * dt;
    vec3 series = dt * (1.0 - x * (0.5 - x / 6.0));
    vec3 exact = (1.0 - exp(-x)) / max(sigmaT, vec3(1e-30));
    return mix(exact, series, vec3(lessThan(x, vec3(1e-3))));
}
