#pragma once
// The Poses panel's thumbnails in the window: made with the window's own GL context (the same
// renderer and framing as `posekit thumbnails`), a few per frame, into a cached PNG per pose
// (scene/thumbnail.hpp) and a texture for the panel. A cached PNG with the right key is loaded
// instead of drawn. A pose whose file or rig changed is made again; its old picture shows meanwhile.

#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "posekit/skeleton/skeleton.hpp"
#include "render/box_renderer.hpp"
#include "render/offscreen_target.hpp"
#include "render/texture.hpp"
#include "scene/box_instances.hpp"
#include "ui/ui.hpp"

namespace posekit::app {

class WindowThumbnails final : public ui::ThumbnailSource {
 public:
  const ui::Thumbnail& thumbnail(const std::filesystem::path& pose, const std::filesystem::path& cache) override;

  // Makes queued thumbnails for `skeleton` until `budgetMs` milliseconds have gone (at least
  // one), drawing with `renderer` into its own target; leaves the window's framebuffer unbound.
  // True while more wait. Holding the skeleton keeps another from taking its address, so a new
  // rig is always seen as one.
  bool process(std::shared_ptr<const Skeleton> skeleton, render::BoxRenderer& renderer, double budgetMs);

 private:
  struct Entry {
    ui::Thumbnail shown;
    std::unique_ptr<render::Texture> texture;
    std::filesystem::path cache;
    std::filesystem::file_time_type modified{};
    std::uintmax_t size = 0;
    int rigVersion = -1;
    bool queued = false;
  };
  void make(const std::filesystem::path& pose, Entry& entry, const Skeleton& skeleton, render::BoxRenderer& renderer);

  std::map<std::filesystem::path, Entry> entries_;
  std::deque<std::filesystem::path> queue_;
  std::shared_ptr<const Skeleton> skeleton_;
  std::string rigText_;
  int rigVersion_ = 0;
  std::unique_ptr<render::OffscreenTarget> target_;
  scene::DrawList list_;
};

}  // namespace posekit::app
