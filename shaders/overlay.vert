#version 330 core
// 2D triangles in viewport pixels (y down from the top-left corner), each vertex its own colour:
// the gizmo and anything else drawn flat over the 3D view.

layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec4 aColor;

uniform vec2 uViewportSize;

out vec4 vColor;

void main() {
  vColor = aColor;
  gl_Position = vec4(aPosition.x / uViewportSize.x * 2.0 - 1.0, 1.0 - aPosition.y / uViewportSize.y * 2.0, 0.0, 1.0);
}
