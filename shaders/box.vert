#version 330 core
// Proxy boxes: one unit cube, instanced. Each instance carries its rigid worldFromBox, its size
// (the cube is scaled before the rigid transform, so normals need only the rotation) and colour.

layout(location = 0) in vec3 aPosition;      // unit cube corner, -0.5 .. 0.5
layout(location = 1) in vec3 aNormal;        // face normal
layout(location = 2) in mat4 aWorldFromBox;  // locations 2..5
layout(location = 6) in vec4 aSizeId;        // xyz: edge lengths, w: pick id
layout(location = 7) in vec4 aColor;

uniform mat4 uClipFromWorld;

out vec3 vNormal;
out vec4 vColor;
flat out uint vId;

invariant gl_Position;  // as box_flat.vert's: a ghost and the figure agree where they coincide

void main() {
  vec4 world = aWorldFromBox * vec4(aPosition * aSizeId.xyz, 1.0);
  vNormal = mat3(aWorldFromBox) * aNormal;
  vColor = aColor;
  vId = uint(aSizeId.w + 0.5);
  gl_Position = uClipFromWorld * world;
}
