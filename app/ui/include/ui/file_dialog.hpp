#pragma once
// An ImGui-drawn file dialog: a folder listing filtered by extension, a file name field, and an
// overwrite prompt when saving over an existing file.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace posekit::ui {

class FileDialog {
 public:
  enum class Mode { Open, Save };
  using Accept = std::function<void(const std::filesystem::path&)>;

  // Opens the dialog titled `title` in `folder`, listing files ending in one of `extensions`.
  void open(Mode mode, std::string title, std::filesystem::path folder, std::vector<std::string> extensions,
            Accept accept, std::string suggestedName = {});
  bool isOpen() const { return open_; }

  // Draws the dialog while it is open; calls the accept callback once the user picks a file.
  void draw();

 private:
  void refreshListing();

  bool open_ = false;
  bool justOpened_ = false;
  std::filesystem::path confirmedOverwrite_;  // the existing file the user agreed to replace
  Mode mode_ = Mode::Open;
  std::string title_;
  std::filesystem::path folder_;
  std::vector<std::string> extensions_;
  std::string extensionsLabel_;
  Accept accept_;
  char name_[512] = {};
  std::vector<std::filesystem::directory_entry> entries_;
  std::string error_;
};

}  // namespace posekit::ui
