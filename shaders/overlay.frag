#version 330 core
// The overlay's colour as given.

in vec4 vColor;

out vec4 fragColor;

void main() {
  fragColor = vColor;
}
