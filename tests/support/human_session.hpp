#pragma once
// A session on the bundled human figure, as the window opens it, for the editor-layer tests.

#include <filesystem>

#include <doctest/doctest.h>

#include "editor/session.hpp"

namespace test {

inline posekit::editor::Session humanSession() {
  const std::filesystem::path rig = POSEKIT_SOURCE_DIR "/assets/rigs/human.json";
  auto figure = posekit::io::openFigureFile(rig);
  REQUIRE(figure.ok());
  return posekit::editor::Session(posekit::editor::makeDocument(std::move(figure).value(), rig));
}

}  // namespace test
