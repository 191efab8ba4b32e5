#include "posekit/io/rig_json.hpp"

#include <algorithm>
#include <cmath>

#include "json_support.hpp"
#include "posekit/io/file.hpp"
#include "posekit/math/conventions.hpp"
#include "posekit/skeleton/skeleton_builder.hpp"

namespace posekit::io {
namespace {

using detail::Cursor;
using detail::listNames;
using detail::FieldError;
using detail::Json;
using detail::OrderedJson;
using detail::PathStep;


// The file's units: multiply a file number by these to get metres and radians.
struct Units {
  double length = 1.0;
  double angle = kRadiansPerDegree;
};

float toLength(const Cursor& c, const Units& u) { return static_cast<float>(c.number() * u.length); }
float toAngle(const Cursor& c, const Units& u) { return static_cast<float>(c.number() * u.angle); }
glm::vec3 toLengths(const Cursor& c, const Units& u) {
  c.vec3();  // checks the shape and finiteness
  return {toLength(c.at(0), u), toLength(c.at(1), u), toLength(c.at(2), u)};
}
glm::vec3 toAngles(const Cursor& c, const Units& u) {
  c.vec3();
  return {toAngle(c.at(0), u), toAngle(c.at(1), u), toAngle(c.at(2), u)};
}

EulerOrder readOrder(const Cursor& c) {
  const std::string text = c.string();
  const auto order = parseEulerOrder(text);
  if (!order) c.fail("unknown Euler order \"" + text + "\"; expected one of " + listNames(kAllEulerOrders));
  return *order;
}

Units readUnits(const Cursor& root) {
  Units units;
  const auto c = root.optionalField("units");
  if (!c) return units;
  c->expectObject({"length", "angle"});
  if (const auto length = c->optionalField("length")) {
    const std::string name = length->string();
    if (name == "m") units.length = 1.0;
    else if (name == "cm") units.length = 0.01;
    else if (name == "mm") units.length = 0.001;
    else length->fail("unknown length unit \"" + name + "\"; expected m, cm or mm");
  }
  if (const auto angle = c->optionalField("angle")) {
    const std::string name = angle->string();
    if (name == "deg") units.angle = kRadiansPerDegree;
    else if (name == "rad") units.angle = 1.0;
    else angle->fail("unknown angle unit \"" + name + "\"; expected deg or rad");
  }
  return units;
}

// The file field path of a SkeletonError raised for the joint read from joints[index].
std::vector<PathStep> pathOfBuildError(const SkeletonError& e, const Json& joints) {
  std::vector<PathStep> path{std::string("joints")};
  if (e.joint() < 0) return path;
  path.emplace_back(static_cast<std::size_t>(e.joint()));
  const Json& joint = joints[e.joint()];
  if (e.field().starts_with("limits.")) {
    const std::string param = e.field().substr(7);
    const Json& dofs = joint.contains("dofs") ? joint["dofs"] : Json::array();
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      if (dofs[k].value("name", "") == param) {
        path.emplace_back(std::string("dofs"));
        path.emplace_back(k);
        return path;
      }
    }
    return path;
  }
  if (e.field().starts_with("swing.") && joint.contains("swing")) {
    path.emplace_back(std::string("swing"));
    if (joint["swing"].contains(e.field().substr(6))) path.emplace_back(e.field().substr(6));
    return path;
  }
  if (e.field() == "offset.translation" || e.field() == "offset.rotation") {
    path.emplace_back(std::string("offset"));
    path.emplace_back(e.field().substr(7));
    return path;
  }
  if (joint.contains(e.field())) path.emplace_back(e.field());
  return path;
}

JointSpec readJoint(const Cursor& j, const Units& units) {
  j.expectObject({"name", "parent", "type", "order", "axis", "offset", "dofs", "proxy", "mimic", "swing", "twist", "comment"});
  JointSpec spec;
  spec.name = j.field("name").string();

  const Cursor parent = j.field("parent");
  if (parent.json().is_string()) {
    spec.parent = parent.string();
  } else if (!parent.json().is_null()) {
    parent.fail("expected a joint name or null (for the root), found " + detail::describeType(parent.json()));
  }

  const Cursor type = j.field("type");
  const std::string typeName = type.string();
  const auto parsedType = parseJointType(typeName);
  if (!parsedType) type.fail("unknown joint type \"" + typeName + "\"; expected one of " + listNames(kAllJointTypes));
  spec.type = *parsedType;
  const JointTraits& t = traits(spec.type);

  if (const auto order = j.optionalField("order")) {
    if (!t.hasOrder) order->fail("only spherical and free joints have an Euler order");
    spec.order = readOrder(*order);
  }
  if (t.hasAxis) {
    spec.axis = j.field("axis").vec3();
  } else if (const auto axis = j.optionalField("axis")) {
    axis->fail("only revolute and prismatic joints have an axis");
  }

  if (const auto offset = j.optionalField("offset")) {
    offset->expectObject({"translation", "rotation", "order"});
    if (const auto c = offset->optionalField("translation")) spec.offset.translation = toLengths(*c, units);
    if (const auto c = offset->optionalField("rotation")) spec.offset.rotation = toAngles(*c, units);
    if (const auto c = offset->optionalField("order")) spec.offset.order = readOrder(*c);
  }

  if (const auto dofs = j.optionalField("dofs")) {
    dofs->expectArray();
    std::array<bool, kMaxParamsPerJoint> seen{};
    for (std::size_t k = 0; k < dofs->size(); ++k) {
      const Cursor dof = dofs->at(k);
      dof.expectObject({"name", "min", "max", "default"});
      const Cursor nameField = dof.field("name");
      const std::string name = nameField.string();
      int p = 0;
      while (p < t.paramCount && t.paramNames[p] != name) ++p;
      if (p == t.paramCount) {
        std::string names;
        for (int q = 0; q < t.paramCount; ++q) names += (q ? ", " : "") + std::string(t.paramNames[q]);
        nameField.fail("a " + std::string(t.name) + " joint has no DOF \"" + name + "\"" +
                       (t.paramCount ? "; it has " + names : "; it has none"));
      }
      if (seen[p]) nameField.fail("DOF \"" + name + "\" is listed twice");
      seen[p] = true;
      const auto read = [&](const Cursor& c) {
        return t.paramKinds[p] == ParamKind::Angle ? toAngle(c, units) : toLength(c, units);
      };
      ParamLimit& limit = spec.limits[p];
      if (const auto c = dof.optionalField("min")) limit.min = read(*c);
      if (const auto c = dof.optionalField("max")) limit.max = read(*c);
      if (const auto c = dof.optionalField("default")) {
        limit.defaultValue = read(*c);
      } else {  // no default given: the value in range nearest to zero
        limit.defaultValue = std::clamp(0.0f, limit.min, std::max(limit.min, limit.max));
      }
    }
  }

  if (const auto proxy = j.optionalField("proxy")) {
    proxy->expectObject({"center", "size", "rotation"});
    ProxyBox box;
    box.center = toLengths(proxy->field("center"), units);
    box.size = toLengths(proxy->field("size"), units);
    if (const auto c = proxy->optionalField("rotation")) box.rotation = toAngles(*c, units);
    spec.proxy = box;
  }

  if (const auto mimic = j.optionalField("mimic")) {
    mimic->expectObject({"joint", "multiplier", "offset"});
    MimicSpec m;
    m.leader = mimic->field("joint").string();
    if (const auto c = mimic->optionalField("multiplier")) m.multiplier = static_cast<float>(c->number());
    if (const auto c = mimic->optionalField("offset")) {
      // In the follower's file units: degrees for a revolute joint, metres for a prismatic one.
      m.offset = spec.type == JointType::Revolute ? static_cast<float>(c->number() * units.angle)
                                                    : static_cast<float>(c->number() * units.length);
    }
    spec.mimic = m;
  }

  const auto swing = j.optionalField("swing");
  const auto twist = j.optionalField("twist");
  if (twist && !swing) twist->fail("needs \"swing\" too (its axis is the twist axis; \"limits\": [180, 180] for no cone)");
  if (swing) {
    if (spec.type != JointType::Spherical) swing->fail("only spherical joints have swing-twist limits");
    swing->expectObject({"axis", "limits"});
    SwingTwistSpec st;
    if (const auto axis = swing->optionalField("axis")) st.axis = axis->vec3();
    const Cursor limits = swing->field("limits");
    limits.expectArray();
    if (limits.size() == 2) {
      st.halfAngles = {toAngle(limits.at(0), units), toAngle(limits.at(0), units), toAngle(limits.at(1), units),
                       toAngle(limits.at(1), units)};
    } else if (limits.size() == 4) {
      for (std::size_t k = 0; k < 4; ++k) st.halfAngles[k] = toAngle(limits.at(k), units);
    } else {
      limits.fail("expected 2 half-angles [a, b] or 4 [+a, -a, +b, -b], found " + std::to_string(limits.size()) + " values");
    }
    if (twist) {
      twist->expectArray();
      if (twist->size() != 2) twist->fail("expected [min, max], found " + std::to_string(twist->size()) + " values");
      st.twistMin = toAngle(twist->at(0), units);
      st.twistMax = toAngle(twist->at(1), units);
    }
    spec.swingTwist = st;
  }
  return spec;
}

// Numbers as written: metres and degrees, shortest text that reads back exactly.
OrderedJson lengthsJson(const glm::vec3& v) {
  return OrderedJson::array({detail::shortestForFloat(v.x), detail::shortestForFloat(v.y),
                             detail::shortestForFloat(v.z)});
}
OrderedJson anglesJson(const glm::vec3& v) {
  return OrderedJson::array({detail::shortestForFloat(v.x, kRadiansPerDegree), detail::shortestForFloat(v.y, kRadiansPerDegree),
                             detail::shortestForFloat(v.z, kRadiansPerDegree)});
}
double paramJson(ParamKind kind, float value) {
  return detail::shortestForFloat(value, kind == ParamKind::Angle ? kRadiansPerDegree : 1.0);
}

}  // namespace

LoadResult<Skeleton> readRig(std::string_view text, std::string_view displayName) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  const Json& json = parsed.value();
  try {
    const Cursor root(json);
    detail::expectHeader(root, "posekit-rig");
    root.expectObject({"format", "version", "name", "units", "up", "joints", "comment"});
    std::string name;
    if (const auto c = root.optionalField("name")) name = c->string();
    const Units units = readUnits(root);
    if (const auto up = root.optionalField("up")) {
      if (up->string() != "y") up->fail("only \"y\" is supported (Y up)");
    }
    const Cursor joints = root.field("joints");
    joints.expectArray();
    if (joints.size() == 0) joints.fail("no joints; a rig needs at least its root");

    SkeletonBuilder builder(name);
    for (std::size_t k = 0; k < joints.size(); ++k) builder.addJoint(readJoint(joints.at(k), units));
    try {
      return builder.build();
    } catch (const SkeletonError& e) {
      throw FieldError{pathOfBuildError(e, joints.json()), e.detail()};
    }
  } catch (const FieldError& e) {
    return detail::toLoadError(e, text, displayName);
  }
}

LoadResult<Skeleton> loadRigFile(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return readRig(text.value(), path.string());
}

std::string writeRig(const Skeleton& skeleton) {
  OrderedJson root;
  root["format"] = "posekit-rig";
  root["version"] = 1;
  root["name"] = skeleton.name();
  root["units"] = {{"length", "m"}, {"angle", "deg"}};
  root["up"] = "y";
  OrderedJson joints = OrderedJson::array();
  for (const JointDesc& joint : skeleton.joints()) {
    const JointTraits& t = traits(joint.type);
    OrderedJson j;
    j["name"] = joint.name;
    j["parent"] = joint.parent == kNoParent ? OrderedJson(nullptr) : OrderedJson(skeleton.joint(joint.parent).name);
    j["type"] = std::string(t.name);
    if (t.hasOrder) j["order"] = std::string(toString(joint.order));
    if (t.hasAxis) j["axis"] = lengthsJson(joint.axis);
    if (joint.offset != RestOffset{}) {
      OrderedJson offset;
      offset["translation"] = lengthsJson(joint.offset.translation);
      if (joint.offset.rotation != glm::vec3(0.0f) || joint.offset.order != EulerOrder::XYZ) {
        offset["rotation"] = anglesJson(joint.offset.rotation);
        offset["order"] = std::string(toString(joint.offset.order));
      }
      j["offset"] = offset;
    }
    OrderedJson dofs = OrderedJson::array();
    for (int p = 0; p < joint.paramCount(); ++p) {
      const ParamLimit& limit = joint.limits[p];
      if (limit == ParamLimit{}) continue;
      OrderedJson dof;
      dof["name"] = std::string(joint.paramName(p));
      if (std::isfinite(limit.min)) dof["min"] = paramJson(joint.paramKind(p), limit.min);
      if (std::isfinite(limit.max)) dof["max"] = paramJson(joint.paramKind(p), limit.max);
      dof["default"] = paramJson(joint.paramKind(p), limit.defaultValue);
      dofs.push_back(dof);
    }
    if (!dofs.empty()) j["dofs"] = dofs;
    if (joint.explicitProxy) {
      OrderedJson proxy;
      proxy["center"] = lengthsJson(joint.explicitProxy->center);
      proxy["size"] = lengthsJson(joint.explicitProxy->size);
      if (joint.explicitProxy->rotation != glm::vec3(0.0f)) proxy["rotation"] = anglesJson(joint.explicitProxy->rotation);
      j["proxy"] = proxy;
    }
    if (joint.mimic) {
      OrderedJson mimic;
      mimic["joint"] = skeleton.joint(joint.mimic->leader).name;
      mimic["multiplier"] = detail::shortestForFloat(joint.mimic->multiplier);
      mimic["offset"] = paramJson(joint.paramKind(0), joint.mimic->offset);
      j["mimic"] = mimic;
    }
    if (joint.swingTwist) {
      const SwingTwistLimit& st = *joint.swingTwist;
      const auto angle = [](float value) { return paramJson(ParamKind::Angle, value); };
      OrderedJson swing;
      swing["axis"] = lengthsJson(st.twistAxis);
      const auto& h = st.halfAngles;
      swing["limits"] = h[0] == h[1] && h[2] == h[3]
                            ? OrderedJson::array({angle(h[0]), angle(h[2])})
                            : OrderedJson::array({angle(h[0]), angle(h[1]), angle(h[2]), angle(h[3])});
      j["swing"] = swing;
      j["twist"] = OrderedJson::array({angle(st.twistMin), angle(st.twistMax)});
    }
    joints.push_back(j);
  }
  root["joints"] = joints;
  return detail::formatJson(root);
}

std::optional<std::string> saveRigFile(const std::filesystem::path& path, const Skeleton& skeleton) {
  return writeTextFileAtomic(path, writeRig(skeleton));
}

}  // namespace posekit::io
