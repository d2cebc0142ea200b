// bin.h: stage 7, binning, with stages 2-5 run over the whole frame in front of it.
//
// The image is cut into 128x128 tiles; every triangle is appended to the bin of each tile its
// bounding box touches, in submission order (object by object, primID by primID). Each tile is
// then drawn by one task (raster.h), which visits its bin in that order: the z-buffer sees the
// triangles in the same order whatever the thread count, so the result is identical for any
// number of threads, including ties and --no-depth-test's "last writer wins".
//
// How stages 2-5 run here. The perspective divide and the viewport (stages 4-5) run once per
// mesh vertex, with the vertex's outcode (clip.h). A triangle whose three vertices are inside
// the near, far and guard-band planes (nearly all of them) then needs no clipping, and its
// window vertices are those; primitive assembly (stage 2) is just the index fetch. Any other
// triangle goes through assemble -> clip_triangle -> divide -> viewport, and each piece of its
// clipped polygon is binned as its own triangle with the original primID.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "common/frame.h"
#include "common/tiles.h"
#include "raster/clip.h"
#include "raster/options.h"
#include "raster/setup.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

// A bin entry: a mesh triangle (object, prim), or with kPieceFlag set in `object`, piece
// number `prim` of FrameGeometry::pieces.
struct BinEntry {
  std::uint32_t object;
  std::uint32_t prim;
};
inline constexpr std::uint32_t kPieceFlag = 0x80000000u;

struct Bins {
  int tiles_x = 0, tiles_y = 0;
  std::vector<Tile> tiles;           // row by row, bin-size square (smaller at the edges)
  std::vector<std::uint32_t> begin;  // tiles.size() + 1 offsets into entries
  std::vector<BinEntry> entries;     // bin by bin, each in submission order
  std::span<const BinEntry> bin(std::size_t tile) const {
    return {entries.data() + begin[tile], entries.data() + begin[tile + 1]};
  }
};

// Everything stages 2-7 produce for one frame. Kept between frames so that its buffers are
// reused (no allocation, no page faults, after the first frame of a given size).
struct FrameGeometry {
  GuardBand band;
  std::vector<std::vector<vec4>> window;          // per object, per vertex: window x, y, z, 1/w
  std::vector<std::vector<std::uint16_t>> codes;  // per object, per vertex: outcode
  std::vector<WindowTriangle> pieces;             // pieces of clipped triangles
  std::vector<std::size_t> first_triangle;        // per object: submission index of prim 0
  std::size_t triangle_count = 0;                 // triangles submitted (all objects)
  Bins bins;

  // The window triangle a bin entry stands for (stage 5's output, ready for setup).
  WindowTriangle triangle(const Frame& frame, BinEntry entry) const;
  // Its submission index: first_triangle[object] + prim.
  std::size_t sequence(BinEntry entry) const;
  // Its place in the drawing order (order_bins): the submission index unless reordered.
  std::vector<std::uint32_t> position;  // per submitted triangle; empty: submission order
  std::size_t draw_position(BinEntry entry) const {
    const std::size_t s = sequence(entry);
    return position.empty() ? s : position[s];
  }

  // Scratch for the binning passes.
  struct TileRect {
    std::uint16_t x0, y0, x1, y1;  // inclusive tile range; x0 > x1: not binned
  };
  std::vector<TileRect> rects;  // per submitted triangle
  std::vector<std::vector<WindowTriangle>> chunk_pieces;
  std::vector<std::vector<TileRect>> chunk_piece_rects;
  std::vector<std::uint32_t> counts;  // per chunk, per tile
  std::vector<std::size_t> chunk_piece_base;
};

// Stages 2-5 for one triangle that needs clipping (or for --explain, any triangle): assemble,
// clip, then divide and viewport each vertex of the polygon's fan. Returns the polygon; its
// fan's pieces (polygon.triangle_count() of them) are written to `pieces`.
ClippedPolygon clip_to_window(const Frame& frame, const GuardBand& band, TriangleRef ref,
                              std::array<WindowTriangle, kMaxPolygonVertices - 2>& pieces);

// Twice the signed area of a window triangle (as setup computes it).
double signed_area2(const std::array<WindowVertex, 3>& v);

// Stages 2-7 for the whole frame (TBB, in the caller's arena), into `g`, with tiles of
// side x side pixels (at most kBinTileSize; RasterOptions::bin_size).
void bin_frame(const Frame& frame, FrameGeometry& g, int side = kBinTileSize);

// --order: the submission indices (object by object, primID by primID, counted over the whole
// frame) of `triangles` triangles in the order they are drawn. Both paths draw in this order.
std::vector<std::uint32_t> drawing_order(std::size_t triangles, const Order& order);

// --order: puts every bin in the drawing order `order` asks for (a permutation of the
// submission order, the same in every bin; a clipped triangle's pieces stay together).
// Submission order leaves the bins as bin_frame made them. The one place the order changes.
void order_bins(FrameGeometry& g, const Order& order);

// The bin tile containing pixel (x, y) of a width x height image.
Tile tile_of(int x, int y, int width, int height);

}  // namespace rayster::raster
