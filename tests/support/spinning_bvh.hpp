#pragma once
// A BVH clip whose angles jump and flip the way exporters write them, for the Euler filter tests:
// a root and a spine turning smoothly about y, several turns over 200 frames, with the x and z
// angles swinging. Each written angle is wrapped to (-180, 180], and every 7th frame writes the
// other solution of the channel order (Zrotation Xrotation Yrotation is R = Rz Rx Ry: y acts
// first, so y + 180, 180 - x, z + 180). spinningAngle() gives the smooth path the filter should
// recover, in degrees.

#include <cmath>
#include <sstream>
#include <string>

namespace test {

inline constexpr int kSpinningFrames = 200;

// Joint 0 (the root) or 1 (the spine); axis 0, 1, 2 = x, y, z; degrees.
inline double spinningAngle(int joint, int axis, int frame) {
  const double f = frame;
  if (joint == 0) return axis == 0 ? 20.0 * std::sin(f / 10.0) : axis == 1 ? 3.0 * f : 10.0 * std::cos(f / 7.0);
  return axis == 0 ? 30.0 * std::sin(f / 13.0) : axis == 1 ? -2.5 * f : 15.0 * std::sin(f / 9.0);
}

inline double wrapDegrees(double a) {
  a = std::fmod(a, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

inline std::string spinningBvh() {
  std::ostringstream out;
  out << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"
         "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         "  JOINT Spine\n  {\n    OFFSET 0 0.2 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "    End Site\n    {\n      OFFSET 0 0.3 0\n    }\n  }\n}\n"
      << "MOTION\nFrames: " << kSpinningFrames << "\nFrame Time: 0.0333333\n";
  out.precision(10);
  for (int f = 0; f < kSpinningFrames; ++f) {
    out << "0 1 0";
    for (int joint = 0; joint < 2; ++joint) {
      double x = spinningAngle(joint, 0, f), y = spinningAngle(joint, 1, f), z = spinningAngle(joint, 2, f);
      if (f % 7 == 3) {
        x = 180.0 - x;
        y += 180.0;
        z += 180.0;
      }
      out << ' ' << wrapDegrees(z) << ' ' << wrapDegrees(x) << ' ' << wrapDegrees(y);
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace test
