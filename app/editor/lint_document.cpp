#include "editor/lint_document.hpp"

namespace posekit::editor {

std::vector<io::LintProblem> lintDocument(const Session& session) {
  const Editor& editor = session.editor();
  if (!editor.animation().channels().empty()) return io::lintAnimation(editor.skeleton(), editor.animation());
  return io::lintPose(editor.skeleton(), editor.pose());
}

void goToProblem(Session& session, const io::LintProblem& problem) {
  if (problem.joint != kNoParent) session.editor().select(problem.joint);
  if (problem.frame) session.goToFrame(*problem.frame);
}

}  // namespace posekit::editor
