// raster.h: the rasterizer, stages 2-12 of pipeline.h over a whole frame:
//
//   bin_frame                        stages 2-7: assemble, clip, divide, viewport, bin
//   per 128x128 tile, in parallel:   stage 6 setup, 8 rasterize, 9 depth test (draw_bin),
//                                    stage 10 resolve, then stage 11 shade (common/) while the
//                                    tile is still in cache
//
// The seed's z-buffer loop "for each triangle A: for each pixel (i, j) in A" becomes "for each
// tile: for each triangle A in the tile's bin: for each pixel (i, j) of A in the tile"; the
// tiles are independent and each visits its triangles in submission order, so the image is
// the same for any number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "raster/bin.h"
#include "raster/options.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

// Stages 6, 8 and 9 for the entries of one bin, in order, into the tile's state.
void draw_bin(const Frame& frame, const FrameGeometry& g, std::span<const BinEntry> entries,
              const RasterOptions& options, TileState& state);

// A rasterizer that keeps its buffers (bins, tile scratch, visibility buffer, framebuffer)
// from one frame to the next, so that repeated frames of the same size allocate nothing.
class Rasterizer {
 public:
  explicit Rasterizer(RasterOptions options = {});
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Stages 2-10: the visibility buffer (one Hit per pixel).
  const HitBuffer& rasterize(const Frame& frame);
  // Stages 2-12: the shaded framebuffer with every AOV; hits() holds the visibility buffer
  // (with options().keep_hits).
  const Framebuffer& render(const Frame& frame);

  const RasterOptions& options() const { return options_; }
  // The visibility buffer of the last rasterize(), or of the last render() with keep_hits.
  const HitBuffer& hits() const { return hits_; }
  const Framebuffer& framebuffer() const { return fb_; }
  const FrameGeometry& geometry() const { return geometry_; }
  // Fragments generated per pixel (before the depth test), row by row; with
  // options.count_coverage only.
  const std::vector<std::uint16_t>& coverage() const { return coverage_; }

 private:
  void run(const Frame& frame, bool shade);

  RasterOptions options_;
  FrameGeometry geometry_;
  HitBuffer hits_;
  Framebuffer fb_;
  std::vector<std::uint16_t> coverage_;
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

// One-off conveniences.
HitBuffer rasterize(const Frame& frame, const RasterOptions& options = {});
Framebuffer render(const Frame& frame, const RasterOptions& options = {},
                   HitBuffer* hits = nullptr);

}  // namespace rayster::raster
