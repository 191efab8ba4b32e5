#pragma once
// What readers return: a value, or one error saying where and what, plus any warnings.
// Readers never throw on bad input and never hand back a half-built value.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace posekit::io {

struct LoadError {
  std::string path;    // the file as the user named it, or a display name for text
  int line = 0;        // 1-based; 0 when unknown
  int column = 0;      // 1-based; 0 when unknown
  std::string field;   // JSON field path such as joints[3].parent; empty when none
  std::string message;

  // "rig.json:14:9: joints[3].dofs[0]: min 120 is above max 50"
  std::string toString() const;
};

template <typename T>
class LoadResult {
 public:
  LoadResult(T value, std::vector<std::string> warnings = {})
      : state_(std::move(value)), warnings_(std::move(warnings)) {}
  LoadResult(LoadError error) : state_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<T>(state_); }
  T&& value() && { return std::get<T>(std::move(state_)); }
  const LoadError& error() const { return std::get<LoadError>(state_); }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::variant<T, LoadError> state_;
  std::vector<std::string> warnings_;
};

}  // namespace posekit::io
