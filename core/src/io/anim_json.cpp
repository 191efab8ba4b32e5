#include "posekit/io/anim_json.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "json_support.hpp"
#include "read_json.hpp"
#include "posekit/io/file.hpp"
#include "posekit/text/number_text.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/math/conventions.hpp"

namespace posekit::io {
namespace {

using detail::Cursor;
using detail::listNames;
using detail::FieldError;
using detail::Json;
using detail::OrderedJson;

Handle readHandle(const Cursor& c, ParamKind kind) {
  if (!c.json().is_array() || c.size() != 2) {
    c.fail("expected an array of 2 numbers (frame offset, value offset), found " +
           (c.json().is_array() ? "an array of " + std::to_string(c.size()) : detail::describeType(c.json())));
  }
  return Handle{c.at(0).number(), paramFromFileUnits(kind, c.at(1).number())};
}

Key readKey(const Cursor& k, ParamKind kind) {
  k.expectObject({"frame", "value", "interp", "in", "out"});
  Key key;
  key.frame = k.field("frame").number();
  key.value = paramFromFileUnits(kind, k.field("value").number());
  if (const auto interp = k.optionalField("interp")) {
    const std::string name = interp->string();
    const auto parsed = parseInterpolation(name);
    if (!parsed) interp->fail("unknown interpolation \"" + name + "\"; expected one of " + listNames(kAllInterpolations));
    key.interp = *parsed;
  }
  if (const auto in = k.optionalField("in")) key.in = readHandle(*in, kind);
  if (const auto out = k.optionalField("out")) key.out = readHandle(*out, kind);
  return key;
}

// The keys of one channel, sorted by frame; two on one frame fail naming both (file order).
std::vector<Key> readKeys(const Cursor& keysField, ParamKind kind) {
  keysField.expectArray();
  if (keysField.size() == 0) keysField.fail("no keys; a channel needs at least one");
  std::vector<std::pair<Key, std::size_t>> keys;  // with the index in the file
  keys.reserve(keysField.size());
  for (std::size_t k = 0; k < keysField.size(); ++k) keys.emplace_back(readKey(keysField.at(k), kind), k);
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first.frame < b.first.frame; });
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (keys[k].first.frame != keys[k - 1].first.frame) continue;
    const std::size_t earlier = std::min(keys[k - 1].second, keys[k].second);
    const std::size_t later = std::max(keys[k - 1].second, keys[k].second);
    keysField.at(later).field("frame").fail("keys[" + std::to_string(earlier) + "] and keys[" + std::to_string(later) +
                                            "] are both on frame " + formatForMessage(keys[k].first.frame));
  }
  std::vector<Key> sorted;
  sorted.reserve(keys.size());
  for (auto& [key, index] : keys) sorted.push_back(key);
  return sorted;
}

void readRotationInterpolation(const Cursor& field, const Skeleton& skeleton, Animation& animation) {
  if (!field.json().is_object()) {
    field.fail("expected an object of joint names, found " + detail::describeType(field.json()));
  }
  for (auto it = field.json().begin(); it != field.json().end(); ++it) {
    const Cursor mode = field.field(it.key());
    const auto joint = skeleton.findJoint(it.key());
    if (!joint) throw FieldError{mode.path(), "unknown joint \"" + it.key() + "\"", true};
    const std::string name = mode.string();
    const auto parsed = parseRotationInterpolation(name);
    if (!parsed) mode.fail("unknown rotation interpolation \"" + name + "\"; expected euler or quaternion");
    const JointDesc& desc = skeleton.joint(*joint);
    if (!traits(desc.type).hasOrder) {
      mode.fail("joint \"" + desc.name + "\" is " + std::string(toString(desc.type)) +
                "; only spherical and free joints have a rotation interpolation");
    }
    animation.setRotationInterpolation(*joint, *parsed);
  }
}

// A channel's curve from its "keys" or its "samples" (with "sample_start"): exactly one of the two.
Curve readChannelCurve(const Cursor& channel, ParamKind kind, Extrapolation extrapolation) {
  const bool keyed = channel.has("keys");
  const bool sampled = channel.has("samples");
  if (keyed && sampled) channel.field("samples").fail("a channel has \"keys\" or \"samples\", not both");
  if (!sampled) {
    if (channel.has("sample_start")) channel.field("sample_start").fail("only a channel with \"samples\" has a sample_start");
    return Curve(readKeys(channel.field("keys"), kind), extrapolation);
  }
  const Cursor samplesField = channel.field("samples");
  samplesField.expectArray();
  if (samplesField.size() == 0) samplesField.fail("no samples; a channel needs at least one");
  double start = 0.0;
  if (const auto s = channel.optionalField("sample_start")) start = s->number();
  std::vector<float> values;
  values.reserve(samplesField.size());
  const Json& array = samplesField.json();
  for (std::size_t i = 0; i < array.size(); ++i) {
    const Json& v = array[i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) samplesField.at(i).number();  // fails naming samples[i]
    const float value = paramFromFileUnits(kind, v.get<double>());
    if (!std::isfinite(value)) samplesField.at(i).fail("is out of range for a float");
    values.push_back(value);
  }
  return Curve::sampled(start, std::move(values), extrapolation);
}

// True when every animated rotation angle of `joint` has keys on the same frames.
bool rotationKeysShareFrames(const Animation& animation, JointIndex joint) {
  const Curve* reference = nullptr;
  for (int a = 0; a < 3; ++a) {
    const Curve* curve = animation.curve(animation.rotationParam(joint) + a);
    if (curve == nullptr) continue;
    if (reference == nullptr) {
      reference = curve;
      continue;
    }
    if (curve->keyCount() != reference->keyCount()) return false;
    for (std::size_t k = 0; k < curve->keyCount(); ++k) {
      if (curve->keyFrame(k) != reference->keyFrame(k)) return false;
    }
  }
  return true;
}

OrderedJson handleJson(const Handle& handle, ParamKind kind) {
  return OrderedJson::array({handle.frame, paramToFileUnits(kind, handle.value)});
}

}  // namespace

LoadResult<Animation> readAnimation(std::string_view text, std::string_view displayName, const Skeleton& skeleton) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  return detail::readAnimationJson(parsed.value(), text, displayName, skeleton);
}

LoadResult<Animation> detail::readAnimationJson(const Json& json, std::string_view text, std::string_view displayName,
                                                const Skeleton& skeleton) {
  std::vector<std::string> warnings;
  try {
    const Cursor root(json);
    detail::expectHeader(root, "posekit-anim");
    root.expectObject({"format", "version", "rig", "fps", "start", "end", "rotation_interpolation", "channels", "comment"});
    if (auto warning = detail::otherRigWarning(root, skeleton.name(), "animation", text, displayName)) {
      warnings.push_back(std::move(*warning));
    }
    const Cursor fpsField = root.field("fps");
    const double fps = fpsField.number();
    if (!(fps > 0.0)) fpsField.fail("must be above 0, found " + formatForMessage(fps));
    const double start = root.field("start").number();
    const Cursor endField = root.field("end");
    const double end = endField.number();
    if (end < start) endField.fail(formatForMessage(end) + " is before start " + formatForMessage(start));
    Animation animation(skeleton, fps, start, end);

    const auto rotationField = root.optionalField("rotation_interpolation");
    if (rotationField) readRotationInterpolation(*rotationField, skeleton, animation);

    const Cursor channels = root.field("channels");
    channels.expectArray();
    std::vector<int> channelIndexOfParam(static_cast<std::size_t>(skeleton.paramCount()), -1);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Cursor channel = channels.at(c);
      channel.expectObject({"joint", "dof", "extrapolation", "keys", "samples", "sample_start", "comment"});
      const Cursor jointField = channel.field("joint");
      const std::string jointName = jointField.string();
      const auto joint = skeleton.findJoint(jointName);
      if (!joint) jointField.fail("unknown joint \"" + jointName + "\"");
      const JointDesc& desc = skeleton.joint(*joint);
      const Cursor dofField = channel.field("dof");
      const std::string dofName = dofField.string();
      const auto param = skeleton.findParam(*joint, dofName);
      if (!param) {
        std::string names;
        for (int p = 0; p < desc.paramCount(); ++p) names += (p ? ", " : "") + std::string(desc.paramName(p));
        dofField.fail("joint \"" + desc.name + "\" (" + std::string(toString(desc.type)) + ") has no DOF \"" +
                      dofName + "\"" + (names.empty() ? "; it has none" : "; it has " + names));
      }
      int& previous = channelIndexOfParam[static_cast<std::size_t>(*param)];
      if (previous >= 0) {
        channel.fail(jointName + "." + dofName + " is already animated by channels[" + std::to_string(previous) + "]");
      }
      previous = static_cast<int>(c);
      Extrapolation extrapolation = Extrapolation::Hold;
      if (const auto e = channel.optionalField("extrapolation")) {
        const std::string name = e->string();
        const auto parsedExtrapolation = parseExtrapolation(name);
        if (!parsedExtrapolation) {
          e->fail("unknown extrapolation \"" + name + "\"; expected one of " + listNames(kAllExtrapolations));
        }
        extrapolation = *parsedExtrapolation;
      }
      const ParamKind kind = desc.paramKind(*param - desc.firstParam);
      animation.setCurve(*param, readChannelCurve(channel, kind, extrapolation));
    }

    for (const JointIndex joint : animation.quaternionJoints()) {
      if (rotationKeysShareFrames(animation, joint)) continue;
      const Cursor mode = rotationField->field(skeleton.joint(joint).name);
      warnings.push_back(detail::toLoadError(FieldError{mode.path(), "rx, ry and rz keys are on different frames; "
                                                                     "slerping between the union of their key frames",
                                                        true},
                                             text, displayName).toString());
    }
    return LoadResult<Animation>(std::move(animation), std::move(warnings));
  } catch (const FieldError& e) {
    return detail::toLoadError(e, text, displayName);
  }
}

LoadResult<AnimationOutline> readAnimationOutline(std::string_view text, std::string_view displayName) {
  auto parsed = detail::parseJson(text, displayName);
  if (!parsed) return parsed.error();
  try {
    const Cursor root(parsed.value());
    detail::expectHeader(root, "posekit-anim");
    root.expectObject({"format", "version", "rig", "fps", "start", "end", "rotation_interpolation", "channels", "comment"});
    AnimationOutline outline;
    if (const auto rig = root.optionalField("rig")) outline.rig = rig->string();
    const Cursor fpsField = root.field("fps");
    outline.fps = fpsField.number();
    if (!(outline.fps > 0.0)) fpsField.fail("must be above 0, found " + formatForMessage(outline.fps));
    outline.start = root.field("start").number();
    const Cursor endField = root.field("end");
    outline.end = endField.number();
    if (outline.end < outline.start) {
      endField.fail(formatForMessage(outline.end) + " is before start " + formatForMessage(outline.start));
    }
    if (const auto rotationField = root.optionalField("rotation_interpolation")) {
      if (!rotationField->json().is_object()) {
        rotationField->fail("expected an object of joint names, found " + detail::describeType(rotationField->json()));
      }
      for (auto it = rotationField->json().begin(); it != rotationField->json().end(); ++it) {
        const Cursor mode = rotationField->field(it.key());
        const std::string name = mode.string();
        if (!parseRotationInterpolation(name)) {
          mode.fail("unknown rotation interpolation \"" + name + "\"; expected euler or quaternion");
        }
      }
    }
    const Cursor channels = root.field("channels");
    channels.expectArray();
    std::vector<std::pair<std::string, std::size_t>> animated;  // joint.dof, channel index
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Cursor channel = channels.at(c);
      channel.expectObject({"joint", "dof", "extrapolation", "keys", "samples", "sample_start", "comment"});
      const std::string jointName = channel.field("joint").string();
      const std::string dofName = channel.field("dof").string();
      const std::string both = jointName + "." + dofName;
      for (const auto& [name, index] : animated) {
        if (name == both) channel.fail(both + " is already animated by channels[" + std::to_string(index) + "]");
      }
      animated.emplace_back(both, c);
      if (const auto e = channel.optionalField("extrapolation")) {
        const std::string name = e->string();
        if (!parseExtrapolation(name)) {
          e->fail("unknown extrapolation \"" + name + "\"; expected one of " + listNames(kAllExtrapolations));
        }
      }
      // Without the rig the unit is unknown; the kind only scales values, which are not kept.
      outline.keyCount += static_cast<int>(readChannelCurve(channel, ParamKind::Length, Extrapolation::Hold).keyCount());
      if (std::find(outline.joints.begin(), outline.joints.end(), jointName) == outline.joints.end()) {
        outline.joints.push_back(jointName);
      }
    }
    outline.channelCount = static_cast<int>(channels.size());
    return outline;
  } catch (const FieldError& e) {
    return detail::toLoadError(e, text, displayName);
  }
}

LoadResult<Animation> loadAnimationFile(const std::filesystem::path& path, const Skeleton& skeleton) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return readAnimation(text.value(), path.string(), skeleton);
}

std::string writeAnimation(const Skeleton& skeleton, const Animation& animation) {
  if (animation.paramCount() != skeleton.paramCount() || animation.jointCount() != skeleton.jointCount()) {
    throw std::invalid_argument("writeAnimation: animation is for " + std::to_string(animation.jointCount()) +
                                " joints and " + std::to_string(animation.paramCount()) +
                                " parameters, skeleton has " + std::to_string(skeleton.jointCount()) +
                                " joints and " + std::to_string(skeleton.paramCount()) + " parameters");
  }
  OrderedJson root;
  root["format"] = "posekit-anim";
  root["version"] = 1;
  root["rig"] = skeleton.name();
  root["fps"] = animation.fps();
  root["start"] = animation.start();
  root["end"] = animation.end();
  if (!animation.quaternionJoints().empty()) {
    OrderedJson modes = OrderedJson::object();
    for (const JointIndex joint : animation.quaternionJoints()) {
      modes[skeleton.joint(joint).name] = std::string(toString(RotationInterpolation::Quaternion));
    }
    root["rotation_interpolation"] = modes;
  }
  OrderedJson channels = OrderedJson::array();
  std::vector<std::pair<const Curve*, ParamKind>> sampled;  // the sampled curves, by placeholder
  for (const Channel& channel : animation.channels()) {
    const JointDesc& joint = skeleton.joint(skeleton.jointOfParam(channel.param));
    const int dof = channel.param - joint.firstParam;
    const ParamKind kind = joint.paramKind(dof);
    OrderedJson c;
    c["joint"] = joint.name;
    c["dof"] = std::string(joint.paramName(dof));
    if (channel.curve.extrapolation() != Extrapolation::Hold) {
      c["extrapolation"] = std::string(toString(channel.curve.extrapolation()));
    }
    if (channel.curve.isSampled()) {
      if (channel.curve.firstFrame() != 0.0) c["sample_start"] = channel.curve.firstFrame();
      // A placeholder the samples replace after formatting (below), written straight from the floats.
      c["samples"] = "\x01" + std::to_string(sampled.size());
      sampled.push_back({&channel.curve, kind});
      channels.push_back(std::move(c));
      continue;
    }
    OrderedJson keys = OrderedJson::array();
    for (const Key& key : channel.curve.keys()) {
      OrderedJson k;
      k["frame"] = key.frame;
      k["value"] = paramToFileUnits(kind, key.value);
      if (key.interp != Interpolation::Linear) k["interp"] = std::string(toString(key.interp));
      if (key.in != Handle{}) k["in"] = handleJson(key.in, kind);
      if (key.out != Handle{}) k["out"] = handleJson(key.out, kind);
      keys.push_back(std::move(k));
    }
    c["keys"] = std::move(keys);
    channels.push_back(std::move(c));
  }
  root["channels"] = std::move(channels);
  std::string text = detail::formatJson(root);
  if (sampled.empty()) return text;
  // The placeholders as formatted ("\u0001" + index; no name can hold a control character, the
  // readers refuse them) become the sample arrays, one line each.
  std::string out;
  std::size_t reserve = text.size();
  for (const auto& [curve, kind] : sampled) reserve += curve->keyCount() * 12;
  out.reserve(reserve);
  std::size_t from = 0;
  constexpr std::string_view kMark = "\"\\u0001";
  for (std::size_t at = text.find(kMark); at != std::string::npos; at = text.find(kMark, from)) {
    out.append(text, from, at - from);
    const std::size_t close = text.find('"', at + kMark.size());
    const std::size_t index = std::stoul(text.substr(at + kMark.size(), close - at - kMark.size()));
    const auto& [curve, kind] = sampled.at(index);
    const double scale = kind == ParamKind::Angle ? kRadiansPerDegree : 1.0;
    out += '[';
    bool first = true;
    for (const float v : curve->samples()) {
      if (!first) out += ", ";
      first = false;
      detail::appendShortestForFloat(out, v, scale);
    }
    out += ']';
    from = close + 1;
  }
  out.append(text, from, std::string::npos);
  return out;
}

std::optional<std::string> saveAnimationFile(const std::filesystem::path& path, const Skeleton& skeleton,
                                             const Animation& animation) {
  return writeTextFileAtomic(path, writeAnimation(skeleton, animation));
}

}  // namespace posekit::io
