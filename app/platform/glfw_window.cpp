#include "platform/glfw_window.hpp"

#include <stdexcept>

#include <glad/gl.h>
// glad first: GLFW must not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "render/gl_loader.hpp"

namespace posekit::platform {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown error";
}

}  // namespace

GlfwWindow::GlfwWindow(const std::string& title, int width, int height) {
  if (!glfwInit()) throw std::runtime_error("cannot start GLFW: " + lastGlfwError());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the 3D view multisamples in its own framebuffer (app/app.cpp)
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string error = lastGlfwError();
    glfwTerminate();
    throw std::runtime_error("cannot open a window with OpenGL 3.3: " + error);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  const std::string glError = render::initGl(reinterpret_cast<render::GlProcLoader>(&glfwGetProcAddress));
  if (!glError.empty()) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw std::runtime_error(glError);
  }

  float xScale = 1.0f, yScale = 1.0f;
  glfwGetWindowContentScale(window_, &xScale, &yScale);
  contentScale_ = std::max(1.0f, std::max(xScale, yScale));

  // Callbacks that note that something happened, so the frame loop can tell input from a
  // timeout, and the key callback keeps every key that goes down (GlfwWindow::takeKeyDowns).
  // Installed before ImGui's backend, which keeps and calls them before its own.
  glfwSetWindowUserPointer(window_, &inbox_);
  static const auto inboxOf = [](GLFWwindow* w) -> Inbox& { return *static_cast<Inbox*>(glfwGetWindowUserPointer(w)); };
  static const auto noteEvent = [](GLFWwindow* w) { inboxOf(w).eventSeen = true; };
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double, double) { noteEvent(w); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int, int, int) { noteEvent(w); });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { noteEvent(w); });
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    Inbox& inbox = inboxOf(w);
    inbox.eventSeen = true;
    if (key != GLFW_KEY_UNKNOWN && (action == GLFW_PRESS || action == GLFW_REPEAT)) {
      inbox.keyDowns.push_back({key, mods, action == GLFW_REPEAT});
    }
  });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned int) { noteEvent(w); });
  glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { noteEvent(w); });
  glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { noteEvent(w); });
  glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) { noteEvent(w); });
  glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { noteEvent(w); });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) { noteEvent(w); });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  ImFontConfig font;
  font.SizePixels = 13.0f * contentScale_;
  io.Fonts->AddFontDefault(&font);
  ImGui::GetStyle().ScaleAllSizes(contentScale_);
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

GlfwWindow::~GlfwWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlfwWindow::waitEvents(double timeoutSeconds) {
  inbox_.eventSeen = false;
  if (timeoutSeconds <= 0.0) glfwPollEvents();
  else glfwWaitEventsTimeout(timeoutSeconds);
  return inbox_.eventSeen;
}

bool GlfwWindow::closeRequested() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::cancelClose() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }
void GlfwWindow::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void GlfwWindow::beginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void GlfwWindow::renderUi() {
  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, framebufferWidth(), framebufferHeight());
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void GlfwWindow::swapBuffers() { glfwSwapBuffers(window_); }

int GlfwWindow::framebufferWidth() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwWindow::framebufferHeight() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

int GlfwWindow::windowWidth() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return w;
}

int GlfwWindow::windowHeight() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return h;
}

float GlfwWindow::pixelRatio() const {
  return windowWidth() > 0 ? static_cast<float>(framebufferWidth()) / static_cast<float>(windowWidth()) : 1.0f;
}

void GlfwWindow::readFramebuffer(scene::Image& out, int x, int y, int width, int height) const {
  // (x, y) is from the top-left; GL counts rows from the bottom.
  const int glY = framebufferHeight() - y - height;
  out.width = width;
  out.height = height;
  out.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, glY, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
  for (int row = 0; row < height / 2; ++row) {
    std::swap_ranges(out.rgba.begin() + row * rowBytes, out.rgba.begin() + (row + 1) * rowBytes,
                     out.rgba.begin() + (height - 1 - row) * rowBytes);
  }
  for (std::size_t i = 3; i < out.rgba.size(); i += 4) out.rgba[i] = 255;  // the window has no alpha to keep
}

void GlfwWindow::setUiSettingsFile(const std::string& path) {
  uiSettingsFile_ = path;
  ImGui::GetIO().IniFilename = uiSettingsFile_.c_str();
}

bool GlfwWindow::uiHadInput() {
  const ImGuiIO& io = ImGui::GetIO();
  bool input = io.MousePos.x != lastMouseX_ || io.MousePos.y != lastMouseY_ || io.MouseWheel != 0.0f ||
               io.MouseWheelH != 0.0f || io.InputQueueCharacters.Size > 0;
  lastMouseX_ = io.MousePos.x;
  lastMouseY_ = io.MousePos.y;
  for (bool down : io.MouseDown) input = input || down;
  for (bool down : io.KeysDown) input = input || down;
  return input;
}

std::vector<KeyDown> GlfwWindow::takeKeyDowns() {
  std::vector<KeyDown> taken;
  taken.swap(inbox_.keyDowns);
  return taken;
}

}  // namespace posekit::platform
