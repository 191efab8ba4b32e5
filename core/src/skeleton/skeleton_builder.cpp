#include "posekit/skeleton/skeleton_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

#include "posekit/math/conventions.hpp"

namespace posekit {
namespace {

// A limit as the user wrote it: degrees for angles, metres for lengths.
std::string formatLimit(ParamKind kind, float value) {
  std::ostringstream out;
  if (kind == ParamKind::Angle) {
    out << radiansToDegrees(static_cast<double>(value)) << " deg";
  } else {
    out << value << " m";
  }
  return out.str();
}

bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

float largestComponent(const glm::vec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// `axis` scaled to unit length. An axis already unit to float precision (a few ulps: normalizing
// in float lands within that) is kept as it is, so a saved rig reads back bit for bit.
glm::vec3 unitAxis(const glm::vec3& axis) {
  if (std::abs(glm::length(axis) - 1.0f) <= 1e-6f) return axis;
  const glm::vec3 scaled = axis / largestComponent(axis);  // so the length cannot overflow
  return scaled / glm::length(scaled);
}

// The rotation taking +Y onto the unit vector `dir` along the shortest arc.
glm::mat3 rotationFromYTo(const glm::vec3& dir) {
  const glm::vec3 y(0.0f, 1.0f, 0.0f);
  const float c = glm::dot(y, dir);
  if (c > 1.0f - 1e-6f) return glm::mat3(1.0f);
  if (c < -1.0f + 1e-6f) return axisRotation(0, static_cast<float>(kPi));
  const glm::vec3 axis = glm::normalize(glm::cross(y, dir));
  return axisAngleRotation(axis, std::acos(std::clamp(c, -1.0f, 1.0f)));
}

}  // namespace

ProxyBox boneProxy(const glm::vec3& toChild, float figureScale) {
  const float length = glm::length(toChild);
  if (length < 1e-6f * figureScale) return {};
  const float thickness = std::clamp(0.2f * length, 0.01f * figureScale, 0.08f * figureScale);
  ProxyBox box;
  box.center = 0.5f * toChild;
  box.size = glm::vec3(thickness, length, thickness);
  box.rotation = matrixToEuler(EulerOrder::XYZ, rotationFromYTo(toChild / length));
  return box;
}

SkeletonError::SkeletonError(int joint, std::string jointName, std::string field,
                             std::string detail, int param)
    : std::runtime_error(joint < 0 ? field + ": " + detail
                                   : "joint " + std::to_string(joint) +
                                         (jointName.empty() ? "" : " '" + jointName + "'") +
                                         ": " + field + ": " + detail),
      joint_(joint), field_(std::move(field)), param_(param), detail_(std::move(detail)) {}

int SkeletonBuilder::addJoint(JointSpec spec) {
  specs_.push_back(std::move(spec));
  return static_cast<int>(specs_.size()) - 1;
}

namespace {

using SpecIndex = std::map<std::string_view, int>;  // spec name -> its index among the added specs

std::string degrees(float radians) {
  std::ostringstream out;
  out << radiansToDegrees(static_cast<double>(radians)) << " deg";
  return out.str();
}

// A spec's swing-twist fields on their own (the axis toward the first child and the default
// orientation are checked once the tree is known, in build()).
template <typename Fail>
void checkSwingTwist(const JointSpec& spec, const Fail& fail) {
  const SwingTwistSpec& st = *spec.swingTwist;
  if (spec.type != JointType::Spherical) fail("swing", "only spherical joints have swing-twist limits");
  if (st.axis && !isFinite(*st.axis)) fail("swing.axis", "not a finite number");
  if (st.axis && largestComponent(*st.axis) < 1e-6f) fail("swing.axis", "zero-length axis");
  for (const float h : st.halfAngles) {
    if (std::isnan(h)) fail("swing.limits", "not a finite number");
    if (h < 0.0f || h > kPiF) fail("swing.limits", "half-angle " + degrees(h) + " is outside [0, 180] deg");
  }
  if (std::isnan(st.twistMin) || std::isnan(st.twistMax)) fail("twist", "not a finite number");
  if (st.twistMin < -kPiF || st.twistMax > kPiF) {
    fail("twist", "[" + degrees(st.twistMin) + ", " + degrees(st.twistMax) + "] is outside [-180, 180] deg");
  }
  if (st.twistMin > st.twistMax) fail("twist", "min " + degrees(st.twistMin) + " is above max " + degrees(st.twistMax));
  for (int p = 0; p < 3; ++p) {
    const ParamLimit& limit = spec.limits[p];
    if (limit.min > -std::numeric_limits<float>::infinity() || limit.max < std::numeric_limits<float>::infinity()) {
      fail(("limits." + std::string(traits(spec.type).paramNames[p])).c_str(),
           "a joint with swing-twist limits takes no min or max on its angles (only a default)", p);
    }
  }
}

// Names and numbers, joint by joint; returns the specs by name.
SpecIndex checkSpecs(const std::vector<JointSpec>& specs) {
  const int count = static_cast<int>(specs.size());
  if (count == 0) throw SkeletonError(-1, "", "joints", "no joints");
  SpecIndex specByName;
  for (int s = 0; s < count; ++s) {
    const JointSpec& spec = specs[s];
    auto fail = [&](const char* field, const std::string& detail, int param = -1) {
      throw SkeletonError(s, spec.name, field, detail, param);
    };
    if (spec.name.empty()) fail("name", "empty name");
    if (const auto [it, inserted] = specByName.emplace(spec.name, s); !inserted) {
      fail("name", "duplicate name \"" + spec.name + "\" (joint " + std::to_string(it->second) + " has it too)");
    }
    if (!isFinite(spec.offset.translation)) fail("offset.translation", "not a finite number");
    if (!isFinite(spec.offset.rotation)) fail("offset.rotation", "not a finite number");
    if (traits(spec.type).hasAxis) {
      if (!isFinite(spec.axis)) fail("axis", "not a finite number");
      if (largestComponent(spec.axis) < 1e-6f) fail("axis", "zero-length axis");
    }
    if (spec.proxy && (!isFinite(spec.proxy->center) || !isFinite(spec.proxy->size) ||
                       !isFinite(spec.proxy->rotation))) {
      fail("proxy", "not a finite number");
    }
    if (spec.proxy && (spec.proxy->size.x < 0 || spec.proxy->size.y < 0 || spec.proxy->size.z < 0)) {
      fail("proxy", "negative size");
    }
    if (spec.swingTwist) checkSwingTwist(spec, fail);
    for (int p = 0; p < paramCount(spec.type); ++p) {
      const ParamLimit& limit = spec.limits[p];
      const std::string field = "limits." + std::string(traits(spec.type).paramNames[p]);
      const ParamKind kind = traits(spec.type).paramKinds[p];
      if (std::isnan(limit.min) || std::isnan(limit.max) || !std::isfinite(limit.defaultValue)) {
        fail(field.c_str(), "not a finite number", p);
      }
      if (limit.min > limit.max) {
        fail(field.c_str(), "min " + formatLimit(kind, limit.min) + " is above max " + formatLimit(kind, limit.max), p);
      }
      if (limit.defaultValue < limit.min || limit.defaultValue > limit.max) {
        fail(field.c_str(), "default " + formatLimit(kind, limit.defaultValue) + " is outside [" +
                                formatLimit(kind, limit.min) + ", " + formatLimit(kind, limit.max) + "]", p);
      }
    }
  }
  return specByName;
}

// Mimics: of a known one-DOF joint, from a one-DOF joint, finite, and no loops.
void checkMimics(const std::vector<JointSpec>& specs, const SpecIndex& specByName) {
  const int count = static_cast<int>(specs.size());
  const auto oneDof = [](JointType type) { return type == JointType::Revolute || type == JointType::Prismatic; };
  for (int s = 0; s < count; ++s) {
    const JointSpec& spec = specs[s];
    if (!spec.mimic) continue;
    const auto fail = [&](const std::string& detail) { throw SkeletonError(s, spec.name, "mimic", detail); };
    if (!oneDof(spec.type)) fail("only revolute and prismatic joints can mimic another");
    const auto leader = specByName.find(spec.mimic->leader);
    if (leader == specByName.end()) fail("unknown joint \"" + spec.mimic->leader + "\"");
    if (!oneDof(specs[leader->second].type)) fail("the leader \"" + spec.mimic->leader + "\" is not revolute or prismatic");
    if (!std::isfinite(spec.mimic->multiplier) || !std::isfinite(spec.mimic->offset)) fail("not a finite number");
    int at = leader->second;
    for (int steps = 0; steps <= count && specs[at].mimic; ++steps) {
      if (at == s) fail("the mimics form a loop through \"" + spec.mimic->leader + "\"");
      at = specByName.at(specs[at].mimic->leader);
    }
    if (at == s) fail("the mimics form a loop through \"" + spec.mimic->leader + "\"");
  }
}

// Parents: known, exactly one root. Returns each spec's parent spec (-1 for the root) and sets `root`
// (-1 when there is none).
std::vector<int> parentSpecs(const std::vector<JointSpec>& specs, const SpecIndex& specByName, int& root) {
  const int count = static_cast<int>(specs.size());
  std::vector<int> parentSpec(count, -1);
  root = -1;
  for (int s = 0; s < count; ++s) {
    const JointSpec& spec = specs[s];
    if (!spec.parent) {
      if (root >= 0) {
        throw SkeletonError(s, spec.name, "parent", "a second root (\"" + specs[root].name +
                                                        "\" has no parent either); exactly one joint may have parent null");
      }
      root = s;
      continue;
    }
    const auto it = specByName.find(*spec.parent);
    if (it == specByName.end()) {
      throw SkeletonError(s, spec.name, "parent", "unknown joint \"" + *spec.parent + "\"");
    }
    parentSpec[s] = it->second;
  }
  return parentSpec;
}

// The specs parent-before-child: a depth-first walk from the root, children in the order they were
// added, so each subtree is contiguous. A spec the walk does not reach is on a cycle of parents.
std::vector<int> parentBeforeChild(const std::vector<JointSpec>& specs, const std::vector<int>& parentSpec, int root) {
  const int count = static_cast<int>(specs.size());
  std::vector<std::vector<int>> childSpecs(count);
  for (int s = 0; s < count; ++s) {
    if (parentSpec[s] >= 0) childSpecs[parentSpec[s]].push_back(s);
  }
  std::vector<int> order;
  order.reserve(count);
  if (root >= 0) {
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int s = stack.back();
      stack.pop_back();
      order.push_back(s);
      for (auto it = childSpecs[s].rbegin(); it != childSpecs[s].rend(); ++it) stack.push_back(*it);
    }
  }
  if (static_cast<int>(order.size()) != count) {
    // Some joint is not below the root: follow its parents until one repeats; that loop is a cycle.
    std::vector<bool> reached(count, false);
    for (int s : order) reached[s] = true;
    int start = 0;
    while (reached[start]) ++start;
    std::vector<int> seenAt(count, -1);
    std::vector<int> path;
    int s = start;
    while (seenAt[s] < 0) {
      seenAt[s] = static_cast<int>(path.size());
      path.push_back(s);
      s = parentSpec[s];
    }
    std::string cycle;
    for (std::size_t k = seenAt[s]; k < path.size(); ++k) cycle += "\"" + specs[path[k]].name + "\" -> ";
    cycle += "\"" + specs[s].name + "\"";
    const std::string prefix = root < 0 ? "no root (every joint has a parent); " : "";
    throw SkeletonError(s, specs[s].name, "parent", prefix + "the parents form a cycle: " + cycle);
  }
  return order;
}

// The joints in skeleton order, each with its parameters laid out after the previous joint's.
std::vector<JointDesc> layOutJoints(const std::vector<JointSpec>& specs, const SpecIndex& specByName,
                                    const std::vector<int>& parentSpec, const std::vector<int>& order) {
  const int count = static_cast<int>(specs.size());
  std::vector<JointIndex> indexOfSpec(count);
  for (int i = 0; i < count; ++i) indexOfSpec[order[i]] = i;
  std::vector<JointDesc> joints(count);
  int nextParam = 0;
  for (int i = 0; i < count; ++i) {
    const JointSpec& spec = specs[order[i]];
    JointDesc& desc = joints[i];
    desc.name = spec.name;
    desc.parent = parentSpec[order[i]] < 0 ? kNoParent : indexOfSpec[parentSpec[order[i]]];
    desc.type = spec.type;
    desc.offset = spec.offset;
    desc.parentFromRest = spec.offset.toTransform();
    desc.axis = traits(spec.type).hasAxis ? unitAxis(spec.axis) : glm::vec3(0, 0, 1);
    desc.order = spec.order;
    desc.firstParam = nextParam;
    for (int p = 0; p < desc.paramCount(); ++p) desc.limits[p] = spec.limits[p];
    desc.explicitProxy = spec.proxy;
    if (spec.mimic) desc.mimic = Mimic{indexOfSpec[specByName.at(spec.mimic->leader)], spec.mimic->multiplier, spec.mimic->offset};
    nextParam += desc.paramCount();
  }
  return joints;
}

// The mimic joints leaders first: a follower after every joint up its chain of leaders.
std::vector<JointIndex> mimicOrder(const std::vector<JointDesc>& joints) {
  const auto mimicDepth = [&](int i) {
    int depth = 0;
    for (int at = i; joints[at].mimic; at = joints[at].mimic->leader) ++depth;
    return depth;
  };
  std::vector<std::pair<int, int>> followers;  // (depth, joint)
  for (int i = 0; i < static_cast<int>(joints.size()); ++i) {
    if (joints[i].mimic) followers.emplace_back(mimicDepth(i), i);
  }
  std::stable_sort(followers.begin(), followers.end());
  std::vector<JointIndex> out;
  for (const auto& [depth, i] : followers) out.push_back(i);
  return out;
}

// What the FK kernel reads for one joint.
FkJoint fkJoint(const JointDesc& desc) {
  FkJoint fk{};
  const glm::mat4 rest = toMat4(desc.parentFromRest);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) fk.rest[c * 4 + r] = rest[c][r];
  fk.axis[0] = desc.axis.x;
  fk.axis[1] = desc.axis.y;
  fk.axis[2] = desc.axis.z;
  fk.axis[3] = 0.0f;
  fk.parent = desc.parent;
  fk.firstParam = desc.firstParam;
  fk.order = desc.order;
  switch (desc.type) {
    case JointType::Fixed: fk.motion = FkMotion::Fixed; break;
    case JointType::Revolute: {
      // About +-x, +-y or +-z exactly: the kernel turns two columns instead.
      const auto onAxis = [&](int k) {
        return std::abs(desc.axis[k]) == 1.0f && desc.axis[(k + 1) % 3] == 0.0f && desc.axis[(k + 2) % 3] == 0.0f;
      };
      fk.motion = onAxis(0) ? FkMotion::RevoluteX : onAxis(1) ? FkMotion::RevoluteY : onAxis(2) ? FkMotion::RevoluteZ
                                                                                          : FkMotion::Revolute;
      break;
    }
    case JointType::Prismatic: fk.motion = FkMotion::Prismatic; break;
    case JointType::Spherical: fk.motion = FkMotion::Spherical; break;
    case JointType::Free: fk.motion = FkMotion::Free; break;
  }
  return fk;
}

}  // namespace

Skeleton SkeletonBuilder::build() const {
  const SpecIndex specByName = checkSpecs(specs_);
  checkMimics(specs_, specByName);
  int root = -1;
  const std::vector<int> parentSpec = parentSpecs(specs_, specByName, root);
  const std::vector<int> order = parentBeforeChild(specs_, parentSpec, root);
  const int count = static_cast<int>(specs_.size());

  Skeleton skeleton;
  skeleton.name_ = name_;
  skeleton.joints_ = layOutJoints(specs_, specByName, parentSpec, order);
  skeleton.parents_.resize(count);
  for (int i = 0; i < count; ++i) skeleton.parents_[i] = skeleton.joints_[i].parent;
  const JointDesc& last = skeleton.joints_.back();
  const int paramCount = last.firstParam + last.paramCount();
  skeleton.paramCount_ = paramCount;
  skeleton.mimicOrder_ = mimicOrder(skeleton.joints_);

  // Children, as ranges of one list; then the boxes, which are derived from the first child.
  skeleton.childStart_.assign(count + 1, 0);
  for (int i = 1; i < count; ++i) ++skeleton.childStart_[skeleton.parents_[i] + 1];
  for (int i = 0; i < count; ++i) skeleton.childStart_[i + 1] += skeleton.childStart_[i];
  skeleton.childList_.resize(count > 0 ? count - 1 : 0);
  std::vector<int> fill(skeleton.childStart_.begin(), skeleton.childStart_.end() - 1);
  for (int i = 1; i < count; ++i) skeleton.childList_[fill[skeleton.parents_[i]]++] = i;

  for (int i = 0; i < count; ++i) {
    JointDesc& desc = skeleton.joints_[i];
    const auto kids = skeleton.children(i);
    desc.proxy = desc.explicitProxy ? *desc.explicitProxy
                 : kids.empty()     ? ProxyBox{}
                                    : boneProxy(skeleton.joints_[kids.front()].offset.translation);
  }

  // Swing-twist limits: the twist axis as given or toward the first child; the default inside.
  for (int i = 0; i < count; ++i) {
    const JointSpec& spec = specs_[order[i]];
    if (!spec.swingTwist) continue;
    JointDesc& desc = skeleton.joints_[i];
    const auto fail = [&](const char* field, const std::string& detail) {
      throw SkeletonError(order[i], spec.name, field, detail);
    };
    glm::vec3 axis;
    if (spec.swingTwist->axis) {
      axis = unitAxis(*spec.swingTwist->axis);
    } else {
      const auto kids = skeleton.children(i);
      if (kids.empty()) fail("swing", "no axis given and no child to point it at");
      const glm::vec3 toChild = skeleton.joints_[kids.front()].offset.translation;
      if (largestComponent(toChild) < 1e-6f) fail("swing", "no axis given and the first child sits on the joint");
      axis = unitAxis(toChild);
    }
    SwingTwistLimit limit{axis, spec.swingTwist->halfAngles, spec.swingTwist->twistMin, spec.swingTwist->twistMax};
    const glm::vec3 defaults(desc.limits[0].defaultValue, desc.limits[1].defaultValue, desc.limits[2].defaultValue);
    if (!insideSwingTwist(limit, decomposeSwingTwist(limit, eulerToMatrix(desc.order, defaults)))) {
      fail("swing", "the default orientation is outside the swing cone or twist range");
    }
    desc.swingTwist = limit;
  }

  skeleton.fkJoints_.resize(count);
  for (int i = 0; i < count; ++i) skeleton.fkJoints_[i] = fkJoint(skeleton.joints_[i]);

  // Indexes: the joint of each parameter, joints by name, and each joint's mirror and side.
  skeleton.paramJoint_.resize(paramCount);
  for (int i = 0; i < count; ++i) {
    const JointDesc& desc = skeleton.joints_[i];
    for (int p = 0; p < desc.paramCount(); ++p) skeleton.paramJoint_[desc.firstParam + p] = i;
  }

  skeleton.byName_.reserve(count);
  for (int i = 0; i < count; ++i) skeleton.byName_.emplace_back(skeleton.joints_[i].name, i);
  std::sort(skeleton.byName_.begin(), skeleton.byName_.end());

  skeleton.mirror_.resize(count);
  skeleton.side_.resize(count);
  for (int i = 0; i < count; ++i) {
    skeleton.side_[i] = sideOfName(skeleton.joints_[i].name);
    const auto other = mirroredName(skeleton.joints_[i].name);
    const auto j = other ? skeleton.findJoint(*other) : std::nullopt;
    skeleton.mirror_[i] = j ? *j : i;
  }
  return skeleton;
}

std::vector<JointSpec> jointSpecs(const Skeleton& skeleton) {
  std::vector<JointSpec> specs;
  specs.reserve(static_cast<std::size_t>(skeleton.jointCount()));
  for (const JointDesc& desc : skeleton.joints()) {
    // The parent's name is read before `spec` exists (GCC 12 takes a write to spec.name for one
    // that may alias desc.parent, and warns).
    std::optional<std::string> parent;
    if (desc.parent != kNoParent) parent = skeleton.joint(desc.parent).name;
    JointSpec spec;
    spec.name = desc.name;
    spec.parent = std::move(parent);
    spec.type = desc.type;
    spec.offset = desc.offset;
    spec.axis = desc.axis;
    spec.order = desc.order;
    spec.limits = desc.limits;
    spec.proxy = desc.explicitProxy;
    if (desc.mimic) spec.mimic = MimicSpec{skeleton.joint(desc.mimic->leader).name, desc.mimic->multiplier, desc.mimic->offset};
    specs.push_back(std::move(spec));
  }
  return specs;
}

Skeleton withEulerOrder(const Skeleton& skeleton, JointIndex joint, EulerOrder order) {
  if (joint < 0 || joint >= skeleton.jointCount()) {
    throw std::invalid_argument("withEulerOrder: joint " + std::to_string(joint) + " is out of range (the skeleton has " +
                                std::to_string(skeleton.jointCount()) + " joints)");
  }
  const JointDesc& desc = skeleton.joint(joint);
  if (!traits(desc.type).hasOrder) {
    throw std::invalid_argument("withEulerOrder: joint '" + desc.name + "' is " + std::string(toString(desc.type)) +
                                ", not spherical or free");
  }
  std::vector<JointSpec> specs = jointSpecs(skeleton);
  JointSpec& spec = specs[static_cast<std::size_t>(joint)];
  if (spec.order != order) {
    const int e = traits(desc.type).eulerStart;
    glm::vec3 defaults, lo, hi;
    for (int a = 0; a < 3; ++a) {
      const ParamLimit& limit = spec.limits[static_cast<std::size_t>(e + a)];
      defaults[a] = limit.defaultValue;
      lo[a] = limit.min;
      hi[a] = limit.max;
    }
    const glm::vec3 solved = nearestEuler(order, eulerToMatrix(spec.order, defaults), defaults, lo, hi);
    for (int a = 0; a < 3; ++a) spec.limits[static_cast<std::size_t>(e + a)].defaultValue = solved[a];
    spec.order = order;
  }
  SkeletonBuilder builder(skeleton.name());
  for (JointSpec& s : specs) builder.addJoint(std::move(s));
  return builder.build();
}

}  // namespace posekit
