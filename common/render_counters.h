// render_counters.h: what a render did, counted by the reference loops (raster/reference.cpp,
// raycast/reference.cpp) when asked (`--counters`), with the same names in both renderers
// where the quantity exists in both (docs/conventions.md, "Counters"). The fast paths count
// nothing: a counter in their inner loops would cost time on every frame.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace rayster {

struct RenderCounters {
  std::uint64_t rays = 0;               // ray caster: primary rays cast, one per pixel
  std::uint64_t triangles_in = 0;       // rasterizer: triangles submitted
  std::uint64_t triangles_culled = 0;   // dropped by --cull back
  std::uint64_t triangles_clipped = 0;  // cut or dropped by clipping (near, far, guard band)
  std::uint64_t triangles_setup = 0;    // triangles (clipped pieces) through setup, not degenerate
  std::uint64_t fragments_tested = 0;   // pixel centres inside a triangle (after the fill rule)
  std::uint64_t fragments_passed = 0;   // fragments that passed the depth test (all, without it)
  std::uint64_t fragments_failed = 0;   // fragments behind what the z-buffer held
  std::uint64_t pixels_shaded = 0;      // covered pixels, each shaded once after visibility

  // Fragments written per covered pixel: 1 when every pixel is written once, more when later
  // triangles overwrite earlier ones (0 for an empty image).
  double overdraw() const {
    return pixels_shaded ? double(fragments_passed) / double(pixels_shaded) : 0.0;
  }
};

// The counters `renderer` ("raycast" or "raster") keeps: one a line, ending with a newline.
std::string to_string(const RenderCounters& c, const std::string& renderer);
nlohmann::json to_json(const RenderCounters& c, const std::string& renderer);

}  // namespace rayster
