#include "script/script.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <filesystem>

#include "posekit/math/conventions.hpp"
#include "ui/app_commands.hpp"

namespace posekit::script {
namespace {

struct CommandShape {
  std::string_view name;
  int args;
};

constexpr CommandShape kCommands[] = {
    {"open", 1},       {"open-pose", 1},  {"save-pose", 1},           {"select", 1},     {"select-none", 0},
    {"set", 2},        {"reset", 0},      {"reset-joint", 0},         {"undo", 0},       {"redo", 0},
    {"mirror", 1},     {"camera", 1},     {"frame", 0},               {"screenshot", 1}, {"screenshot-viewport", 1},
    {"id-pass", 1},    {"wait", 1},       {"quit", 0},
    {"frame", 1},      {"key", 0},        {"key-all", 0},             {"play", 0},       {"stop", 0},
    {"auto-key", 1},   {"open-anim", 1},  {"save-anim", 1},           {"delete-key", 1},
    {"dope-sheet", 1}, {"export", 1},     {"save-rig", 1},
};

// A finite number; a leading '+' is allowed.
std::optional<double> parseNumber(std::string_view text) {
  if (text.starts_with('+')) text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || !std::isfinite(value)) return std::nullopt;
  return value;
}

constexpr double kMaxWaitFrames = 100000;

}  // namespace

std::variant<Script, std::string> parseScript(std::string_view text, std::string_view displayName) {
  Script script{std::string(displayName), {}};
  std::istringstream in{std::string(text)};
  std::string raw;
  int number = 0;
  while (std::getline(in, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::istringstream words(raw);
    Line line{number, {}, {}};
    if (!(words >> line.command) || line.command[0] == '#') continue;
    for (std::string word; words >> word;) line.args.push_back(word);
    const auto where = std::string(displayName) + ":" + std::to_string(number) + ": ";
    // A command may have more than one shape ("frame" and "frame N").
    const CommandShape* shape = nullptr;
    bool fits = false;
    for (const CommandShape& c : kCommands) {
      if (c.name != line.command) continue;
      if (!shape) shape = &c;
      fits = fits || static_cast<int>(line.args.size()) == c.args;
    }
    if (!shape) return where + "unknown command \"" + line.command + "\"";
    if (!fits) {
      return where + line.command + " takes " + std::to_string(shape->args) + " argument" + (shape->args == 1 ? "" : "s") +
             ", found " + std::to_string(line.args.size());
    }
    if ((line.command == "frame" || line.command == "delete-key") && !line.args.empty() && !parseNumber(line.args[0])) {
      return where + line.command + ": \"" + line.args[0] + "\" is not a number";
    }
    if ((line.command == "auto-key" || line.command == "dope-sheet") && line.args[0] != "on" && line.args[0] != "off") {
      return where + line.command + ": expected on or off, found \"" + line.args[0] + "\"";
    }
    if (line.command == "set" && !parseNumber(line.args[1])) {
      return where + "set: \"" + line.args[1] + "\" is not a number";
    }
    if (line.command == "wait") {
      const auto frames = parseNumber(line.args[0]);
      if (!frames || *frames < 0 || *frames > kMaxWaitFrames || *frames != std::floor(*frames)) {
        return where + "wait: \"" + line.args[0] + "\" is not a whole number of frames from 0 to 100000";
      }
    }
    script.lines.push_back(std::move(line));
  }
  return script;
}

std::optional<std::string> Runner::step(ui::AppState& state, const Host& host) {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return std::nullopt;
  }
  if (next_ >= script_.lines.size()) return std::nullopt;
  const Line& line = script_.lines[next_++];
  const std::string where = script_.path + ":" + std::to_string(line.number) + ": ";
  const std::string& cmd = line.command;
  const auto arg = [&](std::size_t i) -> const std::string& { return line.args[i]; };
  // Commands report failure through the status line; a script stops at the first one.
  const auto check = [&](bool ok) -> std::optional<std::string> {
    if (ok) return std::nullopt;
    return where + (state.statusMessage.empty() ? cmd + " failed" : state.statusMessage);
  };
  const auto hostResult = [&](const std::optional<std::string>& error) -> std::optional<std::string> {
    if (error) return where + *error;
    return std::nullopt;
  };
  editor::Editor& editor = state.editor;

  if (cmd == "open") return check(ui::openRig(state, arg(0)));
  if (cmd == "open-pose") return check(ui::openPose(state, arg(0)));
  if (cmd == "save-pose") return check(ui::savePose(state, arg(0)));
  if (cmd == "select") return check(ui::selectJoint(state, arg(0)));
  if (cmd == "select-none") editor.select(std::nullopt);
  if (cmd == "set") return check(ui::setDof(state, arg(0), *parseNumber(arg(1))));
  if (cmd == "reset") editor.resetAll();
  if (cmd == "reset-joint") {
    if (!editor.selected()) return where + "reset-joint: no joint is selected";
    editor.resetJoint(*editor.selected());
  }
  if (cmd == "undo") editor.undo();
  if (cmd == "redo") editor.redo();
  if (cmd == "mirror") {
    if (arg(0) == "left-to-right") editor.mirror(MirrorMode::LeftToRight);
    else if (arg(0) == "right-to-left") editor.mirror(MirrorMode::RightToLeft);
    else if (arg(0) == "flip") editor.mirror(MirrorMode::Flip);
    else return where + "mirror: expected left-to-right, right-to-left or flip, found \"" + arg(0) + "\"";
  }
  if (cmd == "camera") {
    if (const auto preset = render::parseCameraPreset(arg(0))) {
      ui::applyCameraPreset(state, *preset);
    } else {
      // YAW,PITCH,DIST in degrees and metres, looking at the centre of the figure.
      std::vector<double> parts;
      std::string_view rest = arg(0);
      while (!rest.empty()) {
        const std::size_t comma = rest.find(',');
        const auto value = parseNumber(rest.substr(0, comma));
        if (!value) break;
        parts.push_back(*value);
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
      }
      if (parts.size() != 3 || !(parts[2] > 0)) {
        return where + "camera: expected front, back, left, right, side, top, three-quarter or YAW,PITCH,DIST";
      }
      state.camera.yaw = degreesToRadians(static_cast<float>(parts[0]));
      state.camera.pitch = degreesToRadians(static_cast<float>(parts[1]));
      ui::frameAll(state);
      state.camera.distance = static_cast<float>(parts[2]);
    }
  }
  if (cmd == "frame" && line.args.empty()) ui::frameAll(state);
  if (cmd == "frame" && !line.args.empty()) {
    ui::stop(state);
    editor.setFrame(*parseNumber(arg(0)));
  }
  if (cmd == "key") {
    if (!editor.selected()) return where + "key: no joint is selected (select one, or use key-all)";
    editor.keyJoint(*editor.selected());
  }
  if (cmd == "key-all") editor.keyAll();
  if (cmd == "delete-key") {
    if (!editor.selected()) return where + "delete-key: no joint is selected";
    const JointDesc& joint = editor.skeleton().joint(*editor.selected());
    bool any = false;
    for (int p = 0; p < joint.paramCount(); ++p) any = editor.deleteKey(joint.firstParam + p, *parseNumber(arg(0))) || any;
    if (!any) return where + "delete-key: " + joint.name + " has no key at frame " + arg(0);
  }
  if (cmd == "play") ui::play(state);
  if (cmd == "stop") ui::stop(state);
  if (cmd == "auto-key") editor.setAutoKey(arg(0) == "on");
  if (cmd == "dope-sheet") state.dopeSheet = arg(0) == "on";
  if (cmd == "open-anim") return check(ui::openAnimation(state, arg(0)));
  if (cmd == "save-anim") return check(ui::saveAnimation(state, arg(0)));
  if (cmd == "export") {
    if (std::filesystem::path(arg(0)).extension() == ".png") {
      state.pngExportPath = arg(0);
      return std::nullopt;
    }
    return check(ui::exportFigure(state, arg(0)));
  }
  if (cmd == "save-rig") return check(ui::saveRig(state, arg(0)));
  if (cmd == "screenshot") return hostResult(host.screenshot(arg(0)));
  if (cmd == "screenshot-viewport") return hostResult(host.screenshotViewport(arg(0)));
  if (cmd == "id-pass") return hostResult(host.idPass(arg(0)));
  if (cmd == "wait") waitFrames_ = static_cast<int>(*parseNumber(arg(0)));
  if (cmd == "quit") state.quit = true;
  return std::nullopt;
}

}  // namespace posekit::script
