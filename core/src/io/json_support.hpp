#pragma once
// Private helpers shared by the JSON readers and writers: a cursor that knows its field path and
// fails with it, a locator that finds a field's line and column in the text, and a compact printer.

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "posekit/io/load_error.hpp"

namespace posekit::io::detail {

// "a, b, c": the names of every value in a kAll... table, for "expected one of ..." messages.
template <typename T, std::size_t N>
std::string listNames(const std::array<T, N>& values) {
  std::string out;
  for (const T& v : values) out += (out.empty() ? "" : ", ") + std::string(toString(v));
  return out;
}

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // for writing: keys stay in the order written
using PathStep = std::variant<std::string, std::size_t>;  // object key or array index

// Thrown inside a reader when a field is wrong; the reader's entry point turns it into a LoadError.
struct FieldError {
  std::vector<PathStep> path;
  std::string message;
  bool pointAtKey = false;  // locate the key itself (unknown fields) rather than its value
};

std::string pathToString(const std::vector<PathStep>& path);

// A JSON value and the path that led to it.
class Cursor {
 public:
  Cursor(const Json& value, std::vector<PathStep> path = {}) : value_(&value), path_(std::move(path)) {}

  const Json& json() const { return *value_; }
  const std::vector<PathStep>& path() const { return path_; }

  bool has(std::string_view key) const;
  Cursor field(std::string_view key) const;                  // fails when missing
  std::optional<Cursor> optionalField(std::string_view key) const;
  Cursor at(std::size_t index) const;
  std::size_t size() const { return value_->size(); }

  // Fail unless this is an object whose keys are all in `allowed`.
  void expectObject(std::initializer_list<std::string_view> allowed) const;
  void expectArray() const;
  std::string string() const;
  double number() const;      // finite
  int integer() const;
  glm::vec3 vec3() const;     // exactly three finite numbers

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const Json* value_;
  std::vector<PathStep> path_;
};

// Checks a posekit document's header: an object whose "format" is `format` and whose "version" is
// 1. Checked before the field list, so a rig given where a pose is expected says what it is.
void expectHeader(const Cursor& root, std::string_view format);

// The warning for a document whose "rig" names another rig than `rigName`, if it does.
// `what` is "pose" or "animation".
std::optional<std::string> otherRigWarning(const Cursor& root, const std::string& rigName, std::string_view what,
                                           std::string_view text, std::string_view displayName);

// Parses `text` or returns the parser's error with its line and column.
LoadResult<Json> parseJson(std::string_view text, std::string_view displayName);

// The error for a FieldError, with the line and column of the field in `text` when found.
LoadError toLoadError(const FieldError& error, std::string_view text, std::string_view displayName);

// The JSON type name used in messages: "a string", "an array", "null", ...
std::string describeType(const Json& value);

// Pretty JSON with two-space indents and arrays of plain values kept on one line.
std::string formatJson(const OrderedJson& value);

// The number as it should be written: the shortest decimal that reads back as `value`, given that
// the reader computes float(parsed * scale).
double shortestForFloat(float value, double scale = 1.0);
// The same number, appended as text to `out`: far faster, for long arrays (sampled curves). It
// may be longer than shortestForFloat's text, never reads back as another float.
void appendShortestForFloat(std::string& out, float value, double scale = 1.0);

}  // namespace posekit::io::detail
