// What the hierarchy panel shows (editor/hierarchy_rows.hpp): the filter, the tree's rows at any
// depth, the list mode, the indent per depth and the breadcrumb's ellipsis.

#include <vector>

#include <doctest/doctest.h>

#include "editor/hierarchy_rows.hpp"
#include "posekit/math/conventions.hpp"
#include "support/fixtures.hpp"

using namespace posekit;
using doctest::Approx;

TEST_CASE("hierarchy: the filter matches substrings, ignores case, takes commas and -exclusions") {
  const struct { const char* name; const char* filter; bool passes; } kRows[] = {
      {"LeftHandIndex1", "", true},
      {"LeftHandIndex1", "index", true},
      {"LeftHandIndex1", "INDEX", true},
      {"LeftHandIndex1", "thumb", false},
      {"Hips", "arm,leg", false},
      {"LeftArm", "arm,leg", true},
      {"RightUpLeg", "arm, leg", true},
      {"LeftHand", "-hand", false},
      {"LeftArm", "-hand", true},
      {"LeftHandIndex1", "left,-index", false},
      {"LeftHand", "left,-index", true},
      {"LeftArm", " , ", true},
      {"", "arm", false},
  };
  for (const auto& row : kRows) {
    CAPTURE(row.name);
    CAPTURE(row.filter);
    CHECK(editor::nameMatchesFilter(row.name, row.filter) == row.passes);
  }
}

TEST_CASE("hierarchy: a 1,000-joint chain gives 1,000 rows, one level deeper each") {
  const Skeleton chain = test::makeChain(1000, JointType::Revolute);
  const auto rows = editor::hierarchyRows(chain, {}, "");
  REQUIRE(rows.size() == 1000);
  for (int i = 0; i < 1000; ++i) {
    CAPTURE(i);
    CHECK(rows[i].joint == i);
    CHECK(rows[i].depth == i);
    CHECK(rows[i].hasChildren == (i < 999));
  }
  const std::vector<JointIndex> collapsed = {500};
  const auto closed = editor::hierarchyRows(chain, collapsed, "");
  CHECK(closed.size() == 501);
  CHECK(closed.back().joint == 500);
  // A filter keeps the match and every joint above it, whatever is collapsed.
  const auto deep = editor::hierarchyRows(chain, collapsed, "j999");
  CHECK(deep.size() == 1000);
  CHECK(deep.back().depth == 999);
  const auto middle = editor::hierarchyRows(test::makeChain(10, JointType::Revolute), {}, "j5");
  REQUIRE(middle.size() == 6);
  CHECK(middle.back().joint == 5);
}

TEST_CASE("hierarchy: rows go depth first; the list shows matches in skeleton order") {
  // Given as hips, spine, leg, head; head is spine's child, so the tree reads hips, spine, head, leg.
  const Skeleton skeleton = test::build({test::spec("hips", std::nullopt), test::spec("spine", "hips"),
                                         test::spec("leg", "hips"), test::spec("head", "spine")});
  const auto rows = editor::hierarchyRows(skeleton, {}, "");
  REQUIRE(rows.size() == 4);
  const char* names[] = {"hips", "spine", "head", "leg"};
  const int depths[] = {0, 1, 2, 1};
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(skeleton.joint(rows[i].joint).name == names[i]);
    CHECK(rows[i].depth == depths[i]);
  }
  // The list: every name with an "e" (any case), in skeleton order, with no depth.
  const auto list = editor::hierarchyListRows(skeleton, "E");
  REQUIRE(list.size() == 3);
  for (std::size_t i = 0; i + 1 < list.size(); ++i) CHECK(list[i].joint < list[i + 1].joint);
  for (const auto& row : list) {
    CHECK(skeleton.joint(row.joint).name != "hips");
    CHECK(row.depth == 0);
  }
  CHECK(editor::hierarchyListRows(skeleton, "").size() == 4);
  CHECK(editor::hierarchyListRows(skeleton, "tail").empty());
}

TEST_CASE("hierarchy: the indent is a full step for three levels, then shrinks to the least") {
  CHECK(editor::hierarchyIndent(0, 12, 1) == 0.0f);
  CHECK(editor::hierarchyIndent(3, 12, 1) == Approx(36));
  CHECK(editor::hierarchyIndentStep(4, 12, 1) == Approx(9.6));
  CHECK(editor::hierarchyIndentStep(5, 12, 1) == Approx(7.68));
  CHECK(editor::hierarchyIndent(5, 12, 1) == Approx(36 + 9.6 + 7.68));
  // 12 * 0.8^k reaches 1 or less at k = 12 (depth 15): depths 4..14 add 48 (1 - 0.8^11), then 1 each.
  CHECK(editor::hierarchyIndentStep(15, 12, 1) == 1.0f);
  CHECK(editor::hierarchyIndentStep(900, 12, 1) == 1.0f);
  CHECK(editor::hierarchyIndent(1000, 12, 1) == Approx(36 + 48 * (1 - 0.08589934592) + 986).epsilon(1e-5));
  for (int depth = 1; depth <= 1000; ++depth) {
    CAPTURE(depth);
    REQUIRE(editor::hierarchyIndent(depth, 12, 1) > editor::hierarchyIndent(depth - 1, 12, 1));
  }
}

TEST_CASE("hierarchy: a joint's path, and the breadcrumb's first part in a given width") {
  const Skeleton chain = test::makeChain(5, JointType::Revolute);
  CHECK(editor::jointPath(chain, 3) == std::vector<JointIndex>{0, 1, 2, 3});
  CHECK(editor::jointPath(chain, 0) == std::vector<JointIndex>{0});
  const std::vector<float> widths = {50, 60, 70};
  CHECK(editor::breadcrumbFirst(widths, 200, 20) == 0);  // 180 fits: no ellipsis
  CHECK(editor::breadcrumbFirst(widths, 150, 20) == 1);  // "..." 20 + 60 + 70
  CHECK(editor::breadcrumbFirst(widths, 100, 20) == 2);  // "..." 20 + 70
  CHECK(editor::breadcrumbFirst(widths, 10, 20) == 2);   // the last is always shown
  CHECK(editor::breadcrumbFirst({}, 10, 20) == 0);
}

TEST_CASE("hierarchy: the gimbal meter fills as the middle Euler angle nears +-90 degrees") {
  using posekit::degreesToRadians;
  JointSpec yxz = test::spec("neck", "root", JointType::Spherical);
  yxz.order = EulerOrder::YXZ;  // the middle angle is about x
  const Skeleton skeleton = test::build({test::spec("root", std::nullopt, JointType::Free),
                                         test::spec("ball", "root", JointType::Spherical), yxz,
                                         test::spec("hinge", "root", JointType::Revolute)});
  Pose pose = defaultPose(skeleton);
  const auto first = [&](const char* name) { return skeleton.joint(*skeleton.findJoint(name)).eulerParam(); };
  // Hand-worked: fill = 1 - distance / 90 degrees; the warning within 10 degrees of lock.
  const struct { const char* joint; int angle; float degrees; float distance; float fill; bool warning; int middle; } kRows[] = {
      {"ball", 1, 0.0f, 90.0f, 0.0f, false, 1},
      {"ball", 1, 30.0f, 60.0f, 1.0f / 3.0f, false, 1},
      {"ball", 1, -85.0f, 5.0f, 17.0f / 18.0f, true, 1},
      {"ball", 0, 85.0f, 90.0f, 0.0f, false, 1},  // the first angle does not matter
      {"neck", 0, -70.0f, 20.0f, 7.0f / 9.0f, false, 0},
      {"neck", 0, 89.0f, 1.0f, 89.0f / 90.0f, true, 0},
      {"root", 1, 45.0f, 45.0f, 0.5f, false, 1},  // free: its rx ry rz
  };
  for (const auto& row : kRows) {
    CAPTURE(row.joint);
    CAPTURE(row.degrees);
    Pose p = pose;
    p.params[first(row.joint) + row.angle] = degreesToRadians(row.degrees);
    const auto meter = editor::gimbalMeter(skeleton, p, *skeleton.findJoint(row.joint));
    REQUIRE(meter);
    CHECK(meter->distance == Approx(degreesToRadians(row.distance)).epsilon(1e-4));
    CHECK(meter->fill == Approx(row.fill).epsilon(1e-4));
    CHECK(meter->warning == row.warning);
    CHECK(meter->middleAxis == row.middle);
  }
  CHECK_FALSE(editor::gimbalMeter(skeleton, pose, *skeleton.findJoint("hinge")));
}
