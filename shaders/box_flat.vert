#version 330 core
// The ghosts' boxes: box.vert's instanced cube, lit per vertex with box.frag's lights. A face's
// four vertices share its normal, so this is the same light as box.frag's per pixel, and the
// fragment shader only writes a flat colour: on llvmpipe that is most of the ghosts' cost.

layout(location = 0) in vec3 aPosition;      // unit cube corner, -0.5 .. 0.5
layout(location = 1) in vec3 aNormal;        // face normal
layout(location = 2) in mat4 aWorldFromBox;  // locations 2..5
layout(location = 6) in vec4 aSizeId;        // xyz: edge lengths, w: pick id
layout(location = 7) in vec4 aColor;

uniform mat4 uClipFromWorld;
uniform vec3 uKeyDirection;   // towards the key light, world space, unit length
uniform vec3 uFillDirection;  // towards the fill light
uniform float uAmbient;

flat out vec4 vColor;

// The same position as box.vert gives the same box bit for bit, so a ghost that coincides with
// the live figure stays behind it instead of fighting it.
invariant gl_Position;

void main() {
  vec4 world = aWorldFromBox * vec4(aPosition * aSizeId.xyz, 1.0);
  vec3 n = normalize(mat3(aWorldFromBox) * aNormal);
  float key = max(dot(n, uKeyDirection), 0.0);
  float fill = max(dot(n, uFillDirection), 0.0);
  float light = uAmbient + 0.65 * key + 0.25 * fill;
  vColor = vec4(aColor.rgb * light, aColor.a);
  gl_Position = uClipFromWorld * world;
}
