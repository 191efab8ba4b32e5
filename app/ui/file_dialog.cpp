#include "ui/file_dialog.hpp"

#include <algorithm>
#include <cstring>

#include <imgui.h>

namespace posekit::ui {

void FileDialog::open(Mode mode, std::string title, std::filesystem::path folder, std::vector<std::string> extensions,
                      Accept accept, std::string suggestedName) {
  mode_ = mode;
  title_ = std::move(title);
  std::error_code ec;
  folder_ = std::filesystem::is_directory(folder, ec) ? folder : std::filesystem::current_path(ec);
  extensions_ = std::move(extensions);
  accept_ = std::move(accept);
  std::snprintf(name_, sizeof name_, "%s", suggestedName.c_str());
  extensionsLabel_.clear();
  for (const auto& e : extensions_) extensionsLabel_ += (extensionsLabel_.empty() ? "" : " ") + e;
  open_ = justOpened_ = true;
  confirmedOverwrite_.clear();
  error_.clear();
  refreshListing();
}

void FileDialog::refreshListing() {
  entries_.clear();
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, std::filesystem::directory_options::skip_permission_denied, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code typeError;
    const bool isDir = entry.is_directory(typeError);
    const std::string ext = entry.path().extension().string();
    if (isDir || std::find(extensions_.begin(), extensions_.end(), ext) != extensions_.end()) entries_.push_back(entry);
  }
  std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
    std::error_code e1, e2;
    const bool da = a.is_directory(e1), db = b.is_directory(e2);
    if (da != db) return da;
    return a.path().filename() < b.path().filename();
  });
  if (ec) error_ = "cannot list " + folder_.string() + ": " + ec.message();
}

void FileDialog::draw() {
  if (!open_) return;
  if (justOpened_) {
    ImGui::OpenPopup(title_.c_str());
    justOpened_ = false;
  }
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x * 0.5f, viewport->WorkPos.y + viewport->WorkSize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(viewport->WorkSize.x * 0.5f, viewport->WorkSize.y * 0.6f), ImGuiCond_Appearing);
  bool keepOpen = true;
  if (!ImGui::BeginPopupModal(title_.c_str(), &keepOpen)) {
    if (!keepOpen) open_ = false;
    return;
  }
  ImGui::TextUnformatted(folder_.string().c_str());
  if (ImGui::Button("Up") && folder_.has_parent_path()) {
    folder_ = folder_.parent_path();
    refreshListing();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("showing %s", extensionsLabel_.c_str());

  const float footer = ImGui::GetFrameHeightWithSpacing() * 3.0f;
  ImGui::BeginChild("files", ImVec2(0, -footer), true);
  std::filesystem::path enter;
  for (const auto& entry : entries_) {
    std::error_code ec;
    const bool isDir = entry.is_directory(ec);
    const std::string label = entry.path().filename().string() + (isDir ? "/" : "");
    const bool chosen = !isDir && label == name_;
    if (ImGui::Selectable(label.c_str(), chosen, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (isDir) {
        if (ImGui::IsMouseDoubleClicked(0)) enter = entry.path();
      } else {
        std::snprintf(name_, sizeof name_, "%s", label.c_str());
      }
    }
  }
  ImGui::EndChild();
  if (!enter.empty()) {
    folder_ = enter;
    refreshListing();
  }

  ImGui::SetNextItemWidth(-1);
  const bool entered = ImGui::InputTextWithHint("##name", "file name", name_, sizeof name_, ImGuiInputTextFlags_EnterReturnsTrue);
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", error_.c_str());

  const bool pressed = ImGui::Button(mode_ == Mode::Open ? "Open" : "Save") || entered;
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    open_ = false;
    ImGui::CloseCurrentPopup();
  }
  if (pressed && std::strlen(name_) > 0) {
    std::filesystem::path chosen = folder_ / name_;
    if (mode_ == Mode::Save && chosen.extension().empty() && !extensions_.empty()) chosen += extensions_.front();
    std::error_code ec;
    const bool exists = std::filesystem::exists(chosen, ec);
    if (mode_ == Mode::Open && !exists) {
      error_ = chosen.string() + " does not exist";
    } else if (mode_ == Mode::Save && exists && confirmedOverwrite_ != chosen) {
      confirmedOverwrite_ = chosen;  // a second Save on the same name replaces the file
      error_ = chosen.filename().string() + " exists. Press Save again to replace it.";
    } else {
      open_ = false;
      ImGui::CloseCurrentPopup();
      Accept accept = std::move(accept_);  // the callback may open the dialog again
      accept(chosen);
    }
  }
  ImGui::EndPopup();
}

}  // namespace posekit::ui
