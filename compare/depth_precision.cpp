#include "compare/depth_precision.h"

#include <fmt/core.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>

#include "common/tiles.h"

namespace rayster::compare {

float window_depth(const Camera& camera, double d) {
  // Clip z = P[2][2] z_e + P[3][2] with z_e = -d, w = d (GLM indexes [column][row]).
  const mat4& P = camera.projection();
  const double z_ndc = -double(P[2][2]) + double(P[3][2]) / d;
  return float((z_ndc + 1.0) * 0.5);
}

namespace {

// How many floats apart two window depths (in [0, 1]) are: for non-negative floats the bit
// patterns are in the same order as the values.
std::int64_t float_steps(float x, float y) {
  const auto bits = [](float v) {
    return std::int64_t(std::bit_cast<std::uint32_t>(std::max(v, 0.0f)));
  };
  return std::abs(bits(x) - bits(y));
}

bool hit(const Framebuffer& fb, std::size_t i) {
  return fb.object_id[i] >= 0 && std::isfinite(fb.z[i]) && fb.z[i] > 0.0f;
}

struct Counts {
  std::size_t covered = 0, at_far = 0, merged = 0, mismatches = 0, explained = 0;
  double nearest = std::numeric_limits<double>::infinity(), farthest = 0.0;
};

}  // namespace

DepthPrecision depth_precision(const Framebuffer& a, const Framebuffer& b,
                               const Classification& classes, const Camera& camera,
                               const Tolerances& tol, int threads) {
  DepthPrecision p;
  p.near = camera.near();
  p.far = camera.far();
  p.ratio = p.far / p.near;
  p.steps = tol.window_depth_steps;
  Counts total;
  std::mutex merge;
  parallel_for_index(std::size_t(a.height), threads, [&](std::size_t row) {
    Counts c;
    const std::size_t begin = row * std::size_t(a.width);
    for (std::size_t i = begin; i < begin + std::size_t(a.width); ++i) {
      const bool ha = hit(a, i), hb = hit(b, i);
      const bool mismatch = class_of(classes.detail[i]) == PixelClass::Mismatch;
      c.mismatches += mismatch ? 1 : 0;
      if (!ha && !hb) continue;
      ++c.covered;
      const double d = ha && hb ? std::min(a.z[i], b.z[i]) : (ha ? a.z[i] : b.z[i]);
      c.nearest = std::min(c.nearest, d);
      c.farthest = std::max(c.farthest, d);
      const bool far = float_steps(window_depth(camera, d), 1.0f) <= tol.window_depth_steps;
      // Two surfaces at unequal eye depths (not a tie or agreement) on one window depth.
      const bool two = ha && hb &&
                       (a.object_id[i] != b.object_id[i] || a.prim_id[i] != b.prim_id[i]) &&
                       !depths_equal(a.z[i], b.z[i], tol);
      const bool merged =
          two && float_steps(window_depth(camera, a.z[i]), window_depth(camera, b.z[i])) <=
                     tol.window_depth_steps;
      c.at_far += far ? 1 : 0;
      c.merged += merged ? 1 : 0;
      c.explained += mismatch && (far || merged) ? 1 : 0;
    }
    std::lock_guard lock(merge);
    total.covered += c.covered;
    total.at_far += c.at_far;
    total.merged += c.merged;
    total.mismatches += c.mismatches;
    total.explained += c.explained;
    total.nearest = std::min(total.nearest, c.nearest);
    total.farthest = std::max(total.farthest, c.farthest);
  });
  p.covered = total.covered;
  p.at_far = total.at_far;
  p.merged = total.merged;
  p.mismatches = total.mismatches;
  p.explained = total.explained;
  if (p.covered > 0) {
    p.nearest = total.nearest;
    p.farthest = total.farthest;
    const float z = window_depth(camera, p.farthest);
    const float next = std::nextafter(z, 2.0f);
    p.step_rel_at_farthest =
        z >= 1.0f ? std::numeric_limits<double>::infinity()
                  : (camera.eye_depth_from_window(double(next)) - p.farthest) / p.farthest;
  }
  return p;
}

namespace {

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double fraction(std::size_t n, std::size_t of) {
  return of ? double(n) / double(of) : 0.0;
}

}  // namespace

nlohmann::json to_json(const DepthPrecision& p) {
  return {{"limits", p.limits()},
          {"near", p.near},
          {"far", p.far},
          {"far_near_ratio", finite_or_null(p.ratio)},
          {"covered_pixels", p.covered},
          {"at_far", p.at_far},
          {"at_far_fraction", fraction(p.at_far, p.covered)},
          {"merged", p.merged},
          {"merged_fraction", fraction(p.merged, p.covered)},
          {"window_depth_steps", p.steps},
          {"mismatches", p.mismatches},
          {"mismatches_explained", p.explained},
          {"nearest_depth", p.nearest},
          {"farthest_depth", p.farthest},
          {"step_rel_at_farthest", finite_or_null(p.step_rel_at_farthest)},
          {"summary", describe(p)}};
}

std::string describe(const DepthPrecision& p) {
  const auto pct = [&](std::size_t n) {
    const double f = 100.0 * fraction(n, p.covered);
    return n == 0 ? std::string("0%") : fmt::format("{:.3g}%", f);
  };
  std::string s = fmt::format(
      "far/near = {:.3g}: window depth is within {} floats of 1 (the cleared far value, which "
      "GL_LESS never passes) on {} of the covered pixels, and two surfaces' window depths are "
      "within {} floats of each other on {}",
      p.ratio, p.steps, pct(p.at_far), p.steps, pct(p.merged));
  if (p.explained > 0)
    s += fmt::format("; that explains {} of the {} mismatches", p.explained, p.mismatches);
  if (p.limits()) {
    s = "the z-buffer (float window depth) cannot separate the depths seen: " + s;
  } else if (p.covered > 0 && std::isfinite(p.step_rel_at_farthest)) {
    s += fmt::format(
        "; at the farthest visible depth ({:.4g}) one float step of window depth is "
        "{:.2g} of the depth",
        p.farthest, p.step_rel_at_farthest);
  }
  return s;
}

}  // namespace rayster::compare
