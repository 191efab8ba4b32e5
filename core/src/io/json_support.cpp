#include "json_support.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace posekit::io::detail {
namespace {

struct TextPosition {
  int line = 0;
  int column = 0;
};

TextPosition positionOfOffset(std::string_view text, std::size_t offset) {
  TextPosition pos{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else {
      ++pos.column;
    }
  }
  return pos;
}

// Walks already-parsed JSON text to the value (or key) at a path. The text is known to be valid,
// so the scanner only has to skip values, not check them.
class Locator {
 public:
  explicit Locator(std::string_view text) : text_(text) {}

  std::optional<std::size_t> find(const std::vector<PathStep>& path, bool pointAtKey) {
    skipSpace();
    for (std::size_t depth = 0; depth < path.size(); ++depth) {
      const bool last = depth + 1 == path.size();
      if (const auto* key = std::get_if<std::string>(&path[depth])) {
        if (!enterKey(*key, last && pointAtKey)) return std::nullopt;
        if (last && pointAtKey) return pos_;
      } else if (!enterIndex(std::get<std::size_t>(path[depth]))) {
        return std::nullopt;
      }
    }
    return pos_;
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r')) ++pos_;
  }
  std::string readString() {  // at the opening quote; returns the raw contents
    std::string out;
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) out += text_[pos_++];
      out += text_[pos_++];
    }
    ++pos_;
    return out;
  }
  void skipValue() {
    skipSpace();
    if (pos_ >= text_.size()) return;
    const char c = text_[pos_];
    if (c == '"') {
      readString();
    } else if (c == '{' || c == '[') {
      int depth = 0;
      while (pos_ < text_.size()) {
        const char d = text_[pos_];
        if (d == '"') { readString(); continue; }
        if (d == '{' || d == '[') ++depth;
        if (d == '}' || d == ']') --depth;
        ++pos_;
        if (depth == 0) break;
      }
    } else {
      while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' && text_[pos_] != ']') ++pos_;
    }
    skipSpace();
  }
  bool enterKey(const std::string& key, bool stopAtKey) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != '{') return false;
    ++pos_;
    while (true) {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') return false;
      const std::size_t keyPos = pos_;
      const std::string name = readString();
      skipSpace();
      ++pos_;  // ':'
      skipSpace();
      if (name == key) {  // keys with escapes are rare in our files; raw comparison is enough
        if (stopAtKey) pos_ = keyPos;
        return true;
      }
      skipValue();
      if (pos_ >= text_.size() || text_[pos_] != ',') return false;
      ++pos_;
    }
  }
  bool enterIndex(std::size_t index) {
    skipSpace();
    if (pos_ >= text_.size() || text_[pos_] != '[') return false;
    ++pos_;
    for (std::size_t i = 0; i < index; ++i) {
      skipValue();
      if (pos_ >= text_.size() || text_[pos_] != ',') return false;
      ++pos_;
    }
    skipSpace();
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

// One line: {"name": "ty", "min": -2, "max": 3}.
void formatCompact(const OrderedJson& value, std::string& out) {
  if (value.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (i > 0) out += ", ";
      formatCompact(value[i], out);
    }
    out += ']';
  } else if (value.is_object()) {
    out += '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out += ", ";
      first = false;
      out += OrderedJson(it.key()).dump();
      out += ": ";
      formatCompact(it.value(), out);
    }
    out += '}';
  } else if (value.is_number_float() && std::abs(value.get<double>()) < 1e15 &&
             value.get<double>() == std::floor(value.get<double>())) {
    out += std::to_string(static_cast<long long>(value.get<double>()));  // 35, not 35.0
  } else {
    out += value.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
  }
}

// Values that fit on a line of `kWidth` stay on one line; larger ones open up, one entry a line.
void formatInto(const OrderedJson& value, int indent, std::string& out) {
  constexpr std::size_t kWidth = 100;
  std::string compact;
  formatCompact(value, compact);
  if (!value.is_structured() || value.empty() || indent + compact.size() <= kWidth) {
    out += compact;
    return;
  }
  const bool isArray = value.is_array();
  out += isArray ? "[\n" : "{\n";
  std::size_t i = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++i) {
    out.append(indent + 2, ' ');
    if (!isArray) {
      out += OrderedJson(it.key()).dump();
      out += ": ";
    }
    formatInto(it.value(), indent + 2, out);
    out += i + 1 < value.size() ? ",\n" : "\n";
  }
  out.append(indent, ' ');
  out += isArray ? ']' : '}';
}

}  // namespace

std::string pathToString(const std::vector<PathStep>& path) {
  std::string out;
  for (const PathStep& step : path) {
    if (const auto* key = std::get_if<std::string>(&step)) {
      if (!out.empty()) out += '.';
      out += *key;
    } else {
      out += '[' + std::to_string(std::get<std::size_t>(step)) + ']';
    }
  }
  return out;
}

std::string describeType(const Json& value) {
  switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

bool Cursor::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

Cursor Cursor::field(std::string_view key) const {
  if (!has(key)) fail("missing field \"" + std::string(key) + "\"");
  std::vector<PathStep> path = path_;
  path.emplace_back(std::string(key));
  return Cursor(value_->find(key).value(), std::move(path));
}

std::optional<Cursor> Cursor::optionalField(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return field(key);
}

Cursor Cursor::at(std::size_t index) const {
  std::vector<PathStep> path = path_;
  path.emplace_back(index);
  return Cursor((*value_)[index], std::move(path));
}

void Cursor::expectObject(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("expected an object, found " + describeType(*value_));
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (std::string_view name : allowed) known = known || it.key() == name;
    if (!known) {
      std::string expected;
      for (std::string_view name : allowed) expected += (expected.empty() ? "" : ", ") + std::string(name);
      std::vector<PathStep> path = path_;
      path.emplace_back(it.key());
      throw FieldError{std::move(path), "unknown field; expected one of: " + expected, true};
    }
  }
}

void Cursor::expectArray() const {
  if (!value_->is_array()) fail("expected an array, found " + describeType(*value_));
}

std::string Cursor::string() const {
  if (!value_->is_string()) fail("expected a string, found " + describeType(*value_));
  return value_->get<std::string>();
}

double Cursor::number() const {
  if (!value_->is_number()) fail("expected a number, found " + describeType(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  if (std::abs(v) > 3.0e38) fail("number too large");  // beyond single precision, where values live
  return v;
}

int Cursor::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 1e9) fail("expected a whole number");
  return static_cast<int>(v);
}

glm::vec3 Cursor::vec3() const {
  if (!value_->is_array() || value_->size() != 3) {
    fail("expected an array of 3 numbers, found " +
         (value_->is_array() ? "an array of " + std::to_string(value_->size()) : describeType(*value_)));
  }
  glm::vec3 v;
  for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = static_cast<float>(at(i).number());
  return v;
}

void Cursor::fail(const std::string& message) const { throw FieldError{path_, message}; }

void expectHeader(const Cursor& root, std::string_view format) {
  if (!root.json().is_object()) root.fail("expected an object, found " + describeType(root.json()));
  const Cursor formatField = root.field("format");
  if (formatField.string() != format) {
    formatField.fail("expected \"" + std::string(format) + "\", found \"" + formatField.string() + "\"");
  }
  const Cursor version = root.field("version");
  if (version.integer() != 1) {
    version.fail("unsupported version " + std::to_string(version.integer()) + "; this posekit reads version 1");
  }
}

std::optional<std::string> otherRigWarning(const Cursor& root, const std::string& rigName, std::string_view what,
                                           std::string_view text, std::string_view displayName) {
  const auto rig = root.optionalField("rig");
  if (!rig || rig->string() == rigName) return std::nullopt;
  return toLoadError(FieldError{rig->path(), std::string(what) + " is for rig \"" + rig->string() + "\", applied to rig \"" +
                                                 rigName + "\""},
                     text, displayName)
      .toString();
}

LoadResult<Json> parseJson(std::string_view text, std::string_view displayName) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    LoadError error;
    error.path = std::string(displayName);
    const TextPosition pos = positionOfOffset(text, e.byte > 0 ? e.byte - 1 : 0);
    error.line = pos.line;
    error.column = pos.column;
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
    // error while parsing ..."; keep the part after the position.
    std::string message = e.what();
    const std::size_t colon = message.find(": ", message.find("column"));
    message = colon == std::string::npos ? message : message.substr(colon + 2);
    constexpr std::string_view kValueNoise = "syntax error while parsing value - ";
    if (message.starts_with(kValueNoise)) message = message.substr(kValueNoise.size());
    error.message = "invalid JSON: " + message;
    return error;
  } catch (const Json::out_of_range& e) {
    // A number too large for a double ("number overflow parsing '1e999'"): point at it.
    LoadError error;
    error.path = std::string(displayName);
    const std::string message = e.what();
    const std::size_t open = message.find('\'');
    const std::size_t close = message.rfind('\'');
    const std::string number = open != std::string::npos && close > open ? message.substr(open + 1, close - open - 1) : "";
    if (const std::size_t at = number.empty() ? std::string_view::npos : text.find(number); at != std::string_view::npos) {
      const TextPosition pos = positionOfOffset(text, at);
      error.line = pos.line;
      error.column = pos.column;
    }
    error.message = "number too large: " + (number.empty() ? message : number);
    return error;
  }
}

LoadError toLoadError(const FieldError& fieldError, std::string_view text, std::string_view displayName) {
  LoadError error;
  error.path = std::string(displayName);
  error.field = pathToString(fieldError.path);
  error.message = fieldError.message;
  if (const auto offset = Locator(text).find(fieldError.path, fieldError.pointAtKey)) {
    const TextPosition pos = positionOfOffset(text, *offset);
    error.line = pos.line;
    error.column = pos.column;
  }
  return error;
}

std::string formatJson(const OrderedJson& value) {
  std::string out;
  formatInto(value, 0, out);
  out += '\n';
  return out;
}

double shortestForFloat(float value, double scale) {
  const double exact = static_cast<double>(value) / scale;
  char buffer[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, exact);
    const double parsed = std::strtod(buffer, nullptr);
    if (static_cast<float>(parsed * scale) == value) return parsed;
  }
  return exact;
}

void appendShortestForFloat(std::string& out, float value, double scale) {
  const double exact = static_cast<double>(value) / scale;
  char buffer[40];
  const auto readsBack = [&](const char* end) {
    double parsed = 0.0;
    std::from_chars(buffer, end, parsed);
    return static_cast<float>(parsed * scale) == value;
  };
  // The float's own shortest text (at most 9 digits) mostly reads back; then 9 digits of the
  // double; then the double's shortest text, which is exact (float(exact * scale) is value).
  char* end = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(exact)).ptr;
  if (!readsBack(end)) {
    end = std::to_chars(buffer, buffer + sizeof buffer, exact, std::chars_format::general, 9).ptr;
    if (!readsBack(end)) end = std::to_chars(buffer, buffer + sizeof buffer, exact).ptr;
  }
  out.append(buffer, end);
}

}  // namespace posekit::io::detail
