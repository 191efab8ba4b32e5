#include "window_thumbnails.hpp"

#include <chrono>
#include <system_error>

#include "posekit/fk/forward_kinematics.hpp"
#include "posekit/io/file.hpp"
#include "posekit/io/pose_json.hpp"
#include "posekit/io/rig_json.hpp"
#include "scene/image.hpp"
#include "scene/thumbnail.hpp"

namespace posekit::app {

const ui::Thumbnail& WindowThumbnails::thumbnail(const std::filesystem::path& pose, const std::filesystem::path& cache) {
  Entry& entry = entries_[pose];
  std::error_code ec;
  const auto modified = std::filesystem::last_write_time(pose, ec);
  const auto size = std::filesystem::file_size(pose, ec);
  const bool stale = entry.rigVersion != rigVersion_ || entry.modified != modified || entry.size != size || entry.cache != cache;
  if (stale && !entry.queued) {
    entry.queued = true;
    entry.shown.pending = true;
    entry.cache = cache;
    queue_.push_back(pose);
  }
  return entry.shown;
}

bool WindowThumbnails::process(std::shared_ptr<const Skeleton> rig, render::BoxRenderer& renderer, double budgetMs) {
  if (rig != skeleton_) {  // another rig (or the same one with a joint's Euler order changed)
    skeleton_ = std::move(rig);
    const std::string text = io::writeRig(*skeleton_);
    if (text != rigText_) {
      rigText_ = text;
      ++rigVersion_;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  while (!queue_.empty()) {
    const std::filesystem::path pose = queue_.front();
    queue_.pop_front();
    Entry& entry = entries_[pose];
    entry.queued = false;
    make(pose, entry, *skeleton_, renderer);
    if (std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >= budgetMs) break;
  }
  return !queue_.empty();
}

void WindowThumbnails::make(const std::filesystem::path& pose, Entry& entry, const Skeleton& skeleton,
                            render::BoxRenderer& renderer) {
  std::error_code ec;
  entry.modified = std::filesystem::last_write_time(pose, ec);
  entry.size = std::filesystem::file_size(pose, ec);
  entry.rigVersion = rigVersion_;
  entry.shown.pending = false;
  entry.shown.error.clear();
  const auto text = io::readTextFile(pose);
  if (!text) {
    entry.shown.error = text.error().toString();
    return;
  }
  constexpr int kSize = scene::kThumbnailSize;
  const std::uint64_t key = scene::thumbnailKey(text.value(), rigText_, kSize, kSize);
  const auto png = scene::thumbnailPath(entry.cache, pose, key);
  auto image = std::filesystem::exists(png, ec) ? scene::readPng(png) : std::nullopt;
  if (!image || image->width != kSize || image->height != kSize) {
    const auto loaded = io::readPose(text.value(), pose.string(), skeleton);
    if (!loaded) {
      entry.shown.error = loaded.error().toString();
      entry.texture.reset();
      entry.shown.texture = 0;
      return;
    }
    FkBuffers fk(skeleton);
    computeForwardKinematics(skeleton, loaded.value(), fk);
    const scene::SceneOptions options = scene::thumbnailOptions();
    list_.clear();
    scene::addFigureToDrawList(skeleton, fk.world, options, list_);
    if (!target_) target_ = std::make_unique<render::OffscreenTarget>(kSize, kSize, 4);
    target_->bind();
    renderer.draw(list_, scene::thumbnailCamera(skeleton, fk.world, kSize, kSize),
                  {kSize, kSize, 0, 0, options.grid, options.palette, options.gridLayout});
    image.emplace();
    target_->readPixels(*image);
    std::filesystem::create_directories(entry.cache, ec);
    if (!scene::writeThumbnail(png, *image)) scene::removeStaleThumbnails(entry.cache, pose, key);
  }
  entry.texture = std::make_unique<render::Texture>(*image);
  entry.shown.texture = entry.texture->id();
}

}  // namespace posekit::app
