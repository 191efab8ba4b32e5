// Running script lines without a window: wait-file holds the script until a file appears (or
// fails after its limit), and probe writes where the view shows the figure and the gizmo, in
// window pixels, for tests that press the real mouse.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../support/human_session.hpp"
#include "editor/session.hpp"
#include "editor/view.hpp"
#include "script/script.hpp"

using namespace posekit;
using editor::Session;
using test::humanSession;

namespace {

script::Runner runnerFor(const char* text) {
  auto parsed = script::parseScript(text, "t.pkscript");
  REQUIRE(std::holds_alternative<script::Script>(parsed));
  return script::Runner(std::get<script::Script>(std::move(parsed)));
}

std::filesystem::path scratch(const char* name) {
  const auto folder = std::filesystem::temp_directory_path() / "posekit_script_run_test";
  std::filesystem::create_directories(folder);
  const auto path = folder / name;
  std::filesystem::remove(path);
  return path;
}

nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

// A window-pixel ray from the probe's camera (worldFromClip), through window pixel (x, y).
glm::vec3 rayDirection(const nlohmann::json& probe, float x, float y) {
  const auto& vp = probe["viewport"];
  const float ndcX = (x - vp["x"].get<float>()) / vp["width"].get<float>() * 2.0f - 1.0f;
  const float ndcY = 1.0f - (y - vp["y"].get<float>()) / vp["height"].get<float>() * 2.0f;
  const auto& m = probe["camera"]["worldFromClip"];
  glm::vec4 p(0.0f);
  const float clip[4] = {ndcX, ndcY, 1.0f, 1.0f};  // the far plane
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) p[r] += m[4 * c + r].get<float>() * clip[c];
  }
  const auto& e = probe["camera"]["eye"];
  return glm::normalize(glm::vec3(p) / p.w - glm::vec3(e[0].get<float>(), e[1].get<float>(), e[2].get<float>()));
}

}  // namespace

TEST_CASE("script run: wait-file holds the next line until the file exists") {
  Session session = humanSession();
  editor::View view;
  const auto flag = scratch("go.flag");
  const std::string text = "wait-file " + flag.string() + "\nselect hips\n";
  script::Runner runner = runnerFor(text.c_str());
  const script::Host host;
  REQUIRE_FALSE(runner.step(session, view, host));  // the wait-file line itself
  for (int frame = 0; frame < 5; ++frame) {
    REQUIRE_FALSE(runner.step(session, view, host));
    CHECK_FALSE(runner.done());
    CHECK_FALSE(session.editor().selected().has_value());
  }
  std::ofstream(flag) << "go\n";
  REQUIRE_FALSE(runner.step(session, view, host));  // sees the file
  REQUIRE_FALSE(runner.step(session, view, host));  // select hips
  CHECK(session.editor().selected() == session.skeleton().findJoint("hips"));
  CHECK(runner.done());
}

TEST_CASE("script run: wait-file fails with its line and limit when the file never comes") {
  Session session = humanSession();
  editor::View view;
  const auto flag = scratch("never.flag");
  const std::string text = "# nothing writes it\nwait-file " + flag.string() + " 0.05\nquit\n";
  script::Runner runner = runnerFor(text.c_str());
  const script::Host host;
  const auto start = std::chrono::steady_clock::now();
  std::optional<std::string> error;
  for (int frame = 0; frame < 400 && !error; ++frame) {
    error = runner.step(session, view, host);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  REQUIRE(error.has_value());
  CHECK(*error == "t.pkscript:2: wait-file: " + flag.string() + " did not appear within 0.05 s");
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(50));
  CHECK_FALSE(session.quitting());  // the line after it did not run
}

TEST_CASE("script run: import-scale sets the BVH scale for open; follow and frame-animation set the view") {
  Session session = humanSession();
  editor::View view;
  view.viewport = {0, 0, 800, 600};
  script::Runner runner = runnerFor("import-scale 0.0254\nfollow on\nimport-scale auto\nframe-animation\n");
  const script::Host host;
  CHECK(session.autoImportScale());  // the default
  REQUIRE_FALSE(runner.step(session, view, host));
  CHECK_FALSE(session.autoImportScale());
  CHECK(session.importOptions().bvh.scale == 0.0254);
  REQUIRE_FALSE(runner.step(session, view, host));
  CHECK(view.follow);
  REQUIRE_FALSE(runner.step(session, view, host));
  CHECK(session.autoImportScale());
  view.camera.target = glm::vec3(5.0f, 5.0f, 5.0f);
  REQUIRE_FALSE(runner.step(session, view, host));
  CHECK_FALSE(view.follow);  // framing the whole path turns follow off
  // Nothing is keyed: the whole animation is the standing figure, and the camera looks at it.
  CHECK(glm::length(view.camera.target - glm::vec3(0.0f, 0.9f, 0.0f)) < 0.3f);
  CHECK(runner.done());
}

TEST_CASE("script run: probe needs a window") {
  Session session = humanSession();
  editor::View view;
  script::Runner runner = runnerFor("probe p.json\n");
  const auto error = runner.step(session, view, script::Host{});
  REQUIRE(error.has_value());
  CHECK(*error == "t.pkscript:1: probe: there is no window to probe");
}

TEST_CASE("script run: probe gives joints, rings and the camera in window pixels, at any pixel ratio") {
  Session session = humanSession();
  REQUIRE(session.selectJoint("upper_arm_l"));
  nlohmann::json probes[2];
  const float ratios[2] = {1.0f, 2.0f};
  for (int k = 0; k < 2; ++k) {
    // The same window, 900 x 600 window pixels, once on an ordinary screen and once on a high-DPI
    // one (the framebuffer twice as large); the view sits 100 window pixels from the left.
    const float ratio = ratios[k];
    editor::View view;
    view.viewport = {static_cast<int>(100 * ratio), static_cast<int>(20 * ratio), static_cast<int>(800 * ratio),
                     static_cast<int>(560 * ratio)};
    view.frame(session.skeleton(), session.fk().world);
    script::Host host;
    host.windowSize = [ratio] { return script::WindowSize{900, 600, ratio}; };
    const auto path = scratch(k == 0 ? "probe1.json" : "probe2.json");
    script::Runner runner = runnerFor(("probe " + path.string() + "\n").c_str());
    REQUIRE_FALSE(runner.step(session, view, host));
    CHECK_FALSE(std::filesystem::exists(path.string() + ".partial"));
    probes[k] = readJson(path);
  }
  const nlohmann::json& probe = probes[0];
  CHECK(probe["window"]["width"] == 900);
  CHECK(probe["window"]["height"] == 600);
  CHECK(probes[1]["window"]["pixelRatio"] == 2.0);
  for (const auto& p : probes) {
    CHECK(p["viewport"]["x"] == 100.0);
    CHECK(p["viewport"]["y"] == 20.0);
    CHECK(p["viewport"]["width"] == 800.0);
    CHECK(p["viewport"]["height"] == 560.0);
  }
  CHECK(probe["selected"] == "upper_arm_l");
  REQUIRE(probe["joints"].size() == static_cast<std::size_t>(session.skeleton().jointCount()));

  const auto& e = probe["camera"]["eye"];
  const glm::vec3 eye(e[0].get<float>(), e[1].get<float>(), e[2].get<float>());
  for (std::size_t i = 0; i < probe["joints"].size(); ++i) {
    const auto& joint = probe["joints"][i];
    const auto& twin = probes[1]["joints"][i];
    CAPTURE(joint["name"].get<std::string>());
    CHECK(joint["name"] == session.skeleton().joint(static_cast<JointIndex>(i)).name);
    // World origins are FK's.
    const glm::vec3 fk(session.fk().world[i][3]);
    const glm::vec3 origin(joint["world"][0].get<float>(), joint["world"][1].get<float>(), joint["world"][2].get<float>());
    CHECK(glm::length(origin - fk) < 1e-6f);
    // The ray through the joint's window pixel passes through its origin.
    const glm::vec3 d = rayDirection(probe, joint["window"][0].get<float>(), joint["window"][1].get<float>());
    const glm::vec3 toOrigin = origin - eye;
    CHECK(glm::length(toOrigin - glm::dot(toOrigin, d) * d) < 1e-4f);
    // The figure sits inside the view, and a high-DPI framebuffer changes no window pixel.
    CHECK(joint["window"][0].get<float>() > 100.0f);
    CHECK(joint["window"][0].get<float>() < 900.0f);
    CHECK(std::abs(joint["window"][0].get<float>() - twin["window"][0].get<float>()) < 1e-3f);
    CHECK(std::abs(joint["window"][1].get<float>() - twin["window"][1].get<float>()) < 1e-3f);
    CHECK(joint["metresPerPixel"].get<float>() == doctest::Approx(twin["metresPerPixel"].get<float>()).epsilon(1e-4));
    // The figure is some 1.8 m tall in a 560-pixel-high view: a few millimetres a pixel.
    CHECK(joint["metresPerPixel"].get<float>() > 0.001f);
    CHECK(joint["metresPerPixel"].get<float>() < 0.01f);
  }
  CHECK(probe["joints"][0]["box"]["size"][0].get<float>() == doctest::Approx(0.34f));

  // Three rings on upper_arm_l's Euler DOFs, 80 window pixels across at any pixel ratio.
  const auto arm = *session.skeleton().findJoint("upper_arm_l");
  const glm::vec2 centre(probe["joints"][arm]["window"][0].get<float>(), probe["joints"][arm]["window"][1].get<float>());
  for (const auto& p : probes) {
    REQUIRE(p["rings"].size() == 3);
    const char* dofs[] = {"upper_arm_l.rx", "upper_arm_l.ry", "upper_arm_l.rz"};
    bool seen[3] = {false, false, false};
    for (const auto& ring : p["rings"]) {
      const int axis = ring["axis"].get<int>();  // the rings come in the gizmo's drawing order
      REQUIRE(axis >= 0);
      REQUIRE(axis < 3);
      CHECK_FALSE(seen[axis]);
      seen[axis] = true;
      CHECK(ring["dof"] == dofs[axis]);
      CHECK(ring["enabled"] == true);
      CHECK(ring["param"] == session.skeleton().joint(arm).firstParam + axis);
      REQUIRE(ring["points"].size() == 65);
      float farthest = 0.0f;
      for (const auto& point : ring["points"]) {
        farthest = std::max(farthest, glm::length(glm::vec2(point[0].get<float>(), point[1].get<float>()) - centre));
      }
      CHECK(farthest == doctest::Approx(80.0f).epsilon(0.1));  // seen in perspective, not exactly round
    }
  }
}
