#pragma once
// The desktop window: GLFW with an OpenGL 3.3 core context (single-sampled: the 3D view
// multisamples in its own framebuffer), and Dear ImGui's context with its GLFW and OpenGL3
// backends. The only file that calls GLFW (the panels use its key codes).

#include <string>
#include <vector>

#include "scene/image.hpp"

struct GLFWwindow;

namespace posekit::platform {

// A key going down, as GLFW's key callback reports it: GLFW_KEY_*, the GLFW_MOD_* bits held then,
// and whether it is the system's auto-repeat of a held key.
struct KeyDown {
  int key = 0;
  int mods = 0;
  bool repeat = false;
};

class GlfwWindow {
 public:
  // Opens the window; throws std::runtime_error when there is no display or no GL 3.3.
  GlfwWindow(const std::string& title, int width, int height);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  // Sleeps until input arrives or `timeoutSeconds` pass (0 polls), so an idle window costs no CPU.
  // Returns true when any window event (input, resize, expose) arrived.
  bool waitEvents(double timeoutSeconds);
  bool closeRequested() const;
  void cancelClose();  // the user chose to keep working after asking to close
  void setTitle(const std::string& title);

  void beginFrame();   // starts an ImGui frame
  void renderUi();     // draws ImGui over the scene into the back buffer
  void swapBuffers();  // shows the frame

  int framebufferWidth() const;
  int framebufferHeight() const;
  int windowWidth() const;
  int windowHeight() const;
  float contentScale() const { return contentScale_; }  // 1 on ordinary screens, 2 on high-DPI
  // Framebuffer pixels per window coordinate (mouse positions are in window coordinates).
  float pixelRatio() const;

  // The back buffer as drawn so far this frame (call before swapBuffers), top row first.
  void readFramebuffer(scene::Image& out, int x, int y, int width, int height) const;

  // Where ImGui keeps its window layout (saved when the window closes).
  void setUiSettingsFile(const std::string& path);
  // True when ImGui saw input this frame that may change what is drawn (mouse moved or held,
  // wheel, keys held, text typed): then draw again soon.
  bool uiHadInput();
  // Every key that went down since the last call, in order. ImGui's backend keeps only each key's
  // state at the frame, so a key pressed and released between two frames is seen only here.
  std::vector<KeyDown> takeKeyDowns();

 private:
  GLFWwindow* window_ = nullptr;
  std::string uiSettingsFile_;
  float lastMouseX_ = -1, lastMouseY_ = -1;
  float contentScale_ = 1.0f;
  // Set by the callbacks installed before ImGui's, which call them in turn.
  struct Inbox {
    bool eventSeen = false;
    std::vector<KeyDown> keyDowns;
  };
  Inbox inbox_;
};

}  // namespace posekit::platform
