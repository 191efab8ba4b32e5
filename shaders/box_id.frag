#version 330 core
// The ID pass: each box in a colour that encodes its pick id (0 is the background), 24 bits in
// red, green and blue, no lighting, so a pixel maps back to a joint exactly.

in vec3 vNormal;
in vec4 vColor;
flat in uint vId;

out vec4 fragColor;

void main() {
  fragColor = vec4(float(vId & 255u), float((vId >> 8u) & 255u), float((vId >> 16u) & 255u), 255.0) / 255.0;
}
