// The radial blur's values as uniforms, named as its manifest parameters; declared here
// once for both programs that make rays: radial_blur.frag and the composite's near-light
// program (composite_near_light.frag, which reads them through reads_params_of). `frame`
// is the sequence's frame number (manifest sequence_params), which moves the jitter on.
// Needs: nothing.
// Options: none.
uniform int samples;
uniform float density;
uniform float weight;
uniform float decay;
uniform float exposure;
uniform float tap_cutoff;
uniform float grading_radius;
uniform float light_radius;
uniform float disc_tap_density;
uniform vec2 light_uv;
uniform int frame;
