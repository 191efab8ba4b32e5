// The keyframing lines of `posekit --script`: frame N, key, key-all, delete-key, auto-key, play,
// stop, open-anim, save-anim.

#include <string>
#include <variant>

#include <doctest/doctest.h>

#include "script/script.hpp"

using posekit::script::parseScript;
using posekit::script::Script;

TEST_CASE("script anim: keyframing lines parse, and frame takes zero or one argument") {
  const auto parsed = parseScript("frame\nframe 12.5\nkey\nkey-all\ndelete-key 3\nauto-key on\nplay\nstop\n"
                                  "open-anim a.json\nsave-anim b.json\n",
                                  "k.pkscript");
  REQUIRE(std::holds_alternative<Script>(parsed));
  const Script& script = std::get<Script>(parsed);
  REQUIRE(script.lines.size() == 10);
  CHECK(script.lines[0].args.empty());
  CHECK(script.lines[1].args == std::vector<std::string>{"12.5"});
  CHECK(script.lines[5].args == std::vector<std::string>{"on"});
  CHECK(script.lines[9].command == "save-anim");
}

TEST_CASE("script anim: bad keyframing lines name the line and what is wrong") {
  const struct { const char* name; const char* text; const char* message; } rows[] = {
      {"frame not a number", "frame soon\n", "k.pkscript:1: frame: \"soon\" is not a number"},
      {"frame with two", "frame 1 2\n", "k.pkscript:1: frame takes 0 arguments, found 2"},
      {"auto-key word", "key\nauto-key maybe\n", "k.pkscript:2: auto-key: expected on or off, found \"maybe\""},
      {"key with an argument", "key elbow_l\n", "k.pkscript:1: key takes 0 arguments, found 1"},
      {"delete-key without a frame", "delete-key\n", "k.pkscript:1: delete-key takes 1 argument, found 0"},
  };
  for (const auto& row : rows) {
    CAPTURE(row.name);
    const auto parsed = parseScript(row.text, "k.pkscript");
    REQUIRE(std::holds_alternative<std::string>(parsed));
    CHECK(std::get<std::string>(parsed) == row.message);
  }
}
