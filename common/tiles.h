// tiles.h: the outer loop both renderers share (as Embree's tutorials do): the image cut into
// small square tiles, rendered in parallel with TBB in a task arena of the requested size.
// Every pixel is computed by one task from the same inputs, so the result is bit-identical for
// any thread count.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <vector>

namespace rayster {

inline constexpr int kTileSize = 16;

struct Tile {
  int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1), image coordinates
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

std::vector<Tile> make_tiles(int width, int height, int tile_size = kTileSize);

// The task arena a render's parallel work runs in: `threads` workers (RenderOptions::threads;
// 0: one per core). The one place a render's thread count becomes TBB's; the command line caps
// it at the cores (app/options.h, apply_thread_limit).
inline tbb::task_arena render_arena(int threads) {
  return tbb::task_arena(threads > 0 ? threads : tbb::task_arena::automatic);
}

// Runs f(tile) for every tile with `threads` workers (0: one per core).
template <class F>
void parallel_for_tiles(const std::vector<Tile>& tiles, int threads, F&& f) {
  tbb::task_arena arena = render_arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles.size()),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) f(tiles[i]);
                      });
  });
}

// Runs f(i) for i in [0, n) with `threads` workers (0: one per core).
template <class F>
void parallel_for_index(std::size_t n, int threads, F&& f) {
  tbb::task_arena arena = render_arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                      });
  });
}

}  // namespace rayster
