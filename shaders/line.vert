#version 330 core
// Coloured lines and points in world space: the ground grid, bone lines and joint dots.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;

uniform mat4 uClipFromWorld;
uniform float uPointSize;

out vec4 vColor;

void main() {
  vColor = aColor;
  gl_PointSize = uPointSize;
  gl_Position = uClipFromWorld * vec4(aPosition, 1.0);
}
