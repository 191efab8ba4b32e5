#include "render/box_renderer.hpp"

#include <cstddef>
#include <optional>
#include <vector>

#include <glad/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/shader_program.hpp"
#include "scene/ground_grid.hpp"

namespace posekit::render {
namespace {

// The ghosts' depth offset (glPolygonOffset): the slope factor lets a ghost face seen at a
// grazing angle lose to a figure face it crosses at a shallow angle; the units are steps of the
// 24-bit depth buffer, a few millimetres at the figure's distance.
constexpr float kGhostOffsetFactor = 2.0f;
constexpr float kGhostOffsetUnits = 16.0f;

struct CubeVertex {
  glm::vec3 position;
  glm::vec3 normal;
};

// A unit cube, four vertices per face so each face has its own normal (flat shading).
void makeCube(std::vector<CubeVertex>& vertices, std::vector<unsigned short>& indices) {
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      glm::vec3 normal(0.0f);
      normal[axis] = sign;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<unsigned short>(vertices.size());
      for (int corner = 0; corner < 4; ++corner) {
        glm::vec3 p(0.0f);
        p[axis] = 0.5f * sign;
        p[u] = (corner == 1 || corner == 2) ? 0.5f : -0.5f;
        p[v] = (corner >= 2) ? 0.5f : -0.5f;
        vertices.push_back({p, normal});
      }
      // Counter-clockwise seen from outside: flip the winding on the negative faces.
      const unsigned short a = base, b = base + 1, c = base + 2, d = base + 3;
      if (sign > 0) indices.insert(indices.end(), {a, b, c, a, c, d});
      else indices.insert(indices.end(), {a, c, b, a, d, c});
    }
  }
}

// Grows `buffer` (bound to GL_ARRAY_BUFFER) when `bytes` exceed its capacity, then writes them.
void upload(GLuint buffer, std::size_t& capacity, const void* data, std::size_t bytes) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (bytes > capacity) {
    capacity = std::max(bytes, 2 * capacity);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}

void setupLineAttributes() {
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(scene::LineVertex), reinterpret_cast<void*>(offsetof(scene::LineVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(scene::LineVertex), reinterpret_cast<void*>(offsetof(scene::LineVertex, color)));
}

}  // namespace

struct BoxRenderer::Gl {
  ShaderProgram boxProgram{"box.vert", "box.frag"};
  ShaderProgram idProgram{"box.vert", "box_id.frag"};
  ShaderProgram lineProgram{"line.vert", "line.frag"};
  ShaderProgram backgroundProgram{"background.vert", "background.frag"};
  ShaderProgram overlayProgram{"overlay.vert", "overlay.frag"};
  ShaderProgram ghostProgram{"box_flat.vert", "box_flat.frag"};

  GLuint cubeVertices = 0, cubeIndices = 0;
  GLsizei cubeIndexCount = 0;
  // Three box streams (the figure, the overlay and the ghosts), each a VAO over the cube and its
  // own instances.
  static constexpr int kStreams = 3;
  static constexpr int kFigureStream = 0, kOverlayStream = 1, kGhostStream = 2;
  GLuint boxVao[kStreams] = {0, 0, 0};
  GLuint instanceBuffer[kStreams] = {0, 0, 0};
  std::size_t instanceCapacity[kStreams] = {0, 0, 0};
  GLuint lineVao = 0, lineBuffer = 0;
  std::size_t lineCapacity = 0;
  // The ground grid, rebuilt when its layout (the figure moved or changed size) or palette changes.
  GLuint gridVao = 0, gridBuffer = 0;
  std::size_t gridCapacity = 0;
  std::vector<scene::LineVertex> gridLines;
  std::optional<scene::GridLayout> gridLayout;
  scene::Palette gridPalette = scene::darkPalette();
  GLuint emptyVao = 0;
  // The 2D overlay: its triangles, tessellated on the CPU into a vector that only grows.
  GLuint overlayVao = 0, overlayBuffer = 0;
  std::size_t overlayCapacity = 0;
  std::vector<scene::OverlayVertex> overlayTriangles;

  Gl() {
    std::vector<CubeVertex> vertices;
    std::vector<unsigned short> indices;
    makeCube(vertices, indices);
    cubeIndexCount = static_cast<GLsizei>(indices.size());
    glGenBuffers(1, &cubeVertices);
    glBindBuffer(GL_ARRAY_BUFFER, cubeVertices);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(CubeVertex)), vertices.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &cubeIndices);

    glGenVertexArrays(kStreams, boxVao);
    glGenBuffers(kStreams, instanceBuffer);
    for (int stream = 0; stream < kStreams; ++stream) {
      glBindVertexArray(boxVao[stream]);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, cubeIndices);
      if (stream == 0) {
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned short)),
                     indices.data(), GL_STATIC_DRAW);
      }
      glBindBuffer(GL_ARRAY_BUFFER, cubeVertices);
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(CubeVertex), reinterpret_cast<void*>(offsetof(CubeVertex, position)));
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(CubeVertex), reinterpret_cast<void*>(offsetof(CubeVertex, normal)));
      glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer[stream]);
      for (int column = 0; column < 4; ++column) {
        const GLuint location = 2 + column;
        glEnableVertexAttribArray(location);
        glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, sizeof(scene::BoxInstance),
                              reinterpret_cast<void*>(offsetof(scene::BoxInstance, worldFromBox) + column * sizeof(glm::vec4)));
        glVertexAttribDivisor(location, 1);
      }
      glEnableVertexAttribArray(6);
      glVertexAttribPointer(6, 4, GL_FLOAT, GL_FALSE, sizeof(scene::BoxInstance), reinterpret_cast<void*>(offsetof(scene::BoxInstance, sizeAndId)));
      glVertexAttribDivisor(6, 1);
      glEnableVertexAttribArray(7);
      glVertexAttribPointer(7, 4, GL_FLOAT, GL_FALSE, sizeof(scene::BoxInstance), reinterpret_cast<void*>(offsetof(scene::BoxInstance, color)));
      glVertexAttribDivisor(7, 1);
    }

    glGenVertexArrays(1, &lineVao);
    glGenBuffers(1, &lineBuffer);
    glBindVertexArray(lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, lineBuffer);
    setupLineAttributes();

    glGenVertexArrays(1, &gridVao);
    glGenBuffers(1, &gridBuffer);
    glBindVertexArray(gridVao);
    glBindBuffer(GL_ARRAY_BUFFER, gridBuffer);
    setupLineAttributes();

    glGenVertexArrays(1, &overlayVao);
    glGenBuffers(1, &overlayBuffer);
    glBindVertexArray(overlayVao);
    glBindBuffer(GL_ARRAY_BUFFER, overlayBuffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(scene::OverlayVertex),
                          reinterpret_cast<void*>(offsetof(scene::OverlayVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(scene::OverlayVertex),
                          reinterpret_cast<void*>(offsetof(scene::OverlayVertex, color)));

    glGenVertexArrays(1, &emptyVao);
    glBindVertexArray(0);
  }

  ~Gl() {
    glDeleteVertexArrays(kStreams, boxVao);
    glDeleteBuffers(kStreams, instanceBuffer);
    glDeleteBuffers(1, &cubeVertices);
    glDeleteBuffers(1, &cubeIndices);
    glDeleteVertexArrays(1, &lineVao);
    glDeleteBuffers(1, &lineBuffer);
    glDeleteVertexArrays(1, &gridVao);
    glDeleteBuffers(1, &gridBuffer);
    glDeleteVertexArrays(1, &overlayVao);
    glDeleteBuffers(1, &overlayBuffer);
    glDeleteVertexArrays(1, &emptyVao);
  }

  void writeGrid(const scene::GridLayout& layout, const scene::Palette& palette) {
    scene::buildGridLines(layout, palette, gridLines);
    upload(gridBuffer, gridCapacity, gridLines.data(), gridLines.size() * sizeof(scene::LineVertex));
    gridLayout = layout;
    gridPalette = palette;
  }

  void drawBoxes(int stream, std::span<const scene::BoxInstance> boxes) {
    upload(instanceBuffer[stream], instanceCapacity[stream], boxes.data(), boxes.size_bytes());
    if (boxes.empty()) return;
    glBindVertexArray(boxVao[stream]);
    glDrawElementsInstanced(GL_TRIANGLES, cubeIndexCount, GL_UNSIGNED_SHORT, nullptr, static_cast<GLsizei>(boxes.size()));
  }

  void drawLines(std::span<const scene::LineVertex> vertices, GLenum mode) {
    if (vertices.empty()) return;
    upload(lineBuffer, lineCapacity, vertices.data(), vertices.size_bytes());
    glBindVertexArray(lineVao);
    glDrawArrays(mode, 0, static_cast<GLsizei>(vertices.size()));
  }
};

BoxRenderer::BoxRenderer() : gl_(std::make_unique<Gl>()) {}
BoxRenderer::~BoxRenderer() = default;

void BoxRenderer::draw(const scene::DrawList& list, const scene::OrbitCamera& camera, const FrameSettings& frame) {
  Gl& gl = *gl_;
  const float aspect = static_cast<float>(frame.width) / static_cast<float>(std::max(frame.height, 1));
  const glm::mat4 clipFromWorld = camera.clipFromWorld(aspect);
  const glm::mat3 worldFromView = glm::transpose(glm::mat3(camera.viewFromWorld()));

  // Everything stays inside the viewport rectangle, clears included.
  glViewport(frame.x, frame.y, frame.width, frame.height);
  glScissor(frame.x, frame.y, frame.width, frame.height);
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Background: no depth, behind everything.
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(gl.backgroundProgram.id());
  glUniform3fv(gl.backgroundProgram.uniform("uTop"), 1, glm::value_ptr(frame.palette.backgroundTop));
  glUniform3fv(gl.backgroundProgram.uniform("uBottom"), 1, glm::value_ptr(frame.palette.backgroundBottom));
  glBindVertexArray(gl.emptyVao);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glUseProgram(gl.lineProgram.id());
  glUniformMatrix4fv(gl.lineProgram.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  glUniform1f(gl.lineProgram.uniform("uPointSize"), 7.0f);
  glEnable(GL_BLEND);
  // Colour blends; the framebuffer's alpha stays opaque, so saved images have no see-through lines.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  if (frame.grid) {
    // The grid lies on the ground under everything: depth-tested, but it writes no depth, so
    // boxes resting on y = 0 cover it instead of fighting it.
    if (!(gl.gridLayout == frame.gridLayout) || !(frame.palette == gl.gridPalette)) {
      gl.writeGrid(frame.gridLayout, frame.palette);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(gl.gridVao);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(gl.gridLines.size()));
    glDepthMask(GL_TRUE);
  }

  // The boxes, lit from the camera's upper left (key) and lower right (fill).
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(gl.boxProgram.id());
  glUniformMatrix4fv(gl.boxProgram.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
  const glm::vec3 key = glm::normalize(worldFromView * glm::vec3(-0.45f, 0.65f, 0.6f));
  const glm::vec3 fill = glm::normalize(worldFromView * glm::vec3(0.6f, -0.2f, 0.5f));
  glUniform3fv(gl.boxProgram.uniform("uKeyDirection"), 1, glm::value_ptr(key));
  glUniform3fv(gl.boxProgram.uniform("uFillDirection"), 1, glm::value_ptr(fill));
  glUniform1f(gl.boxProgram.uniform("uAmbient"), 0.28f);
  gl.drawBoxes(Gl::kFigureStream, list.boxes.boxes());

  // Ghosts (the onion skin) over the figure, farthest in time first as the list holds them:
  // depth-tested so the live figure hides what lies behind it (and a ghost where the figure
  // stands), but writing no depth, so every ghost blends over the ones before it. Back faces are
  // culled so a box shows one layer of its tint, not two. Lit per vertex (box_flat.vert: the
  // same light, a flat colour per face), which on llvmpipe costs a third less than box.frag.
  // Pushed back in depth a little (polygon offset): a ghost face all but coplanar with the
  // figure's (a spine that barely moves) would otherwise z-fight it, a stipple over the chest.
  if (!list.ghosts.boxes().empty()) {
    glUseProgram(gl.ghostProgram.id());
    glUniformMatrix4fv(gl.ghostProgram.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
    glUniform3fv(gl.ghostProgram.uniform("uKeyDirection"), 1, glm::value_ptr(key));
    glUniform3fv(gl.ghostProgram.uniform("uFillDirection"), 1, glm::value_ptr(fill));
    glUniform1f(gl.ghostProgram.uniform("uAmbient"), 0.28f);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kGhostOffsetFactor, kGhostOffsetUnits);
    gl.drawBoxes(Gl::kGhostStream, list.ghosts.boxes());
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
  }

  // Bones and dots over the boxes, then the overlay boxes on a fresh depth buffer.
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(gl.lineProgram.id());
  gl.drawLines(list.lines, GL_LINES);
  gl.drawLines(list.dots, GL_POINTS);

  if (!list.overlay.boxes().empty()) {
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(gl.boxProgram.id());
    glUniform1f(gl.boxProgram.uniform("uAmbient"), 0.55f);
    gl.drawBoxes(Gl::kOverlayStream, list.overlay.boxes());
  }

  // The 2D overlay last, over everything (no depth), blended.
  if (!list.screen.empty()) {
    scene::tessellateOverlay(list.screen, gl.overlayTriangles);
    upload(gl.overlayBuffer, gl.overlayCapacity, gl.overlayTriangles.data(),
           gl.overlayTriangles.size() * sizeof(scene::OverlayVertex));
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glUseProgram(gl.overlayProgram.id());
    glUniform2f(gl.overlayProgram.uniform("uViewportSize"), static_cast<float>(frame.width), static_cast<float>(frame.height));
    glBindVertexArray(gl.overlayVao);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(gl.overlayTriangles.size()));
  }
  glBindVertexArray(0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
}

void BoxRenderer::drawIds(const scene::DrawList& list, const scene::OrbitCamera& camera, int width, int height) {
  Gl& gl = *gl_;
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  glViewport(0, 0, width, height);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(gl.idProgram.id());
  glUniformMatrix4fv(gl.idProgram.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(camera.clipFromWorld(aspect)));
  gl.drawBoxes(Gl::kFigureStream, list.boxes.boxes());  // the figure only: ghosts are never picked
  glBindVertexArray(0);
}

void clearWindow(int width, int height, glm::vec3 color) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(color.r, color.g, color.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace posekit::render
