#include "app.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

#include "cli/cli.hpp"
#include "cli/cli_support.hpp"
#include "editor/app_files.hpp"
#include "editor/session.hpp"
#include "editor/view.hpp"
#include "platform/glfw_window.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/interchange.hpp"
#include "render/box_renderer.hpp"
#include "render/gl_loader.hpp"
#include "render/offscreen_target.hpp"
#include "scene/motion_trail.hpp"
#include "script/script.hpp"
#include "ui/ui.hpp"
#include "window_thumbnails.hpp"

namespace posekit::app {
namespace {

constexpr std::chrono::seconds kRecoveryInterval{10};

std::string windowTitle(const editor::Session& session) {
  const auto& doc = session.document();
  const std::string pose = doc.posePath.empty() ? "untitled pose" : doc.posePath.filename().string();
  const std::string animation = doc.animationPath.empty() ? "" : " + " + doc.animationPath.filename().string();
  return std::string(session.unsaved() ? "* " : "") + pose + animation + " - " + doc.rigPath.filename().string() + " - posekit";
}

std::vector<std::filesystem::path> findPresets(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> presets;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (entry.path().extension() == ".json") presets.push_back(entry.path());
  }
  std::sort(presets.begin(), presets.end());
  return presets;
}

// 4x multisampling, except on software GL (llvmpipe), where it would cost most of each frame.
// POSEKIT_SAMPLES overrides.
int sceneSamples(const std::string& gl) {
  if (const char* env = std::getenv("POSEKIT_SAMPLES")) return std::atoi(env);
  const bool software = gl.find("llvmpipe") != std::string::npos || gl.find("softpipe") != std::string::npos;
  return software ? 0 : 4;
}

// Frame times for POSEKIT_REPORT_FRAMES=1 (bench/app_bench.sh), printed at exit.
void reportFrameTimes(std::vector<double> times) {
  if (times.empty()) return;
  double total = 0;
  for (double t : times) total += t;
  std::sort(times.begin(), times.end());
  std::cerr << "posekit: " << times.size() << " frames, median " << times[times.size() / 2] << " ms, mean "
            << total / static_cast<double>(times.size()) << " ms, slowest " << times.back() << " ms\n";
}

}  // namespace

struct App::State {
  std::chrono::steady_clock::time_point startTime = std::chrono::steady_clock::now();
  std::filesystem::path configFolder;
  editor::Settings settings;
  int savedSelectionSetsRevision = 0;  // the session's selection sets as settings.ini last got them
  std::optional<editor::Session> session;
  editor::View view;
  ui::UiState ui;
  std::optional<script::Runner> runner;
  script::Host host;
  std::unique_ptr<platform::GlfwWindow> window;
  std::unique_ptr<render::BoxRenderer> renderer;
  std::unique_ptr<render::OffscreenTarget> sceneTarget;  // the multisampled 3D view, when samples > 0
  std::unique_ptr<WindowThumbnails> thumbnails;          // the Poses panel's (needs the window's context)
  scene::DrawList drawList;
  scene::OnionSkin onionSkin;  // the ghosts' buffers, rebuilt every drawn frame
  int samples = 0;
  int busyFrames = 2;
  int exitCode = cli::kExitOk;
  std::string lastTitle;
  bool firstFrame = true;
  bool imguiLight = false;  // ImGui starts dark
  bool reportFrames = false;
  std::vector<double> frameTimes;

  void drawView(const render::FrameSettings& frame);
  void exportPng(const render::FrameSettings& frame);
  void saveScreenshot();
  scene::Image readViewport() const;
};

App::App() : state_(std::make_unique<State>()) {}
App::~App() = default;

std::optional<int> App::init(const AppOptions& options) {
  State& s = *state_;
  auto figure = io::openFigureFile(options.rigPath);  // a rig, or a BVH or URDF to import
  if (!figure) {
    std::cerr << figure.error().toString() << '\n';
    return cli::kExitBadFile;
  }
  cli::printWarnings(figure.warnings(), std::cerr);
  const std::vector<std::string> openWarnings = figure.warnings();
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
    s.runner.emplace(std::move(std::get<script::Script>(parsed)));
  }

  s.configFolder = editor::configDirectory();
  s.session.emplace(editor::makeDocument(std::move(figure).value(), options.rigPath), s.configFolder / "recovery.posekit");
  editor::Session& session = *s.session;
  if (!openWarnings.empty()) session.setStatus(editor::warningSummary(openWarnings), true);  // shown in the window too
  s.settings = editor::loadSettings(s.configFolder / "settings.ini");
  editor::addRecentFile(s.settings.recentFiles, options.rigPath);
  session.setRecentFiles(s.settings.recentFiles);
  s.view.setTheme(s.settings.lightTheme);
  s.view.scene.grid = s.settings.grid;
  s.view.scene.bones = s.view.scene.jointDots = s.settings.bones;
  s.view.localAxes = s.settings.localAxes;
  s.view.panels = s.settings.panels;
  s.view.onionSkin = s.settings.onionSkin;
  s.view.jointLimits = s.settings.jointLimits;
  s.view.follow = s.settings.follow;
  s.view.showKeys = s.settings.showKeys;
  s.view.motionTrails.on = s.settings.trails;
  s.view.motionTrails.allJoints = s.settings.trailsAllJoints;
  s.view.motionTrails.wholeRange = s.settings.trailsWholeRange;
  s.view.motionTrails.halfWidth = s.settings.trailFrames;
  s.ui.showSelectionSets = s.settings.selectionSetsPanel;
  session.setAutoImportScale(s.settings.autoImportScale);
  session.setAllSelectionSets(s.settings.selectionSets);
  if (options.posePath && !session.openPose(*options.posePath)) {
    std::cerr << session.status().message << '\n';
    return cli::kExitBadFile;
  }
  // A recovery file left by a session that did not end cleanly is offered once (not to scripts).
  if (!s.runner) s.ui.offeredRecovery = editor::readRecovery(s.configFolder / "recovery.posekit");
  s.ui.posesFolder = options.assetFolder / "poses";
  s.ui.animsFolder = options.assetFolder / "anims";
  s.ui.presets = findPresets(s.ui.posesFolder);
  s.ui.poses.library = editor::PoseLibrary(editor::defaultLibraryFolders(s.ui.posesFolder, s.configFolder));
  s.ui.poses.show = s.settings.poseLibrary;
  s.ui.poses.blend = s.settings.poseBlend;

  std::error_code ec;
  std::filesystem::create_directories(s.configFolder, ec);
  s.window = std::make_unique<platform::GlfwWindow>(windowTitle(session), s.settings.windowWidth, s.settings.windowHeight);
  s.window->setUiSettingsFile((s.configFolder / "imgui.ini").string());
  s.renderer = std::make_unique<render::BoxRenderer>();
  s.thumbnails = std::make_unique<WindowThumbnails>();
  s.ui.poses.thumbnails = s.thumbnails.get();
  s.ui.glDescription = render::glDescription();
  s.samples = sceneSamples(s.ui.glDescription);
  s.reportFrames = std::getenv("POSEKIT_REPORT_FRAMES") != nullptr;

  const auto writeImage = [](const std::string& path, const scene::Image& image) { return scene::writePng(path, image); };
  s.host.screenshot = [&s, writeImage](const std::string& path) {
    scene::Image image;
    s.window->readFramebuffer(image, 0, 0, s.window->framebufferWidth(), s.window->framebufferHeight());
    return writeImage(path, image);
  };
  s.host.screenshotViewport = [&s, writeImage](const std::string& path) { return writeImage(path, s.readViewport()); };
  s.host.idPass = [&s, writeImage](const std::string& path) {
    render::OffscreenTarget target(s.view.viewport.width, s.view.viewport.height, 0);
    scene::DrawList ids;
    ids.boxes.addFigure(s.session->skeleton(), s.session->fk().world, scene::SceneOptions{});
    target.bind();
    s.renderer->drawIds(ids, s.view.camera, target.width(), target.height());
    scene::Image image;
    target.readPixels(image);
    return writeImage(path, image);
  };
  s.host.windowSize = [&s] { return script::WindowSize{s.window->windowWidth(), s.window->windowHeight(), s.window->pixelRatio()}; };
  s.host.exportPng = [&s](const std::string& path) -> std::optional<std::string> {
    s.ui.pngExportPath = path;  // drawn in this frame's render step
    return std::nullopt;
  };
  return std::nullopt;
}

scene::Image App::State::readViewport() const {
  scene::Image image;
  const editor::ViewportRect& vp = view.viewport;
  window->readFramebuffer(image, vp.x, vp.y, vp.width, vp.height);
  return image;
}

void App::State::drawView(const render::FrameSettings& frame) {
  render::clearWindow(window->framebufferWidth(), window->framebufferHeight(), view.scene.palette.backgroundBottom);
  if (samples == 0) {
    renderer->draw(drawList, view.camera, frame);
    return;
  }
  // Draw the 3D view multisampled into its own target, then resolve it into the window.
  if (!sceneTarget || sceneTarget->width() != frame.width || sceneTarget->height() != frame.height) {
    sceneTarget = std::make_unique<render::OffscreenTarget>(frame.width, frame.height, samples);
  }
  render::FrameSettings inTarget = frame;
  inTarget.x = inTarget.y = 0;
  sceneTarget->bind();
  renderer->draw(drawList, view.camera, inTarget);
  sceneTarget->blitToWindow(frame.x, frame.y);
}

void App::State::exportPng(const render::FrameSettings& frame) {
  // File > Export > PNG: the 3D view as it is, drawn again without the panels over it.
  render::OffscreenTarget target(frame.width, frame.height, 4);
  render::FrameSettings inTarget = frame;
  inTarget.x = inTarget.y = 0;
  target.bind();
  renderer->draw(drawList, view.camera, inTarget);
  scene::Image image;
  target.readPixels(image);
  const auto error = scene::writePng(ui.pngExportPath, image);
  session->setStatus(error ? *error : "Exported the view to " + ui.pngExportPath.string(), error.has_value());
  ui.pngExportPath.clear();
}

void App::State::saveScreenshot() {
  scene::Image image;
  window->readFramebuffer(image, 0, 0, window->framebufferWidth(), window->framebufferHeight());
  const auto error = scene::writePng(ui.screenshotPath, image);
  session->setStatus(error ? *error : "Saved " + ui.screenshotPath.string(), error.has_value());
  ui.screenshotPath.clear();
}

bool App::frame() {
  State& s = *state_;
  editor::Session& session = *s.session;
  if (session.quitting()) return false;
  const auto frameStart = std::chrono::steady_clock::now();
  // Sleep until input when nothing is moving; keep drawing while the user interacts. A wait
  // that ends without an event draws nothing: only the recovery timer runs.
  const bool busy = s.busyFrames > 0 || s.runner || session.editor().dragging() || session.playing();
  const bool event = s.window->waitEvents(busy ? 0.0 : 2.0);
  if (s.busyFrames > 0) --s.busyFrames;
  if (!busy && !event && !s.window->closeRequested()) {
    session.maybeWriteRecovery(editor::Clock::now(), kRecoveryInterval);
    return true;
  }
  if (s.window->closeRequested()) {
    s.window->cancelClose();
    session.requestQuit();
  }
  if (s.view.lightTheme != s.imguiLight) {  // the panels follow the viewport's theme
    s.imguiLight = s.view.lightTheme;
    ui::applyImGuiTheme(s.imguiLight);
  }

  s.window->beginFrame();
  s.ui.keys.presses.clear();  // this frame's, from the window's key callback (ImGui misses quick taps)
  for (const platform::KeyDown& down : s.window->takeKeyDowns()) s.ui.keys.presses.push_back({down.key, down.mods, down.repeat});
  ui::Context context{session, s.view, s.ui};
  ui::drawUi(context, s.window->contentScale(), s.window->pixelRatio());
  if (session.consumeRigOpened()) editor::showNewFigure(s.view, session);  // sized to it and framed
  session.advancePlayback(editor::Clock::now());
  session.refresh();
  editor::trackFigure(s.view, session);  // the grid under the root; the camera with it when following
  s.view.sync(session.editor());
  session.maybeWriteRecovery(editor::Clock::now(), kRecoveryInterval);
  // Selection sets are the user's work too: settings.ini gets them as soon as they change, not only
  // at a clean exit (the recovery file holds them only while the document has unsaved work).
  if (session.selectionSetsRevision() != s.savedSelectionSetsRevision) {
    s.savedSelectionSetsRevision = session.selectionSetsRevision();
    s.settings.selectionSets = session.allSelectionSets();
    if (const auto error = editor::saveSettings(s.configFolder / "settings.ini", s.settings)) std::cerr << "warning: " << *error << '\n';
  }

  // A few of the Poses panel's thumbnails (at most ~8 ms a frame), drawn in the window's context;
  // frames keep coming while more wait.
  if (s.thumbnails->process(session.document().skeleton, *s.renderer, 8.0)) s.busyFrames = std::max(s.busyFrames, 2);

  s.drawList.clear();
  scene::addFigureToDrawList(session.skeleton(), session.fk().world, s.view.scene, s.drawList);
  if (s.view.onionSkin.enabled) {  // sampled and FK'd again each drawn frame: edits show at once
    const editor::Editor& editor = session.editor();
    // Each ghost as scrubbing to its frame would pose the figure (limits, Ignore limits and
    // unanimated DOFs as Editor::poseAt treats them), like the motion trails.
    const scene::GhostSampler sample = [&editor](double frame, std::span<float> params) { editor.poseAt(frame, params); };
    s.onionSkin.build(session.skeleton(), editor.animation(), editor.frame(), s.view.onionSkin, s.view.scene.palette,
                      sample, s.drawList.ghosts, session.fk().world);
  }
  {
    // Motion trails from this frame's document (edits and the playhead included), in the 3D view
    // under the panels and the gizmo.
    editor::updateMotionTrails(s.view.motionTrails, session.editor(), session.editor().selection());
    scene::drawMotionTrails(s.view.motionTrails.trails, s.view.camera,
                            glm::vec2(s.view.viewport.width, s.view.viewport.height), s.drawList.screen);
  }
  render::FrameSettings frame;
  frame.width = s.view.viewport.width;
  frame.height = s.view.viewport.height;
  frame.x = s.view.viewport.x;
  frame.y = s.window->framebufferHeight() - s.view.viewport.y - s.view.viewport.height;  // GL counts from the bottom
  frame.grid = s.view.scene.grid;
  frame.palette = s.view.scene.palette;
  frame.gridLayout = s.view.scene.gridLayout;
  s.drawView(frame);
  if (!s.ui.pngExportPath.empty()) s.exportPng(frame);
  s.window->renderUi();

  if (s.runner && !s.runner->done()) {
    if (const auto error = s.runner->step(session, s.view, s.host)) {
      std::cerr << *error << '\n';
      s.exitCode = cli::kExitBadFile;
      session.quitNow();
    }
  }
  if (!s.ui.screenshotPath.empty() && !s.ui.dialog.isOpen()) s.saveScreenshot();
  s.window->swapBuffers();

  if (s.firstFrame) {
    s.firstFrame = false;
    if (std::getenv("POSEKIT_REPORT_STARTUP")) {
      std::cerr << "posekit: first frame after "
                << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s.startTime).count() << " ms\n";
    }
  }
  if (s.window->uiHadInput() || event || session.editor().dragging()) s.busyFrames = 3;
  const std::string title = windowTitle(session);
  if (title != s.lastTitle) {
    s.window->setTitle(title);
    s.lastTitle = title;
  }
  s.ui.frameMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count();
  if (s.reportFrames) s.frameTimes.push_back(s.ui.frameMilliseconds);
  return !session.quitting();
}

int App::shutdown() {
  State& s = *state_;
  if (s.reportFrames) reportFrameTimes(s.frameTimes);
  if (s.window) {
    s.settings.windowWidth = s.window->windowWidth();
    s.settings.windowHeight = s.window->windowHeight();
  }
  s.settings.lightTheme = s.view.lightTheme;
  s.settings.grid = s.view.scene.grid;
  s.settings.bones = s.view.scene.bones;
  s.settings.localAxes = s.view.localAxes;
  s.settings.panels = s.view.panels;
  s.settings.onionSkin = s.view.onionSkin;
  s.settings.jointLimits = s.view.jointLimits;
  s.settings.follow = s.view.follow;
  s.settings.showKeys = s.view.showKeys;
  s.settings.trails = s.view.motionTrails.on;
  s.settings.trailsAllJoints = s.view.motionTrails.allJoints;
  s.settings.trailsWholeRange = s.view.motionTrails.wholeRange;
  s.settings.trailFrames = s.view.motionTrails.halfWidth;
  s.settings.selectionSetsPanel = s.ui.showSelectionSets;
  if (s.session) s.settings.autoImportScale = s.session->autoImportScale();
  s.settings.poseLibrary = s.ui.poses.show;
  s.settings.poseBlend = s.ui.poses.blend;
  if (s.session) s.settings.recentFiles = s.session->recentFiles();
  if (s.session) s.settings.selectionSets = s.session->allSelectionSets();
  if (const auto error = editor::saveSettings(s.configFolder / "settings.ini", s.settings)) std::cerr << "warning: " << *error << '\n';
  // A clean exit: the user saved or chose to discard, so the recovery file has done its job.
  if (s.session) s.session->removeRecovery();
  return s.exitCode;
}

int runApp(const AppOptions& options) {
  App app;
  if (const auto exitCode = app.init(options)) return *exitCode;
  while (app.frame()) {
  }
  return app.shutdown();
}

}  // namespace posekit::app
