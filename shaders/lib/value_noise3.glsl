// Smooth 3D value noise in [0, 1]: an integer hash at lattice points (exact in any
// runtime, so the NumPy reference reproduces it bit for bit), blended with smoothstep.
// Needs: nothing.
// Options: none.
uint hashLattice(ivec3 cell) {
    // Shift to non-negative before the unsigned conversion (ES leaves negative ones
    // undefined); cells stay within +-2^16 for any scene at the manifest's noise scales.
    uvec3 u = uvec3(cell + ivec3(65536)) * uvec3(1597334677u, 3812015801u, 2798796415u);
    uint h = (u.x ^ u.y ^ u.z) * 1597334677u;
    h ^= h >> 16u;
    h *= 2246822519u;
    h ^= h >> 13u;
    return h;
}

float latticeValue(ivec3 cell) {
    return float(hashLattice(cell) >> 8u) / 16777216.0;
}

float valueNoise3(vec3 p) {
    vec3 cell = floor(p);
    vec3 f = p - cell;
    vec3 w = f * f * (3.0 - 2.0 * f);
    ivec3 c = ivec3(cell);
    float x00 = mix(latticeValue(c), latticeValue(c + ivec3(1, 0, 0)), w.x);
    float x10 = mix(latticeValue(c + ivec3(0, 1, 0)), latticeValue(c + ivec3(1, 1, 0)), w.x);
    float x01 = mix(latticeValue(c + ivec3(0, 0, 1)), latticeValue(c + ivec3(1, 0, 1)), w.x);
    float x11 = mix(latticeValue(c + ivec3(0, 1, 1)), latticeValue(c + ivec3(1, 1, 1)), w.x);
    return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}
