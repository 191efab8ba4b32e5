#pragma once
// Numbers as text, written once for everything that prints them: the shortest text that reads back
// exactly (what files get), and the short form error messages show.

#include <string>

namespace posekit {

// The shortest decimal text that reads back as exactly `value` (std::to_chars); -0 is written "0".
std::string formatFloat(float value);
std::string formatDouble(double value);
// The same, appended to `out` without a temporary string.
void appendFloat(std::string& out, float value);
void appendDouble(std::string& out, double value);

// Up to six significant digits, as printf's %g ("0.04", "2.5", "1e+11"): numbers in messages.
std::string formatForMessage(double value);

}  // namespace posekit
