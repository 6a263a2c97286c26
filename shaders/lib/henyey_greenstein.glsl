// Henyey-Greenstein phase function of the angle theta between two unit vectors (here:
// toward the light, and along the view ray), in a form that stays finite and accurate in
// float32 for |g| up to HG_MAX_ANISOTROPY (a manifest constant; at g = +-1 the lobe is a
// delta that float32 cannot represent).
// The textbook denominator 1 + g^2 - 2 g cos(theta) cancels catastrophically in the
// lobe: near cos = 1 for g > 0, near cos = -1 for g < 0. With |g| and s = sign(g) it is
// (1 - |g|)^2 + 2 |g| (1 - s cos), and 1 - s cos = |a - s b|^2 / 2 keeps every digit
// when taken from the vectors themselves. d * sqrt(d) replaces pow(d, 1.5).
// Needs: constant HG_MAX_ANISOTROPY.
// Options: none.
float henyeyGreenstein(float g, vec3 a, vec3 b) {
    float k = min(abs(g), HG_MAX_ANISOTROPY);
    vec3 gap = g >= 0.0 ? a - b : a + b;
    float d = (1.0 - k) * (1.0 - k) + k * dot(gap, gap);
    return (1.0 - k * k) / (4.0 * 3.14159265358979 * d * sqrt(d));
}
