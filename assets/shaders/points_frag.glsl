#version 330 core
// The colour map is looked up per fragment: llvmpipe samples textures far faster there than in
// its (single-threaded) vertex stage.
in vec3 vColor;
in float vT;
uniform int uRound;  // 1: discs instead of squares
uniform sampler1D uColormap;
layout(location = 0) out vec4 oColor;

void main() {
    if (uRound == 1 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    vec3 c = vT >= 0.0 ? texture(uColormap, (vT * 255.0 + 0.5) / 256.0).rgb : vColor;
    oColor = vec4(c, 1.0);
}
