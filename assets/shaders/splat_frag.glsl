#version 330 core
// Composites splatted points: their colour, and their window depth so the depth test still
// orders them against everything else drawn in the frame. Depth > 1 marks an empty pixel.
uniform sampler2D uColor;
uniform sampler2D uDepth;
uniform ivec2 uOrigin;  // viewport origin
layout(location = 0) out vec4 oColor;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy) - uOrigin;
    float d = texelFetch(uDepth, p, 0).r;
    if (d > 1.0) discard;
    gl_FragDepth = d;
    oColor = vec4(texelFetch(uColor, p, 0).rgb, 1.0);
}
