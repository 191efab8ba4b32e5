#include "editor/selection_sets.hpp"

#include <algorithm>

namespace posekit::editor {
namespace {

// "upper_arm_l" -> "upper_arm", "LeftUpLeg" -> "UpLeg": the name without its side marker.
std::string withoutSide(const std::string& name) {
  for (std::string_view suffix : {"_l", "_r", "_L", "_R", ".L", ".R", ".l", ".r"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) return name.substr(0, name.size() - suffix.size());
  }
  for (std::string_view prefix : {"Left", "Right", "left", "right"}) {
    if (name.size() > prefix.size() && name.starts_with(prefix)) return name.substr(prefix.size());
  }
  return name;
}

int depthOf(const Skeleton& skeleton, JointIndex joint) {
  int depth = 0;
  for (JointIndex j = skeleton.parents()[joint]; j != kNoParent; j = skeleton.parents()[j]) ++depth;
  return depth;
}

// `root` and every joint below it, ascending (parents come before their children).
std::vector<std::string> subtreeNames(const Skeleton& skeleton, JointIndex root) {
  std::vector<std::uint8_t> in(static_cast<std::size_t>(skeleton.jointCount()), 0);
  std::vector<std::string> names;
  for (JointIndex i = root; i < skeleton.jointCount(); ++i) {
    const JointIndex parent = skeleton.parents()[i];
    if (i == root || (parent != kNoParent && in[static_cast<std::size_t>(parent)])) {
      in[static_cast<std::size_t>(i)] = 1;
      names.push_back(skeleton.joint(i).name);
    }
  }
  return names;
}

}  // namespace

std::vector<SelectionSet> builtinSelectionSets(const Skeleton& skeleton) {
  struct Limb {
    JointIndex root;
    int attachDepth;  // the depth of the joint it hangs from (-1 for a root)
  };
  std::vector<Limb> limbs[2];  // left, right
  for (JointIndex i = 0; i < skeleton.jointCount(); ++i) {
    const Side side = skeleton.side(i);
    if (side == Side::Center) continue;
    const JointIndex parent = skeleton.parents()[i];
    if (parent != kNoParent && skeleton.side(parent) != Side::Center) continue;
    limbs[side == Side::Left ? 0 : 1].push_back({i, parent == kNoParent ? -1 : depthOf(skeleton, parent)});
  }
  std::vector<SelectionSet> sets;
  if (limbs[0].empty() && limbs[1].empty()) return sets;
  std::optional<JointIndex> attach;  // the deepest centre joint a limb hangs from
  for (int s = 0; s < 2; ++s) {
    const char* sideName = s == 0 ? "left " : "right ";
    const bool armAndLeg = limbs[s].size() == 2 && limbs[s][0].attachDepth != limbs[s][1].attachDepth;
    for (const Limb& limb : limbs[s]) {
      std::string name = sideName + withoutSide(skeleton.joint(limb.root).name);
      if (armAndLeg) {
        const Limb& other = &limb == &limbs[s][0] ? limbs[s][1] : limbs[s][0];
        name = std::string(sideName) + (limb.attachDepth > other.attachDepth ? "arm" : "leg");
      }
      sets.push_back({std::move(name), subtreeNames(skeleton, limb.root)});
      const JointIndex parent = skeleton.parents()[limb.root];
      if (parent != kNoParent && (!attach || depthOf(skeleton, parent) > depthOf(skeleton, *attach))) attach = parent;
    }
  }
  // Arms first, then legs, then the rest, each left before right: "left arm", "right arm", ...
  const auto rank = [](const SelectionSet& set) {
    return set.name.ends_with(" arm") ? 0 : set.name.ends_with(" leg") ? 1 : 2;
  };
  std::stable_sort(sets.begin(), sets.end(), [&](const SelectionSet& a, const SelectionSet& b) { return rank(a) < rank(b); });
  if (attach) {
    SelectionSet spine{"spine", {}}, head{"head", {}};
    for (JointIndex j = *attach; j != kNoParent; j = skeleton.parents()[j]) spine.joints.insert(spine.joints.begin(), skeleton.joint(j).name);
    for (const std::string& name : subtreeNames(skeleton, *attach)) {
      const JointIndex j = *skeleton.findJoint(name);
      if (j == *attach || skeleton.side(j) != Side::Center) continue;
      // Centre joints below a limb (a tail's tip, say) are not the head's.
      bool underLimb = false;
      for (JointIndex a = skeleton.parents()[j]; a != kNoParent && a != *attach; a = skeleton.parents()[a]) {
        underLimb = underLimb || skeleton.side(a) != Side::Center;
      }
      if (!underLimb) head.joints.push_back(name);
    }
    sets.push_back(std::move(spine));
    if (!head.joints.empty()) sets.push_back(std::move(head));
  }
  return sets;
}

std::vector<JointIndex> selectionSetJoints(const Skeleton& skeleton, const SelectionSet& set) {
  std::vector<JointIndex> joints;
  for (const std::string& name : set.joints) {
    if (const auto joint = skeleton.findJoint(name)) joints.push_back(*joint);
  }
  return joints;
}

std::string cleanSetName(std::string_view name) {
  std::string clean(name);
  std::replace_if(clean.begin(), clean.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; }, ' ');
  const std::size_t first = clean.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  return clean.substr(first, clean.find_last_not_of(' ') - first + 1);
}

std::string formatSelectionSet(const SelectionSet& set) {
  std::string line = cleanSetName(set.name);
  for (const std::string& joint : set.joints) line += '\t' + joint;
  return line;
}

std::optional<SelectionSet> parseSelectionSet(std::string_view fields) {
  SelectionSet set;
  std::size_t start = 0;
  bool first = true;
  while (start <= fields.size()) {
    const std::size_t tab = std::min(fields.find('\t', start), fields.size());
    std::string field(fields.substr(start, tab - start));
    if (!field.empty() && field.back() == '\r') field.pop_back();
    if (first) set.name = cleanSetName(field);
    else if (!field.empty()) set.joints.push_back(std::move(field));
    first = false;
    start = tab + 1;
  }
  if (set.name.empty()) return std::nullopt;
  return set;
}

}  // namespace posekit::editor
