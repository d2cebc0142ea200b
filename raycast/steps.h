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

// Throws InputError (naming the option) for every < 1, too many frames, or a folder that
// cannot be created or written. Writes nothing.
void check_steps(const StepsOptions& options, std::size_t tiles);

// The ray caster one step at a time: what --steps writes and the viewer's step-through shows.
class TileStepper {
 public:
  explicit TileStepper(const EmbreeScene& scene);
  std::size_t tile_count() const { return tiles_.size(); }
  const std::vector<Tile>& tiles() const { return tiles_; }
  // Traces tiles [traced(), end) in order.
  void trace_until(std::size_t end);
  std::size_t traced() const { return end_; }
  // Rays cast so far (one per pixel of the traced tiles).
  std::size_t rays() const { return rays_; }
  const HitBuffer& hits() const { return hits_; }
  // The shared fragment stage on the visibility buffer so far (after the last tile: the render).
  Framebuffer shade() const;
  // The colour so far: traced pixels shaded, the others no_ray_grey.
  OIIO::ImageBuf image() const;
  // The last trace_until's tiles outlined (yellow) on `image`.
  void outline(OIIO::ImageBuf& image) const;

 private:
  const EmbreeScene& scene_;
  std::vector<Tile> tiles_;
  HitBuffer hits_;
  std::size_t begin_ = 0, end_ = 0, rays_ = 0;
};

// Traces and writes every frame and the animation (call check_steps first); the frame count.
std::size_t write_steps(const EmbreeScene& scene, const StepsOptions& steps);

}  // namespace rayster::raycast
