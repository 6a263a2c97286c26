// exp(x) - 1 with full relative precision near 0, where exp(x) - 1 in float32 keeps only
// about 1e-7 / |x| of it: below |x| = 0.03 a Taylor series to x^5 (truncation error
// x^6 / 720, under 1e-12 of the result), above it the plain difference (relative error
// under 1e-7 / 0.03 = 3.3e-6).
// Needs: nothing.
// Options: none.
float expm1(float x) {
    if (abs(x) < 0.03) {
        return x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0)))));
    }
    return exp(x) - 1.0;
}
