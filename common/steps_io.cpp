#include "common/steps_io.h"

#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "common/error.h"
#include "common/image_io.h"

namespace rayster {

namespace fs = std::filesystem;
namespace IBA = OIIO::ImageBufAlgo;

std::size_t step_frame_count(std::size_t items, int every) {
  if (every < 1) return 0;
  return (items + std::size_t(every) - 1) / std::size_t(every);
}

void check_steps_folder(const std::string& dir_name, std::size_t items, int every,
                        const std::string& what) {
  if (every < 1)
    throw InputError("", "--every",
                     fmt::format("must be at least 1 ({} per frame), got {}", what, every));
  const std::size_t frames = step_frame_count(items, every);
  if (frames > kMaxStepFrames) {
    const std::size_t need = (items + kMaxStepFrames - 1) / kMaxStepFrames;
    throw InputError("", "--steps",
                     fmt::format("{} {} at --every {} make {} frames, more than the limit of "
                                 "{}; use --every {} or more",
                                 items, what, every, frames, kMaxStepFrames, need));
  }
  std::error_code ec;
  const fs::path dir(dir_name);
  if (dir_name.empty()) throw InputError("", "--steps", "the folder name is empty");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw InputError(dir_name, "--steps", "exists and is not a folder");
    if (access(dir.c_str(), W_OK) != 0)
      throw InputError(dir_name, "--steps", "folder is not writable");
    return;
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError(dir_name, "--steps",
                     fmt::format("cannot create: folder {} does not exist", parent.string()));
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError(dir_name, "--steps",
                     fmt::format("cannot create: folder {} is not writable", parent.string()));
}

void make_steps_folder(const std::string& dir) {
  std::error_code ec;
  fs::create_directory(dir, ec);
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "--steps", "cannot create the folder");
}

OIIO::ImageBuf color_image(const Framebuffer& fb) {
  OIIO::ImageBuf image(OIIO::ImageSpec(fb.width, fb.height, 3, OIIO::TypeDesc::UINT8));
  auto* px = static_cast<std::uint8_t*>(image.localpixels());
  for (std::size_t i = 0; i < fb.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) px[3 * i + c] = to_8bit(fb.color[i][c]);
  return image;
}

bool Labeller::draw(OIIO::ImageBuf& dst, int x, int y, const std::string& text, int size) {
  if (failed_) return false;
  static const char* const kFonts[] = {"DejaVuSans",
                                       "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", ""};
  const float white[3] = {1.0f, 1.0f, 1.0f};
  for (std::size_t i = font_; i < std::size(kFonts); ++i) {
    if (IBA::render_text(dst, x, y, text, size, kFonts[i], white)) {
      font_ = i;
      return true;
    }
    (void)dst.geterror();  // clear the message, try the next font
  }
  failed_ = true;
  return false;
}

OIIO::ImageBuf thumbnail(const OIIO::ImageBuf& src, int tw, int th, OIIO::ROI from) {
  const OIIO::ImageBuf part = from.defined() ? IBA::cut(src, from) : src;
  OIIO::ImageBuf t(OIIO::ImageSpec(tw, th, 3, OIIO::TypeDesc::FLOAT));
  IBA::resize(t, part, "box");  // a thumbnail: the cheap filter is plenty
  return t;
}

bool in_animation(std::size_t frame, std::size_t frames) {
  const std::size_t every = (frames + kMaxAnimationFrames - 1) / kMaxAnimationFrames;
  return every == 0 || (frame - 1) % every == 0 || frame == frames;
}

void write_animation(const std::vector<OIIO::ImageBuf>& frames, const std::string& path) {
  if (frames.empty()) return;
  write_atomically(path, [&](const std::string& tmp) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp);
    if (!out || !out->supports("multiimage"))
      throw std::runtime_error("OpenImageIO cannot write an animated GIF here");
    std::vector<OIIO::ImageSpec> specs(frames.size(), frames.front().spec());
    for (OIIO::ImageSpec& spec : specs) {
      const int fps[2] = {kAnimationFps, 1};
      spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
      spec.attribute("gif:LoopCount", 0);  // loop for ever
    }
    if (!out->open(tmp, int(specs.size()), specs.data())) throw std::runtime_error(out->geterror());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i > 0 && !out->open(tmp, specs[i], OIIO::ImageOutput::AppendSubimage))
        throw std::runtime_error(out->geterror());
      if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].localpixels()))
        throw std::runtime_error(out->geterror());
    }
    if (!out->close()) throw std::runtime_error(out->geterror());
  });
}

}  // namespace rayster
