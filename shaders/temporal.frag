// Temporal accumulation of the ray-marched light on a held view: each frame jitters its
// march anew, and this pass blends the frame into the history of the earlier frames of
// the same view (the manifest's held_view_history: a runtime starts it again whenever the
// camera or a light moved), so that the jitter averages out. A held view needs no
// reprojection: the history is read at the pixel itself, clamped first to the range of
// this frame's 3x3 neighbourhood, so that light a changed setting took away (a slider
// moved on a held view) cannot linger. Without a valid history (the first frame, a cut,
// a view that moved) it passes the frame through.

uniform sampler2D volumetric_frame;
uniform sampler2D history;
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
    vec4 low = current;
    vec4 high = current;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            vec4 n = texelFetch(volumetric_frame, clamp(pixel + ivec2(dx, dy), ivec2(0), size - 1), 0);
            low = min(low, n);
            high = max(high, n);
        }
    }
    vec4 previous = clamp(texelFetch(history, pixel, 0), low, high);
    fragColor = mix(previous, current, temporal_blend);
}
