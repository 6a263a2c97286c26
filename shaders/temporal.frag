// Temporal accumulation of the ray-marched light: each frame jitters its march anew, and
// this pass blends the frame into the history of earlier ones, reprojected with the
// previous frame's camera. The history is clamped to the range of this frame's 3x3
// neighbourhood first, so that light that is no longer there (ghosts of moved edges)
// cannot linger. Without a valid history (the first frame, a camera cut) it passes the
// frame through.
#include "lib/view_ray.glsl"

uniform sampler2D volumetric_frame;
uniform sampler2D history;
uniform sampler2D depth;
uniform mat4 projectionMatrixInverse;
uniform mat4 cameraMatrixWorld;
uniform vec3 cameraPosition;
uniform mat4 previousViewMatrix;
uniform mat4 previousProjectionMatrix;
uniform int historyValid;
// Option, compiled in (see shaders/README.md): TEMPORAL.
uniform float temporal_blend;

layout(location = 0) out vec4 fragColor;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 size = textureSize(volumetric_frame, 0);
    vec4 current = texelFetch(volumetric_frame, pixel, 0);
    if (TEMPORAL == TEMPORAL_OFF || historyValid == 0) {
        fragColor = current;
        return;
    }
    // Where this pixel's surface (or, for the sky, its direction) was a frame ago.
    vec2 uv = gl_FragCoord.xy / vec2(size);
    vec3 direction = viewRayDirection(uv, projectionMatrixInverse, cameraMatrixWorld);
    float d = texelFetch(depth, pixel, 0).r;
    vec4 world = d > 0.0 ? vec4(cameraPosition + d * direction, 1.0) : vec4(direction, 0.0);
    vec4 clip = previousProjectionMatrix * (previousViewMatrix * world);
    vec2 previousUv = clip.xy / clip.w * 0.5 + 0.5;
    if (clip.w <= 0.0 || any(lessThan(previousUv, vec2(0.0))) || any(greaterThan(previousUv, vec2(1.0)))) {
        fragColor = current;  // nothing was seen there last frame
        return;
    }
    vec4 low = current;
    vec4 high = current;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            vec4 n = texelFetch(volumetric_frame, clamp(pixel + ivec2(dx, dy), ivec2(0), size - 1), 0);
            low = min(low, n);
            high = max(high, n);
        }
    }
    vec4 previous = clamp(texture(history, previousUv), low, high);
    fragColor = mix(previous, current, temporal_blend);
}
