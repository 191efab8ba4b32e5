// Parsing `posekit --script` files: commands, arguments, line numbers and the error for the first
// bad line. Running a script needs the window and is covered by the e2e test.

#include <string>
#include <variant>
#include <vector>

#include <doctest/doctest.h>

#include "script/script.hpp"

using posekit::script::parseScript;
using posekit::script::Script;

namespace {

struct Expected {
  int number;
  const char* command;
  std::vector<std::string> args;
};

void checkLines(const Script& script, const std::vector<Expected>& expected) {
  REQUIRE(script.lines.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CAPTURE(i);
    CHECK(script.lines[i].number == expected[i].number);
    CHECK(script.lines[i].command == expected[i].command);
    CHECK(script.lines[i].args == expected[i].args);
  }
}

}  // namespace

TEST_CASE("script: a valid script gives its commands, arguments and line numbers") {
  const char* text =
      "# Pose the left arm and take pictures.\n"                // 1
      "open assets/rigs/human.json\n"                          // 2
      "\n"                                                     // 3
      "   # an indented comment\n"                             // 4
      "select elbow_l\n"                                       // 5
      "set   elbow_l.angle\t45\n"                              // 6: runs of spaces and tabs
      "set hips.ty -0.05\n"                                    // 7
      "set wrist_l.rz 1e1\n"                                   // 8
      "   \t  \n"                                              // 9: whitespace only
      "mirror left-to-right\n"                                 // 10
      "camera 30,-10,3.5\n"                                    // 11
      "wait 3\n"                                               // 12
      "screenshot-viewport out/arm.png\n"                      // 13
      "select-none\n"                                          // 14
      "undo\n"                                                 // 15
      "quit";                                                  // 16: no final newline
  const auto result = parseScript(text, "arm.pkscript");
  REQUIRE(std::holds_alternative<Script>(result));
  const Script& script = std::get<Script>(result);
  CHECK(script.path == "arm.pkscript");
  checkLines(script, {
                         {2, "open", {"assets/rigs/human.json"}},
                         {5, "select", {"elbow_l"}},
                         {6, "set", {"elbow_l.angle", "45"}},
                         {7, "set", {"hips.ty", "-0.05"}},
                         {8, "set", {"wrist_l.rz", "1e1"}},
                         {10, "mirror", {"left-to-right"}},
                         {11, "camera", {"30,-10,3.5"}},
                         {12, "wait", {"3"}},
                         {13, "screenshot-viewport", {"out/arm.png"}},
                         {14, "select-none", {}},
                         {15, "undo", {}},
                         {16, "quit", {}},
                     });
}

TEST_CASE("script: every command the language names is accepted with its argument count") {
  const char* text =
      "open r.json\nopen-pose p.json\nsave-pose q.json\nselect hips\nselect-none\nset hips.tx 1\nreset\n"
      "reset-joint\nundo\nredo\nmirror flip\ncamera front\nframe\nscreenshot a.png\nscreenshot-viewport b.png\n"
      "id-pass c.png\nwait 1\nquit\n";
  const auto result = parseScript(text, "all.pkscript");
  REQUIRE(std::holds_alternative<Script>(result));
  const Script& script = std::get<Script>(result);
  REQUIRE(script.lines.size() == 18);
  CHECK(script.lines[1].command == "open-pose");
  CHECK(script.lines[7].command == "reset-joint");
  CHECK(script.lines[15].command == "id-pass");
  CHECK(script.lines[17].number == 18);
}

TEST_CASE("script: wait-file takes a path and an optional limit in seconds; probe takes a path") {
  const auto result = parseScript("wait-file go.flag\nwait-file go.flag 2.5\nprobe where.json\n", "w.pkscript");
  REQUIRE(std::holds_alternative<Script>(result));
  checkLines(std::get<Script>(result), {
                                           {1, "wait-file", {"go.flag"}},
                                           {2, "wait-file", {"go.flag", "2.5"}},
                                           {3, "probe", {"where.json"}},
                                       });
}

TEST_CASE("script: the pose aids' lines parse: ignore-limits and randomize") {
  const auto result = parseScript("ignore-limits on\nrandomize 4294967295 subtree\nrandomize 0 all\nignore-limits off\n", "a.pkscript");
  REQUIRE(std::holds_alternative<Script>(result));
  checkLines(std::get<Script>(result), {
                                           {1, "ignore-limits", {"on"}},
                                           {2, "randomize", {"4294967295", "subtree"}},
                                           {3, "randomize", {"0", "all"}},
                                           {4, "ignore-limits", {"off"}},
                                       });
}

TEST_CASE("script: an empty script or one of comments only has no lines") {
  for (const char* text : {"", "\n\n", "# only\n#comments\n", "\r\n"}) {
    CAPTURE(text);
    const auto result = parseScript(text, "empty.pkscript");
    REQUIRE(std::holds_alternative<Script>(result));
    CHECK(std::get<Script>(result).lines.empty());
  }
}

TEST_CASE("script: a bad line gives FILE:LINE: and what is wrong") {
  const struct {
    const char* name;
    const char* text;
    const char* message;
  } kBadScripts[] = {
      {"unknown command", "open r.json\nfly away\n", "t.pkscript:2: unknown command \"fly\""},
      {"commands are case-sensitive", "Quit\n", "t.pkscript:1: unknown command \"Quit\""},
      {"set with one argument", "set elbow_l.angle\n", "t.pkscript:1: set takes 2 arguments, found 1"},
      {"set with three", "set elbow_l.angle 4 5\n", "t.pkscript:1: set takes 2 arguments, found 3"},
      {"open with none", "# first\n\nopen\n", "t.pkscript:3: open takes 1 argument, found 0"},
      {"quit with one", "quit now\n", "t.pkscript:1: quit takes 0 arguments, found 1"},
      {"wait with two", "wait 1 2\n", "t.pkscript:1: wait takes 1 argument, found 2"},
      {"mirror with none", "mirror\n", "t.pkscript:1: mirror takes 1 argument, found 0"},
      {"set with a word", "set elbow_l.angle ten\n", "t.pkscript:1: set: \"ten\" is not a number"},
      {"set with a unit", "set elbow_l.angle 45deg\n", "t.pkscript:1: set: \"45deg\" is not a number"},
      {"set with two numbers glued", "set elbow_l.angle 4,5\n", "t.pkscript:1: set: \"4,5\" is not a number"},
      {"wait with a word", "select hips\nwait soon\n", "t.pkscript:2: wait: \"soon\" is not a whole number of frames from 0 to 100000"},
      {"the first bad line wins", "bogus\nwait x\n", "t.pkscript:1: unknown command \"bogus\""},
      {"wait-file with none", "wait-file\n", "t.pkscript:1: wait-file takes 1 argument, found 0"},
      {"wait-file with three", "wait-file a b c\n", "t.pkscript:1: wait-file takes 1 argument, found 3"},
      {"wait-file with a word for seconds", "wait-file go.flag soon\n",
       "t.pkscript:1: wait-file: \"soon\" is not a number of seconds above 0 and at most 3600"},
      {"wait-file with no time", "wait-file go.flag 0\n",
       "t.pkscript:1: wait-file: \"0\" is not a number of seconds above 0 and at most 3600"},
      {"wait-file with over an hour", "wait-file go.flag 3601\n",
       "t.pkscript:1: wait-file: \"3601\" is not a number of seconds above 0 and at most 3600"},
      {"probe with none", "probe\n", "t.pkscript:1: probe takes 1 argument, found 0"},
      {"probe with two", "probe a.json b.json\n", "t.pkscript:1: probe takes 1 argument, found 2"},
      {"import-scale with a word", "import-scale big\n",
       "t.pkscript:1: import-scale: expected auto or a number above 0, found \"big\""},
      {"import-scale of 0", "import-scale 0\n", "t.pkscript:1: import-scale: expected auto or a number above 0, found \"0\""},
      {"import-scale below 0", "import-scale -0.01\n",
       "t.pkscript:1: import-scale: expected auto or a number above 0, found \"-0.01\""},
      {"follow with a word", "follow yes\n", "t.pkscript:1: follow: expected on or off, found \"yes\""},
      {"frame-animation with one", "frame-animation all\n", "t.pkscript:1: frame-animation takes 0 arguments, found 1"},
      {"ignore-limits with a word", "ignore-limits yes\n", "t.pkscript:1: ignore-limits: expected on or off, found \"yes\""},
      {"randomize without a scope", "randomize 42\n", "t.pkscript:1: randomize takes 2 arguments, found 1"},
      {"randomize with a negative seed", "randomize -1 all\n",
       "t.pkscript:1: randomize: \"-1\" is not a whole number from 0 to 4294967295"},
      {"randomize with a fractional seed", "randomize 4.5 all\n",
       "t.pkscript:1: randomize: \"4.5\" is not a whole number from 0 to 4294967295"},
      {"randomize with a seed too large", "randomize 4294967296 joint\n",
       "t.pkscript:1: randomize: \"4294967296\" is not a whole number from 0 to 4294967295"},
      {"randomize with a bad scope", "randomize 42 arm\n",
       "t.pkscript:1: randomize: expected joint, subtree or all, found \"arm\""},
      {"a bad line after good ones", "open r.json\nset hips.tx 1\nundo\nset hips.tx\n",
       "t.pkscript:4: set takes 2 arguments, found 1"},
  };
  for (const auto& row : kBadScripts) {
    CAPTURE(row.name);
    const auto result = parseScript(row.text, "t.pkscript");
    REQUIRE(std::holds_alternative<std::string>(result));
    CHECK(std::get<std::string>(result) == row.message);
  }
}

TEST_CASE("script: CRLF line ends are accepted and counted like LF") {
  const auto result = parseScript("# made on Windows\r\nopen r.json\r\n\r\nset elbow_l.angle 30\r\nquit\r\n", "w.pkscript");
  REQUIRE(std::holds_alternative<Script>(result));
  checkLines(std::get<Script>(result), {
                                           {2, "open", {"r.json"}},
                                           {4, "set", {"elbow_l.angle", "30"}},
                                           {5, "quit", {}},
                                       });
  // Errors in a CRLF file name the right line and carry no '\r'.
  const auto bad = parseScript("open r.json\r\n\r\nwait 2x\r\n", "w.pkscript");
  REQUIRE(std::holds_alternative<std::string>(bad));
  CHECK(std::get<std::string>(bad) == "w.pkscript:3: wait: \"2x\" is not a whole number of frames from 0 to 100000");
}
