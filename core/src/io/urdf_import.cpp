#include "posekit/io/urdf_import.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>

#include "posekit/io/file.hpp"
#include "posekit/math/euler.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace posekit::io {
namespace {

// Beyond this (metres, radians or plain factors) a number is a typo or garbage, not a robot.
constexpr double kMaxMagnitude = 1e6;
// Deeper XML than this is not a robot description; TinyXML recurses per level, so refusing it
// first keeps a hostile file from exhausting the stack.
constexpr int kMaxXmlDepth = 256;
// The edge of the box drawn for a mesh visual, whose mesh posekit does not load.
constexpr double kMeshBoxSize = 0.05;

// Thrown inside this file only; readUrdf turns it into a LoadError.
struct Failure {
  int line;
  std::string message;
  int column = 0;
};

std::string formatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return buffer;
}

int lineAt(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

// ---- the text before TinyXML -------------------------------------------------------------------

// Refuses NUL bytes (TinyXML would stop there silently) and nesting deeper than kMaxXmlDepth. A
// lexical scan only: comments, CDATA, processing instructions and quoted attribute values are
// skipped, everything else TinyXML judges.
void checkRawText(std::string_view text) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    throw Failure{lineAt(text, nul), "the file contains a NUL byte; URDF is text"};
  }
  int depth = 0;
  std::size_t i = 0;
  const auto skipPast = [&](std::string_view end) {
    const auto at = text.find(end, i);
    i = at == std::string_view::npos ? text.size() : at + end.size();
  };
  while ((i = text.find('<', i)) != std::string_view::npos) {
    const std::string_view rest = text.substr(i);
    if (rest.starts_with("<!--")) { skipPast("-->"); continue; }
    if (rest.starts_with("<![CDATA[")) { skipPast("]]>"); continue; }
    if (rest.starts_with("<?")) { skipPast("?>"); continue; }
    if (rest.starts_with("<!")) { skipPast(">"); continue; }
    const bool closing = rest.starts_with("</");
    const std::size_t start = i;
    char quote = 0;
    for (++i; i < text.size(); ++i) {
      if (quote) {
        if (text[i] == quote) quote = 0;
      } else if (text[i] == '"' || text[i] == '\'') {
        quote = text[i];
      } else if (text[i] == '>') {
        break;
      }
    }
    if (i >= text.size()) return;  // unterminated tag: TinyXML reports it with its line
    if (closing) {
      --depth;
    } else if (text[i - 1] != '/' && ++depth > kMaxXmlDepth) {
      throw Failure{lineAt(text, start), "XML nested more than " + std::to_string(kMaxXmlDepth) + " elements deep"};
    }
    ++i;
  }
}

// ---- numbers as written --------------------------------------------------------------------

// The whitespace-separated numbers of an attribute value.
std::optional<std::vector<double>> parseNumbers(std::string_view value, std::string* bad) {
  std::vector<double> out;
  std::size_t i = 0;
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (i < value.size()) {
    while (i < value.size() && isSpace(value[i])) ++i;
    if (i == value.size()) break;
    std::size_t end = i;
    while (end < value.size() && !isSpace(value[end])) ++end;
    std::string_view token = value.substr(i, end - i);
    std::string_view digits = token.starts_with('+') ? token.substr(1) : token;
    double number = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty()) {
      *bad = std::string(token);
      return std::nullopt;
    }
    out.push_back(number);
    i = end;
  }
  return out;
}

enum class Sign { Any, NonNegative };

// Checks attribute `name` of `element`, if present: `count` numbers, finite, not absurd.
// `what` names the place in messages ("joint 'elbow': origin xyz").
void checkNumbers(const TiXmlElement& element, const char* name, std::size_t count, Sign sign,
                  const std::string& what) {
  const char* value = element.Attribute(name);
  if (!value) return;
  const int line = element.Row();
  std::string bad;
  const auto numbers = parseNumbers(value, &bad);
  if (!numbers) throw Failure{line, what + ": \"" + bad + "\" is not a number"};
  if (numbers->size() != count) {
    throw Failure{line, what + ": expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
                            ", found " + std::to_string(numbers->size()) + " (\"" + value + "\")"};
  }
  for (const double n : *numbers) {
    if (!std::isfinite(n)) throw Failure{line, what + ": " + formatNumber(n) + " is not a finite number"};
    if (std::abs(n) > kMaxMagnitude) {
      throw Failure{line, what + ": " + formatNumber(n) + " is out of range (more than " +
                              formatNumber(kMaxMagnitude) + " in size)"};
    }
    if (sign == Sign::NonNegative && n < 0.0) throw Failure{line, what + ": " + formatNumber(n) + " is negative"};
  }
}

void checkOrigin(const TiXmlElement& parent, const std::string& what) {
  if (const TiXmlElement* origin = parent.FirstChildElement("origin")) {
    checkNumbers(*origin, "xyz", 3, Sign::Any, what + "origin xyz");
    checkNumbers(*origin, "rpy", 3, Sign::Any, what + "origin rpy");
  }
}

void checkJointNumbers(const TiXmlElement& joint, const std::string& what) {
  checkOrigin(joint, what);
  if (const TiXmlElement* axis = joint.FirstChildElement("axis")) checkNumbers(*axis, "xyz", 3, Sign::Any, what + "axis xyz");
  if (const TiXmlElement* limit = joint.FirstChildElement("limit")) {
    checkNumbers(*limit, "lower", 1, Sign::Any, what + "limit lower");
    checkNumbers(*limit, "upper", 1, Sign::Any, what + "limit upper");
  }
  if (const TiXmlElement* mimic = joint.FirstChildElement("mimic")) {
    checkNumbers(*mimic, "multiplier", 1, Sign::Any, what + "mimic multiplier");
    checkNumbers(*mimic, "offset", 1, Sign::Any, what + "mimic offset");
  }
}

void checkLinkNumbers(const TiXmlElement& link, const std::string& what) {
  for (const TiXmlElement* visual = link.FirstChildElement("visual"); visual;
       visual = visual->NextSiblingElement("visual")) {
    checkOrigin(*visual, what + "visual ");
    // urdfdom drops a visual it cannot read without failing; refuse it instead.
    const TiXmlElement* geometry = visual->FirstChildElement("geometry");
    if (!geometry) throw Failure{visual->Row(), what + "visual without <geometry>"};
    const TiXmlElement* shape = geometry->FirstChildElement();
    if (!shape) throw Failure{geometry->Row(), what + "empty <geometry>"};
    const std::string& kind = shape->ValueStr();
    if (kind != "box" && kind != "cylinder" && kind != "sphere" && kind != "mesh") {
      throw Failure{shape->Row(), what + "geometry <" + kind + "> is not supported; expected box, cylinder, sphere or mesh"};
    }
    if (const TiXmlElement* box = geometry->FirstChildElement("box")) {
      checkNumbers(*box, "size", 3, Sign::NonNegative, what + "box size");
    }
    if (const TiXmlElement* cylinder = geometry->FirstChildElement("cylinder")) {
      checkNumbers(*cylinder, "radius", 1, Sign::NonNegative, what + "cylinder radius");
      checkNumbers(*cylinder, "length", 1, Sign::NonNegative, what + "cylinder length");
    }
    if (const TiXmlElement* sphere = geometry->FirstChildElement("sphere")) {
      checkNumbers(*sphere, "radius", 1, Sign::NonNegative, what + "sphere radius");
    }
    if (const TiXmlElement* mesh = geometry->FirstChildElement("mesh")) {
      checkNumbers(*mesh, "scale", 3, Sign::Any, what + "mesh scale");
    }
  }
}

// rpy of an element's <origin> as written (urdfdom keeps only a quaternion); zero when absent.
// The numbers were checked by checkOrigin.
glm::vec3 originRpy(const TiXmlElement& parent) {
  const TiXmlElement* origin = parent.FirstChildElement("origin");
  const char* rpy = origin ? origin->Attribute("rpy") : nullptr;
  if (!rpy) return glm::vec3(0.0f);
  std::string bad;
  const auto numbers = parseNumbers(rpy, &bad);
  if (!numbers || numbers->size() != 3) throw Failure{origin->Row(), "origin rpy: unreadable"};
  return {static_cast<float>((*numbers)[0]), static_cast<float>((*numbers)[1]), static_cast<float>((*numbers)[2])};
}

// ---- the <robot>'s own elements ----------------------------------------------------------------

// The <link> and <joint> children of <robot>, by name. Only direct children count: <joint>
// elements inside <transmission> merely refer to joints.
struct XmlIndex {
  std::map<std::string, const TiXmlElement*, std::less<>> links;
  std::map<std::string, const TiXmlElement*, std::less<>> joints;
  std::vector<const TiXmlElement*> jointOrder;  // file order

  int lineOf(const std::map<std::string, const TiXmlElement*, std::less<>>& from, std::string_view name) const {
    const auto it = from.find(name);
    return it == from.end() ? 0 : it->second->Row();
  }
  int linkLine(std::string_view name) const { return lineOf(links, name); }
  int jointLine(std::string_view name) const { return lineOf(joints, name); }
};

XmlIndex indexRobot(const TiXmlElement& robot) {
  XmlIndex index;
  for (const TiXmlElement* e = robot.FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view tag = e->ValueStr();
    if (tag != "link" && tag != "joint") continue;
    const char* nameAttribute = e->Attribute("name");
    if (!nameAttribute || !*nameAttribute) throw Failure{e->Row(), std::string(tag) + ": missing name"};
    const std::string name = nameAttribute;
    auto& into = tag == "link" ? index.links : index.joints;
    if (const auto [it, inserted] = into.emplace(name, e); !inserted) {
      throw Failure{e->Row(), std::string(tag) + " '" + name + "': a second " + std::string(tag) +
                                  " of this name (the first is on line " + std::to_string(it->second->Row()) + ")"};
    }
    if (tag == "link") {
      checkLinkNumbers(*e, "link '" + name + "': ");
    } else {
      checkJointNumbers(*e, "joint '" + name + "': ");
      index.jointOrder.push_back(e);
    }
  }
  return index;
}

// ---- urdfdom's messages ------------------------------------------------------------------------

// Collects what urdfdom logs through console_bridge while it parses, so nothing reaches stderr;
// anyone else's messages go on to the handler that was installed before.
class UrdfdomLog : public console_bridge::OutputHandler {
 public:
  explicit UrdfdomLog(console_bridge::OutputHandler* previous) : previous_(previous) {}

  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (filename && std::string_view(filename).find("urdf") != std::string_view::npos) {
      if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
      else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) warnings.push_back(text);
    } else if (previous_) {
      previous_->log(text, level, filename, line);
    }
  }

  std::vector<std::string> errors;
  std::vector<std::string> warnings;

 private:
  console_bridge::OutputHandler* previous_;
};

// console_bridge's handler is one global; one parse at a time owns it.
std::mutex& urdfdomMutex() {
  static std::mutex mutex;
  return mutex;
}

struct UrdfdomParse {
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;

  UrdfdomParse() = default;
  UrdfdomParse(UrdfdomParse&&) = default;
  UrdfdomParse& operator=(UrdfdomParse&&) = default;
  // Links hold their children by shared_ptr, so links joined in a cycle (a file we refuse) would
  // keep each other alive: cut those edges before the model goes.
  ~UrdfdomParse() {
    if (!model) return;
    for (auto& [name, link] : model->links_) {
      if (link) link->child_links.clear();
    }
  }
};

UrdfdomParse parseWithUrdfdom(const std::string& text) {
  const std::lock_guard lock(urdfdomMutex());
  UrdfdomLog log(console_bridge::getOutputHandler());
  const console_bridge::LogLevel previousLevel = console_bridge::getLogLevel();
  console_bridge::useOutputHandler(&log);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  UrdfdomParse result;
  try {
    result.model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    log.errors.push_back(e.what());
  } catch (...) {
    log.errors.push_back("unknown exception");
  }
  console_bridge::setLogLevel(previousLevel);
  console_bridge::restorePreviousOutputHandler();
  result.errors = std::move(log.errors);
  result.warnings = std::move(log.warnings);
  return result;
}

// The names urdfdom quotes in a message: [name] and 'name', those after "joint" or "link" first.
std::vector<std::string> quotedNames(const std::string& message) {
  std::vector<std::string> preferred, others;
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char open = message[i];
    if (open != '[' && open != '\'') continue;
    const char close = open == '[' ? ']' : '\'';
    const std::size_t end = message.find(close, i + 1);
    if (end == std::string::npos) break;
    std::string name = message.substr(i + 1, end - i - 1);
    const std::string before = message.substr(i >= 6 ? i - 6 : 0, i >= 6 ? 6 : i);
    const bool named = before.find("joint") != std::string::npos || before.find("link") != std::string::npos;
    (named ? preferred : others).push_back(std::move(name));
    i = end;
  }
  preferred.insert(preferred.end(), others.begin(), others.end());
  return preferred;
}

// urdfdom's failure as one error: its messages (first sentence each, without the generic
// follow-ups), at the line of the first joint or link they name, else at `robotLine`.
Failure urdfdomFailure(const std::vector<std::string>& errors, const XmlIndex& index, int robotLine) {
  std::string message;
  int line = 0;
  for (const std::string& error : errors) {
    if (error.find("xml is not initialized correctly") != std::string::npos) continue;
    std::string sentence = error.substr(0, error.find(".  "));
    while (!sentence.empty() && (sentence.back() == '.' || sentence.back() == ' ')) sentence.pop_back();
    if (sentence.empty() || message.find(sentence) != std::string::npos) continue;
    message += (message.empty() ? "" : "; ") + sentence;
    for (const std::string& name : quotedNames(error)) {
      if (line > 0) break;
      line = index.jointLine(name);
      if (line == 0) line = index.linkLine(name);
    }
  }
  if (message.empty()) message = "urdfdom could not read the robot";
  return Failure{line > 0 ? line : robotLine, "urdfdom: " + message};
}

// ---- the mapping -------------------------------------------------------------------------------

glm::vec3 toVec3(const urdf::Vector3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

struct Extent {
  glm::vec3 center;
  glm::vec3 size;
  glm::vec3 rotation;
};

// The link's visuals as one box in the link frame: the box itself for one visual, the axis-aligned
// bounds of all of them for several; nullopt for none.
std::optional<ProxyBox> proxyOfLink(const urdf::Link& link, const TiXmlElement& xml, const std::string& displayName,
                                    std::vector<std::string>& warnings) {
  std::vector<const TiXmlElement*> visualXml;
  for (const TiXmlElement* v = xml.FirstChildElement("visual"); v; v = v->NextSiblingElement("visual")) {
    visualXml.push_back(v);
  }
  if (visualXml.size() != link.visual_array.size()) {
    throw Failure{xml.Row(), "link '" + link.name + "': urdfdom read " + std::to_string(link.visual_array.size()) +
                                 " visuals, the file has " + std::to_string(visualXml.size())};
  }
  std::vector<Extent> extents;
  for (std::size_t k = 0; k < visualXml.size(); ++k) {
    const urdf::Visual& visual = *link.visual_array[k];
    const int line = visualXml[k]->Row();
    Extent e{toVec3(visual.origin.position), glm::vec3(0.0f), originRpy(*visualXml[k])};
    const urdf::Geometry* geometry = visual.geometry.get();
    if (!geometry) {
      warnings.push_back(LoadError{displayName, line, 0, "", "link '" + link.name + "': visual without geometry; ignored"}.toString());
      continue;
    }
    switch (geometry->type) {
      case urdf::Geometry::BOX:
        e.size = toVec3(static_cast<const urdf::Box*>(geometry)->dim);
        break;
      case urdf::Geometry::CYLINDER: {
        const auto* cylinder = static_cast<const urdf::Cylinder*>(geometry);
        const auto diameter = static_cast<float>(2.0 * cylinder->radius);
        e.size = {diameter, diameter, static_cast<float>(cylinder->length)};
        break;
      }
      case urdf::Geometry::SPHERE:
        e.size = glm::vec3(static_cast<float>(2.0 * static_cast<const urdf::Sphere*>(geometry)->radius));
        break;
      case urdf::Geometry::MESH:
        e.size = glm::vec3(static_cast<float>(kMeshBoxSize));
        warnings.push_back(LoadError{displayName, line, 0, "",
                                     "link '" + link.name + "': mesh \"" + static_cast<const urdf::Mesh*>(geometry)->filename +
                                         "\" is not loaded; drawn as a " + formatNumber(kMeshBoxSize) + " m box"}
                               .toString());
        break;
    }
    extents.push_back(e);
  }
  if (extents.empty()) return std::nullopt;
  if (extents.size() == 1) return ProxyBox{extents[0].center, extents[0].size, extents[0].rotation};
  glm::vec3 lo(std::numeric_limits<float>::infinity());
  glm::vec3 hi(-std::numeric_limits<float>::infinity());
  for (const Extent& e : extents) {
    const glm::mat3 linkFromBox = eulerToMatrix(EulerOrder::XYZ, e.rotation);
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f, (corner & 4) ? 1.0f : -1.0f);
      const glm::vec3 p = e.center + linkFromBox * (0.5f * sign * e.size);
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  return ProxyBox{0.5f * (lo + hi), hi - lo, glm::vec3(0.0f)};
}

ParamLimit limitOf(double lower, double upper) {
  const auto lo = static_cast<float>(lower);
  const auto hi = static_cast<float>(upper);
  return ParamLimit{lo, hi, std::clamp(0.0f, lo, std::max(lo, hi))};
}

struct Mapped {
  SkeletonBuilder builder;
  std::vector<std::pair<int, std::string>> specLines;  // the file line and name of each added spec
};

using ParentJoints = std::map<std::string, std::string, std::less<>>;  // link -> the joint it is the child of

// Each link's parent joint, from the joints as the file lists them (urdfdom keeps only the last
// when a link is the child of two).
ParentJoints parentJointsOfLinks(const urdf::ModelInterface& model, const XmlIndex& index) {
  ParentJoints parentJointOfLink;
  for (const TiXmlElement* xml : index.jointOrder) {
    const std::string name = xml->Attribute("name");
    const auto it = model.joints_.find(name);
    if (it == model.joints_.end() || !it->second) throw Failure{xml->Row(), "joint '" + name + "': not read by urdfdom"};
    const urdf::Joint& joint = *it->second;
    if (const auto [other, inserted] = parentJointOfLink.emplace(joint.child_link_name, name); !inserted) {
      throw Failure{xml->Row(), "joint '" + name + "': link '" + joint.child_link_name +
                                    "' is already the child of joint '" + other->second + "' (line " +
                                    std::to_string(index.jointLine(other->second)) + "); a link has one parent"};
    }
  }
  return parentJointOfLink;
}

const TiXmlElement& linkXml(const XmlIndex& index, const std::string& name) {
  const auto it = index.links.find(name);
  if (it == index.links.end()) throw Failure{0, "link '" + name + "': not in the file"};
  return *it->second;
}

// The root link as a fixed root joint, turned Y up when asked.
JointSpec rootSpec(const urdf::Link& root, const XmlIndex& index, const std::string& displayName,
                   const UrdfReadOptions& options, std::vector<std::string>& warnings) {
  JointSpec spec;
  spec.name = root.name;
  spec.type = JointType::Fixed;
  if (options.yUp) {
    // Columns: where URDF's x, y and z go (+z, +x, +y).
    const glm::mat3 zUpToYUp(glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0));
    spec.offset.rotation = matrixToEuler(EulerOrder::XYZ, zUpToYUp);
  }
  spec.proxy = proxyOfLink(root, linkXml(index, root.name), displayName, warnings);
  return spec;
}

// The joint's type, limits and axis into `spec`; `what` ("joint 'x': ") starts each message.
void setMotion(const urdf::Joint& joint, const TiXmlElement& xml, const std::string& what, JointSpec& spec) {
  const int line = xml.Row();
  const TiXmlElement* limitXml = xml.FirstChildElement("limit");
  const int limitLine = limitXml ? limitXml->Row() : line;
  const auto checkedLimits = [&]() {
    if (!joint.limits) throw Failure{line, what + "no <limit>"};
    if (joint.limits->lower > joint.limits->upper) {
      throw Failure{limitLine, what + "limit lower " + formatNumber(joint.limits->lower) + " is above upper " +
                                   formatNumber(joint.limits->upper)};
    }
    return limitOf(joint.limits->lower, joint.limits->upper);
  };
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      spec.type = JointType::Revolute;
      spec.limits[0] = checkedLimits();
      break;
    case urdf::Joint::CONTINUOUS:
      spec.type = JointType::Revolute;
      break;
    case urdf::Joint::PRISMATIC:
      spec.type = JointType::Prismatic;
      spec.limits[0] = checkedLimits();
      break;
    case urdf::Joint::FIXED:
      spec.type = JointType::Fixed;
      break;
    case urdf::Joint::FLOATING:
      spec.type = JointType::Free;
      break;
    case urdf::Joint::PLANAR:
      throw Failure{line, what + "planar joints are not supported"};
    default:
      throw Failure{line, what + "unknown joint type"};
  }
  if (traits(spec.type).hasAxis) {
    spec.axis = toVec3(joint.axis);
    if (spec.axis == glm::vec3(0.0f)) {
      const TiXmlElement* axisXml = xml.FirstChildElement("axis");
      throw Failure{axisXml ? axisXml->Row() : line, what + "axis is zero"};
    }
  }
}

// The joint's <mimic> as posekit's, when both sides are one-DOF; otherwise a warning and nullopt.
std::optional<MimicSpec> mimicOf(const urdf::Joint& joint, const TiXmlElement& xml, const std::string& what,
                                 const urdf::ModelInterface& model, const XmlIndex& index,
                                 const std::string& displayName, std::vector<std::string>& warnings) {
  if (!joint.mimic) return std::nullopt;
  const urdf::JointMimic& mimic = *joint.mimic;
  const TiXmlElement* mimicXml = xml.FirstChildElement("mimic");
  const int mimicLine = mimicXml ? mimicXml->Row() : xml.Row();
  if (!index.joints.contains(mimic.joint_name)) {
    throw Failure{mimicLine, what + "mimic names unknown joint '" + mimic.joint_name + "'"};
  }
  const auto oneDof = [](int type) {
    return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
  };
  const auto leader = model.joints_.find(mimic.joint_name);
  if (oneDof(joint.type) && leader != model.joints_.end() && leader->second && oneDof(leader->second->type)) {
    return MimicSpec{mimic.joint_name, static_cast<float>(mimic.multiplier), static_cast<float>(mimic.offset)};
  }
  warnings.push_back(LoadError{displayName, mimicLine, 0, "",
                               what + "mimics '" + mimic.joint_name + "' (multiplier " +
                                   formatNumber(mimic.multiplier) + ", offset " + formatNumber(mimic.offset) +
                                   "); posekit couples only revolute and prismatic joints, so it is imported "
                                   "as an independent joint"}
                         .toString());
  return std::nullopt;
}

// The builder's specs for the model: the root link as a fixed root, then each joint as the file
// lists it, framed at its joint and boxed with its child link.
Mapped mapModel(const urdf::ModelInterface& model, const XmlIndex& index, const std::string& displayName,
                const UrdfReadOptions& options, std::vector<std::string>& warnings) {
  Mapped out{SkeletonBuilder(model.name_), {}};
  const auto root = model.getRoot();
  if (!root) throw Failure{0, "no root link"};
  const ParentJoints parentJointOfLink = parentJointsOfLinks(model, index);
  const auto frameOfLink = [&](const std::string& link) {
    const auto it = parentJointOfLink.find(link);
    return it == parentJointOfLink.end() ? link : it->second;  // the root link names the root joint
  };

  out.builder.addJoint(rootSpec(*root, index, displayName, options, warnings));
  out.specLines.emplace_back(index.linkLine(root->name), root->name);

  for (const TiXmlElement* xml : index.jointOrder) {
    const std::string name = xml->Attribute("name");
    const urdf::Joint& joint = *model.joints_.at(name);
    const std::string what = "joint '" + name + "': ";
    JointSpec spec;
    spec.name = name;
    spec.parent = frameOfLink(joint.parent_link_name);
    spec.offset.translation = toVec3(joint.parent_to_joint_origin_transform.position);
    spec.offset.rotation = originRpy(*xml);
    spec.offset.order = EulerOrder::XYZ;
    setMotion(joint, *xml, what, spec);
    spec.mimic = mimicOf(joint, *xml, what, model, index, displayName, warnings);
    const auto child = model.getLink(joint.child_link_name);
    if (child) spec.proxy = proxyOfLink(*child, linkXml(index, joint.child_link_name), displayName, warnings);
    out.builder.addJoint(std::move(spec));
    out.specLines.emplace_back(xml->Row(), name);
  }
  return out;
}

Skeleton readOrThrow(std::string_view text, const std::string& displayName, const UrdfReadOptions& options,
                     std::vector<std::string>& warnings) {
  checkRawText(text);
  const std::string owned(text);
  TiXmlDocument document;
  document.Parse(owned.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (document.Error()) {
    throw Failure{std::max(document.ErrorRow(), 1), std::string("invalid XML: ") + document.ErrorDesc(),
                  std::max(document.ErrorCol(), 0)};
  }
  const TiXmlElement* robot = document.RootElement();
  if (!robot) throw Failure{1, "invalid XML: no root element"};
  if (robot->ValueStr() != "robot") {
    throw Failure{robot->Row(), "the root element is <" + robot->ValueStr() + ">; a URDF file has <robot>"};
  }
  const XmlIndex index = indexRobot(*robot);

  const UrdfdomParse parsed = parseWithUrdfdom(owned);
  if (!parsed.model) throw urdfdomFailure(parsed.errors, index, robot->Row());
  // Errors urdfdom logged but got past (it skips what it cannot read) are still worth seeing.
  for (const std::string& w : parsed.errors) {
    warnings.push_back(LoadError{displayName, 0, 0, "", "urdfdom: " + w}.toString());
  }
  for (const std::string& w : parsed.warnings) {
    warnings.push_back(LoadError{displayName, 0, 0, "", "urdfdom: " + w}.toString());
  }

  Mapped mapped = mapModel(*parsed.model, index, displayName, options, warnings);
  try {
    return mapped.builder.build();
  } catch (const SkeletonError& e) {
    if (e.joint() < 0 || e.joint() >= static_cast<int>(mapped.specLines.size())) throw Failure{0, e.detail()};
    const auto& [line, jointName] = mapped.specLines[e.joint()];
    throw Failure{line, "joint '" + jointName + "': " + e.detail()};
  }
}

}  // namespace

LoadResult<Skeleton> readUrdf(std::string_view text, std::string_view displayName, const UrdfReadOptions& options) {
  const std::string name(displayName);
  std::vector<std::string> warnings;
  try {
    Skeleton skeleton = readOrThrow(text, name, options, warnings);
    return LoadResult<Skeleton>(std::move(skeleton), std::move(warnings));
  } catch (const Failure& f) {
    return LoadError{name, f.line, f.line > 0 ? f.column : 0, "", f.message};
  } catch (const std::exception& e) {
    return LoadError{name, 0, 0, "", std::string("cannot read the robot: ") + e.what()};
  } catch (...) {
    return LoadError{name, 0, 0, "", "cannot read the robot"};
  }
}

LoadResult<Skeleton> loadUrdfFile(const std::filesystem::path& path, const UrdfReadOptions& options) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return readUrdf(text.value(), path.string(), options);
}

}  // namespace posekit::io
