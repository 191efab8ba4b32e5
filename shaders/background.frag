#version 330 core
// A soft vertical gradient behind the figure.

in float vHeight;

uniform vec3 uTop;
uniform vec3 uBottom;

out vec4 fragColor;

void main() {
  float t = smoothstep(0.0, 1.0, clamp(vHeight, 0.0, 1.0));
  fragColor = vec4(mix(uBottom, uTop, t), 1.0);
}
