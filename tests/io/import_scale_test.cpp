// Choosing the unit of an imported BVH. The real clips' rest extents were measured by summing
// their OFFSETs down the hierarchy with a separate script: cmu_02_02_dazfriendly 152.69 (y, cm),
// cmu_12_03 25.26 (x; CMU's own unit), makehuman_walk1 16.36 (z; Z-up, decimetre-ish).
#include <string>

#include <doctest/doctest.h>

#include "posekit/io/bvh.hpp"
#include "posekit/io/import_scale.hpp"

using namespace posekit;

TEST_CASE("io: import scale keeps metres, snaps to cm, mm and inch, else makes the figure 1.7 m") {
  CHECK(io::chooseImportScale(1.75) == 1.0);
  CHECK(io::chooseImportScale(0.3) == 1.0);
  CHECK(io::chooseImportScale(3.0) == 1.0);
  CHECK(io::chooseImportScale(0.0) == 1.0);
  CHECK(io::chooseImportScale(170.0) == 0.01);    // centimetres
  CHECK(io::chooseImportScale(150.0) == 0.01);    // 1.7 / 150 = 0.0113, within 15% of 0.01
  CHECK(io::chooseImportScale(1800.0) == 0.001);  // millimetres
  CHECK(io::chooseImportScale(68.0) == 0.0254);   // inches: 1.7 / 68 = 0.025
  CHECK(io::chooseImportScale(25.0) == doctest::Approx(0.068));  // no common unit near
  CHECK(io::chooseImportScale(0.1) == doctest::Approx(17.0));
}

TEST_CASE("io: rest height of the real clips, and the scale chosen for them") {
  const std::string dir = std::string(POSEKIT_TEST_DATA_DIR) + "/real/bvh/";
  const struct {
    const char* file;
    double height;
    double scale;
  } rows[] = {
      {"cmu_02_02_dazfriendly.bvh", 152.68584, 0.01},
      {"cmu_12_03.bvh", 25.26103, 1.7 / 25.26103},
      {"makehuman_walk1.bvh", 16.362838, 1.7 / 16.362838},
  };
  for (const auto& row : rows) {
    CAPTURE(row.file);
    const auto figure = io::loadBvhFile(dir + row.file);
    REQUIRE(figure.ok());
    const double height = io::restHeight(figure.value().skeleton);
    CHECK(height == doctest::Approx(row.height).epsilon(1e-5));
    CHECK(io::chooseImportScale(height) == doctest::Approx(row.scale).epsilon(1e-5));
  }
}
