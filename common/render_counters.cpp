#include "common/render_counters.h"

#include <fmt/core.h>

#include <utility>
#include <vector>

namespace rayster {

namespace {

std::vector<std::pair<const char*, std::uint64_t>> kept(const RenderCounters& c,
                                                        const std::string& renderer) {
  if (renderer == "raycast") return {{"rays", c.rays}, {"pixels_shaded", c.pixels_shaded}};
  return {{"triangles_in", c.triangles_in},           {"triangles_culled", c.triangles_culled},
          {"triangles_clipped", c.triangles_clipped}, {"triangles_setup", c.triangles_setup},
          {"fragments_tested", c.fragments_tested},   {"fragments_passed", c.fragments_passed},
          {"fragments_failed", c.fragments_failed},   {"pixels_shaded", c.pixels_shaded}};
}

}  // namespace

std::string to_string(const RenderCounters& c, const std::string& renderer) {
  std::string s = "counters (counted by the reference path, --path reference)\n";
  for (const auto& [name, value] : kept(c, renderer))
    s += fmt::format("  {:<18} {}\n", name, value);
  if (renderer != "raycast")
    s += fmt::format("  {:<18} {:.3f} (fragments_passed / pixels_shaded)\n", "overdraw",
                     c.overdraw());
  return s;
}

nlohmann::json to_json(const RenderCounters& c, const std::string& renderer) {
  nlohmann::json j;
  j["path"] = "reference";
  for (const auto& [name, value] : kept(c, renderer)) j[name] = value;
  if (renderer != "raycast") j["overdraw"] = c.overdraw();
  return j;
}

}  // namespace rayster
