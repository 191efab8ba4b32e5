#include "posekit/io/pose_json.hpp"

#include <algorithm>

#include "json_support.hpp"
#include "read_json.hpp"
#include "posekit/io/file.hpp"
#include "posekit/text/number_text.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::io {
namespace {

using detail::Cursor;
using detail::FieldError;
using detail::Json;
using detail::OrderedJson;


}  // namespace

double paramToFileUnits(ParamKind kind, float value) {
  return detail::shortestForFloat(value, kind == ParamKind::Angle ? kRadiansPerDegree : 1.0);
}

float paramFromFileUnits(ParamKind kind, double value) {
  return static_cast<float>(kind == ParamKind::Angle ? value * kRadiansPerDegree : value);
}

LoadResult<Pose> readPose(std::string_view text, std::string_view displayName, const Skeleton& skeleton,
                          std::vector<JointIndex>* listed) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  return detail::readPoseJson(parsed.value(), text, displayName, skeleton, true, listed);
}

LoadResult<Pose> detail::readPoseJson(const Json& json, std::string_view text, std::string_view displayName,
                                      const Skeleton& skeleton, bool clamp, std::vector<JointIndex>* listed) {
  std::vector<std::string> warnings;
  if (listed) listed->clear();
  try {
    const Cursor root(json);
    detail::expectHeader(root, "posekit-pose");
    root.expectObject({"format", "version", "rig", "partial", "values", "comment"});
    bool partial = false;
    if (root.json().contains("partial")) {
      const Cursor field = root.field("partial");
      if (!field.json().is_boolean()) field.fail("expected true or false, found " + detail::describeType(field.json()));
      partial = field.json().get<bool>();
    }
    if (auto warning = detail::otherRigWarning(root, skeleton.name(), "pose", text, displayName)) {
      warnings.push_back(std::move(*warning));
    }
    const Cursor values = root.field("values");
    if (!values.json().is_object()) values.fail("expected an object, found " + detail::describeType(values.json()));
    Pose pose = defaultPose(skeleton);
    for (auto it = values.json().begin(); it != values.json().end(); ++it) {
      const Cursor jointValues = values.field(it.key());
      const auto joint = skeleton.findJoint(it.key());
      if (!joint) throw FieldError{jointValues.path(), "unknown joint \"" + it.key() + "\"", true};
      const JointDesc& desc = skeleton.joint(*joint);
      if (listed && partial) listed->push_back(*joint);
      if (!jointValues.json().is_object()) {
        jointValues.fail("expected an object of DOF values, found " + detail::describeType(jointValues.json()));
      }
      for (auto dof = jointValues.json().begin(); dof != jointValues.json().end(); ++dof) {
        const Cursor valueField = jointValues.field(dof.key());
        const auto param = skeleton.findParam(*joint, dof.key());
        if (!param) {
          std::string names;
          for (int p = 0; p < desc.paramCount(); ++p) names += (p ? ", " : "") + std::string(desc.paramName(p));
          throw FieldError{valueField.path(),
                           "joint \"" + desc.name + "\" (" + std::string(toString(desc.type)) + ") has no DOF \"" +
                               dof.key() + "\"" + (names.empty() ? "; it has none" : "; it has " + names),
                           true};
        }
        const ParamKind kind = desc.paramKind(*param - desc.firstParam);
        const double fileValue = valueField.number();
        const float value = paramFromFileUnits(kind, fileValue);
        const ParamLimit& limit = skeleton.paramLimit(*param);
        const float clamped = clamp ? std::clamp(value, limit.min, limit.max) : value;
        if (clamped != value) {
          const char* side = value < limit.min ? "below the minimum " : "above the maximum ";
          const std::string unit = kind == ParamKind::Angle ? " deg" : " m";
          warnings.push_back(
              detail::toLoadError(FieldError{valueField.path(), formatForMessage(fileValue) + unit + " is " + side +
                                                                    formatForMessage(paramToFileUnits(kind, clamped)) + unit + "; clamped"},
                                  text, displayName).toString());
        }
        pose.params[*param] = clamped;
      }
    }
    if (clamp) {
      // Swing-twist joints outside their cone come onto it here, as clampToLimits would, with a warning.
      for (const JointDesc& desc : skeleton.joints()) {
        if (!desc.swingTwist || !values.json().contains(desc.name)) continue;
        if (!clampSwingTwist(desc, pose.params)) continue;
        std::string angles;
        for (int k = 0; k < 3; ++k) {
          angles += (k ? ", " : "") + std::string(desc.paramName(desc.eulerParam() - desc.firstParam + k)) + " " +
                    formatForMessage(paramToFileUnits(ParamKind::Angle, pose.params[desc.eulerParam() + k]));
        }
        warnings.push_back(detail::toLoadError(FieldError{values.field(desc.name).path(),
                                                          "outside the swing cone or twist range; clamped to " + angles + " deg"},
                                               text, displayName).toString());
      }
      clampToLimits(skeleton, pose);  // mimic joints follow their leaders (the rest is in range already)
    }
    else applyMimic(skeleton, pose.params);
    if (listed) std::sort(listed->begin(), listed->end());
    return LoadResult<Pose>(std::move(pose), std::move(warnings));
  } catch (const FieldError& e) {
    if (listed) listed->clear();
    return detail::toLoadError(e, text, displayName);
  }
}

LoadResult<Pose> loadPoseFile(const std::filesystem::path& path, const Skeleton& skeleton, std::vector<JointIndex>* listed) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return readPose(text.value(), path.string(), skeleton, listed);
}

std::string writePose(const Skeleton& skeleton, const Pose& pose, std::span<const JointIndex> joints) {
  OrderedJson root;
  root["format"] = "posekit-pose";
  root["version"] = 1;
  root["rig"] = skeleton.name();
  if (!joints.empty()) root["partial"] = true;
  OrderedJson values = OrderedJson::object();
  for (JointIndex j = 0; j < skeleton.jointCount(); ++j) {
    const JointDesc& joint = skeleton.joint(j);
    if (joint.paramCount() == 0) continue;
    if (!joints.empty() && std::find(joints.begin(), joints.end(), j) == joints.end()) continue;
    OrderedJson dofs = OrderedJson::object();
    for (int p = 0; p < joint.paramCount(); ++p) {
      dofs[std::string(joint.paramName(p))] = paramToFileUnits(joint.paramKind(p), pose.params[joint.firstParam + p]);
    }
    values[joint.name] = dofs;
  }
  root["values"] = values;
  return detail::formatJson(root);
}

std::optional<std::string> savePoseFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                        const Pose& pose, std::span<const JointIndex> joints) {
  return writeTextFileAtomic(path, writePose(skeleton, pose, joints));
}

}  // namespace posekit::io
