#version 330 core
// A face's colour, lit in box_flat.vert.

flat in vec4 vColor;

out vec4 fragColor;

void main() {
  fragColor = vColor;
}
