// steps.h: `rayster raycast --steps DIR [--every N]`, the seed's ray casting loop watched: the
// image filling in tile by tile, in the order the render hands its tiles out (make_tiles:
// kRaycastTileSize squares, row by row), each tile traced by trace_tile, the render's own
// function (4x4 packets of rays), then shaded by the shared fragment stage.
//
//   DIR/color_0001.png   the image so far: traced pixels shaded, pixels no ray has reached
//                        yet a grey checkerboard (no_ray_grey); the last one is the render
//   DIR/steps.gif        the sequence animated, the step's tiles outlined (common/steps_io.h)
//
// Frame k shows the image after tiles 0 .. min(k N, T) - 1 (T: the image's tiles).
//
// The viewer (`rayster serve`) also steps pixel by pixel in the same order: tile by tile, in a
// tile its 4x4 packets row by row, in a packet its rays row by row (the lanes trace_packets
// fills). A packet's 16 rays are traced together by one rtcIntersect16, so a tile begun is
// traced whole into a scratch buffer by trace_tile, and its hits are handed out one pixel at a
// time: every hit shown is the render's own.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/tiles.h"
#include "raycast/embree_scene.h"

namespace rayster::raycast {

struct StepsOptions {
  std::string dir;  // created if missing (its parent must exist)
  int every = 1;    // tiles per frame, >= 1
};

// The grey of pixel (x, y) before its ray is cast: an 8x8 checkerboard, so that it cannot be
// taken for a dark background.
inline std::uint8_t no_ray_grey(int x, int y) {
  return ((x / 8 + y / 8) % 2) ? 72 : 48;
}

// The image's tiles in the render's order.
std::vector<Tile> step_tiles(const Frame& frame);

// The pixels of `tile` in the order its rays are cast: 4x4 packets row by row, in a packet
// row by row (trace_packets' lanes), lanes outside the tile skipped.
std::vector<ivec2> tile_pixel_order(const Tile& tile);

// Throws InputError (naming the option) for every < 1, too many frames, or a folder that
// cannot be created or written. Writes nothing.
void check_steps(const StepsOptions& options, std::size_t tiles);

// The ray caster one step at a time: what --steps writes and the viewer's step-through shows.
// It counts in pixels (in tile_pixel_order, tile after tile); a tile step is its pixels.
class TileStepper {
 public:
  explicit TileStepper(const EmbreeScene& scene);
  std::size_t tile_count() const { return tiles_.size(); }
  const std::vector<Tile>& tiles() const { return tiles_; }
  std::size_t pixel_count() const { return tile_start_.back(); }
  // Traces tiles [whole tiles traced, end) in order.
  void trace_until(std::size_t end);
  // Traces pixels [pixels_traced(), end) in order (a tile begun is finished only when its
  // last pixel's turn comes).
  void trace_pixels_until(std::size_t end);
  std::size_t pixels_traced() const { return done_; }
  // The last trace call's pixels: [first_pixel(), pixels_traced()).
  std::size_t first_pixel() const { return begin_; }
  // The k-th pixel of the whole order (k < pixel_count()), and the tile holding it.
  ivec2 pixel_at(std::size_t k) const;
  std::size_t tile_of(std::size_t k) const;
  // Rays cast so far: one per pixel handed out.
  std::size_t rays() const { return done_; }
  const HitBuffer& hits() const { return hits_; }
  // The shared fragment stage on the visibility buffer so far (after the last tile: the render).
  Framebuffer shade() const;
  // The colour so far: traced pixels shaded, the others no_ray_grey.
  OIIO::ImageBuf image() const;
  // The tiles the last trace call worked in, outlined (yellow) on `image`.
  void outline(OIIO::ImageBuf& image) const;

 private:
  const EmbreeScene& scene_;
  std::vector<Tile> tiles_;
  std::vector<std::size_t> tile_start_;  // pixels before each tile; back(): all of them
  HitBuffer hits_;
  HitBuffer scratch_;                    // the tile begun, traced whole
  std::size_t scratch_tile_ = SIZE_MAX;  // which tile scratch_ holds
  std::vector<ivec2> scratch_order_;     // its tile_pixel_order
  std::size_t begin_ = 0, done_ = 0;     // pixels
};

// Traces and writes every frame and the animation (call check_steps first); the frame count.
std::size_t write_steps(const EmbreeScene& scene, const StepsOptions& steps);

}  // namespace rayster::raycast
