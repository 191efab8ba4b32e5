#include "ui/app.hpp"

#include <chrono>
#include <cstdlib>
#include <iostream>

#include <glad/gl.h>
#include <imgui.h>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "platform/glfw_window.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/interchange.hpp"
#include "render/box_renderer.hpp"
#include "render/gl_loader.hpp"
#include "render/offscreen_target.hpp"
#include "script/script.hpp"
#include "ui/app_commands.hpp"
#include "ui/panels.hpp"
#include "ui/viewport.hpp"

namespace posekit::ui {
namespace {

// Anything ImGui saw this frame that may change what is drawn: then draw again soon.
bool hadInput(const ImGuiIO& io, ImVec2& lastMouse) {
  bool input = io.MousePos.x != lastMouse.x || io.MousePos.y != lastMouse.y || io.MouseWheel != 0.0f ||
               io.MouseWheelH != 0.0f || io.InputQueueCharacters.Size > 0;
  lastMouse = io.MousePos;
  for (bool down : io.MouseDown) input = input || down;
  for (bool down : io.KeysDown) input = input || down;
  return input;
}

std::string windowTitle(const AppState& state) {
  const auto& doc = state.editor.document();
  const std::string pose = doc.posePath.empty() ? "untitled pose" : doc.posePath.filename().string();
  const std::string anim = doc.animPath.empty() ? "" : " + " + doc.animPath.filename().string();
  const bool dirty = state.editor.dirty() || state.editor.animationDirty();
  return std::string(dirty ? "* " : "") + pose + anim + " - " + doc.rigPath.filename().string() + " - posekit";
}

std::vector<std::filesystem::path> findPresets() {
  std::vector<std::filesystem::path> presets;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(cli::assetDirectory() / "poses", ec)) {
    if (entry.path().extension() == ".json") presets.push_back(entry.path());
  }
  std::sort(presets.begin(), presets.end());
  return presets;
}

}  // namespace

int runApp(const AppOptions& options) {
  const auto startTime = std::chrono::steady_clock::now();
  auto figure = io::openFigureFile(options.rigPath);  // a rig, or a BVH or URDF to import
  if (!figure) {
    std::cerr << figure.error().toString() << '\n';
    return cli::kExitBadFile;
  }
  cli::printWarnings(figure.warnings(), std::cerr);
  const std::vector<std::string> openWarnings = figure.warnings();
  std::optional<script::Runner> runner;
  if (options.scriptPath) {
    const auto text = io::readTextFile(*options.scriptPath);
    if (!text) {
      std::cerr << text.error().toString() << '\n';
      return cli::kExitBadFile;
    }
    auto parsed = script::parseScript(text.value(), options.scriptPath->string());
    if (const auto* error = std::get_if<std::string>(&parsed)) {
      std::cerr << *error << '\n';
      return cli::kExitBadFile;
    }
    runner.emplace(std::move(std::get<script::Script>(parsed)));
  }

  AppState state(makeDocument(std::move(figure).value(), options.rigPath));
  if (!openWarnings.empty()) {  // an imported file's warnings show in the window too
    setStatus(state, "warning: " + openWarnings.front() +
                         (openWarnings.size() > 1 ? " (and " + std::to_string(openWarnings.size() - 1) + " more)" : ""),
              true);
  }
  const std::filesystem::path configDir = editor::configDirectory();
  state.settingsPath = configDir / "settings.ini";
  state.recoveryPath = configDir / "recovery.posekit";
  state.settings = editor::loadSettings(state.settingsPath);
  state.settings.addRecent(options.rigPath);
  setTheme(state, state.settings.lightTheme);
  state.scene.grid = state.settings.grid;
  state.scene.bones = state.scene.jointDots = state.settings.bones;
  state.localAxes = state.settings.localAxes;
  state.presets = findPresets();
  state.camera.applyPreset(render::CameraPreset::ThreeQuarter);
  state.frameRequested = true;
  if (options.posePath && !openPose(state, *options.posePath)) {
    std::cerr << state.statusMessage << '\n';
    return cli::kExitBadFile;
  }
  // A recovery file left by a session that did not end cleanly is offered once (not to scripts).
  if (!runner) state.offeredRecovery = editor::readRecovery(state.recoveryPath);

  // ImGui keeps its window layout here; the string outlives the window, which saves it on close.
  const std::string imguiIni = (configDir / "imgui.ini").string();
  std::error_code ec;
  std::filesystem::create_directories(configDir, ec);
  platform::GlfwWindow window(windowTitle(state), state.settings.windowWidth, state.settings.windowHeight);
  ImGui::GetIO().IniFilename = imguiIni.c_str();
  render::BoxRenderer renderer;
  render::DrawList drawList;
  // 4x multisampling, except on software GL (llvmpipe), where it would cost most of each frame.
  // POSEKIT_SAMPLES overrides.
  const bool softwareGl = render::glDescription().find("llvmpipe") != std::string::npos ||
                          render::glDescription().find("softpipe") != std::string::npos;
  const char* samplesEnv = std::getenv("POSEKIT_SAMPLES");
  const int samples = samplesEnv ? std::atoi(samplesEnv) : (softwareGl ? 0 : 4);
  std::unique_ptr<render::OffscreenTarget> sceneTarget;
  FileDialog dialog;
  ViewportDrag drag;
  ImVec2 lastMouse(-1, -1);
  int busyFrames = 2;
  int exitCode = cli::kExitOk;
  std::string lastTitle;
  bool firstFrame = true;
  // POSEKIT_REPORT_FRAMES=1 prints frame-time statistics at exit (bench/app_bench.sh uses it).
  const bool reportFrames = std::getenv("POSEKIT_REPORT_FRAMES") != nullptr;
  std::vector<double> frameTimes;
  bool imguiLight = false;  // ImGui starts dark

  const script::Host host{
      [&](const std::string& path) -> std::optional<std::string> {
        render::Image image;
        window.readFramebuffer(image, 0, 0, window.framebufferWidth(), window.framebufferHeight());
        return render::writePng(path, image);
      },
      [&](const std::string& path) -> std::optional<std::string> {
        render::Image image;
        const ViewportRect& vp = state.viewport;
        window.readFramebuffer(image, vp.x, vp.y, vp.width, vp.height);
        return render::writePng(path, image);
      },
      [&](const std::string& path) -> std::optional<std::string> {
        render::OffscreenTarget target(state.viewport.width, state.viewport.height, 0);
        render::DrawList ids;
        ids.boxes.addFigure(state.editor.skeleton(), state.fk.world, render::SceneOptions{});
        target.bind();
        renderer.drawIds(ids, state.camera, target.width(), target.height());
        render::Image image;
        target.readPixels(image);
        return render::writePng(path, image);
      },
  };

  while (!state.quit) {
    const auto frameStart = std::chrono::steady_clock::now();
    // Sleep until input when nothing is moving; keep drawing while the user interacts. A wait
    // that ends without an event draws nothing: only the recovery timer runs.
    const bool busy = busyFrames > 0 || runner || state.editor.dragging() || state.playing;
    const bool event = window.waitEvents(busy ? 0.0 : 2.0);
    if (busyFrames > 0) --busyFrames;
    if (!busy && !event && !window.closeRequested()) {
      maybeWriteRecovery(state, 10.0);
      continue;
    }
    if (window.closeRequested()) {
      window.cancelClose();
      requestQuit(state);
    }

    if (state.lightTheme != imguiLight) {  // the panels follow the viewport's theme
      imguiLight = state.lightTheme;
      if (imguiLight) ImGui::StyleColorsLight();
      else ImGui::StyleColorsDark();
    }
    window.beginFrame();
    const float scale = window.contentScale();
    const float ratio = window.pixelRatio();
    const ImGuiIO& io = ImGui::GetIO();
    const Layout layout = computeLayout(io.DisplaySize.x, io.DisplaySize.y, scale, state.dopeSheet);
    state.viewport = {static_cast<int>(layout.leftWidth * ratio), static_cast<int>(layout.menuHeight * ratio),
                      std::max(1, static_cast<int>((io.DisplaySize.x - layout.leftWidth - layout.rightWidth) * ratio)),
                      std::max(1, static_cast<int>((io.DisplaySize.y - layout.menuHeight - layout.statusHeight -
                                                    layout.timelineHeight) * ratio))};
    if (state.frameRequested) {
      state.frameRequested = false;
      frameAll(state);
    }

    state.hovered.reset();  // set again below by the viewport or a panel row under the mouse
    handleViewportInput(state, drag, ratio);
    drawMainMenu(state, dialog);
    drawHierarchyPanel(state, layout);
    drawJointPanel(state, layout);
    drawStatusBar(state, layout);
    drawTimelinePanel(state, layout);
    drawDialogs(state, dialog);
    handleShortcuts(state, dialog);
    if (!dialog.isOpen()) handleTimelineShortcuts(state);
    advancePlayback(state);
    refresh(state);
    maybeWriteRecovery(state, 10.0);

    drawList.clear();
    render::addFigureToDrawList(state.editor.skeleton(), state.fk.world, state.scene, drawList);
    render::FrameSettings frame;
    frame.width = state.viewport.width;
    frame.height = state.viewport.height;
    frame.x = state.viewport.x;
    frame.y = window.framebufferHeight() - state.viewport.y - state.viewport.height;
    frame.grid = state.scene.grid;
    frame.palette = state.scene.palette;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, window.framebufferWidth(), window.framebufferHeight());
    const glm::vec3 clear = state.scene.palette.backgroundBottom;
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (samples > 0) {
      // Draw the 3D view multisampled into its own target, then resolve it into the window.
      if (!sceneTarget || sceneTarget->width() != frame.width || sceneTarget->height() != frame.height) {
        sceneTarget = std::make_unique<render::OffscreenTarget>(frame.width, frame.height, samples);
      }
      const int x = frame.x, y = frame.y;
      frame.x = frame.y = 0;
      sceneTarget->bind();
      renderer.draw(drawList, state.camera, frame);
      sceneTarget->blitToWindow(x, y);
    } else {
      renderer.draw(drawList, state.camera, frame);
    }
    if (!state.pngExportPath.empty()) {
      // File > Export > PNG: the 3D view as it is, drawn again without the panels over it.
      render::OffscreenTarget target(frame.width, frame.height, 4);
      render::FrameSettings pngFrame = frame;
      pngFrame.x = pngFrame.y = 0;
      target.bind();
      renderer.draw(drawList, state.camera, pngFrame);
      render::Image image;
      target.readPixels(image);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, window.framebufferWidth(), window.framebufferHeight());
      const auto error = render::writePng(state.pngExportPath, image);
      setStatus(state, error ? *error : "Exported the view to " + state.pngExportPath.string(), error.has_value());
      state.pngExportPath.clear();
    }
    window.renderUi();

    if (runner && !runner->done()) {
      if (const auto error = runner->step(state, host)) {
        std::cerr << *error << '\n';
        exitCode = cli::kExitBadFile;
        state.quit = true;
      }
    }
    if (!state.screenshotPath.empty() && !dialog.isOpen()) {
      render::Image image;
      window.readFramebuffer(image, 0, 0, window.framebufferWidth(), window.framebufferHeight());
      const auto error = render::writePng(state.screenshotPath, image);
      setStatus(state, error ? *error : "Saved " + state.screenshotPath.string(), error.has_value());
      state.screenshotPath.clear();
    }
    window.swapBuffers();

    if (firstFrame) {
      firstFrame = false;
      if (std::getenv("POSEKIT_REPORT_STARTUP")) {
        std::cerr << "posekit: first frame after "
                  << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - startTime).count()
                  << " ms\n";
      }
    }
    if (event || hadInput(io, lastMouse) || state.editor.dragging()) busyFrames = 3;
    const std::string title = windowTitle(state);
    if (title != lastTitle) {
      window.setTitle(title);
      lastTitle = title;
    }
    state.frameMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
    if (reportFrames) frameTimes.push_back(state.frameMilliseconds);
  }
  if (reportFrames && !frameTimes.empty()) {
    std::vector<double> sorted = frameTimes;
    std::sort(sorted.begin(), sorted.end());
    double total = 0;
    for (double t : frameTimes) total += t;
    std::cerr << "posekit: " << frameTimes.size() << " frames, median " << sorted[sorted.size() / 2] << " ms, mean "
              << total / static_cast<double>(frameTimes.size()) << " ms, slowest " << sorted.back() << " ms\n";
  }

  state.settings.windowWidth = window.windowWidth();
  state.settings.windowHeight = window.windowHeight();
  state.settings.lightTheme = state.lightTheme;
  state.settings.grid = state.scene.grid;
  state.settings.bones = state.scene.bones;
  state.settings.localAxes = state.localAxes;
  if (const auto error = editor::saveSettings(state.settingsPath, state.settings)) std::cerr << "warning: " << *error << '\n';
  // A clean exit: the user saved or chose to discard, so the recovery file has done its job.
  removeRecovery(state);
  return exitCode;
}

}  // namespace posekit::ui
