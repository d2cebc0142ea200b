// gl_agreement.h: how far one of our renders agrees with OpenGL's (docs/gl.md, "Agreement").
//
// GL's vertices are snapped to its subpixel grid (llvmpipe: 1/256 pixel) before coverage is
// decided, so a pixel centre within a few thousandths of a pixel of an edge may go to the
// other triangle: by design, not a bug. The measure therefore has two parts:
//
//   visibility  the fraction of all pixels with the same (objectID, primID) in both
//               (background counting as an ID)
//   colour      over the *interior* pixels, those whose whole 3x3 neighbourhood shows the
//               same triangle in both images (so no edge, and no snapped edge, is near), the
//               largest difference of R, G, B, A: the fraction within 1/255, and the maximum
//
// The suite's bounds (tests/test_gl_agreement.cpp): visibility >= 99.5%; colour within 1/255
// on >= 99% of the interior pixels and within 2/255 on all of them.
#pragma once

#include <cstddef>

#include "common/framebuffer.h"
#include "common/math.h"

namespace rayster::compare {

struct GlAgreement {
  std::size_t pixels = 0;
  std::size_t same_id = 0;       // same (objectID, primID) or background in both
  std::size_t interior = 0;      // surface pixels whose 3x3 neighbourhood is one triangle in both
  std::size_t within_1 = 0;      // interior pixels with colour difference <= 1/255
  std::size_t within_2 = 0;      // ... <= 2/255
  float max_color_diff = 0.0f;   // over the interior pixels
  ivec2 worst{-1, -1};           // where
  float max_depth_rel = 0.0f;    // largest |d_a - d_b| / max(d_a, d_b) over interior pixels
  float max_normal_diff = 0.0f;  // largest |N_a - N_b| component over interior pixels

  double id_fraction() const { return pixels ? double(same_id) / double(pixels) : 1.0; }
  double within_1_fraction() const { return interior ? double(within_1) / double(interior) : 1.0; }
  bool within_2_all() const { return within_2 == interior; }
};

// Both framebuffers must have the same size (throws std::invalid_argument otherwise).
GlAgreement gl_agreement(const Framebuffer& ours, const Framebuffer& gl);

}  // namespace rayster::compare
