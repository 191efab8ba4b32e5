#pragma once
// Named selection sets: a name and the joints it selects, by joint name (so a set survives a rig
// whose joints were reordered, and reads in settings.ini and the recovery file). The user's sets
// belong to a rig file (Session keeps them per rig path; settings.ini and the recovery file store
// them); the built-in sets are derived from the rig's mirror names and hierarchy.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "posekit/skeleton/skeleton.hpp"

namespace posekit::editor {

struct SelectionSet {
  std::string name;
  std::vector<std::string> joints;  // joint names, in the order they were selected (the active one last)
  bool operator==(const SelectionSet&) const = default;
};

// The built-in sets, from the mirror names and the hierarchy:
// - a limb is a joint on a side (its name has a side marker, skeleton.side) whose parent is a
//   centre joint (or that is a root), with every joint below it;
// - a side with exactly two limbs attached at different depths gets "left arm" (the one attached
//   deeper in the tree: to the chest) and "left leg" (the one attached nearer the root: to the
//   hips); any other limb is named after its first joint without the side marker ("left tail");
// - "spine": the centre joints from the root down to the deepest point a limb attaches to;
//   "head": the centre joints below that point (neck, head, jaw).
// Left sets come before right ones. A rig without side-marked joints has none.
std::vector<SelectionSet> builtinSelectionSets(const Skeleton& skeleton);

// The joints of `set` that `skeleton` has (names it lacks are skipped), in the set's order.
std::vector<JointIndex> selectionSetJoints(const Skeleton& skeleton, const SelectionSet& set);

// A set's name with tabs and line breaks turned to spaces and the ends trimmed (the files keep
// one set per line, its fields between tabs).
std::string cleanSetName(std::string_view name);

// One line's fields after its key: "NAME\tJOINT\tJOINT..." and back; nullopt for an empty name.
std::string formatSelectionSet(const SelectionSet& set);
std::optional<SelectionSet> parseSelectionSet(std::string_view fields);

}  // namespace posekit::editor
