// Shadow map: distance of the nearest occluder along the light's view axis.
in float vLightDepth;
layout(location = 0) out vec4 fragColor;

void main() {
    fragColor = vec4(vLightDepth, 0.0, 0.0, 1.0);
}
