// framebuffer_tile.h: one tile's AOVs, assembled in cache and then written to the framebuffer
// in one go (and a tile's hits to the image's visibility buffer, the same way).
//
// Three of the AOVs are the visibility buffer itself: Z, objectID and primID are the hits'
// depth, object and prim (a background hit's are +infinity, -1 and -1, the AOVs' clear
// values). The fragment stage assembles the other two, colour and N, and store_tile streams
// those from the tile and these three straight from the hits.
//
// The fragment stage writes its pixels in the order it shades them (one object's fragments at
// a time), which is scattered across the tile's rows. Into the image-sized framebuffer that
// would mean a cache miss per row per AOV, each first reading a line that is about to be
// overwritten (a read-for-ownership). So the tile is assembled here, in the framebuffer's own
// layout row by row, and store_tile copies each row of each AOV with streaming stores, which
// write whole cache lines straight to memory without reading them first. The framebuffer is
// written once per frame and not read back during it, so keeping it out of the cache costs
// nothing. docs/performance.md has the measurements.
#pragma once

#include <cstdint>
#include <vector>

#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/tiles.h"

namespace rayster {

struct FramebufferTile {
  Tile tile{0, 0, 0, 0};
  // The shaded AOVs of the tile's pixels, row by row (tile.width() per row), as in
  // Framebuffer.
  std::vector<vec4> color;
  std::vector<vec3> normal;
  // Per row of the tile: 1 if every pixel of it sees the background. Such a row's colour and N
  // are not written to `color` and `normal`; store_tile stores the background's values there
  // (a tile of sky is then never assembled, only streamed out).
  std::vector<std::uint8_t> background_row;

  // Makes room for `t` (keeping the capacity: no allocation once the largest tile is seen),
  // with no row marked as background. The contents are left as they were: every pixel of a
  // row not marked must be written before store_tile.
  void reset(const Tile& t, vec4 background);
  std::size_t index(int x, int y) const {
    return std::size_t(y - tile.y0) * std::size_t(tile.width()) + std::size_t(x - tile.x0);
  }
  // Marks row y (image coordinates) as all background.
  void set_background_row(int y) { background_row[std::size_t(y - tile.y0)] = 1; }

  // A row of the background's colour and of N's empty value (0, 0, 0), the source of the
  // rows marked as background.
  std::vector<vec4> background_color;
  std::vector<vec3> background_normal;
};

// Copies every AOV of the tile that `fb` holds (all, or the colour only) to its place in `fb`:
// colour and N from `t` (the background's for the rows it marks), Z, objectID and primID from
// `hits`, the tile's hits (its own buffer or the image's).
void store_tile(const FramebufferTile& t, const HitBuffer& hits, Framebuffer& fb);
// Copies the hits of `from` (a tile's) to their place in `to` (the image's).
void store_hits(const HitBuffer& from, HitBuffer& to);

}  // namespace rayster
