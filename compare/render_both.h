// render_both.h: scene mode, the two renderers on one scene in one process: the same scene
// and shading mode, each renderer with its own options (a mutation changes one of them, see
// mutations.h). Each side keeps its frame and its visibility buffer, which the per-term
// decomposition (terms.h) re-shades. The ray caster runs in Embree's robust (watertight)
// mode, as the rasterizer's fill rule is watertight.
#pragma once

#include <memory>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/scene.h"
#include "compare/mutations.h"

namespace rayster::compare {

struct RenderedPair {
  std::unique_ptr<Frame> raycast_frame, raster_frame;  // Frame is move-only; these never move
  HitBuffer raycast_hits, raster_hits;
  Framebuffer raycast, raster;
  double raycast_seconds = 0.0, raster_seconds = 0.0;  // frame setup + render, each
};

// `scene` must outlive the result (the frames point at it).
RenderedPair render_both(const Scene& scene, const MutatedOptions& options);

}  // namespace rayster::compare
