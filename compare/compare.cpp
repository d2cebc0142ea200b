#include "compare/compare.h"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "common/error.h"
#include "compare/geometry.h"
#include "compare/shading_ties.h"

namespace rayster::compare {

namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A tie class's check: its count against max(min_ties, fraction * covered); the value is
// reported as a fraction of the covered pixels.
Check fraction_check(std::string name, std::size_t count, std::size_t covered, double fraction,
                     const Tolerances& tol) {
  const double f = covered ? double(count) / double(covered) : 0.0;
  const double allowed = std::max(double(tol.min_ties), fraction * double(covered));
  return {std::move(name),
          fmt::format("<= {:g}% of covered pixels (at least {} pixels allowed)", fraction * 100.0,
                      tol.min_ties),
          f, fraction, double(count) <= allowed};
}

std::size_t mismatch_kind_count(const Classification& c, Expected e) {
  switch (e) {
    case Expected::Coverage:
      return c.count(Detail::CoverageA) + c.count(Detail::CoverageB) + c.count(Detail::CrackInA) +
             c.count(Detail::CrackInB);
    case Expected::OtherObject:
      return c.count(Detail::OtherObject);
    case Expected::OtherTriangle:
      return c.count(Detail::OtherTriangle);
    case Expected::Depth:
      return c.count(Detail::Depth);
    case Expected::Shading:
      return 0;
  }
  return 0;
}

MutationOutcome judge_mutation(const Mutation& m, const CompareResult& r, const Tolerances& tol) {
  MutationOutcome out;
  const Classification& c = r.classes;
  std::string kinds;
  for (int k = 0; k < kDetailCount; ++k) {
    const Detail d = Detail(k);
    if (class_of(d) == PixelClass::Mismatch && c.count(d) > 0)
      kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", c.count(d), name(d));
  }
  const bool color_failed = std::any_of(r.checks.begin(), r.checks.end(), [](const Check& k) {
    return !k.pass && k.name.rfind("colour", 0) == 0;
  });
  if (m.expected == Expected::Shading) {
    out.detected = !r.agree && color_failed;
    out.observed = fmt::format(
        "colour difference over agreeing pixels max {:.4g} (bound {:.4g}); "
        "mismatches: {}",
        r.color.stats.max, tol.max_color_diff, kinds.empty() ? "none" : kinds);
  } else {
    const std::size_t n = mismatch_kind_count(c, m.expected);
    out.detected = !r.agree && n > 0;
    out.observed = fmt::format("{} mismatch pixels of kind \"{}\"; all mismatches: {}", n,
                               to_string(m.expected), kinds.empty() ? "none" : kinds);
  }
  return out;
}

}  // namespace

std::vector<WorstPixel> worst_pixels(const Classification& c, const ColorDifference& color) {
  // Candidates as (score, pixel index) only; words are made for the few that are picked.
  using Candidate = std::pair<double, std::size_t>;
  std::vector<Candidate> mismatches, ties, colors;
  const auto* d = static_cast<const float*>(color.per_pixel.localpixels());
  for (std::size_t i = 0; i < c.pixel_count(); ++i) {
    const PixelClass k = class_of(c.detail[i]);
    const double distance = c.distance_px[i] >= 0.0f ? c.distance_px[i] : 0.0;
    if (k == PixelClass::Mismatch) {
      // Farther from any edge, or further apart in depth, is worse.
      double score = distance;
      if (c.depth_rel[i] >= 0.0f) score = std::max(score, double(c.depth_rel[i]) * 1e3);
      mismatches.emplace_back(score, i);
    } else if (k != PixelClass::Agree) {
      ties.emplace_back(distance, i);
    } else if (d && d[i] > 0.0f) {
      colors.emplace_back(d[i], i);
    }
  }
  std::vector<WorstPixel> out;
  constexpr int kSpacing = 10;  // about a crop's half-width: one crop per neighbourhood
  auto pick = [&](std::vector<Candidate>& group, int n) {
    // The best few hundred, in order (ties broken by scan order), then spread out.
    const std::size_t keep = std::min<std::size_t>(group.size(), 512);
    auto better = [](const Candidate& x, const Candidate& y) {
      return x.first > y.first || (x.first == y.first && x.second < y.second);
    };
    std::partial_sort(group.begin(), group.begin() + std::ptrdiff_t(keep), group.end(), better);
    int taken = 0;
    for (std::size_t j = 0; j < keep && taken < n; ++j) {
      const std::size_t i = group[j].second;
      const ivec2 p(int(i % std::size_t(c.width)), int(i / std::size_t(c.width)));
      const bool near = std::any_of(out.begin(), out.end(), [&](const WorstPixel& o) {
        return std::abs(o.p.x - p.x) < kSpacing && std::abs(o.p.y - p.y) < kSpacing;
      });
      if (near) continue;
      const Detail detail = c.detail[i];
      const PixelClass k = class_of(detail);
      std::string why;
      if (k == PixelClass::Mismatch)
        why = fmt::format("mismatch: {}", name(detail));
      else if (k != PixelClass::Agree)
        why = fmt::format("{}: {}", name(k), name(detail));
      else
        why = fmt::format("colour difference {:.4g}", group[j].first);
      out.push_back({p, detail, why, group[j].first});
      ++taken;
    }
  };
  pick(mismatches, kWorstMismatches);
  pick(ties, kWorstTies);
  pick(colors, kWorstColors);
  return out;
}

CompareResult run_compare(const CompareInput& in, const Tolerances& tol) {
  if (!in.a.fb || !in.b.fb) throw std::invalid_argument("run_compare: both AOV sets are required");
  CompareResult r;
  auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<SceneGeometry> geometry;
  if (in.geometry) {
    if (in.geometry->width() != in.a.fb->width || in.geometry->height() != in.a.fb->height)
      throw InputError(
          "", "--scene",
          fmt::format("the scene's image is {}x{} but the AOVs are {}x{}", in.geometry->width(),
                      in.geometry->height(), in.a.fb->width, in.a.fb->height));
    geometry = std::make_unique<SceneGeometry>(*in.geometry, tol.position_rel);
  }
  r.classes = classify(*in.a.fb, *in.b.fb, geometry.get(), tol, in.threads);
  r.classify_ms = ms_since(t0);

  t0 = std::chrono::steady_clock::now();
  r.color = color_difference(*in.a.fb, *in.b.fb, r.classes, tol, in.threads);
  const bool have_hits = in.a.frame && in.a.hits && in.b.frame && in.b.hits;
  if (have_hits && r.color.stats.over_bound > 0) {
    // Pixels over the bound whose two hits are the same point are shading ties; the
    // statistics are then taken without them.
    add_per_pixel(r.color, *in.a.fb, in.threads);
    if (find_shading_ties(r.classes, r.color, *in.a.frame, *in.a.hits, *in.b.frame, *in.b.hits,
                          tol) > 0)
      r.color = color_difference(*in.a.fb, *in.b.fb, r.classes, tol, in.threads);
  }
  if (r.classes.count(PixelClass::CoplanarTie) > 0)
    r.coplanar_color =
        color_difference(*in.a.fb, *in.b.fb, r.classes, tol, in.threads, Detail::Coplanar).stats;
  r.color_ms = ms_since(t0);
  if (in.geometry)
    r.depth_precision =
        depth_precision(*in.a.fb, *in.b.fb, r.classes, in.geometry->camera, tol, in.threads);

  // For the report: the per-pixel colour difference and the worst pixels.
  t0 = std::chrono::steady_clock::now();
  add_per_pixel(r.color, *in.a.fb, in.threads);
  r.worst = worst_pixels(r.classes, r.color);
  r.details_ms = ms_since(t0);

  if (have_hits) {
    t0 = std::chrono::steady_clock::now();
    r.terms =
        term_differences(*in.a.frame, *in.a.hits, *in.b.frame, *in.b.hits, r.classes, in.threads);
    r.terms_ms = ms_since(t0);
  }

  // The gate.
  const Classification& c = r.classes;
  const std::size_t mismatches = c.count(PixelClass::Mismatch);
  r.checks.push_back({"mismatches", fmt::format("<= {} pixels", tol.max_mismatches),
                      double(mismatches), double(tol.max_mismatches),
                      mismatches <= tol.max_mismatches});
  r.checks.push_back(fraction_check("edge ties", c.count(PixelClass::EdgeTie), c.covered,
                                    tol.max_edge_tie_fraction, tol));
  r.checks.push_back(fraction_check("crossing ties", c.count(PixelClass::CrossingTie), c.covered,
                                    tol.max_crossing_tie_fraction, tol));
  // Coplanar ties are not counted against a fraction (a coincident face is a whole area of
  // them): which triangle each renderer reports may differ, what it looks like may not.
  const ColorStats& cs = r.coplanar_color;
  r.checks.push_back({"coplanar tie colours",
                      fmt::format("<= {:.4g} ({:g}/255) per channel on coplanar ties",
                                  tol.max_color_diff, tol.max_color_diff * 255.0f),
                      cs.max, tol.max_color_diff,
                      cs.max <= tol.max_color_diff && cs.nonfinite == 0});
  r.checks.push_back(fraction_check("silhouette ties", c.count(PixelClass::SilhouetteTie),
                                    c.covered, tol.max_silhouette_tie_fraction, tol));
  r.checks.push_back(fraction_check("shading ties", c.count(PixelClass::ShadingTie), c.covered,
                                    tol.max_shading_tie_fraction, tol));
  const ColorStats& s = r.color.stats;
  r.checks.push_back({"colour max",
                      fmt::format("<= {:.4g} ({:g}/255) per channel", tol.max_color_diff,
                                  tol.max_color_diff * 255.0f),
                      s.max, tol.max_color_diff, s.max <= tol.max_color_diff && s.nonfinite == 0});
  r.checks.push_back(
      {"colour RMS",
       fmt::format("<= {:.4g} ({:g}/255)", tol.max_color_rms, tol.max_color_rms * 255.0f), s.rms,
       tol.max_color_rms, s.rms <= tol.max_color_rms});
  r.checks.push_back(
      {"non-finite colours", "= 0 pixels", double(s.nonfinite), 0.0, s.nonfinite == 0});
  r.agree = std::all_of(r.checks.begin(), r.checks.end(), [](const Check& k) { return k.pass; });

  if (in.mutation) r.mutation = judge_mutation(*in.mutation, r, tol);
  return r;
}

}  // namespace rayster::compare
