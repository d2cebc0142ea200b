// Must equal raster/reference.cpp (tests/test_raster_reference.cpp); speed: docs/performance.md
//
// raster.cpp: the fast path's outer loop (raster.h): bins of tiles drawn in parallel.
#include "raster/raster.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>

#include "common/fragment_stage.h"
#include "common/framebuffer_tile.h"
#include "raster/rasterize.h"
#include "raster/setup.h"

namespace rayster::raster {

void draw_bin(const Frame& frame, const FrameGeometry& g, std::span<const BinEntry> entries,
              const RasterOptions& options, TileState& state) {
  const int width = frame.width(), height = frame.height();
  TriangleSetup s;
  // Each triangle A of this tile's bin, in drawing order (reference.cpp's loop, per bin).
  for (const BinEntry& entry : entries) {
    setup_triangle(g.triangle(frame, entry), options.fill_rule, frame.options.interp, width, height,
                   s);  // stage 6
    if (s.degenerate) continue;
    const auto id = std::int32_t(state.drawn.size());
    state.drawn.push_back(resolve_setup(s));
    rasterize_in_tile(s, id, state, options);  // stages 8, 9
  }
}

// Per-thread tile state: allocated once per worker thread, reused for every tile it draws.
struct Rasterizer::Scratch {
  tbb::enumerable_thread_specific<TileState> tiles;
};

Rasterizer::Rasterizer(RasterOptions options)
    : options_(options), scratch_(std::make_unique<Scratch>()) {
  if (options_.bin_size < 8 || options_.bin_size > kBinTileSize || options_.bin_size % 8 != 0)
    throw std::invalid_argument("RasterOptions::bin_size: a multiple of 8 up to 128");
}
Rasterizer::~Rasterizer() = default;

const HitBuffer& Rasterizer::rasterize(const Frame& frame) {
  run(frame, false);
  return hits_;
}

const Framebuffer& Rasterizer::render(const Frame& frame) {
  run(frame, true);
  return fb_;
}

void Rasterizer::run(const Frame& frame, bool shade) {
  const int width = frame.width(), height = frame.height();
  const bool keep_hits = !shade || options_.keep_hits;
  if (keep_hits && (hits_.width != width || hits_.height != height))
    hits_ = HitBuffer(width, height);
  const vec3 background = frame.scene->image.background;
  if (shade && (fb_.width != width || fb_.height != height || fb_.has_aovs() != options_.aovs))
    fb_ = Framebuffer(width, height, background, options_.aovs);
  if (options_.count_coverage) coverage_.assign(std::size_t(width) * height, 0);

  tbb::task_arena arena = render_arena(frame.options.threads);
  arena.execute([&] {
    bin_frame(frame, geometry_, options_.bin_size);  // stages 2-7
    order_bins(geometry_, options_.order);           // --order
    const Bins& bins = geometry_.bins;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, bins.tiles.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          TileState& state = scratch_->tiles.local();
          for (std::size_t t = range.begin(); t != range.end(); ++t) {
            const Tile& tile = bins.tiles[t];
            state.clear(tile, options_.count_coverage);                // Z-buffer <- FAR
            draw_bin(frame, geometry_, bins.bin(t), options_, state);  // stages 6, 8, 9
            // Stage 10 into the tile's own hits (in cache for stage 11), stored into the
            // image's below when they are kept.
            HitBuffer& hits = state.hits;
            hits.cover(tile.x0, tile.y0, tile.width(), tile.height());
            resolve_tile(state, frame.options.interp, hits);  // stage 10
            if (options_.count_coverage)
              for (int y = tile.y0; y < tile.y1; ++y)
                std::copy_n(state.coverage + (y - tile.y0) * TileState::kSide, tile.width(),
                            coverage_.begin() + std::ptrdiff_t(std::size_t(y) * width + tile.x0));
            if (keep_hits) store_hits(hits, hits_);
            if (!shade) continue;
            // Stage 11 (shared) writes every pixel of the tile, the background's clear values
            // included, so the framebuffer is reused from frame to frame without clearing.
            shade_tile(frame, hits, tile, fb_);
          }
        });
  });
}

HitBuffer rasterize(const Frame& frame, const RasterOptions& options) {
  Rasterizer r(options);
  r.rasterize(frame);
  return r.hits();
}

Framebuffer render(const Frame& frame, const RasterOptions& options, HitBuffer* hits) {
  RasterOptions o = options;
  o.keep_hits = hits != nullptr;
  Rasterizer r(o);
  Framebuffer fb = r.render(frame);
  if (hits) *hits = r.hits();
  return fb;
}

}  // namespace rayster::raster
