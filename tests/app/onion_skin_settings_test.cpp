// The onion skin's settings in settings.ini: their own [onion_skin] section, a round trip, and
// bad values keeping their defaults.

#include <fstream>
#include <string>

#include <doctest/doctest.h>

#include "editor/app_files.hpp"
#include "posekit/io/file.hpp"
#include "support/temp_dir.hpp"

using namespace posekit;

TEST_CASE("onion skin settings: saved in their own section and read back") {
  test::TempDir dir;
  const auto file = dir.path() / "settings.ini";
  editor::Settings settings;
  CHECK(settings.onionSkin == scene::OnionSkinSettings{});  // off, 3 and 3, frames, every frame
  settings.onionSkin = {.enabled = true, .before = 7, .after = 0, .spacing = scene::GhostSpacing::Keys, .step = 4};
  REQUIRE_FALSE(editor::saveSettings(file, settings).has_value());
  const auto text = io::readTextFile(file);
  REQUIRE(text.ok());
  CHECK(text.value().find("[onion_skin]\nonion_skin=1\nonion_skin_before=7\nonion_skin_after=0\n"
                          "onion_skin_spacing=keys\nonion_skin_step=4\n") != std::string::npos);
  CHECK(editor::loadSettings(file).onionSkin == settings.onionSkin);
}

TEST_CASE("onion skin settings: bad values keep their defaults, out-of-range ones are clamped") {
  test::TempDir dir;
  const auto file = dir.path() / "settings.ini";
  {
    std::ofstream out(file);
    out << "[onion_skin]\nonion_skin=maybe\nonion_skin_before=25\nonion_skin_after=-2\n"
           "onion_skin_spacing=seconds\nonion_skin_step=2.5\n";
  }
  const scene::OnionSkinSettings read = editor::loadSettings(file).onionSkin;
  CHECK_FALSE(read.enabled);
  CHECK(read.before == 10);
  CHECK(read.after == 0);
  CHECK((read.spacing == scene::GhostSpacing::Frames));
  CHECK(read.step == 1);
}
