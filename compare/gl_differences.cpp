#include "compare/gl_differences.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace rayster::compare {

Tolerances gl_tolerances(int subpixel_bits) {
  Tolerances t = kTolerances;
  const double step = std::ldexp(1.0, -std::max(subpixel_bits, 0));  // 1/256 px for 8 bits
  t.edge_tie_px = std::max(t.edge_tie_px, step);
  t.silhouette_px = std::max(t.silhouette_px, step);
  return t;
}

bool flat_lighting_differs(const Scene& scene) {
  if (scene.light_model.local_viewer) return true;
  return std::any_of(scene.lights.begin(), scene.lights.end(),
                     [](const Light& l) { return !l.directional(); });
}

std::vector<KnownDifference> gl_known_differences(const CompareResult& strict, CompareResult& gl,
                                                  const GlAgreement& agreement, int subpixel_bits,
                                                  bool flat_differs) {
  std::vector<KnownDifference> out;
  // Pixels the standard tolerances call a mismatch but one subpixel step of snapping explains.
  const std::size_t sm = strict.classes.count(PixelClass::Mismatch),
                    gm = gl.classes.count(PixelClass::Mismatch);
  const std::size_t snapped = sm > gm ? sm - gm : 0;
  auto ties = [](const Classification& c) {
    return c.count(PixelClass::EdgeTie) + c.count(PixelClass::CrossingTie) +
           c.count(PixelClass::CoplanarTie) + c.count(PixelClass::SilhouetteTie) +
           c.count(PixelClass::ShadingTie);
  };
  const std::size_t strict_ties = ties(strict.classes), gl_ties = ties(gl.classes);
  out.push_back(
      {"vertex_snapping",
       fmt::format("llvmpipe snaps vertices to 1/{} pixel ({} subpixel bits) before deciding "
                   "coverage: {} pixels within one subpixel step of an edge went to the other "
                   "side and are ties here, not mismatches ({} ties in all, {} with the "
                   "standard 1e-3 px tolerance); the same triangle on {:.3f}% of the pixels",
                   1 << subpixel_bits, subpixel_bits, snapped, gl_ties, strict_ties,
                   agreement.id_fraction() * 100.0),
       snapped});
  if (flat_differs) {
    // GL_FLAT lights the provoking vertex; the colour checks would test that choice, not the
    // renderers: report them, do not gate on them.
    std::size_t over = gl.color.stats.over_bound;
    std::erase_if(gl.checks, [](const Check& k) {
      return k.name.rfind("colour", 0) == 0 || k.name == "coplanar tie colours";
    });
    gl.agree =
        std::all_of(gl.checks.begin(), gl.checks.end(), [](const Check& k) { return k.pass; });
    out.push_back({"flat_provoking_vertex",
                   fmt::format("GL_FLAT colours a triangle with the colour lit at its last vertex, "
                               "Rayster's flat program lights its centroid; with positional lights "
                               "or a local viewer they differ (here by up to {:.3g}/255, {} pixels "
                               "over 1/255), so the colour checks are not gated",
                               gl.color.stats.max * 255.0, over),
                   over});
  }
  return out;
}

}  // namespace rayster::compare
