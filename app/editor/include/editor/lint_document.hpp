#pragma once
// File > Lint: the open document's problems (io/lint.hpp) and "go to" one of them.

#include <vector>

#include "editor/session.hpp"
#include "posekit/io/lint.hpp"

namespace posekit::editor {

// The animation's problems when it has keys, else the pose's (both as the session holds them,
// so within the limits unless Editor::ignoreLimits left values outside, which are errors here;
// otherwise what lint finds is gimbal lock, boxes running into each other, the range and fps,
// and what BVH export cannot say).
std::vector<io::LintProblem> lintDocument(const Session& session);

// Selects the problem's joint (when it names one) and moves the playhead to its frame (when it
// has one).
void goToProblem(Session& session, const io::LintProblem& problem);

}  // namespace posekit::editor
