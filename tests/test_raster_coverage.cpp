// Tier 1, fragment-exact: which pixels a triangle covers, worked out by hand (dyadic
// coordinates, so every expected value is exact), through the rasterizer's own stages
// (setup_triangle, then rasterize_in_tile on every 128x128 tile of the box, counting fragments).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "common/tiles.h"
#include "raster/bin.h"
#include "raster/rasterize.h"
#include "raster/setup.h"
#include "raster/zbuffer.h"

using namespace rayster;
using namespace rayster::raster;

namespace {

using Pixel = std::pair<int, int>;      // (x, y), image coordinates
using Coverage = std::map<Pixel, int>;  // fragments per pixel

WindowTriangle window_triangle(vec2 a, vec2 b, vec2 c, int prim = 0) {
  WindowTriangle t;
  t.ref = {0, prim};
  const vec2 p[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    t.v[k].p_window = vec3(p[k], 0.5f);
    t.v[k].inv_w = 1.0f;
    t.v[k].weights = vec3(0.0f);
    t.v[k].weights[k] = 1.0f;
  }
  return t;
}

// Adds the fragments of each triangle (no depth test) to `coverage`.
void rasterize(const std::vector<WindowTriangle>& triangles, int width, int height,
               Coverage& coverage, FillRule rule = FillRule::TopLeft) {
  RasterOptions options;
  options.depth_test = false;
  options.count_coverage = true;
  options.fill_rule = rule;
  auto state = std::make_unique<TileState>();
  for (const Tile& tile : make_tiles(width, height, kBinTileSize)) {
    state->clear(tile);
    for (const WindowTriangle& t : triangles) {
      const TriangleSetup s = setup_triangle(t, rule, Interpolation::Perspective, width, height);
      state->drawn.push_back(resolve_setup(s));
      rasterize_in_tile(s, std::int32_t(state->drawn.size() - 1), *state, options);
    }
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x)
        if (const int n = state->coverage[state->local_index(x, y)]) coverage[{x, y}] += n;
  }
}

std::set<Pixel> covered(const WindowTriangle& t, int width = 16, int height = 16,
                        FillRule rule = FillRule::TopLeft) {
  Coverage c;
  rasterize({t}, width, height, c, rule);
  std::set<Pixel> pixels;
  for (const auto& [p, n] : c) {
    REQUIRE(n == 1);
    pixels.insert(p);
  }
  return pixels;
}

}  // namespace

TEST_CASE("a small triangle covers exactly the pixels whose centres it contains", "[raster]") {
  // Legs on x = 0.75 and y = 0.75, hypotenuse x + y = 5 through the centres with i + j = 4.
  // Centres (i + 0.5, j + 0.5): i >= 1, j >= 1, i + j <= 3 strictly inside; the hypotenuse
  // faces up-left (its interior lies towards smaller x and y), so it is neither a left nor a
  // top edge and the centres on it are outside.
  const auto pixels = covered(window_triangle({0.75f, 0.75f}, {4.25f, 0.75f}, {0.75f, 4.25f}));
  CHECK(pixels == std::set<Pixel>{{1, 1}, {2, 1}, {1, 2}});
}

TEST_CASE("a small triangle covers the same pixels anywhere in its tile and across tile borders",
          "[raster]") {
  // The triangle above, moved by whole pixels: inside a tile (also across a multiple of 8
  // columns, which a narrow triangle's block of 8 need not start at), against the tile's right
  // edge (where the block starts left of the triangle), straddling the border between two tiles
  // (each drawing its clipped part), and at the image's last columns.
  const vec2 a{0.75f, 0.75f}, b{4.25f, 0.75f}, c{0.75f, 4.25f};
  const int side = kBinTileSize, width = 2 * side, height = side + 8;
  const int columns[] = {0,        5,        6,        side - 9, side - 6,
                         side - 4, side - 3, side - 2, side - 1, width - 4};
  for (const int dx : columns) {
    for (const int dy : {0, side - 3}) {
      INFO("moved by " << dx << ", " << dy);
      const vec2 d{float(dx), float(dy)};
      const auto pixels = covered(window_triangle(a + d, b + d, c + d), width, height);
      CHECK(pixels == std::set<Pixel>{{1 + dx, 1 + dy}, {2 + dx, 1 + dy}, {1 + dx, 2 + dy}});
    }
  }
}

TEST_CASE("the same triangle wound the other way covers the same pixels", "[raster]") {
  const auto pixels = covered(window_triangle({0.75f, 0.75f}, {0.75f, 4.25f}, {4.25f, 0.75f}));
  CHECK(pixels == std::set<Pixel>{{1, 1}, {2, 1}, {1, 2}});
}

TEST_CASE("a centre on a left edge is inside, on a right edge outside", "[raster]") {
  // The mirror triangle: its hypotenuse x + y = 5 has the interior to the lower right, so the
  // edge function grows with x: a left edge, which owns the centres (1,3), (2,2), (3,1) on it.
  const auto pixels = covered(window_triangle({4.25f, 4.25f}, {0.75f, 4.25f}, {4.25f, 0.75f}));
  CHECK(pixels == std::set<Pixel>{{3, 1}, {2, 2}, {3, 2}, {1, 3}, {2, 3}, {3, 3}});
}

TEST_CASE("top-left rule: a square with corners on pixel centres owns its top and left sides",
          "[raster]") {
  // Square [1.5, 4.5]^2 as two triangles split along the diagonal x = y, which runs through
  // the centres (1,1), (2,2), (3,3) (and (4,4), a corner of the square).
  //   upper triangle A: (1.5,1.5) (4.5,1.5) (4.5,4.5), interior y < x: the diagonal is a
  //     left edge of A (the interior is to its right), the top side y = 1.5 is a top edge,
  //     the right side x = 4.5 is neither;
  //   lower triangle B: (1.5,1.5) (4.5,4.5) (1.5,4.5): the left side x = 1.5 is a left
  //     edge, the diagonal and the bottom side are neither.
  const auto a = covered(window_triangle({1.5f, 1.5f}, {4.5f, 1.5f}, {4.5f, 4.5f}));
  const auto b = covered(window_triangle({1.5f, 1.5f}, {4.5f, 4.5f}, {1.5f, 4.5f}));
  CHECK(a == std::set<Pixel>{{1, 1}, {2, 1}, {3, 1}, {2, 2}, {3, 2}, {3, 3}});
  CHECK(b == std::set<Pixel>{{1, 2}, {1, 3}, {2, 3}});
}

TEST_CASE("an axis-aligned edge on a row of centres belongs to the triangle below it", "[raster]") {
  // Two triangles sharing the horizontal edge y = 2.5 between x = 0.25 and x = 8.75.
  const auto above = covered(window_triangle({0.25f, 2.5f}, {4.5f, 0.25f}, {8.75f, 2.5f}));
  const auto below = covered(window_triangle({0.25f, 2.5f}, {8.75f, 2.5f}, {4.5f, 4.75f}));
  for (int x = 0; x <= 7; ++x) {
    CHECK(below.count({x, 2}) == 1);  // top edge of the lower triangle: owned
    CHECK(above.count({x, 2}) == 0);  // bottom edge of the upper one: not owned
  }
  CHECK(below.count({8, 2}) == 1);
}

TEST_CASE("the inclusive rule gives a shared edge to both triangles (why a rule is needed)",
          "[raster]") {
  const auto a = covered(window_triangle({1.5f, 1.5f}, {4.5f, 1.5f}, {4.5f, 4.5f}), 16, 16,
                         FillRule::Inclusive);
  const auto b = covered(window_triangle({1.5f, 1.5f}, {4.5f, 4.5f}, {1.5f, 4.5f}), 16, 16,
                         FillRule::Inclusive);
  for (int i = 1; i <= 4; ++i) {
    CHECK(a.count({i, i}) == 1);
    CHECK(b.count({i, i}) == 1);
  }
}

TEST_CASE("two triangles sharing a slanted edge cover each pixel along it exactly once",
          "[raster]") {
  // A quad split along a diagonal with a slope that is not a simple ratio, over several tiles.
  const vec2 p0{3.1f, 2.7f}, p1{150.3f, 9.2f}, p2{141.8f, 97.4f}, p3{7.9f, 88.6f};
  Coverage c;
  rasterize({window_triangle(p0, p1, p2), window_triangle(p0, p2, p3)}, 160, 100, c);
  // Independently: a centre strictly inside the convex quad (no centre lies on its outline:
  // checked below) must be covered exactly once, every other centre never.
  auto cross = [](vec2 a, vec2 b, double x, double y) {
    return (double(b.x) - a.x) * (y - a.y) - (double(b.y) - a.y) * (x - a.x);
  };
  const vec2 quad[4] = {p0, p1, p2, p3};
  int inside_count = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 160; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      bool inside = true;
      for (int k = 0; k < 4; ++k) {
        const double e = cross(quad[k], quad[(k + 1) % 4], cx, cy);
        REQUIRE(e != 0.0);
        inside = inside && e > 0.0;  // the quad runs clockwise on screen (y down)
      }
      inside_count += inside;
      const auto it = c.find({x, y});
      const int n = it == c.end() ? 0 : it->second;
      INFO("pixel " << x << "," << y);
      CHECK(n == (inside ? 1 : 0));
    }
  }
  CHECK(inside_count > 10000);
}

TEST_CASE("a jittered mesh grid has no cracks and no pixel drawn twice", "[raster]") {
  // 23 x 17 quads over [4.3, 250.7] x [3.6, 180.2]; interior vertices moved by up to a third
  // of a cell (deterministically), outline straight. Every centre strictly inside the outline
  // is covered exactly once; none outside.
  const int nx = 23, ny = 17, width = 256, height = 192;
  const float x0 = 4.3f, x1 = 250.7f, y0 = 3.6f, y1 = 180.2f;
  const float cw = (x1 - x0) / nx, ch = (y1 - y0) / ny;
  std::vector<vec2> v;
  std::uint32_t seed = 12345;
  auto jitter = [&seed]() {
    seed = seed * 1664525u + 1013904223u;
    return float((seed >> 8) & 0xFFFF) / 65535.0f - 0.5f;  // [-0.5, 0.5]
  };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      vec2 p{x0 + cw * i, y0 + ch * j};
      if (i == nx) p.x = x1;
      if (j == ny) p.y = y1;
      if (i > 0 && i < nx) p.x += jitter() * cw * 0.66f;
      if (j > 0 && j < ny) p.y += jitter() * ch * 0.66f;
      v.push_back(p);
    }
  std::vector<WindowTriangle> triangles;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, d = a + nx + 1, c = d + 1;
      triangles.push_back(window_triangle(v[a], v[b], v[c], int(triangles.size())));
      triangles.push_back(window_triangle(v[a], v[c], v[d], int(triangles.size())));
    }
  Coverage c;
  rasterize(triangles, width, height, c);
  int holes = 0, doubles = 0, outside = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool in = cx > x0 && cx < x1 && cy > y0 && cy < y1;
      const auto it = c.find({x, y});
      const int n = it == c.end() ? 0 : it->second;
      holes += in && n == 0;
      doubles += n > 1;
      outside += !in && n > 0;
    }
  CHECK(holes == 0);
  CHECK(doubles == 0);
  CHECK(outside == 0);
}

TEST_CASE("a sliver covers only the centres inside it", "[raster]") {
  // A (0.25, 2.25), B (16.25, 2.75), C (16.25, 2.625): between the lines
  //   AB: y = 2.25 + (x - 0.25) / 32   and   AC: y = 2.25 + 3 (x - 0.25) / 128.
  // The row of centres y = 2.5 is inside where AC < 2.5 < AB: 8.25 < x < 10.92, i.e. the
  // centres x = 8.5, 9.5, 10.5. No other row of centres meets the band [2.25, 2.75].
  const auto pixels =
      covered(window_triangle({0.25f, 2.25f}, {16.25f, 2.75f}, {16.25f, 2.625f}), 32, 8);
  CHECK(pixels == std::set<Pixel>{{8, 2}, {9, 2}, {10, 2}});
}

TEST_CASE("a sliver between two rows of centres covers nothing", "[raster]") {
  const auto pixels =
      covered(window_triangle({0.25f, 2.625f}, {30.25f, 2.875f}, {30.25f, 2.75f}), 32, 8);
  CHECK(pixels.empty());
}

TEST_CASE("a zero-area triangle draws nothing, even through centres", "[raster]") {
  const WindowTriangle t = window_triangle({0.5f, 0.5f}, {4.5f, 4.5f}, {2.5f, 2.5f});
  CHECK(setup_triangle(t, FillRule::TopLeft, Interpolation::Perspective, 8, 8).degenerate);
  CHECK(covered(t, 8, 8).empty());
}

TEST_CASE("a triangle smaller than a pixel covers the one centre it contains, or none",
          "[raster]") {
  CHECK(covered(window_triangle({5.25f, 5.25f}, {5.75f, 5.25f}, {5.5f, 5.75f})) ==
        std::set<Pixel>{{5, 5}});
  CHECK(covered(window_triangle({5.0f, 5.0f}, {5.375f, 5.0f}, {5.0f, 5.375f})).empty());
}

TEST_CASE("coverage is the same across tile borders as inside a tile", "[raster]") {
  // The same triangle drawn at two offsets differing by whole pixels: once inside one tile,
  // once straddling the tile corner (64, 64). The pixel sets match after the shift.
  const vec2 a{10.25f, 12.5f}, b{41.75f, 20.125f}, c{18.5f, 47.875f};
  const vec2 shift{40.0f, 37.0f};
  const auto here = covered(window_triangle(a, b, c), 128, 128);
  const auto there = covered(window_triangle(a + shift, b + shift, c + shift), 128, 128);
  std::set<Pixel> moved;
  for (const Pixel& p : here) moved.insert({p.first + 40, p.second + 37});
  CHECK(there == moved);
  CHECK(here.size() > 300);
}

TEST_CASE("the probe reports what the inner loop decided", "[raster]") {
  // probe_fragment (the fast loop's arithmetic at one pixel) agrees with rasterize_in_tile at
  // every pixel.
  const WindowTriangle t = window_triangle({3.1f, 70.2f}, {90.6f, 60.5f}, {40.3f, 120.9f});
  const auto pixels = covered(t, 128, 128);
  const TriangleSetup s =
      setup_triangle(t, FillRule::TopLeft, Interpolation::Perspective, 128, 128);
  for (int y = 50; y < 128; ++y)
    for (int x = 0; x < 100; ++x) {
      const FragmentProbe p = probe_fragment(s, x, y);
      CHECK(p.covered == (pixels.count({x, y}) == 1));
    }
}

TEST_CASE("wide triangles with edges through pixel centres cover what the probe decides",
          "[raster]") {
  // rasterize_in_tile finds a wide triangle's span in each row from a guess per edge, checked
  // with the fill rule; vertices on the half-pixel grid put edges exactly through centres (the
  // ties, where a guess can be one column off) and give horizontal and vertical edges. Every
  // pixel of the image must get the probe's verdict (plane_at_pixel, reference.cpp's loop).
  const int width = 300, height = 200;  // across tile borders
  std::uint32_t seed = 12345u;
  const auto next = [&](int n) {  // a small deterministic generator (no platform dependence)
    seed = seed * 1664525u + 1013904223u;
    return int((seed >> 8) % std::uint32_t(n));
  };
  const auto grid = [&](int n) { return float(next(2 * n + 40) - 20) * 0.5f; };  // some outside
  for (const FillRule rule : {FillRule::TopLeft, FillRule::Inclusive}) {
    std::size_t ties = 0;
    for (int i = 0; i < 120; ++i) {
      vec2 a{grid(width), grid(height)}, b{grid(width), grid(height)}, c{grid(width), grid(height)};
      if (i % 4 == 1) b.y = a.y;  // a horizontal edge
      if (i % 4 == 2) c.x = a.x;  // a vertical edge
      const WindowTriangle t = window_triangle(a, b, c, i);
      const TriangleSetup s = setup_triangle(t, rule, Interpolation::Perspective, width, height);
      Coverage coverage;
      rasterize({t}, width, height, coverage, rule);
      INFO("triangle " << i << ": " << a.x << "," << a.y << " " << b.x << "," << b.y << " " << c.x
                       << "," << c.y);
      std::size_t wrong = 0;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const FragmentProbe p = probe_fragment(s, x, y);
          const auto it = coverage.find({x, y});
          wrong += p.covered != (it != coverage.end() && it->second == 1);
          ties += p.in_bounds && (p.e[0] == 0.0 || p.e[1] == 0.0 || p.e[2] == 0.0);
        }
      CHECK(wrong == 0);
    }
    CHECK(ties > 1000);  // the ties were there to be decided
  }
}
