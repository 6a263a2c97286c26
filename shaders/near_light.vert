// The composite's near-light box: the full-screen quad (fullscreen.vert's) shrunk to the
// pixels within near_light_radius of the light (a fraction of the image height), its
// edges on pixel boundaries so that each pixel is plainly in or out; no quad at all when
// there is nothing to make again: rays at full resolution, no screen-space rays, radius 0.
uniform sampler2D scene;
uniform vec2 light_uv;
uniform float near_light_radius;
// Options, compiled in (see shaders/README.md): METHOD, RAYS_DIVISOR (the rays' divisor).

in vec3 position;

void main() {
    vec2 size = vec2(textureSize(scene, 0));
    vec2 centre = light_uv * size;
    float radius = near_light_radius * size.y;
    vec2 low = clamp(floor(centre - radius), vec2(0.0), size);
    vec2 high = clamp(ceil(centre + radius), vec2(0.0), size);
    bool skip = METHOD == METHOD_VOLUMETRIC || RAYS_DIVISOR == 1 || radius <= 0.0;
    vec2 corner = mix(low, high, position.xy * 0.5 + 0.5);
    gl_Position = skip ? vec4(2.0, 2.0, 0.0, 1.0) : vec4(corner / size * 2.0 - 1.0, 0.0, 1.0);
}
