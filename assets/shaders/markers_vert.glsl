#version 330 core
// Markers: screen-space sprites of a given pixel size, shaded as spheres or filled as squares.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
layout(location = 2) in float aSize;
layout(location = 3) in float aShape;  // 0 sphere, 1 square
uniform mat4 uViewProjection;
out vec3 vColor;
flat out int vShape;

void main() {
    vColor = aColor;
    vShape = int(aShape + 0.5);
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_PointSize = aSize;
}
