#include "compare/tolerances.h"

#include <fmt/core.h>

namespace rayster::compare {

nlohmann::json to_json(const Tolerances& t) {
  return {{"depth_rel", t.depth_rel},
          {"depth_abs", t.depth_abs},
          {"depth_px", t.depth_px},
          {"edge_tie_px", t.edge_tie_px},
          {"silhouette_px", t.silhouette_px},
          {"shading_tie_px", t.shading_tie_px},
          {"coplanar_rel", t.coplanar_rel},
          {"window_depth_steps", t.window_depth_steps},
          {"position_rel", t.position_rel},
          {"max_mismatches", t.max_mismatches},
          {"min_ties", t.min_ties},
          {"max_edge_tie_fraction", t.max_edge_tie_fraction},
          {"max_crossing_tie_fraction", t.max_crossing_tie_fraction},
          {"max_silhouette_tie_fraction", t.max_silhouette_tie_fraction},
          {"max_shading_tie_fraction", t.max_shading_tie_fraction},
          {"max_color_diff", t.max_color_diff},
          {"max_color_rms", t.max_color_rms}};
}

std::string to_string(const Tolerances& t) {
  std::string s;
  auto line = [&](const char* key, std::string value, const char* meaning) {
    s += fmt::format("  {:<28} {:<12} {}\n", key, value, meaning);
  };
  line("depth_rel", fmt::format("{:g}", t.depth_rel), "eye depths equal within this fraction ...");
  line("depth_abs", fmt::format("{:g}", t.depth_abs), "... plus this (scene units)");
  line("depth_px", fmt::format("{:g}", t.depth_px),
       "... plus the surface's depth change over this many pixels");
  line("edge_tie_px", fmt::format("{:g}", t.edge_tie_px),
       "edge tie: pixel centre this close to the shared edge (pixels)");
  line("silhouette_px", fmt::format("{:g}", t.silhouette_px),
       "silhouette/crossing tie: this close to the triangle's boundary (pixels)");
  line("shading_tie_px", fmt::format("{:g}", t.shading_tie_px),
       "shading tie: both hits the same point within this (pixels)");
  line("coplanar_rel", fmt::format("{:g}", t.coplanar_rel),
       "coplanar tie: corners this close to the other's plane (fraction of distance from eye)");
  line("window_depth_steps", fmt::format("{}", t.window_depth_steps),
       "depth precision: window depths this many floats apart cannot be ordered");
  line("position_rel", fmt::format("{:g}", t.position_rel),
       "split vertices: same point within this fraction of the mesh size");
  line("max_mismatches", fmt::format("{}", t.max_mismatches), "gate: mismatch pixels allowed");
  line("min_ties", fmt::format("{}", t.min_ties),
       "gate: tie pixels every tie class may have, whatever the fraction");
  line("max_edge_tie_fraction", fmt::format("{:g}", t.max_edge_tie_fraction),
       "gate: edge ties / covered pixels");
  line("max_crossing_tie_fraction", fmt::format("{:g}", t.max_crossing_tie_fraction),
       "gate: crossing ties / covered pixels");
  line("max_silhouette_tie_fraction", fmt::format("{:g}", t.max_silhouette_tie_fraction),
       "gate: silhouette ties / covered pixels");
  line("max_shading_tie_fraction", fmt::format("{:g}", t.max_shading_tie_fraction),
       "gate: shading ties / covered pixels");
  line("max_color_diff", fmt::format("{:.4g}", t.max_color_diff),
       "gate: largest |a - b| per channel on agreeing pixels (1/255 = one 8-bit level)");
  line("max_color_rms", fmt::format("{:.4g}", t.max_color_rms),
       "gate: RMS of |a - b| on agreeing pixels");
  return s;
}

}  // namespace rayster::compare
