// compare/gl_agreement.h, the measure the OpenGL suite gates on, on hand-made framebuffers
// whose right answers are known pixel by pixel (so the suite's bounds are known to bite).
#include <catch2/catch.hpp>

#include "common/hit.h"
#include "compare/gl_agreement.h"

using namespace rayster;

namespace {

// 8x8, the left half triangle 0 of object 0, the right half triangle 1, all colour 0.5.
Framebuffer halves() {
  Framebuffer fb(8, 8, vec3(0.0f));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const std::size_t i = fb.index(x, y);
      fb.object_id[i] = 0;
      fb.prim_id[i] = x < 4 ? 0 : 1;
      fb.color[i] = vec4(0.5f, 0.5f, 0.5f, 1.0f);
      fb.z[i] = 2.0f;
    }
  return fb;
}

}  // namespace

TEST_CASE("gl agreement counts only pixels whose 3x3 neighbourhood is one triangle in both",
          "[compare]") {
  const Framebuffer a = halves();
  Framebuffer b = halves();
  // One pixel on the shared edge went to the other triangle (as GL's snapping may do).
  b.prim_id[b.index(3, 4)] = 1;
  const compare::GlAgreement g = compare::gl_agreement(a, b);
  CHECK(g.pixels == 64);
  CHECK(g.same_id == 63);
  // Interior: columns 0-2 and 5-7 (the neighbourhood crosses x = 3.5 for columns 3 and 4), all
  // rows, minus the pixels whose 3x3 holds (3, 4) in b: (2, 3..5).
  CHECK(g.interior == 48 - 3);
  CHECK(g.within_1 == g.interior);
  CHECK(g.max_color_diff == 0.0f);
}

TEST_CASE("gl agreement measures colour in 1/255 steps on interior pixels", "[compare]") {
  const Framebuffer a = halves();
  Framebuffer b = halves();
  b.color[b.index(1, 1)].x += 1.5f / 255.0f;  // interior: over 1/255, within 2/255
  b.color[b.index(6, 6)].y -= 3.0f / 255.0f;  // interior: over 2/255
  b.color[b.index(3, 0)].z += 0.5f;           // on the edge: not measured
  const compare::GlAgreement g = compare::gl_agreement(a, b);
  CHECK(g.interior == 48);
  CHECK(g.within_1 == 46);
  CHECK(g.within_2 == 47);
  CHECK_FALSE(g.within_2_all());
  CHECK(g.max_color_diff == Approx(3.0f / 255.0f));
  CHECK(g.worst == ivec2(6, 6));
}
