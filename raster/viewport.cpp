#include "raster/viewport.h"

namespace rayster::raster {

NdcVertex perspective_divide(const ClipVertex& v) {
  const double inv_w = 1.0 / v.p_clip.w;
  return {glm::dvec3(v.p_clip) * inv_w, inv_w, v.weights};
}

WindowVertex viewport(const Camera& camera, const NdcVertex& v) {
  return {camera.ndc_to_window(vec3(v.p_ndc)), float(v.inv_w), vec3(v.weights)};
}

}  // namespace rayster::raster
