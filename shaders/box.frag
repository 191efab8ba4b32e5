#version 330 core
// Lambert shading with a key light, a weaker fill from the other side and ambient, so every face
// of a box reads differently and the figure looks solid.

in vec3 vNormal;
in vec4 vColor;
flat in uint vId;

uniform vec3 uKeyDirection;   // towards the key light, world space, unit length
uniform vec3 uFillDirection;  // towards the fill light
uniform float uAmbient;

out vec4 fragColor;

void main() {
  vec3 n = normalize(vNormal);
  float key = max(dot(n, uKeyDirection), 0.0);
  float fill = max(dot(n, uFillDirection), 0.0);
  float light = uAmbient + 0.65 * key + 0.25 * fill;
  fragColor = vec4(vColor.rgb * light, vColor.a);
}
