#version 330 core
in vec3 vColor;
flat in int vShape;
layout(location = 0) out vec4 oColor;

void main() {
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    if (vShape == 1) {
        oColor = vec4(vColor, 1.0);
        return;
    }
    float r2 = dot(p, p);
    if (r2 > 1.0) discard;
    vec3 n = vec3(p.x, -p.y, sqrt(1.0 - r2));
    float shade = 0.35 + 0.65 * max(dot(n, normalize(vec3(-0.4, 0.5, 0.8))), 0.0);
    oColor = vec4(vColor * shade, 1.0);
}
