#version 330 core
in vec3 vColor;
layout(location = 0) out vec4 oColor;

void main() { oColor = vec4(vColor, 1.0); }
