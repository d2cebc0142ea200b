#include "raycast/steps.h"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <utility>

#include "common/fragment_stage.h"
#include "common/image_io.h"
#include "common/steps_io.h"
#include "raycast/raycaster.h"

namespace rayster::raycast {

namespace fs = std::filesystem;
namespace IBA = OIIO::ImageBufAlgo;

std::vector<Tile> step_tiles(const Frame& frame) {
  return make_tiles(frame.width(), frame.height(), kRaycastTileSize);
}

void check_steps(const StepsOptions& o, std::size_t tiles) {
  check_steps_folder(o.dir, tiles, o.every, "tiles");
}

TileStepper::TileStepper(const EmbreeScene& scene)
    : scene_(scene),
      tiles_(step_tiles(scene.frame())),
      hits_(scene.frame().width(), scene.frame().height()) {}

// lecture 01: for each pixel centre, tile by tile
void TileStepper::trace_until(std::size_t end) {
  end = std::clamp(end, end_, tiles_.size());
  begin_ = end_;
  for (std::size_t t = begin_; t < end; ++t) {
    trace_tile(scene_, tiles_[t], hits_);
    rays_ += std::size_t(tiles_[t].width()) * std::size_t(tiles_[t].height());
  }
  end_ = end;
}

Framebuffer TileStepper::shade() const {
  return shade_image(scene_.frame(), hits_);
}

OIIO::ImageBuf TileStepper::image() const {
  OIIO::ImageBuf image = color_image(shade());
  auto* px = static_cast<std::uint8_t*>(image.localpixels());
  const int w = scene_.frame().width();
  for (std::size_t t = end_; t < tiles_.size(); ++t) {  // no ray yet
    const Tile& tile = tiles_[t];
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x)
        for (int c = 0; c < 3; ++c) px[3 * (std::size_t(y) * w + x) + c] = no_ray_grey(x, y);
  }
  return image;
}

void TileStepper::outline(OIIO::ImageBuf& image) const {
  const float yellow[3] = {1.0f, 0.85f, 0.1f};
  for (std::size_t t = begin_; t < end_; ++t) {
    const Tile& tile = tiles_[t];
    IBA::render_box(image, tile.x0, tile.y0, tile.x1 - 1, tile.y1 - 1, yellow);
  }
}

std::size_t write_steps(const EmbreeScene& scene, const StepsOptions& steps) {
  make_steps_folder(steps.dir);
  TileStepper stepper(scene);
  const std::size_t tiles = stepper.tile_count();
  const std::size_t frames = step_frame_count(tiles, steps.every);
  std::vector<OIIO::ImageBuf> animation;
  for (std::size_t f = 1; f <= frames; ++f) {
    stepper.trace_until(std::min(tiles, f * std::size_t(steps.every)));
    const OIIO::ImageBuf color = stepper.image();
    write_image(color, (fs::path(steps.dir) / fmt::format("color_{:04d}.png", f)).string());
    if (in_animation(f, frames)) {
      OIIO::ImageBuf outlined = color.copy(OIIO::TypeDesc::UINT8);
      stepper.outline(outlined);
      animation.push_back(std::move(outlined));
    }
  }
  write_animation(animation, (fs::path(steps.dir) / "steps.gif").string());
  return frames;
}

}  // namespace rayster::raycast
