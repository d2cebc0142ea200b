#include "compare/classify.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

#include "common/error.h"
#include "common/hit.h"
#include "common/tiles.h"

namespace rayster::compare {

PixelClass class_of(Detail d) {
  switch (d) {
    case Detail::BothBackground:
    case Detail::SameTriangle:
      return PixelClass::Agree;
    case Detail::SharedEdge:
    case Detail::SharedVertex:
    case Detail::NearbyTriangle:
      return PixelClass::EdgeTie;
    case Detail::Crossing:
      return PixelClass::CrossingTie;
    case Detail::Coplanar:
      return PixelClass::CoplanarTie;
    case Detail::SilhouetteA:
    case Detail::SilhouetteB:
    case Detail::SilhouetteOverA:
    case Detail::SilhouetteOverB:
      return PixelClass::SilhouetteTie;
    case Detail::ShadingTie:
      return PixelClass::ShadingTie;
    default:
      return PixelClass::Mismatch;
  }
}

std::string_view name(PixelClass c) {
  constexpr std::string_view names[kClassCount] = {"agree",        "edge tie",       "crossing tie",
                                                   "coplanar tie", "silhouette tie", "shading tie",
                                                   "mismatch"};
  return names[std::size_t(c)];
}

std::string_view key(PixelClass c) {
  constexpr std::string_view keys[kClassCount] = {"agree",        "edge_tie",       "crossing_tie",
                                                  "coplanar_tie", "silhouette_tie", "shading_tie",
                                                  "mismatch"};
  return keys[std::size_t(c)];
}

std::string_view name(Detail d) {
  constexpr std::string_view names[kDetailCount] = {
      "both background",
      "same triangle",
      "shared edge",
      "shared vertex",
      "nearby triangle (no scene)",
      "surfaces cross",
      "coincident surfaces (one plane)",
      "outline: surface in a, background in b",
      "outline: background in a, surface in b",
      "outline: nearer surface in a, the one behind in b",
      "outline: nearer surface in b, the one behind in a",
      "same point, on a shading discontinuity",
      "other object in front",
      "other triangle in front",
      "depth",
      "coverage: surface only in a",
      "coverage: surface only in b",
      "crack in a: it sees past b's surface through an inner edge",
      "crack in b: it sees past a's surface through an inner edge"};
  return names[std::size_t(d)];
}

std::string_view key(Detail d) {
  constexpr std::string_view keys[kDetailCount] = {
      "both_background",   "same_triangle", "shared_edge",  "shared_vertex",  "nearby_triangle",
      "crossing",          "coplanar",      "silhouette_a", "silhouette_b",   "silhouette_over_a",
      "silhouette_over_b", "shading_tie",   "other_object", "other_triangle", "depth",
      "coverage_a",        "coverage_b",    "crack_a",      "crack_b"};
  return keys[std::size_t(d)];
}

void Classification::reclassify(std::size_t i, Detail d) {
  const Detail old = detail[i];
  --detail_counts[std::size_t(old)];
  --class_counts[std::size_t(class_of(old))];
  ++detail_counts[std::size_t(d)];
  ++class_counts[std::size_t(class_of(d))];
  detail[i] = d;
}

bool depths_equal(double da, double db, const Tolerances& tol, double gradient) {
  if (!std::isfinite(da) || !std::isfinite(db)) return false;
  return std::fabs(da - db) <=
         tol.depth_abs + tol.depth_rel * std::max(da, db) + tol.depth_px * gradient;
}

namespace {

struct Side {
  std::int32_t object, prim;
  float depth;
  bool hit() const { return object >= 0; }  // -1 (kBackground); any negative counts as none
};

Side side(const Framebuffer& fb, std::size_t i) {
  return {fb.object_id[i], fb.prim_id[i], fb.z[i]};
}

// Image-based evidence (no scene): does `fb` show the surface (object, prim) -- or, with
// object < 0, the background -- within one pixel of (x, y)?
bool shows_nearby(const Framebuffer& fb, int x, int y, std::int32_t object, std::int32_t prim) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= fb.width || ny >= fb.height) continue;
      const std::size_t j = fb.index(nx, ny);
      if (object < 0 ? fb.object_id[j] < 0 : fb.object_id[j] == object && fb.prim_id[j] == prim)
        return true;
    }
  }
  return false;
}

// Image-based depth gradient (no scene): the largest depth step from (x, y) to a 4-neighbour
// on the same triangle in the same image; 0 when there is none.
double image_gradient(const Framebuffer& fb, int x, int y) {
  const std::size_t i = fb.index(x, y);
  double g = 0.0;
  const int steps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (const auto& s : steps) {
    const int nx = x + s[0], ny = y + s[1];
    if (nx < 0 || ny < 0 || nx >= fb.width || ny >= fb.height) continue;
    const std::size_t j = fb.index(nx, ny);
    if (fb.object_id[j] == fb.object_id[i] && fb.prim_id[j] == fb.prim_id[i] &&
        std::isfinite(fb.z[j]))
      g = std::max(g, double(std::fabs(fb.z[j] - fb.z[i])));
  }
  return g;
}

struct Accumulator {
  std::array<std::size_t, kDetailCount> counts{};
  std::size_t covered = 0;
  float max_depth_rel = 0.0f;
  double max_depth_usage = 0.0;
  double max_tie_distance = 0.0;

  void merge(const Accumulator& o) {
    for (int k = 0; k < kDetailCount; ++k) counts[k] += o.counts[k];
    covered += o.covered;
    max_depth_rel = std::max(max_depth_rel, o.max_depth_rel);
    max_depth_usage = std::max(max_depth_usage, o.max_depth_usage);
    max_tie_distance = std::max(max_tie_distance, o.max_tie_distance);
  }
};

class Classifier {
 public:
  Classifier(const Framebuffer& a, const Framebuffer& b, const SceneGeometry* g,
             const Tolerances& tol)
      : a_(a), b_(b), g_(g), tol_(tol) {}

  // One pixel: its detail, and the distance (pixels) that decided a tie or a coverage
  // mismatch (-1 when none did).
  Detail pixel(int x, int y, float& distance) const {
    const std::size_t i = a_.index(x, y);
    const Side sa = side(a_, i), sb = side(b_, i);
    distance = -1.0f;
    if (!sa.hit() && !sb.hit()) return Detail::BothBackground;
    if (g_ && ((sa.hit() && !g_->contains(sa.object, sa.prim)) ||
               (sb.hit() && !g_->contains(sb.object, sb.prim)))) {
      unknown_.store(i + 1);  // reported after the loop
      return sa.hit() && sb.hit() ? Detail::OtherObject
                                  : (sa.hit() ? Detail::CoverageA : Detail::CoverageB);
    }
    if (sa.hit() && sb.hit()) return both_hit(x, y, sa, sb, distance);
    const bool in_a = sa.hit();
    const Side& s = in_a ? sa : sb;
    if (g_) {
      switch (edge_at(x, y, s, distance)) {
        case Edge::Outline:
          return in_a ? Detail::SilhouetteA : Detail::SilhouetteB;
        case Edge::Inner:
          return in_a ? Detail::CrackInB : Detail::CrackInA;
        case Edge::None:
          break;
      }
      return in_a ? Detail::CoverageA : Detail::CoverageB;
    }
    // No scene: the outline passes within a pixel in both images.
    const Framebuffer& with = in_a ? a_ : b_;
    const Framebuffer& without = in_a ? b_ : a_;
    if (shows_nearby(with, x, y, kBackground, -1) && shows_nearby(without, x, y, s.object, s.prim))
      return in_a ? Detail::SilhouetteA : Detail::SilhouetteB;
    return in_a ? Detail::CoverageA : Detail::CoverageB;
  }

  std::size_t unknown_pixel() const { return unknown_.load(); }

  // |d_a - d_b| over the depth tolerance at an agreeing pixel. Below a quarter of the
  // relative and absolute terms the cheap ratio is returned (an upper bound); above, the
  // gradient-aware tolerance is worked out.
  double depth_usage(int x, int y) const {
    const std::size_t i = a_.index(x, y);
    const Side sa = side(a_, i), sb = side(b_, i);
    const double diff = std::fabs(double(sa.depth) - double(sb.depth));
    const double base = tol_.depth_abs + tol_.depth_rel * std::max(sa.depth, sb.depth);
    if (diff <= 0.25 * base) return diff / base;
    const double g = std::max(gradient(x, y, sa, a_), gradient(x, y, sb, b_));
    return diff / (base + tol_.depth_px * g);
  }

 private:
  static dvec2 centre(int x, int y) { return dvec2(x + 0.5, y + 0.5); }

  double gradient(int x, int y, const Side& s, const Framebuffer& fb) const {
    return g_ ? g_->depth_gradient(s.object, s.prim, centre(x, y)) : image_gradient(fb, x, y);
  }

  // Equal depths: the cheap relative test first, the grazing-angle allowance only if needed.
  bool equal_depths(int x, int y, const Side& sa, const Side& sb) const {
    if (depths_equal(sa.depth, sb.depth, tol_)) return true;
    if (!std::isfinite(sa.depth) || !std::isfinite(sb.depth)) return false;
    const double g = std::max(gradient(x, y, sa, a_), gradient(x, y, sb, b_));
    return depths_equal(sa.depth, sb.depth, tol_, g);
  }

  enum class Edge { Outline, Inner, None };

  // Where the pixel centre lies on s's triangle: on the surface's outline (within
  // silhouette_px of an outline edge of the clipped, projected triangle, or -- the near or far
  // plane cutting it here -- at depth near or far), on an edge inside the surface, or neither.
  Edge edge_at(int x, int y, const Side& s, float& distance) const {
    const ImagePolygon t = g_->triangle(s.object, s.prim);
    const dvec2 c = centre(x, y);
    const double all = distance_to_boundary(c, t);
    distance = float(all);
    const Camera& camera = g_->frame().camera;
    for (const double plane : {double(camera.near()), double(camera.far())}) {
      if (depths_equal(s.depth, plane, tol_) ||
          depths_equal(s.depth, plane, tol_, g_->depth_gradient(s.object, s.prim, c)))
        return Edge::Outline;
    }
    if (all > tol_.silhouette_px) return Edge::None;
    const double outline = distance_to_boundary(c, t, g_->outline_edges(s.object, s.prim));
    if (outline <= tol_.silhouette_px) {
      distance = float(outline);
      return Edge::Outline;
    }
    return Edge::Inner;
  }

  // Whether triangle s covers the pixel centre (inside, or on its boundary within tolerance).
  bool covers(int x, int y, const Side& s, double& distance) const {
    const ImagePolygon t = g_->triangle(s.object, s.prim);
    distance = inside(centre(x, y), t) ? 0.0 : distance_to_boundary(centre(x, y), t);
    return distance <= tol_.silhouette_px;
  }

  Detail both_hit(int x, int y, const Side& sa, const Side& sb, float& distance) const {
    const bool equal = equal_depths(x, y, sa, sb);
    if (sa.object == sb.object && sa.prim == sb.prim)
      return equal ? Detail::SameTriangle : Detail::Depth;
    const Detail mismatch = sa.object == sb.object ? Detail::OtherTriangle : Detail::OtherObject;
    const bool a_nearer = sa.depth <= sb.depth;
    const Side& near = a_nearer ? sa : sb;
    const Detail over = a_nearer ? Detail::SilhouetteOverA : Detail::SilhouetteOverB;
    if (!g_) {
      // No scene: each image shows the other's triangle within one pixel.
      const bool nearby =
          shows_nearby(a_, x, y, sb.object, sb.prim) && shows_nearby(b_, x, y, sa.object, sa.prim);
      if (!nearby) return mismatch;
      if (equal) return sa.object == sb.object ? Detail::NearbyTriangle : Detail::Crossing;
      return over;
    }
    if (equal && sa.object == sb.object) {
      // Three corners in common is the same triangle twice (a duplicated face, or one with
      // its winding reversed): not an edge but a whole coincident surface, the rule below.
      const SharedCorners s = g_->shared_corners(sa.object, sa.prim, sb.prim);
      if (s.count > 0 && s.count < 3) {
        const double d =
            distance_to_boundary(centre(x, y), g_->shared_feature(sa.object, sa.prim, s));
        distance = float(d);
        if (d <= tol_.edge_tie_px) return s.count >= 2 ? Detail::SharedEdge : Detail::SharedVertex;
      }
    }
    if (equal) {
      // Two surfaces at equal depth that both cover the pixel centre: on one plane they
      // coincide (over an area), else they cross here (along a curve).
      double da = 0.0, db = 0.0;
      if (covers(x, y, sa, da) && covers(x, y, sb, db)) {
        distance = float(std::max(da, db));
        return g_->coplanar(sa.object, sa.prim, sb.object, sb.prim, tol_.coplanar_rel)
                   ? Detail::Coplanar
                   : Detail::Crossing;
      }
    }
    // The nearer surface's outline passes through the pixel centre: the image without it
    // sees what lies behind.
    float d = -1.0f;
    switch (edge_at(x, y, near, d)) {
      case Edge::Outline:
        distance = d;
        return over;
      case Edge::Inner:
        distance = d;
        return a_nearer ? Detail::CrackInB : Detail::CrackInA;
      case Edge::None:
        break;
    }
    return mismatch;
  }

  const Framebuffer& a_;
  const Framebuffer& b_;
  const SceneGeometry* g_;
  const Tolerances& tol_;
  mutable std::atomic<std::size_t> unknown_{0};  // 1 + index of a pixel whose IDs the scene lacks
};

}  // namespace

Classification classify(const Framebuffer& a, const Framebuffer& b, const SceneGeometry* geometry,
                        const Tolerances& tol, int threads) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("", "",
                     fmt::format("the two AOV sets differ in size: {}x{} and {}x{}", a.width,
                                 a.height, b.width, b.height));
  Classification c;
  c.width = a.width;
  c.height = a.height;
  c.geometry_checked = geometry != nullptr;
  c.detail.resize(a.pixel_count());
  c.depth_rel.resize(a.pixel_count());
  c.distance_px.resize(a.pixel_count());

  const Classifier classifier(a, b, geometry, tol);
  Accumulator total;
  std::mutex merge;
  parallel_for_index(std::size_t(a.height), threads, [&](std::size_t row) {
    const int y = int(row);
    Accumulator acc;
    const float quarter_rel = 0.25f * tol.depth_rel, quarter_abs = 0.25f * tol.depth_abs;
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = a.index(x, y);
      const std::int32_t oa = a.object_id[i], pa = a.prim_id[i];
      // The common case first, without a call: the same triangle (or background) in both,
      // depths well inside the tolerance (under a quarter of its relative and absolute terms).
      if (oa == b.object_id[i] && pa == b.prim_id[i] &&
          (!geometry || oa < 0 || geometry->contains(oa, pa))) {
        if (oa < 0) {
          c.detail[i] = Detail::BothBackground;
          c.distance_px[i] = -1.0f;
          c.depth_rel[i] = -1.0f;
          ++acc.counts[std::size_t(Detail::BothBackground)];
          continue;
        }
        const float za = a.z[i], zb = b.z[i];
        const float m = std::max(za, zb), diff = std::fabs(za - zb);
        if (m > 0.0f && diff <= quarter_abs + quarter_rel * m) {  // false for NaN and infinity
          c.detail[i] = Detail::SameTriangle;
          c.distance_px[i] = -1.0f;
          const float rel = diff / m;
          c.depth_rel[i] = rel;
          ++acc.counts[std::size_t(Detail::SameTriangle)];
          ++acc.covered;
          acc.max_depth_rel = std::max(acc.max_depth_rel, rel);
          acc.max_depth_usage =
              std::max(acc.max_depth_usage, double(diff) / (tol.depth_abs + tol.depth_rel * m));
          continue;
        }
      }
      // Everything else: the rules of Classifier::pixel.
      float distance = -1.0f;
      const Detail d = classifier.pixel(x, y, distance);
      c.detail[i] = d;
      c.distance_px[i] = distance;
      ++acc.counts[std::size_t(d)];
      const bool hit_a = a.object_id[i] >= 0, hit_b = b.object_id[i] >= 0;
      acc.covered += (hit_a || hit_b) ? 1 : 0;
      float rel = -1.0f;
      if (hit_a && hit_b) {
        const float m = std::max(a.z[i], b.z[i]);
        rel = std::fabs(a.z[i] - b.z[i]) / m;
        if (!std::isfinite(rel)) rel = std::numeric_limits<float>::infinity();
        if (d == Detail::SameTriangle) {
          acc.max_depth_rel = std::max(acc.max_depth_rel, rel);
          acc.max_depth_usage = std::max(acc.max_depth_usage, classifier.depth_usage(x, y));
        }
      }
      c.depth_rel[i] = rel;
      const PixelClass k = class_of(d);
      if (k != PixelClass::Agree && k != PixelClass::Mismatch && distance >= 0.0f)
        acc.max_tie_distance = std::max(acc.max_tie_distance, double(distance));
    }
    std::lock_guard lock(merge);
    total.merge(acc);
  });

  if (const std::size_t u = classifier.unknown_pixel()) {
    const std::size_t i = u - 1;
    const int x = int(i % std::size_t(a.width)), y = int(i / std::size_t(a.width));
    throw InputError("", fmt::format("pixel {},{}", x, y),
                     fmt::format("objectID/primID ({}, {}) / ({}, {}) is not a triangle of the "
                                 "scene given (wrong --scene for these files?)",
                                 a.object_id[i], a.prim_id[i], b.object_id[i], b.prim_id[i]));
  }
  c.detail_counts = total.counts;
  for (int k = 0; k < kDetailCount; ++k)
    c.class_counts[std::size_t(class_of(Detail(k)))] += total.counts[k];
  c.covered = total.covered;
  c.max_depth_rel_agree = total.max_depth_rel;
  c.max_depth_usage = total.max_depth_usage;
  c.max_tie_distance_px = total.max_tie_distance;
  return c;
}

}  // namespace rayster::compare
