// bin.cpp: stage 7 (bin.h), the fast path's alone: raster/reference.cpp draws every triangle
// over the whole image, in the drawing order of drawing_order below, which both share.
#include "raster/bin.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>

#include "raster/assemble.h"
#include "raster/viewport.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

namespace {

constexpr std::size_t kChunk = 16384;  // triangles per binning task
constexpr std::size_t kVertexChunk = 8192;

using TileRect = FrameGeometry::TileRect;
constexpr TileRect kNotBinned{1, 0, 0, 0};
constexpr TileRect kClipped{0xFFFF, 0xFFFF, 0, 0};  // see chunk_pieces

TileRect tile_rect(const PixelBounds& b, int side) {
  if (b.empty()) return kNotBinned;
  return {std::uint16_t(b.x0 / side), std::uint16_t(b.y0 / side), std::uint16_t(b.x1 / side),
          std::uint16_t(b.y1 / side)};
}

bool binned(const TileRect& r) {
  return r.x0 <= r.x1 && r.y0 <= r.y1;
}

// Bounds of a triangle worth binning: not degenerate and covering some pixel centre's box.
TileRect rect_of(const std::array<WindowVertex, 3>& v, int width, int height, int side) {
  const double area2 = signed_area2(v);
  if (!(area2 != 0.0 && std::isfinite(area2))) return kNotBinned;
  return tile_rect(pixel_bounds(v, width, height), side);
}

WindowTriangle mesh_window_triangle(const FrameGeometry& g, const Frame& frame, TriangleRef ref) {
  const uvec3& index = frame.objects[std::size_t(ref.object)].indices(std::size_t(ref.prim));
  const std::vector<vec4>& window = g.window[std::size_t(ref.object)];
  WindowTriangle t;
  t.ref = ref;
  for (int k = 0; k < 3; ++k) {
    const vec4& w = window[index[k]];
    t.v[k].p_window = vec3(w);
    t.v[k].inv_w = w.w;
    t.v[k].weights = vec3(0.0f);
    t.v[k].weights[k] = 1.0f;
  }
  return t;
}

// Visits the submitted triangles of chunk `c` in order: f(ref, submission index).
template <class F>
void for_each_in_chunk(const Frame& frame, const FrameGeometry& g, std::size_t c, F&& f) {
  const std::size_t begin = c * kChunk, end = std::min(g.triangle_count, begin + kChunk);
  // The object holding `begin`: the last one whose first triangle is <= begin.
  std::size_t o =
      std::size_t(std::upper_bound(g.first_triangle.begin(), g.first_triangle.end(), begin) -
                  g.first_triangle.begin()) -
      1;
  for (std::size_t s = begin; s < end; ++o) {
    const std::size_t n = frame.objects[o].triangle_count();
    const std::size_t last = std::min(end, g.first_triangle[o] + n);
    for (; s < last; ++s) f(TriangleRef{std::int32_t(o), std::int32_t(s - g.first_triangle[o])}, s);
  }
}

}  // namespace

double signed_area2(const std::array<WindowVertex, 3>& v) {
  const double x0 = v[0].p_window.x, y0 = v[0].p_window.y;
  return (double(v[1].p_window.x) - x0) * (double(v[2].p_window.y) - y0) -
         (double(v[2].p_window.x) - x0) * (double(v[1].p_window.y) - y0);
}

Tile tile_of(int x, int y, int width, int height) {
  const int x0 = x / kBinTileSize * kBinTileSize, y0 = y / kBinTileSize * kBinTileSize;
  return {x0, y0, std::min(x0 + kBinTileSize, width), std::min(y0 + kBinTileSize, height)};
}

ClippedPolygon clip_to_window(const Frame& frame, const GuardBand& band, TriangleRef ref,
                              std::array<WindowTriangle, kMaxPolygonVertices - 2>& pieces) {
  const ClippedPolygon poly = clip_triangle(assemble(frame, ref), band);  // stages 2, 3
  std::array<WindowVertex, kMaxPolygonVertices> window;
  for (int i = 0; i < poly.count; ++i)
    window[i] = viewport(frame.camera, perspective_divide(poly.v[i]));  // stages 4, 5
  for (int i = 0; i < poly.triangle_count(); ++i) {
    const std::array<int, 3> f = poly.fan(i);
    pieces[i] = {ref, {window[f[0]], window[f[1]], window[f[2]]}};
  }
  return poly;
}

WindowTriangle FrameGeometry::triangle(const Frame& frame, BinEntry e) const {
  if (e.object & kPieceFlag) return pieces[e.prim];
  return mesh_window_triangle(*this, frame, {std::int32_t(e.object), std::int32_t(e.prim)});
}

std::size_t FrameGeometry::sequence(BinEntry e) const {
  if (e.object & kPieceFlag) {
    const TriangleRef& r = pieces[e.prim].ref;
    return first_triangle[std::size_t(r.object)] + std::size_t(r.prim);
  }
  return first_triangle[e.object] + e.prim;
}

std::string to_string(const Order& order) {
  switch (order.kind) {
    case DrawOrder::Submission:
      return "submission";
    case DrawOrder::Reverse:
      return "reverse";
    case DrawOrder::Shuffle:
      return "shuffle:" + std::to_string(order.seed);
  }
  return "?";
}

// lecture 05: the drawing order, one permutation of the submission order
std::vector<std::uint32_t> drawing_order(std::size_t triangles, const Order& order) {
  std::vector<std::uint32_t> drawn(triangles);  // drawn[k]: the submission index drawn k-th
  std::iota(drawn.begin(), drawn.end(), 0u);
  if (order.kind == DrawOrder::Reverse) std::reverse(drawn.begin(), drawn.end());
  if (order.kind == DrawOrder::Shuffle) {
    std::mt19937_64 random(order.seed);
    std::shuffle(drawn.begin(), drawn.end(), random);
  }
  return drawn;
}

void order_bins(FrameGeometry& g, const Order& order) {
  g.position.clear();
  if (order.kind == DrawOrder::Submission) return;
  const std::size_t n = g.triangle_count;
  const std::vector<std::uint32_t> drawn = drawing_order(n, order);
  g.position.resize(n);
  for (std::size_t k = 0; k < n; ++k) g.position[drawn[k]] = std::uint32_t(k);
  Bins& bins = g.bins;
  tbb::parallel_for(std::size_t(0), bins.tiles.size(), [&](std::size_t t) {
    std::stable_sort(
        bins.entries.begin() + bins.begin[t], bins.entries.begin() + bins.begin[t + 1],
        [&](BinEntry a, BinEntry b) { return g.draw_position(a) < g.draw_position(b); });
  });
}

void bin_frame(const Frame& frame, FrameGeometry& g, int side) {
  const int width = frame.width(), height = frame.height();
  const std::size_t objects = frame.objects.size();
  g.band = guard_band(frame.camera);
  g.position.clear();  // submission order until order_bins

  // Stages 4-5 (and the outcode for stage 3) once per mesh vertex.
  g.window.resize(objects);
  g.codes.resize(objects);
  g.first_triangle.resize(objects);
  g.triangle_count = 0;
  for (std::size_t o = 0; o < objects; ++o) {
    const ShadedObject& object = frame.objects[o];
    const std::size_t n = object.vertex_count();
    g.first_triangle[o] = g.triangle_count;
    g.triangle_count += object.triangle_count();
    g.window[o].resize(n);
    g.codes[o].resize(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kVertexChunk),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) {
                          const glm::dvec4 p(object.p_clip[i]);
                          const std::uint16_t code = outcode(p, g.band);
                          g.codes[o][i] = code;
                          g.window[o][i] = (code & kClipPlanes)
                                               ? vec4(0.0f)
                                               : window_and_inv_w(frame.camera, object.p_clip[i]);
                        }
                      });
  }

  // The tiles.
  Bins& bins = g.bins;
  bins.tiles_x = (width + side - 1) / side;
  bins.tiles_y = (height + side - 1) / side;
  bins.tiles = make_tiles(width, height, side);
  const std::size_t tiles = bins.tiles.size();
  const std::size_t chunks = (g.triangle_count + kChunk - 1) / kChunk;
  g.rects.resize(g.triangle_count);
  g.chunk_pieces.resize(chunks);
  g.chunk_piece_rects.resize(chunks);
  g.counts.assign(chunks * tiles, 0);

  // Pass 1, per chunk of triangles in parallel: stage 2 (index fetch, culling), trivial
  // rejection, clipping where needed, bounding boxes, and the count of entries per tile.
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::uint32_t* count = g.counts.data() + c * tiles;
    std::vector<WindowTriangle>& pieces = g.chunk_pieces[c];
    std::vector<TileRect>& piece_rects = g.chunk_piece_rects[c];
    pieces.clear();
    piece_rects.clear();
    auto add = [&](const TileRect& r) {
      for (int ty = r.y0; ty <= r.y1; ++ty)
        for (int tx = r.x0; tx <= r.x1; ++tx) ++count[std::size_t(ty) * bins.tiles_x + tx];
    };
    for_each_in_chunk(frame, g, c, [&](TriangleRef ref, std::size_t s) {
      TileRect& rect = g.rects[s];
      rect = kNotBinned;
      if (is_culled(frame, ref)) return;
      const uvec3& index = frame.objects[std::size_t(ref.object)].indices(std::size_t(ref.prim));
      const std::vector<std::uint16_t>& codes = g.codes[std::size_t(ref.object)];
      const std::uint16_t c0 = codes[index[0]], c1 = codes[index[1]], c2 = codes[index[2]];
      if (c0 & c1 & c2) return;               // all three outside one plane: trivially rejected
      if (!((c0 | c1 | c2) & kClipPlanes)) {  // trivially accepted: no clipping
        rect = rect_of(mesh_window_triangle(g, frame, ref).v, width, height, side);
        if (binned(rect)) add(rect);
        return;
      }
      std::array<WindowTriangle, kMaxPolygonVertices - 2> fan;
      const ClippedPolygon poly = clip_to_window(frame, g.band, ref, fan);
      rect = kClipped;
      for (int i = 0; i < poly.triangle_count(); ++i) {
        const TileRect r = rect_of(fan[i].v, width, height, side);
        if (!binned(r)) continue;
        pieces.push_back(fan[i]);
        piece_rects.push_back(r);
        add(r);
      }
    });
  });

  // Pass 2: each tile's bin is the chunks' entries one after the other; counts become offsets.
  g.chunk_piece_base.resize(chunks);
  std::size_t piece_total = 0;
  for (std::size_t c = 0; c < chunks; ++c) {
    g.chunk_piece_base[c] = piece_total;
    piece_total += g.chunk_pieces[c].size();
  }
  g.pieces.resize(piece_total);
  for (std::size_t c = 0; c < chunks; ++c)
    std::copy(g.chunk_pieces[c].begin(), g.chunk_pieces[c].end(),
              g.pieces.begin() + std::ptrdiff_t(g.chunk_piece_base[c]));
  bins.begin.resize(tiles + 1);
  std::uint32_t offset = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    bins.begin[t] = offset;
    for (std::size_t c = 0; c < chunks; ++c) {
      const std::uint32_t n = g.counts[c * tiles + t];
      g.counts[c * tiles + t] = offset;
      offset += n;
    }
  }
  bins.begin[tiles] = offset;
  bins.entries.resize(offset);

  // Pass 3, per chunk in parallel: write the entries, each chunk into its own slots.
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::uint32_t* cursor = g.counts.data() + c * tiles;
    const std::vector<TileRect>& piece_rects = g.chunk_piece_rects[c];
    std::size_t piece = 0;
    auto put = [&](const TileRect& r, BinEntry e) {
      for (int ty = r.y0; ty <= r.y1; ++ty)
        for (int tx = r.x0; tx <= r.x1; ++tx)
          bins.entries[cursor[std::size_t(ty) * bins.tiles_x + tx]++] = e;
    };
    for_each_in_chunk(frame, g, c, [&](TriangleRef ref, std::size_t s) {
      const TileRect& rect = g.rects[s];
      if (rect.x0 == kClipped.x0) {
        // This triangle's pieces are the next ones of the chunk with this ref.
        for (; piece < piece_rects.size(); ++piece) {
          const WindowTriangle& p = g.chunk_pieces[c][piece];
          if (p.ref.object != ref.object || p.ref.prim != ref.prim) break;
          put(piece_rects[piece], {kPieceFlag, std::uint32_t(g.chunk_piece_base[c] + piece)});
        }
      } else if (binned(rect)) {
        put(rect, {std::uint32_t(ref.object), std::uint32_t(ref.prim)});
      }
    });
  });
}

}  // namespace rayster::raster
