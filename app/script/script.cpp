#include "script/script.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "posekit/io/parse_number.hpp"
#include "probe.hpp"

namespace posekit::script {
namespace {

constexpr double kMaxWaitFrames = 100000;
constexpr double kDefaultFileWaitSeconds = 60;
constexpr double kMaxFileWaitSeconds = 3600;

// Everything a line acts on. Runs return an error without the "FILE:LINE: " prefix.
struct Env {
  editor::Session& session;
  editor::View& view;
  const Host& host;
  Runner& runner;
  const Line& line;

  const std::string& arg(std::size_t i) const { return line.args[i]; }
  double number(std::size_t i) const { return *io::parseNumber(line.args[i]); }  // checked when parsed
  // A session command's result: its status message when it failed.
  std::optional<std::string> check(bool ok) const {
    if (ok) return std::nullopt;
    return session.status().message.empty() ? line.command + " failed" : session.status().message;
  }
  editor::Editor& editor() const { return session.editor(); }
};

using Result = std::optional<std::string>;

// Checks a line's arguments when the script is parsed; nullopt when they are fine.
using ArgCheck = Result (*)(const Line& line);

Result firstIsNumber(const Line& line) {
  if (io::parseNumber(line.args[0])) return std::nullopt;
  return line.command + ": \"" + line.args[0] + "\" is not a number";
}
Result secondIsNumber(const Line& line) {
  if (io::parseNumber(line.args[1])) return std::nullopt;
  return line.command + ": \"" + line.args[1] + "\" is not a number";
}
Result onOrOff(const Line& line) {
  if (line.args[0] == "on" || line.args[0] == "off") return std::nullopt;
  return line.command + ": expected on or off, found \"" + line.args[0] + "\"";
}
Result importScaleArg(const Line& line) {
  const auto scale = io::parseNumber(line.args[0]);
  if (line.args[0] == "auto" || (scale && *scale > 0.0 && std::isfinite(*scale))) return std::nullopt;
  return "import-scale: expected auto or a number above 0, found \"" + line.args[0] + "\"";
}
Result importScale(Env& env) {
  const bool automatic = env.arg(0) == "auto";
  env.session.setAutoImportScale(automatic);
  if (!automatic) env.session.importOptions().bvh.scale = env.number(0);
  return std::nullopt;
}
Result wholeFrames(const Line& line) {
  const auto frames = io::parseNumber(line.args[0]);
  if (frames && *frames >= 0 && *frames <= kMaxWaitFrames && *frames == std::floor(*frames)) return std::nullopt;
  return "wait: \"" + line.args[0] + "\" is not a whole number of frames from 0 to 100000";
}

Result fileWaitSeconds(const Line& line) {
  const auto seconds = io::parseNumber(line.args[1]);
  if (seconds && *seconds > 0 && *seconds <= kMaxFileWaitSeconds) return std::nullopt;
  return "wait-file: \"" + line.args[1] + "\" is not a number of seconds above 0 and at most 3600";
}

Result probe(Env& env) {
  if (!env.host.windowSize) return std::string("probe: there is no window to probe");
  env.session.refresh();  // FK as the pose stands now
  return writeProbe(env.arg(0), env.session, env.view, env.host.windowSize());
}

Result secondIsPoint(const Line& line) {
  double xyz[3];
  if (io::parseNumbers(line.args[1], xyz)) return std::nullopt;
  return line.command + ": expected X,Y,Z in metres, found \"" + line.args[1] + "\"";
}

Result ik(Env& env) {
  double xyz[3];
  io::parseNumbers(env.arg(1), xyz);  // checked when parsed
  return env.check(env.session.ikTo(env.arg(0), glm::vec3(xyz[0], xyz[1], xyz[2])));
}

Result selected(const Env& env, std::string_view what, JointIndex& joint) {
  if (const auto s = env.editor().selected()) {
    joint = *s;
    return std::nullopt;
  }
  return std::string(what);
}

// randomize SEED joint|subtree|all: the pose panel's Randomize buttons.
Result randomizeArgs(const Line& line) {
  const auto seed = io::parseNumber(line.args[0]);
  if (!seed || *seed < 0 || *seed > 4294967295.0 || *seed != std::floor(*seed)) {
    return "randomize: \"" + line.args[0] + "\" is not a whole number from 0 to 4294967295";
  }
  if (line.args[1] == "joint" || line.args[1] == "subtree" || line.args[1] == "all") return std::nullopt;
  return "randomize: expected joint, subtree or all, found \"" + line.args[1] + "\"";
}
Result randomize(Env& env) {
  const auto seed = static_cast<std::uint32_t>(env.number(0));
  if (env.arg(1) == "all") {
    env.editor().randomize(seed, std::nullopt, false);
    return std::nullopt;
  }
  JointIndex joint = 0;
  if (auto error = selected(env, "randomize: no joint is selected (select one, or use randomize SEED all)", joint)) return error;
  env.editor().randomize(seed, joint, env.arg(1) == "subtree");
  return std::nullopt;
}

// breakdown PERCENT / push-relax PERCENT: on the selected joints, or every joint when none is
// selected, as the joint panel's Breakdown sliders (100 is the next key, or the pose unchanged).
std::vector<JointIndex> scriptScope(Env& env) {
  return {env.editor().selection().begin(), env.editor().selection().end()};
}
Result breakdown(Env& env) {
  const std::vector<JointIndex> joints = scriptScope(env);
  std::string why;
  if (!env.editor().canBreakdown(joints, &why)) return "breakdown: " + why;
  env.editor().breakdown(static_cast<float>(env.number(0) / 100.0), joints);
  return std::nullopt;
}
Result pushRelax(Env& env) {
  env.editor().pushRelax(static_cast<float>(env.number(0) / 100.0), scriptScope(env));
  return std::nullopt;
}

Result mirror(Env& env) {
  const std::string& mode = env.arg(0);
  if (mode == "left-to-right") env.editor().mirror(MirrorMode::LeftToRight);
  else if (mode == "right-to-left") env.editor().mirror(MirrorMode::RightToLeft);
  else if (mode == "flip") env.editor().mirror(MirrorMode::Flip);
  else return "mirror: expected left-to-right, right-to-left or flip, found \"" + mode + "\"";
  return std::nullopt;
}

Result camera(Env& env) {
  const auto view = scene::parseCameraView(env.arg(0));
  if (!view) return "camera: expected " + std::string(scene::kCameraViewHelp);
  editor::look(env.view, env.session, *view);
  return std::nullopt;
}

Result deleteKey(Env& env) {
  JointIndex index = 0;
  if (auto error = selected(env, "delete-key: no joint is selected", index)) return error;
  const JointDesc& joint = env.editor().skeleton().joint(index);
  bool any = false;
  for (int p = 0; p < joint.paramCount(); ++p) any = env.editor().deleteKey(joint.firstParam + p, env.number(0)) || any;
  if (!any) return "delete-key: " + joint.name + " has no key at frame " + env.arg(0);
  return std::nullopt;
}

Result exportFile(Env& env) {
  if (std::filesystem::path(env.arg(0)).extension() == ".png") return env.host.exportPng(env.arg(0));
  return env.check(env.session.exportFile(env.arg(0)));
}

struct Command {
  std::string_view name;
  int args;
  ArgCheck checkArgs;  // nullptr: any words
  Result (*run)(Env& env);
};

// Every line a script may hold. A name may have more than one shape ("frame" and "frame N").
constexpr Command kCommands[] = {
    {"open", 1, nullptr, [](Env& e) { return e.check(e.session.openRig(e.arg(0))); }},
    {"open-pose", 1, nullptr, [](Env& e) { return e.check(e.session.openPose(e.arg(0))); }},
    {"save-pose", 1, nullptr, [](Env& e) { return e.check(e.session.savePose(e.arg(0))); }},
    {"select", 1, nullptr, [](Env& e) { return e.check(e.session.selectJoint(e.arg(0))); }},
    {"select-toggle", 1, nullptr, [](Env& e) -> Result {  // ctrl+click's toggle, by name
       const auto joint = e.session.skeleton().findJoint(e.arg(0));
       if (!joint) return "select-toggle: no joint named \"" + e.arg(0) + "\"";
       e.editor().toggleSelect(*joint);
       return std::nullopt;
     }},
    {"select-set", 1, nullptr, [](Env& e) { return e.check(e.session.selectSet(std::string_view(e.arg(0)))); }},
    // Two words: the built-in sets' names ("select-set left arm").
    {"select-set", 2, nullptr, [](Env& e) { return e.check(e.session.selectSet(std::string_view(e.arg(0) + " " + e.arg(1)))); }},
    {"save-selection-set", 1, nullptr, [](Env& e) { return e.check(e.session.saveSelectionSet(e.arg(0))); }},
    {"select-none", 0, nullptr, [](Env& e) -> Result { e.editor().select(std::nullopt); return std::nullopt; }},
    {"set", 2, secondIsNumber, [](Env& e) { return e.check(e.session.setDof(e.arg(0), e.number(1))); }},
    {"reset", 0, nullptr, [](Env& e) -> Result { e.editor().resetAll(); return std::nullopt; }},
    {"reset-joint", 0, nullptr, [](Env& e) -> Result {
       JointIndex joint = 0;
       if (auto error = selected(e, "reset-joint: no joint is selected", joint)) return error;
       e.editor().resetJoint(joint);
       return std::nullopt;
     }},
    {"undo", 0, nullptr, [](Env& e) -> Result { e.editor().undo(); return std::nullopt; }},
    {"redo", 0, nullptr, [](Env& e) -> Result { e.editor().redo(); return std::nullopt; }},
    {"mirror", 1, nullptr, mirror},
    {"camera", 1, nullptr, camera},
    {"frame", 0, nullptr, [](Env& e) -> Result { editor::frameAll(e.view, e.session); return std::nullopt; }},
    {"frame", 1, firstIsNumber, [](Env& e) -> Result { e.session.goToFrame(e.number(0)); return std::nullopt; }},
    {"screenshot", 1, nullptr, [](Env& e) { return e.host.screenshot(e.arg(0)); }},
    {"screenshot-viewport", 1, nullptr, [](Env& e) { return e.host.screenshotViewport(e.arg(0)); }},
    {"id-pass", 1, nullptr, [](Env& e) { return e.host.idPass(e.arg(0)); }},
    {"wait", 1, wholeFrames, [](Env& e) -> Result { e.runner.waitFrames(static_cast<int>(e.number(0))); return std::nullopt; }},
    {"quit", 0, nullptr, [](Env& e) -> Result { e.session.quitNow(); return std::nullopt; }},
    {"key", 0, nullptr, [](Env& e) -> Result {
       JointIndex joint = 0;
       if (auto error = selected(e, "key: no joint is selected (select one, or use key-all)", joint)) return error;
       e.editor().keySelection();  // every selected joint, as K in the window
       return std::nullopt;
     }},
    {"key-all", 0, nullptr, [](Env& e) -> Result { e.editor().keyAll(); return std::nullopt; }},
    {"delete-key", 1, firstIsNumber, deleteKey},
    {"play", 0, nullptr, [](Env& e) -> Result { e.session.play(editor::Clock::now()); return std::nullopt; }},
    {"stop", 0, nullptr, [](Env& e) -> Result { e.session.stop(); return std::nullopt; }},
    {"auto-key", 1, onOrOff, [](Env& e) -> Result { e.editor().setAutoKey(e.arg(0) == "on"); return std::nullopt; }},
    {"dope-sheet", 1, onOrOff, [](Env& e) -> Result { e.view.showKeys = e.arg(0) == "on"; return std::nullopt; }},
    {"open-anim", 1, nullptr, [](Env& e) { return e.check(e.session.openAnimation(e.arg(0))); }},
    {"save-anim", 1, nullptr, [](Env& e) { return e.check(e.session.saveAnimation(e.arg(0))); }},
    {"export", 1, nullptr, exportFile},
    {"save-rig", 1, nullptr, [](Env& e) { return e.check(e.session.saveRig(e.arg(0))); }},
    {"wait-file", 1, nullptr, [](Env& e) -> Result { e.runner.waitForFile(e.arg(0), kDefaultFileWaitSeconds); return std::nullopt; }},
    {"wait-file", 2, fileWaitSeconds, [](Env& e) -> Result { e.runner.waitForFile(e.arg(0), e.number(1)); return std::nullopt; }},
    {"probe", 1, nullptr, probe},
    {"ik", 2, secondIsPoint, ik},
    {"import-scale", 1, importScaleArg, importScale},
    {"follow", 1, onOrOff, [](Env& e) -> Result { editor::setFollow(e.view, e.session, e.arg(0) == "on"); return std::nullopt; }},
    {"frame-animation", 0, nullptr, [](Env& e) -> Result { editor::frameAnimation(e.view, e.session); return std::nullopt; }},
    {"pin", 1, nullptr, [](Env& e) { return e.check(e.session.setPinned(e.arg(0), true)); }},
    {"unpin", 1, nullptr, [](Env& e) { return e.check(e.session.setPinned(e.arg(0), false)); }},
    {"ignore-limits", 1, onOrOff, [](Env& e) -> Result { e.editor().setIgnoreLimits(e.arg(0) == "on"); return std::nullopt; }},
    {"randomize", 2, randomizeArgs, randomize},
    {"breakdown", 1, firstIsNumber, breakdown},
    {"push-relax", 1, firstIsNumber, pushRelax},
    {"trails", 1, onOrOff, [](Env& e) -> Result { e.view.motionTrails.on = e.arg(0) == "on"; return std::nullopt; }},
};

// The command of that name and argument count; `named` says whether the name exists at all.
const Command* findCommand(const Line& line, const Command*& named) {
  named = nullptr;
  for (const Command& c : kCommands) {
    if (c.name != line.command) continue;
    if (!named) named = &c;
    if (static_cast<int>(line.args.size()) == c.args) return &c;
  }
  return nullptr;
}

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
    const Command* named = nullptr;
    const Command* command = findCommand(line, named);
    if (!named) return where + "unknown command \"" + line.command + "\"";
    if (!command) {
      return where + line.command + " takes " + std::to_string(named->args) + " argument" + (named->args == 1 ? "" : "s") +
             ", found " + std::to_string(line.args.size());
    }
    if (command->checkArgs) {
      if (const auto error = command->checkArgs(line)) return where + *error;
    }
    script.lines.push_back(std::move(line));
  }
  return script;
}

void Runner::waitForFile(std::string path, double seconds) {
  const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  const int line = next_ > 0 ? script_.lines[next_ - 1].number : 0;
  fileWait_ = FileWait{std::move(path), seconds, std::chrono::steady_clock::now() + limit, line};
}

std::optional<std::string> Runner::step(editor::Session& session, editor::View& view, const Host& host) {
  if (waitFrames_ > 0) {
    --waitFrames_;
    return std::nullopt;
  }
  if (fileWait_) {  // one look a frame, so the window keeps taking input meanwhile
    std::error_code ec;
    if (std::filesystem::exists(fileWait_->path, ec)) {
      fileWait_.reset();
    } else if (std::chrono::steady_clock::now() >= fileWait_->deadline) {
      std::ostringstream seconds;
      seconds << fileWait_->seconds;
      const std::string error = script_.path + ":" + std::to_string(fileWait_->line) + ": wait-file: " + fileWait_->path +
                                " did not appear within " + seconds.str() + " s";
      fileWait_.reset();
      return error;
    }
    return std::nullopt;
  }
  if (next_ >= script_.lines.size()) return std::nullopt;
  const Line& line = script_.lines[next_++];
  const Command* named = nullptr;
  const Command* command = findCommand(line, named);  // parseScript let only known shapes through
  Env env{session, view, host, *this, line};
  if (const auto error = command->run(env)) return script_.path + ":" + std::to_string(line.number) + ": " + *error;
  return std::nullopt;
}

}  // namespace posekit::script
