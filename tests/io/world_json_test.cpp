// The `posekit fk` output: shortest float text and the rows of each world matrix.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "posekit/io/rig_json.hpp"
#include "posekit/io/world_json.hpp"
#include "posekit/text/number_text.hpp"

using namespace posekit;

namespace {

// m[c][r] = rows[r][c]: the rows as a reader sees them, stored column-major as glm does.
glm::mat4 fromRows(const float (&rows)[4][4]) {
  glm::mat4 m(0.0f);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = rows[r][c];
  return m;
}

}  // namespace

TEST_CASE("number text: formatFloat gives the shortest text that reads back exactly") {
  const struct {
    float value;
    const char* text;
  } rows[] = {
      {0.1f, "0.1"},
      {1.0f, "1"},
      {-2.5f, "-2.5"},
      {0.0f, "0"},
      {-0.0f, "0"},  // never "-0"
      {1e-7f, "1e-07"},
      {0.95f, "0.95"},
      {123.456f, "123.456"},
      {1.0f / 3.0f, "0.33333334"},
      {100.0f, "100"},
      {16777216.0f, "16777216"},
      {1e10f, "1e+10"},
      {std::numeric_limits<float>::max(), "3.4028235e+38"},
      {std::numeric_limits<float>::denorm_min(), "1e-45"},
      {-1e-7f, "-1e-07"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.text);
    CHECK(formatFloat(row.value) == row.text);
  }
}

TEST_CASE("number text: formatFloat round-trips random finite floats") {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<std::uint32_t> bits;
  int checked = 0;
  while (checked < 20000) {
    const std::uint32_t b = bits(rng);
    float value;
    std::memcpy(&value, &b, sizeof value);
    if (!std::isfinite(value)) continue;
    ++checked;
    const std::string text = formatFloat(value);
    const float back = std::strtof(text.c_str(), nullptr);
    if (back != value) {
      CAPTURE(text);
      CAPTURE(b);
      CHECK(back == value);
    }
    if (text.size() > 15) CHECK(text.size() <= 15);  // "-1.17549435e-38" is as long as it gets
  }
}

TEST_CASE("io: writeWorldTransforms prints the rows of each matrix, escaped names and a null root parent") {
  const auto rig = io::readRig(R"({"format": "posekit-rig", "version": 1, "joints": [
    {"name": "hips", "parent": null, "type": "fixed"},
    {"name": "say \"hi\"", "parent": "hips", "type": "fixed"},
    {"name": "back\\slash", "parent": "say \"hi\"", "type": "fixed"}
  ]})", "rig.json");
  REQUIRE_MESSAGE(rig.ok(), (rig.ok() ? std::string() : rig.error().toString()));
  REQUIRE(rig.value().joint(1).name == "say \"hi\"");
  REQUIRE(rig.value().joint(2).name == "back\\slash");

  const float first[4][4] = {{1.5f, 2.5f, 3.5f, 4.5f},
                             {5.5f, 6.5f, 7.5f, 8.5f},
                             {9.5f, 10.5f, 11.5f, 12.5f},
                             {13.5f, 14.5f, 15.5f, 16.5f}};
  const float second[4][4] = {{-0.0f, 0.1f, -2.5f, 1e-7f},
                              {123.456f, 1.0f / 3.0f, 7.0f, -8.0f},
                              {9.5f, 10.0f, 1e10f, 12.0f},
                              {0.0f, 0.0f, 0.0f, 1.0f}};
  const std::vector<glm::mat4> world = {fromRows(first), fromRows(second), glm::mat4(1.0f)};
  const std::string text = io::writeWorldTransforms(rig.value(), world);
  CHECK(text ==
        "{\"joints\": [\n"
        "  {\"name\": \"hips\", \"parent\": null, \"position\": [4.5, 8.5, 12.5], \"world\": "
        "[[1.5, 2.5, 3.5, 4.5], [5.5, 6.5, 7.5, 8.5], [9.5, 10.5, 11.5, 12.5], [13.5, 14.5, 15.5, 16.5]]},\n"
        "  {\"name\": \"say \\\"hi\\\"\", \"parent\": \"hips\", \"position\": [1e-07, -8, 12], \"world\": "
        "[[0, 0.1, -2.5, 1e-07], [123.456, 0.33333334, 7, -8], [9.5, 10, 1e+10, 12], [0, 0, 0, 1]]},\n"
        "  {\"name\": \"back\\\\slash\", \"parent\": \"say \\\"hi\\\"\", \"position\": [0, 0, 0], \"world\": "
        "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}\n"
        "]}\n");

  // And it is JSON that decodes back to the names and numbers.
  const auto json = nlohmann::json::parse(text);
  REQUIRE(json["joints"].size() == 3);
  CHECK(json["joints"][1]["name"] == "say \"hi\"");
  CHECK(json["joints"][2]["name"] == "back\\slash");
  CHECK(json["joints"][2]["parent"] == "say \"hi\"");
  CHECK(json["joints"][0]["parent"].is_null());
  CHECK(json["joints"][1]["world"][1][0].get<float>() == 123.456f);
  CHECK(json["joints"][1]["world"][0][3].get<float>() == 1e-7f);
}
