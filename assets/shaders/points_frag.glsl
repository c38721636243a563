#version 330 core
in vec3 vColor;
uniform int uRound;  // 1: discs instead of squares
layout(location = 0) out vec4 oColor;

void main() {
    if (uRound == 1 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    oColor = vec4(vColor, 1.0);
}
