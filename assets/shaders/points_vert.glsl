#version 330 core
// Point clouds: positions uploaded once; a scalar (through the colour map), an RGB colour and a
// visibility flag per point, each in its own buffer.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in float aScalar;
layout(location = 2) in vec3 aColor;
layout(location = 3) in float aVisible;

uniform mat4 uViewProjection;
uniform int uMode;  // 0 uniform colour, 1 scalar through the colour map, 2 per-point RGB
uniform vec3 uColor;
uniform vec2 uRange;  // scalar mapped to [0, 1]: (min, 1 / (max - min))
uniform vec3 uNanColor;
uniform float uPointSize;

out vec3 vColor;
out float vT;  // colour-map coordinate; < 0: use vColor

void main() {
    if (aVisible < 0.5) {
        gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume
        gl_PointSize = 1.0;
        vColor = vec3(0.0);
        vT = -1.0;
        return;
    }
    vT = -1.0;
    if (uMode == 1) {
        if (isnan(aScalar)) {
            vColor = uNanColor;
        } else {
            vT = clamp((aScalar - uRange.x) * uRange.y, 0.0, 1.0);
        }
    } else if (uMode == 2) {
        vColor = aColor;
    } else {
        vColor = uColor;
    }
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_PointSize = uPointSize;
}
