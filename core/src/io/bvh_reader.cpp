// The BVH reader: a hand-written scanner over the text (no copies of it), the HIERARCHY parsed with
// an explicit stack (deep nesting cannot overflow the call stack), MOTION rows read line by line.

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/trigonometric.hpp>

#include "posekit/io/bvh.hpp"

#include "posekit/animation/euler_tools.hpp"
#include "posekit/io/file.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace posekit::io {
namespace {

// A place in the text: 1-based line and column (in bytes; a tab is one column).
struct Location {
  int line = 0;
  int column = 0;
};

// Thrown inside the reader only; readBvh turns it into a LoadError.
struct ParseError {
  Location where;
  std::string message;
};

std::string inQuotes(std::string_view text) { return "\"" + std::string(text) + "\""; }

// Whitespace-separated tokens with their lines and columns. CRLF and tabs are whitespace like any other.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  bool atEnd() {
    skipSpace();
    return pos_ >= text_.size();
  }

  // The next token, or an empty view at the end of the text.
  std::string_view next() {
    skipSpace();
    markToken(pos_);
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
    token_ = text_.substr(begin, pos_ - begin);
    return token_;
  }
  // Where the last token (or row, after nextLine) starts.
  Location tokenLocation() const { return tokenWhere_; }
  std::string_view lastToken() const { return token_; }

  void expect(std::string_view keyword) {
    const std::string_view token = next();
    if (token != keyword) fail("expected " + inQuotes(keyword) + ", found " + describe(token));
  }

  double number(std::string_view what) {
    const std::string_view token = next();
    if (token.empty()) fail("expected " + std::string(what) + ", found the end of the file");
    double value = 0.0;
    if (!parseNumber(token, value)) fail("expected " + std::string(what) + ", found " + inQuotes(token));
    return value;
  }

  // The rest of the current line, for MOTION rows; false at the end of the text.
  bool nextLine(std::string_view& lineText) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    lineText = text_.substr(pos_, end - pos_);
    markToken(pos_);
    pos_ = end < text_.size() ? end + 1 : end;
    ++line_;
    lineStart_ = pos_;
    return true;
  }
  // Skips to the start of the next line (what is left of the current one must be blank).
  void finishLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') {
      if (!isSpace(text_[pos_])) fail("expected the end of the line, found " + inQuotes(next()));
      ++pos_;
    }
    if (pos_ < text_.size()) {
      ++pos_;
      ++line_;
      lineStart_ = pos_;
    }
  }

  // Fails at the last token.
  [[noreturn]] void fail(std::string message) const { throw ParseError{tokenWhere_, std::move(message)}; }

  // Where the scan stands: the offset into the text and the line there.
  std::size_t position() const { return pos_; }
  int line() const { return line_; }
  // True once a scan has run into the end of the text: a token, a blank or a line there may go on
  // in bytes not yet read, so what was found is only final when the text is the whole file.
  bool reachedEnd() const { return pos_ >= text_.size(); }

  static std::string describe(std::string_view token) {
    return token.empty() ? "the end of the file" : inQuotes(token.substr(0, 40));
  }

  // A finite decimal number; a leading '+' is allowed.
  static bool parseNumber(std::string_view token, double& value) {
    const char* first = token.data();
    const char* last = first + token.size();
    if (first != last && *first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last && std::isfinite(value);
  }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') {
        ++line_;
        lineStart_ = pos_ + 1;
      }
      ++pos_;
    }
  }
  void markToken(std::size_t at) { tokenWhere_ = {line_, static_cast<int>(at - lineStart_) + 1}; }

  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::size_t lineStart_ = 0;  // where line_ starts in text_
  Location tokenWhere_{1, 1};
  std::string_view token_;
};

// A channel as the file names it: position or rotation about axis 0, 1 or 2.
struct ChannelName {
  bool rotation;
  int axis;
};

std::optional<ChannelName> parseChannelName(std::string_view token) {
  static constexpr std::array<std::string_view, 6> kNames = {"Xposition", "Yposition", "Zposition",
                                                             "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i) {
    if (token == kNames[static_cast<std::size_t>(i)]) return ChannelName{i >= 3, i % 3};
  }
  return std::nullopt;
}

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into the parsed joints
  Location where;   // its name after ROOT or JOINT, or the "End" of End Site
  glm::dvec3 offset{0.0};
  std::vector<ChannelName> channels;
  bool endSite = false;
};

struct ParsedHierarchy {
  std::vector<BvhJoint> joints;
  int channelCount = 0;
};

constexpr double kMaxLength = 1e9;  // larger offsets or translations are taken as a broken file
constexpr double kMaxDegrees = 1e7;  // and larger angles
constexpr int kMaxChannelsPerJoint = 6;

ParsedHierarchy parseHierarchy(Scanner& in) {
  ParsedHierarchy out;
  in.expect("HIERARCHY");
  in.expect("ROOT");

  // A joint's body: "{", OFFSET, CHANNELS (not in an End Site), then children and "}".
  std::vector<int> open;  // the joints whose "}" is still to come
  const auto beginJoint = [&](std::string name, Location where, bool endSite) {
    BvhJoint joint;
    joint.name = std::move(name);
    joint.parent = open.empty() ? -1 : open.back();
    joint.where = where;
    joint.endSite = endSite;
    in.expect("{");
    in.expect("OFFSET");
    for (int k = 0; k < 3; ++k) {
      joint.offset[k] = in.number("an OFFSET number");
      if (std::abs(joint.offset[k]) > kMaxLength) in.fail("OFFSET " + std::to_string(joint.offset[k]) + " is too large");
    }
    if (!endSite) {
      in.expect("CHANNELS");
      const std::string_view countText = in.next();
      int count = -1;
      const auto [ptr, ec] = std::from_chars(countText.data(), countText.data() + countText.size(), count);
      if (ec != std::errc() || ptr != countText.data() + countText.size() || count < 0 || count > kMaxChannelsPerJoint) {
        in.fail("expected a channel count from 0 to 6, found " + Scanner::describe(countText));
      }
      bool seen[2][3] = {};
      for (int c = 0; c < count; ++c) {
        const std::string_view token = in.next();
        const auto channel = parseChannelName(token);
        if (!channel) {
          in.fail("expected channel " + std::to_string(c + 1) + " of " + std::to_string(count) +
                  " (Xposition ... Zrotation), found " + Scanner::describe(token));
        }
        if (seen[channel->rotation][channel->axis]) in.fail("channel " + inQuotes(token) + " listed twice");
        if (!channel->rotation && seen[1][0] + seen[1][1] + seen[1][2] > 0) {
          in.fail("position channel " + inQuotes(token) + " after a rotation channel is not supported");
        }
        seen[channel->rotation][channel->axis] = true;
        joint.channels.push_back(*channel);
      }
      out.channelCount += count;
    }
    open.push_back(static_cast<int>(out.joints.size()));
    out.joints.push_back(std::move(joint));
  };

  const std::string_view rootName = in.next();
  if (rootName.empty() || rootName == "{") in.fail("expected the root joint's name, found " + Scanner::describe(rootName));
  beginJoint(std::string(rootName), in.tokenLocation(), false);

  while (!open.empty()) {
    const std::string_view token = in.next();
    const Location where = in.tokenLocation();
    if (token == "}") {
      open.pop_back();
    } else if (out.joints[static_cast<std::size_t>(open.back())].endSite) {
      in.fail("expected \"}\" to close the End Site, found " + Scanner::describe(token));
    } else if (token == "JOINT") {
      const std::string_view name = in.next();
      if (name.empty() || name == "{") in.fail("expected a joint name, found " + Scanner::describe(name));
      beginJoint(std::string(name), in.tokenLocation(), false);
    } else if (token == "End") {
      in.expect("Site");
      beginJoint({}, where, true);
    } else if (token == "ROOT") {
      in.fail("a second ROOT inside a joint: expected \"JOINT\", \"End Site\" or \"}\"");
    } else {
      in.fail("expected \"JOINT\", \"End Site\" or \"}\", found " + Scanner::describe(token));
    }
  }
  // Checked here rather than left to the builder, whose message counts joints instead of lines.
  std::map<std::string_view, int> lineOfName;
  for (const BvhJoint& joint : out.joints) {
    if (joint.endSite) continue;
    const auto [it, inserted] = lineOfName.emplace(joint.name, joint.where.line);
    if (!inserted) {
      throw ParseError{joint.where, "duplicate joint name " + inQuotes(joint.name) + " (also on line " +
                                       std::to_string(it->second) + ")"};
    }
  }
  return out;
}

// How a BVH joint becomes a posekit joint, and where each of its channels goes in a pose.
struct JointMapping {
  JointSpec spec;
  std::vector<int> channelParam;  // per channel: the parameter index within the joint
};

JointMapping mapJoint(const BvhJoint& joint, const BvhReadOptions& options) {
  JointMapping out;
  JointSpec& spec = out.spec;
  spec.name = joint.name;
  spec.offset.translation = glm::vec3(joint.offset * options.scale);

  std::vector<int> rotationAxes;  // in listing order
  bool hasPosition[3] = {};
  int positionCount = 0;
  for (const ChannelName& c : joint.channels) {
    if (c.rotation) {
      rotationAxes.push_back(c.axis);
    } else {
      hasPosition[c.axis] = true;
      ++positionCount;
      if (options.positionsReplaceOffset) spec.offset.translation[c.axis] = 0.0f;
    }
  }
  const int rotationCount = static_cast<int>(rotationAxes.size());

  // The Euler order: the listing reversed, with any missing axes acting last.
  const auto orderFromListing = [&]() {
    std::array<int, 3> applied{};
    int n = 0;
    for (int i = rotationCount - 1; i >= 0; --i) applied[static_cast<std::size_t>(n++)] = rotationAxes[static_cast<std::size_t>(i)];
    for (int axis = 0; axis < 3; ++axis) {
      if (std::find(applied.begin(), applied.begin() + n, axis) == applied.begin() + n) applied[static_cast<std::size_t>(n++)] = axis;
    }
    for (EulerOrder order : kAllEulerOrders) {
      if (eulerAxis(order, 0) == applied[0] && eulerAxis(order, 1) == applied[1]) return order;
    }
    return EulerOrder::XYZ;
  };
  const ParamLimit locked{0.0f, 0.0f, 0.0f};

  if (joint.channels.empty()) {
    spec.type = JointType::Fixed;
  } else if (positionCount == 0 && rotationCount == 1) {
    spec.type = JointType::Revolute;
    spec.axis = glm::vec3(0.0f);
    spec.axis[rotationAxes[0]] = 1.0f;
    out.channelParam = {0};
  } else if (positionCount == 1 && rotationCount == 0) {
    spec.type = JointType::Prismatic;
    spec.axis = glm::vec3(0.0f);
    spec.axis[joint.channels[0].axis] = 1.0f;
    out.channelParam = {0};
  } else if (positionCount == 0) {
    spec.type = JointType::Spherical;
    spec.order = orderFromListing();
    for (int axis = 0; axis < 3; ++axis) {
      if (std::find(rotationAxes.begin(), rotationAxes.end(), axis) == rotationAxes.end()) spec.limits[static_cast<std::size_t>(axis)] = locked;
    }
    for (const ChannelName& c : joint.channels) out.channelParam.push_back(c.axis);
  } else {
    spec.type = JointType::Free;
    spec.order = orderFromListing();
    for (int axis = 0; axis < 3; ++axis) {
      if (!hasPosition[axis]) spec.limits[static_cast<std::size_t>(axis)] = locked;
      if (std::find(rotationAxes.begin(), rotationAxes.end(), axis) == rotationAxes.end()) spec.limits[static_cast<std::size_t>(3 + axis)] = locked;
    }
    for (const ChannelName& c : joint.channels) out.channelParam.push_back(c.rotation ? 3 + c.axis : c.axis);
  }
  return out;
}

// End Sites are named after their parent: "<parent>_end", with a number added if that is taken.
void nameEndSites(std::vector<BvhJoint>& joints) {
  std::vector<std::string> taken;
  for (const BvhJoint& j : joints) {
    if (!j.endSite) taken.push_back(j.name);
  }
  std::sort(taken.begin(), taken.end());
  const auto isTaken = [&](const std::string& name) { return std::binary_search(taken.begin(), taken.end(), name); };
  for (BvhJoint& j : joints) {
    if (!j.endSite) continue;
    std::string name = joints[static_cast<std::size_t>(j.parent)].name + "_end";
    for (int n = 2; isTaken(name); ++n) name = joints[static_cast<std::size_t>(j.parent)].name + "_end" + std::to_string(n);
    taken.insert(std::upper_bound(taken.begin(), taken.end(), name), name);
    j.name = std::move(name);
  }
}

struct Motion {
  long frameCount = 0;
  double frameTime = 0.0;
  std::vector<std::vector<float>> columns;  // per channel, frameCount values in file units
};

// MOTION up to its rows: the frame count and time, the columns reserved. `bytesLeft` is what
// follows the header in the file: each value takes at least two characters ("0 "), so it bounds
// what a lying Frames: can make us reserve.
Motion parseMotionHeader(Scanner& in, int channelCount, std::size_t bytesLeft) {
  Motion motion;
  const std::string_view section = in.next();
  if (section == "ROOT") in.fail("a second ROOT: only one skeleton per file is supported; expected \"MOTION\"");
  if (section != "MOTION") in.fail("expected \"MOTION\", found " + Scanner::describe(section));
  in.expect("Frames:");
  const std::string_view countText = in.next();
  const auto [ptr, ec] = std::from_chars(countText.data(), countText.data() + countText.size(), motion.frameCount);
  if (ec != std::errc() || ptr != countText.data() + countText.size() || motion.frameCount < 0) {
    in.fail("expected a frame count, found " + Scanner::describe(countText));
  }
  in.expect("Frame");
  in.expect("Time:");
  motion.frameTime = in.number("the frame time in seconds");
  const std::string timeText(in.lastToken());
  if (!(motion.frameTime > 0.0)) in.fail("Frame Time must be above 0, found " + timeText);
  if (!std::isfinite(1.0 / motion.frameTime)) in.fail("Frame Time " + timeText + " is too small");
  in.finishLine();

  const std::size_t perRow = static_cast<std::size_t>(std::max(channelCount, 1));
  const std::size_t rowsThatFit = (bytesLeft / 2 + 1) / perRow + 1;
  motion.columns.resize(static_cast<std::size_t>(channelCount));
  for (auto& column : motion.columns) column.reserve(std::min<std::size_t>(static_cast<std::size_t>(motion.frameCount), rowsThatFit));
  return motion;
}

// The MOTION rows, fed one line at a time (without its '\n') with its line number, from the
// whole text or from chunks of the file. Row errors name the row's line and a column in it: the
// offending value's, or for a row (or the file) that ends too soon, the column just past its last
// value.
class RowReader {
 public:
  // `lastLine`: the line of the header's last token, named when the file ends before any row.
  // `limits` holds per channel the largest magnitude a sane file has there.
  RowReader(Motion& motion, const std::vector<double>& limits, std::vector<std::string>& warnings,
            std::string_view displayName, int lastLine)
      : motion_(motion), limits_(limits), warnings_(warnings), displayName_(displayName), line_(lastLine) {}

  // False when the rows are done (a row past Frames:, warned about): read no further.
  bool line(std::string_view lineText, int lineNumber) {
    line_ = lineNumber;
    const int channelCount = static_cast<int>(limits_.size());
    std::size_t pos = 0;
    const auto skip = [&]() {
      while (pos < lineText.size() && (lineText[pos] == ' ' || lineText[pos] == '\t' || lineText[pos] == '\r')) ++pos;
    };
    skip();
    if (pos == lineText.size()) {  // blank lines (the end of the file, mostly)
      pastLastValue_ = 1;
      return true;
    }
    if (row_ == motion_.frameCount) {
      warnings_.push_back(std::string(displayName_) + ":" + std::to_string(lineNumber) + ": rows after the " +
                          std::to_string(motion_.frameCount) + " frames of \"Frames:\" ignored");
      return false;
    }
    int count = 0;
    while (pos < lineText.size()) {
      const std::size_t begin = pos;
      while (pos < lineText.size() && lineText[pos] != ' ' && lineText[pos] != '\t' && lineText[pos] != '\r') ++pos;
      const std::string_view token = lineText.substr(begin, pos - begin);
      const std::size_t column = begin + 1;
      pastLastValue_ = pos + 1;
      double value = 0.0;
      if (!Scanner::parseNumber(token, value)) {
        failAt(column, "frame " + std::to_string(row_) + ": expected a number, found " + Scanner::describe(token));
      }
      if (count == channelCount) {
        failAt(column, "frame " + std::to_string(row_) + " has more than the " + std::to_string(channelCount) +
                           " values the channels need");
      }
      if (std::abs(value) > limits_[static_cast<std::size_t>(count)]) {
        failAt(column, "frame " + std::to_string(row_) + ": value " + std::string(token) + " is too large for channel " +
                           std::to_string(count + 1));
      }
      motion_.columns[static_cast<std::size_t>(count)].push_back(static_cast<float>(value));
      ++count;
      skip();
    }
    if (count != channelCount) {
      failAt(pastLastValue_, "frame " + std::to_string(row_) + " has " + std::to_string(count) + " values, expected " +
                                 std::to_string(channelCount));
    }
    ++row_;
    return true;
  }

  // After the last line: fails when there were fewer rows than Frames: says.
  void finish() const {
    if (row_ < motion_.frameCount) {
      failAt(pastLastValue_, "the file ends after " + std::to_string(row_) + " frames; \"Frames:\" says " +
                                 std::to_string(motion_.frameCount));
    }
  }

 private:
  [[noreturn]] void failAt(std::size_t column, std::string message) const {
    throw ParseError{{line_, static_cast<int>(column)}, std::move(message)};
  }

  Motion& motion_;
  const std::vector<double>& limits_;
  std::vector<std::string>& warnings_;
  std::string_view displayName_;
  int line_;
  long row_ = 0;
  std::size_t pastLastValue_ = 1;
};

BvhFigure buildAnimation(std::vector<BvhJoint>& joints, Motion& motion,
                  const BvhReadOptions& options, std::string_view displayName) {
  nameEndSites(joints);
  SkeletonBuilder builder(std::string(std::filesystem::path(displayName).stem().string()));
  std::vector<JointMapping> mappings;
  mappings.reserve(joints.size());
  for (const BvhJoint& joint : joints) {
    JointMapping mapping = mapJoint(joint, options);
    if (joint.parent >= 0) mapping.spec.parent = joints[static_cast<std::size_t>(joint.parent)].name;
    mappings.push_back(std::move(mapping));
  }
  // Boxes along the bones, as thick for a figure in centimetres as for one in metres: the rest
  // figure's largest extent against a person's 1.7 m. (Parents come before children in the file.)
  std::vector<glm::vec3> rest(joints.size());
  glm::vec3 low(0.0f), high(0.0f);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    rest[j] = mappings[j].spec.offset.translation + (parent >= 0 ? rest[static_cast<std::size_t>(parent)] : glm::vec3(0.0f));
    low = glm::min(low, rest[j]);
    high = glm::max(high, rest[j]);
  }
  const glm::vec3 extent = high - low;
  const float size = std::max({extent.x, extent.y, extent.z});
  const float figureScale = size > 0.0f ? size / 1.7f : 1.0f;
  std::vector<bool> boxed(joints.size(), false);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int parent = joints[j].parent;
    if (parent < 0 || boxed[static_cast<std::size_t>(parent)]) continue;
    boxed[static_cast<std::size_t>(parent)] = true;
    mappings[static_cast<std::size_t>(parent)].spec.proxy = boneProxy(mappings[j].spec.offset.translation, figureScale);
  }
  for (const JointMapping& mapping : mappings) builder.addJoint(mapping.spec);
  Skeleton skeleton = [&]() {
    try {
      return builder.build();
    } catch (const SkeletonError& e) {
      const Location where = e.joint() >= 0 ? joints[static_cast<std::size_t>(e.joint())].where : Location{};
      const std::string who = e.joint() >= 0 ? "joint " + inQuotes(joints[static_cast<std::size_t>(e.joint())].name) + ": " : "";
      throw ParseError{where, who + e.detail()};
    }
  }();

  const double fps = 1.0 / motion.frameTime;
  const double last = static_cast<double>(std::max<long>(motion.frameCount - 1, 0));
  Animation animation(skeleton, fps, 0.0, last);
  if (motion.frameCount == 0) return BvhFigure{std::move(skeleton), std::move(animation)};

  const std::size_t rows = static_cast<std::size_t>(motion.frameCount);
  std::size_t column = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const BvhJoint& joint = joints[j];
    const JointIndex index = *skeleton.findJoint(joint.name);
    const int firstParam = skeleton.joint(index).firstParam;
    for (std::size_t c = 0; c < joint.channels.size(); ++c, ++column) {
      const bool angle = joint.channels[c].rotation;
      const double unit = angle ? kRadiansPerDegree : options.scale;
      // The column becomes the curve's samples, converted in place: no copy, no keys.
      std::vector<float>& values = motion.columns[column];
      values.resize(rows);
      for (float& v : values) v = static_cast<float>(static_cast<double>(v) * unit);
      animation.setCurve(firstParam + mappings[j].channelParam[c], Curve::sampled(0.0, std::move(values)));
    }
  }
  if (options.eulerFilter) filterEuler(skeleton, animation);
  return BvhFigure{std::move(skeleton), std::move(animation)};
}

// The channel limits per channel, in file order.
std::vector<double> channelLimits(const ParsedHierarchy& hierarchy) {
  std::vector<double> limits;
  for (const BvhJoint& joint : hierarchy.joints) {
    for (const ChannelName& c : joint.channels) limits.push_back(c.rotation ? kMaxDegrees : kMaxLength);
  }
  return limits;
}

// Thrown when the file itself cannot be read on (not a parse error: no line or column).
struct ReadFailure {
  std::string message;
};

// Runs `read` (which fills the warnings and returns the figure) and turns what it throws into the
// LoadError naming `displayName`.
template <class Read>
LoadResult<BvhFigure> guardedRead(std::string_view displayName, const BvhReadOptions& options, Read read) {
  const auto error = [&](Location where, std::string message) {
    return LoadResult<BvhFigure>(LoadError{std::string(displayName), where.line, where.column, {}, std::move(message)});
  };
  if (!std::isfinite(options.scale) || !(options.scale > 0.0)) {
    return error({}, "scale must be a finite number above 0, got " + std::to_string(options.scale));
  }
  try {
    std::vector<std::string> warnings;
    BvhFigure figure = read(warnings);
    return LoadResult<BvhFigure>(std::move(figure), std::move(warnings));
  } catch (const ParseError& e) {
    return error(e.where, e.message);
  } catch (const ReadFailure& e) {
    return error({}, e.message);
  } catch (const std::bad_alloc&) {
    return error({}, "not enough memory to load the file");
  } catch (const std::exception& e) {  // a curve or animation refused a value: a bug, not a crash
    return error({}, e.what());
  }
}

// Reads up to `count` more bytes of `in` onto the end of `bytes`; returns how many came.
std::size_t readMore(std::ifstream& in, std::string& bytes, std::size_t count) {
  const std::size_t had = bytes.size();
  bytes.resize(had + count);
  in.read(bytes.data() + had, static_cast<std::streamsize>(count));
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  bytes.resize(had + got);
  if (in.bad()) throw ReadFailure{std::string("cannot read: ") + std::strerror(errno)};
  return got;
}

// Opens `path` for reading, with readTextFile's errors.
std::optional<LoadError> openBvhFile(const std::filesystem::path& path, std::ifstream& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return LoadError{path.string(), 0, 0, "", "cannot read: is a directory"};
  file.open(path, std::ios::binary);
  if (!file) return LoadError{path.string(), 0, 0, "", std::string("cannot open: ") + std::strerror(errno)};
  return std::nullopt;
}

// Reads the file's head into `head` and runs `parse` (the hierarchy, and MOTION's header) on it;
// again on a longer head whenever the scan ran into the head's end, since the next bytes might
// have continued the token or line it stopped at. So the head ends past what `parse` read, and an
// error it found is the whole file's. Returns the scanner where `parse` left it.
template <class Parse>
Scanner parseHead(std::ifstream& file, std::size_t chunkBytes, std::string& head, bool& atEof, Parse parse) {
  atEof = readMore(file, head, chunkBytes) < chunkBytes;
  for (;;) {
    Scanner in(head);
    try {
      parse(in);
      if (!in.reachedEnd() || atEof) return in;
    } catch (const ParseError&) {
      if (!in.reachedEnd() || atEof) throw;
    }
    const std::size_t more = std::max(chunkBytes, head.size());
    atEof = readMore(file, head, more) < more;
  }
}

}  // namespace

LoadResult<BvhFigure> readBvh(std::string_view text, std::string_view displayName, const BvhReadOptions& options) {
  return guardedRead(displayName, options, [&](std::vector<std::string>& warnings) {
    Scanner in(text);
    ParsedHierarchy hierarchy = parseHierarchy(in);
    const std::vector<double> limits = channelLimits(hierarchy);
    Motion motion = parseMotionHeader(in, static_cast<int>(limits.size()), text.size() - in.position());
    RowReader rows(motion, limits, warnings, displayName, in.tokenLocation().line);
    std::string_view lineText;
    while (in.nextLine(lineText)) {
      if (!rows.line(lineText, in.tokenLocation().line)) break;
    }
    rows.finish();
    return buildAnimation(hierarchy.joints, motion, options, displayName);
  });
}

LoadResult<BvhFigure> loadBvhFile(const std::filesystem::path& path, const BvhReadOptions& options, std::size_t chunkBytes) {
  std::ifstream file;
  if (auto error = openBvhFile(path, file)) return *error;
  std::error_code ec;
  const auto fileSize = std::filesystem::file_size(path, ec);
  const bool sizeKnown = !ec;
  chunkBytes = std::max<std::size_t>(chunkBytes, 1);
  const std::string displayName = path.string();

  return guardedRead(displayName, options, [&](std::vector<std::string>& warnings) {
    std::string head;
    bool atEof = false;
    ParsedHierarchy hierarchy;
    Motion motion;
    std::vector<double> limits;
    const Scanner in = parseHead(file, chunkBytes, head, atEof, [&](Scanner& scan) {
      hierarchy = parseHierarchy(scan);
      limits = channelLimits(hierarchy);
      const std::size_t left = sizeKnown && fileSize > scan.position() ? static_cast<std::size_t>(fileSize) - scan.position()
                                                                       : head.size() - scan.position();
      motion = parseMotionHeader(scan, static_cast<int>(limits.size()), left);
    });
    const std::size_t rowsStart = in.position();
    int line = in.line();
    const int headerLine = in.tokenLocation().line;

    // The rows, a chunk at a time: whole lines go straight to the reader from the chunk, a line
    // split across chunks is carried over.
    RowReader rows(motion, limits, warnings, displayName, headerLine);
    const auto buffer = std::make_unique_for_overwrite<char[]>(chunkBytes);  // not zero-filled
    std::string_view chunk = std::string_view(head).substr(rowsStart);
    std::string carry;
    bool done = false;
    for (;;) {
      while (!done) {
        const std::size_t end = chunk.find('\n');
        if (end == std::string_view::npos) break;
        if (carry.empty()) {
          done = !rows.line(chunk.substr(0, end), line++);
        } else {
          carry.append(chunk.substr(0, end));
          done = !rows.line(carry, line++);
          carry.clear();
        }
        chunk.remove_prefix(end + 1);
      }
      if (done) break;
      carry.append(chunk);
      if (atEof) {
        if (!carry.empty()) rows.line(carry, line);
        break;
      }
      if (!head.empty()) head = std::string();  // its rows are read: free it
      file.read(buffer.get(), static_cast<std::streamsize>(chunkBytes));
      if (file.bad()) throw ReadFailure{std::string("cannot read: ") + std::strerror(errno)};
      const std::size_t got = static_cast<std::size_t>(file.gcount());
      atEof = got < chunkBytes;
      chunk = std::string_view(buffer.get(), got);
    }
    rows.finish();
    return buildAnimation(hierarchy.joints, motion, options, displayName);
  });
}

LoadResult<Skeleton> loadBvhSkeleton(const std::filesystem::path& path, const BvhReadOptions& options) {
  std::ifstream file;
  if (auto error = openBvhFile(path, file)) return *error;
  const std::string displayName = path.string();
  auto figure = guardedRead(displayName, options, [&](std::vector<std::string>&) {
    std::string head;
    bool atEof = false;
    ParsedHierarchy hierarchy;
    parseHead(file, kBvhReadChunkBytes, head, atEof, [&](Scanner& scan) { hierarchy = parseHierarchy(scan); });
    Motion none;  // no frames: the skeleton and an empty animation
    none.frameTime = 1.0;
    return buildAnimation(hierarchy.joints, none, options, displayName);
  });
  if (!figure) return figure.error();
  return std::move(figure).value().skeleton;
}

}  // namespace posekit::io
