#include "raster/viewport.h"

namespace rayster::raster {

// lecture 02: the warp: divide by w
// lecture 03: clip -> NDC here, NDC -> window in viewport() below
NdcVertex perspective_divide(const ClipVertex& v) {
  const double inv_w = 1.0 / v.p_clip.w;
  return {glm::dvec3(v.p_clip) * inv_w, inv_w, v.weights};
}

// lecture 02: drop z and draw (but keep it for visibility)
WindowVertex viewport(const Camera& camera, const NdcVertex& v) {
  return {camera.ndc_to_window(vec3(v.p_ndc)), float(v.inv_w), vec3(v.weights)};
}

}  // namespace rayster::raster
