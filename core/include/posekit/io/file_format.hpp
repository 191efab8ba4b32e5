#pragma once
// Telling posekit's JSON files apart before reading them properly.

#include <string>
#include <string_view>

namespace posekit::io {

struct FormatTag {
  std::string format;  // the "format" field ("posekit-rig", "posekit-pose"), empty when absent
  std::string rig;     // the "rig" field of a pose, empty when absent
};

// The tags of a JSON document, or empty tags when the text is not a JSON object.
FormatTag sniffFormat(std::string_view text);

}  // namespace posekit::io
