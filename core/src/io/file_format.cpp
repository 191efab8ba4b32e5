#include "posekit/io/file_format.hpp"

#include <nlohmann/json.hpp>

namespace posekit::io {

FormatTag sniffFormat(std::string_view text) {
  const nlohmann::json json = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  FormatTag tag;
  if (!json.is_object()) return tag;
  if (const auto it = json.find("format"); it != json.end() && it->is_string()) tag.format = it->get<std::string>();
  if (const auto it = json.find("rig"); it != json.end() && it->is_string()) tag.rig = it->get<std::string>();
  return tag;
}

}  // namespace posekit::io
