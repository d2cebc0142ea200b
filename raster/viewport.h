// viewport.h: stages 4 and 5, the perspective divide and the viewport transform.
//
// Stage 4 is the seed's "warp all of space so that all the rays are parallel": dividing by
// w = eye depth maps the viewing frustum onto the cube [-1, 1]^3 (NDC), and every ray through
// the eye becomes a line parallel to z. Stage 5 is "then just drop the z-coordinate and draw":
// x and y become image coordinates (Camera::ndc_to_window, shared with the ray caster; y
// flips, because images count rows from the top) and z becomes the depth in [0, 1] that the
// z-buffer keeps "for visibility".
//
// Both run per vertex, after clipping (so w >= near > 0): on the mesh's own vertices once per
// frame (the common case, bin.cpp) and on the vertices clipping creates.
#pragma once

#include <glm/glm.hpp>

#include "common/camera.h"
#include "common/math.h"
#include "raster/assemble.h"

namespace rayster::raster {

struct NdcVertex {
  glm::dvec3 p_ndc{0.0};    // normalized device coordinates, in [-1, 1]^3 inside the view volume
  double inv_w = 0.0;       // 1 / w_clip = 1 / eye depth (kept for perspective-correct weights)
  glm::dvec3 weights{0.0};  // carried through from clipping
};

struct WindowVertex {
  vec3 p_window{0.0f};  // image x, y (pixel centres at +0.5, y down) and depth in [0, 1]
  float inv_w = 0.0f;   // 1 / eye depth
  vec3 weights{0.0f};   // barycentric weights of the original triangle's vertices
};

// Stage 4: p_ndc = p_clip.xyz / p_clip.w.
NdcVertex perspective_divide(const ClipVertex& v);
// Stage 5: glViewport(0, 0, width, height) and glDepthRange(0, 1), with y flipped.
WindowVertex viewport(const Camera& camera, const NdcVertex& v);

// Both at once, as the per-vertex pass runs them: (x, y, z window, 1/w).
inline vec4 window_and_inv_w(const Camera& camera, const vec4& p_clip) {
  const WindowVertex w =
      viewport(camera, perspective_divide({glm::dvec4(p_clip), glm::dvec3(0.0)}));
  return vec4(w.p_window, w.inv_w);
}

}  // namespace rayster::raster
