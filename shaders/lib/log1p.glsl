// log(1 + x) with full relative precision near 0, where 1.0 + x rounds away all but
// about 1e-7 / |x| of x: below |x| = 0.03 a Taylor series to x^6 (truncation error
// |x|^7 / 7, under 4e-12 of the result), above it the plain logarithm (relative error
// under 1e-7 / 0.03 = 3.3e-6).
// Needs: nothing.
// Options: none.
float log1p(float x) {
    if (abs(x) < 0.03) {
        return x * (1.0 - x * (0.5 - x * (1.0 / 3.0 - x * (0.25 - x * (0.2 - x * (1.0 / 6.0))))));
    }
    return log(1.0 + x);
}
