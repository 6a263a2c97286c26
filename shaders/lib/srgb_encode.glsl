// Linear to sRGB-encoded, per channel, for values in [0, 1] (IEC 61966-2-1).
// Needs: nothing.
// Options: none.
vec3 srgbEncode(vec3 linear) {
    vec3 low = linear * 12.92;
    vec3 high = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(linear, vec3(0.0031308))));
}
