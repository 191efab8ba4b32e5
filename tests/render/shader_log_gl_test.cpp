#include <doctest/doctest.h>

#include "render/shader_program.hpp"

using posekit::render::annotateShaderLog;

TEST_CASE("shader log: Mesa's 0:LINE(COL) positions become FILE:LINE:COL") {
  CHECK(annotateShaderLog("0:12(3): error: `foo' undeclared\n", "box.frag") == "box.frag:12:3: error: `foo' undeclared");
  CHECK(annotateShaderLog("0:1(10): error: syntax error\n0:4(2): warning: unused\n", "line.vert") ==
        "line.vert:1:10: error: syntax error\nline.vert:4:2: warning: unused");
}

TEST_CASE("shader log: other drivers' 0(LINE) positions and plain lines keep the file name") {
  CHECK(annotateShaderLog("0(7) : error C0000: syntax error", "box.vert") == "box.vert:7: error C0000: syntax error");
  CHECK(annotateShaderLog("link failed", "box.vert") == "box.vert: link failed");
}
