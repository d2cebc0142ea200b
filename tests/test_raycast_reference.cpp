// raycast/reference.cpp, one rtcIntersect1 per pixel as the ray casting slide reads, against
// the render's packet loop (raycaster.h: 4x4 blocks through rtcIntersect16), on the same
// Embree scene and the same rays (Camera::pixel_ray), on every scene of scenes/ and of the
// tests' scenes.
//
// With --robust (RTC_SCENE_FLAG_ROBUST, which both paths share) Embree's single-ray and packet
// triangle tests are watertight: every pixel sees the same object, and the same triangle
// except for a ray through an edge two triangles of the object share, which hits both at the
// same t: which one is kept depends on the order the BVH visits them in, which differs
// between single rays and packets (a tie, as docs/compare.md calls it; how many:
// docs/performance.md). Depths and weights agree to within 2 ulps.
// Without --robust Embree's faster triangle test may also let such a ray slip between the two
// triangles in one path and not the other (a crack), so the test runs with --robust.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/scene_loader.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"
#include "raycast/reference.h"
#include "tests/scene_files.h"

using namespace rayster;
using namespace rayster::raycast;

namespace {

// How many floats lie strictly between a and b, plus one (0: equal).
long ulps_apart(float a, float b) {
  if (a == b) return 0;
  if (std::isinf(a) || std::isinf(b)) return 1L << 40;
  long n = 0;
  for (float f = std::min(a, b); f < std::max(a, b) && n < 1000; ++n)
    f = std::nextafter(f, std::max(a, b));
  return n;
}

}  // namespace

TEST_CASE("one ray per pixel finds the packet loop's hits on every scene (robust)",
          "[raycast][reference]") {
  const std::vector<std::string> scenes = rayster::testing::all_scene_files();
  REQUIRE(scenes.size() >= 20);
  for (const std::string& path : scenes) {
    INFO(path);
    Scene scene = load_scene(path);
    scene.image.width = 203;  // not a multiple of the tiles or the 4x4 packets
    scene.image.height = 117;
    const Frame frame = make_frame(scene, RenderOptions{});
    const EmbreeScene embree(frame, render_scene_options(frame, true));
    const HitBuffer reference = raycast_reference(embree);
    const HitBuffer packets = raycast::raycast(embree);
    std::size_t ids = 0, ties = 0, far = 0, covered = 0;
    long worst = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
      const Hit r = reference[i], p = packets[i];
      if (r.object == p.object && r.prim != p.prim && ulps_apart(r.depth, p.depth) <= 2) {
        ++ties;  // a shared edge: the same t on both triangles
        continue;
      }
      if (r.object != p.object || r.prim != p.prim) {
        ++ids;
        continue;
      }
      if (r.background()) continue;
      ++covered;
      const long d =
          std::max({ulps_apart(r.depth, p.depth), ulps_apart(r.b1, p.b1), ulps_apart(r.b2, p.b2)});
      worst = std::max(worst, d);
      if (d > 2) ++far;
    }
    INFO("worst " << worst << " ulps");
    CHECK(ids == 0);
    CHECK(ties * 1000 < reference.size());  // under 0.1% of the pixels
    CHECK(far == 0);
    CHECK(covered > 0);
  }
}

TEST_CASE("the reference ray caster counts one ray per pixel", "[raycast][reference][counters]") {
  Scene scene = load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/overlap.json");
  scene.image.width = 37;
  scene.image.height = 23;
  const Frame frame = make_frame(scene, RenderOptions{});
  const EmbreeScene embree(frame, render_scene_options(frame, false));
  RenderCounters c;
  const HitBuffer hits = raycast_reference(embree, &c);
  CHECK(c.rays == 37 * 23);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) covered += hits.object[i] != kBackground;
  CHECK(c.pixels_shaded == covered);
  CHECK(covered > 0);
  CHECK(covered < 37 * 23);
}
