#include "compare/render_both.h"

#include <chrono>

#include "raster/raster.h"
#include "raster/reference.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"
#include "raycast/reference.h"

namespace rayster::compare {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

RenderedPair render_both(const Scene& scene, const MutatedOptions& options) {
  RenderedPair out;
  auto t0 = std::chrono::steady_clock::now();
  out.raycast_frame = std::make_unique<Frame>(scene, options.raycast);
  {
    // Robust (watertight) traversal: Embree's default triangle test can let a ray slip
    // through an edge shared by two triangles (docs/raycast.md, "Holes"), which compare
    // would rightly call a crack; the rasterizer's fill rule is watertight, so both are.
    const raycast::EmbreeScene embree(*out.raycast_frame,
                                      raycast::render_scene_options(*out.raycast_frame, true));
    raycast::RaycastOptions ro;
    ro.robust = true;
    ro.progress = false;
    out.raycast = options.raycast.path == RenderPath::Reference
                      ? raycast::render_reference(embree, true, &out.raycast_hits)
                      : raycast::render(embree, ro, &out.raycast_hits);
  }
  out.raycast_seconds = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  out.raster_frame = std::make_unique<Frame>(scene, options.raster);
  out.raster =
      options.raster.path == RenderPath::Reference
          ? raster::render_reference(*out.raster_frame, options.raster_only, &out.raster_hits)
          : raster::render(*out.raster_frame, options.raster_only, &out.raster_hits);
  out.raster_seconds = seconds_since(t0);
  return out;
}

}  // namespace rayster::compare
