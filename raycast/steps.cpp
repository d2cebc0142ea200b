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
#include "raycast/packets.h"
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

std::vector<ivec2> tile_pixel_order(const Tile& tile) {
  std::vector<ivec2> order;
  order.reserve(std::size_t(tile.width()) * std::size_t(tile.height()));
  for (int y0 = tile.y0; y0 < tile.y1; y0 += kPacketSide)
    for (int x0 = tile.x0; x0 < tile.x1; x0 += kPacketSide)
      for (int i = 0; i < kPacketSize; ++i) {
        const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
        if (x < tile.x1 && y < tile.y1) order.push_back({x, y});
      }
  return order;
}

TileStepper::TileStepper(const EmbreeScene& scene)
    : scene_(scene),
      tiles_(step_tiles(scene.frame())),
      hits_(scene.frame().width(), scene.frame().height()) {
  tile_start_.reserve(tiles_.size() + 1);
  std::size_t n = 0;
  for (const Tile& tile : tiles_) {
    tile_start_.push_back(n);
    n += std::size_t(tile.width()) * std::size_t(tile.height());
  }
  tile_start_.push_back(n);
}

std::size_t TileStepper::tile_of(std::size_t pixel) const {
  // The last tile starting at or before `pixel`.
  return std::size_t(std::upper_bound(tile_start_.begin(), tile_start_.end() - 1, pixel) -
                     tile_start_.begin()) -
         1;
}

ivec2 TileStepper::pixel_at(std::size_t k) const {
  const std::size_t t = tile_of(k);
  if (t == scratch_tile_) return scratch_order_[k - tile_start_[t]];
  return tile_pixel_order(tiles_[t])[k - tile_start_[t]];
}

// lecture 01: for each pixel centre, tile by tile
void TileStepper::trace_until(std::size_t end) {
  trace_pixels_until(tile_start_[std::min(end, tiles_.size())]);
}

void TileStepper::trace_pixels_until(std::size_t end) {
  end = std::clamp(end, done_, pixel_count());
  begin_ = done_;
  while (done_ < end) {
    const std::size_t t = tile_of(done_);
    const Tile& tile = tiles_[t];
    const std::size_t start = tile_start_[t], stop = tile_start_[t + 1];
    if (done_ == start && end >= stop) {  // the whole tile, as the render traces it
      trace_tile(scene_, tile, hits_);
      done_ = stop;
      continue;
    }
    if (scratch_tile_ != t) {  // a tile begun: traced whole, its hits handed out in order
      scratch_.cover(tile.x0, tile.y0, tile.width(), tile.height());
      trace_tile(scene_, tile, scratch_);
      scratch_order_ = tile_pixel_order(tile);
      scratch_tile_ = t;
    }
    const std::size_t last = std::min(end, stop);
    for (std::size_t k = done_; k < last; ++k) {
      const ivec2 p = scratch_order_[k - start];
      hits_.set(p.x, p.y, scratch_.at(p.x, p.y));
    }
    done_ = last;
  }
}

Framebuffer TileStepper::shade() const {
  return shade_image(scene_.frame(), hits_);
}

OIIO::ImageBuf TileStepper::image() const {
  OIIO::ImageBuf image = color_image(shade());
  auto* px = static_cast<std::uint8_t*>(image.localpixels());
  const int w = scene_.frame().width();
  const auto grey = [&](ivec2 p) {
    for (int c = 0; c < 3; ++c) px[3 * (std::size_t(p.y) * w + p.x) + c] = no_ray_grey(p.x, p.y);
  };
  std::size_t t = done_ < pixel_count() ? tile_of(done_) : tiles_.size();
  if (t < tiles_.size() && done_ > tile_start_[t]) {  // the tile begun: its pixels not yet cast
    const std::vector<ivec2> order = tile_pixel_order(tiles_[t]);
    for (std::size_t k = done_ - tile_start_[t]; k < order.size(); ++k) grey(order[k]);
    ++t;
  }
  for (; t < tiles_.size(); ++t) {  // no ray yet
    const Tile& tile = tiles_[t];
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) grey({x, y});
  }
  return image;
}

void TileStepper::outline(OIIO::ImageBuf& image) const {
  if (done_ == begin_) return;
  const float yellow[3] = {1.0f, 0.85f, 0.1f};
  for (std::size_t t = tile_of(begin_); t <= tile_of(done_ - 1); ++t) {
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
