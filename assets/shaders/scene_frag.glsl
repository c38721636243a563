#version 330 core
// Three outputs: Lambert-shaded colour (two-sided, plus ambient), axial depth in metres and the
// instance id. Outputs without a bound draw buffer are discarded (windowed drawing).
in vec3 vNormal;
in vec3 vColor;
in float vDepth;
flat in uint vInstance;

uniform vec3 uLightDir;  // unit, world frame, pointing towards the light
uniform float uAmbient;

layout(location = 0) out vec4 oColor;
layout(location = 1) out float oDepth;
layout(location = 2) out uint oInstance;

void main() {
    float lambert = abs(dot(normalize(vNormal), uLightDir));
    oColor = vec4(vColor * (uAmbient + (1.0 - uAmbient) * lambert), 1.0);
    oDepth = vDepth;
    oInstance = vInstance;
}
