#version 330 core
// Triangle meshes: world-space position, normal, colour and instance id per vertex.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
layout(location = 3) in uint aInstance;

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vNormal;
out vec3 vColor;
out float vDepth;
flat out uint vInstance;

void main() {
    vec4 viewPos = uView * vec4(aPosition, 1.0);
    vNormal = aNormal;
    vColor = aColor;
    vDepth = -viewPos.z;
    vInstance = aInstance;
    gl_Position = uProjection * viewPos;
}
