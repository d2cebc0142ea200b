// Warped-space ray casting (raycast/warped.h, `rayster raycast --warped`): near-plane clipping
// in homogeneous clip space, the perspective correction of NDC barycentrics, and hit-for-hit
// agreement with the perspective pinhole caster. The command-line agreement with both
// renderers through `rayster compare` is tests/warped.cmake.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "common/frame.h"
#include "common/scene_loader.h"
#include "raycast/explain.h"
#include "raycast/raycaster.h"
#include "raycast/warped.h"
#include "raycast/warped_geometry.h"

using namespace rayster;
using namespace rayster::raycast;

namespace {

WarpClipVertex vertex(glm::dvec4 p_clip, int k) {
  glm::dvec3 w(0.0);
  w[k] = 1.0;
  return {p_clip, w};
}

// Position the weights stand for: sum of weights times the original clip positions.
glm::dvec4 from_weights(const std::array<WarpClipVertex, 3>& tri, glm::dvec3 w) {
  return w.x * tri[0].p_clip + w.y * tri[1].p_clip + w.z * tri[2].p_clip;
}

std::string scene_path(const std::string& name) {
  return std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name;
}

}  // namespace

TEST_CASE("near clipping keeps a triangle in front of the near plane unchanged", "[warped]") {
  const std::array<WarpClipVertex, 3> tri{vertex({0, 0, 0.5, 2}, 0), vertex({1, 0, 0.5, 2}, 1),
                                          vertex({0, 1, 1.0, 3}, 2)};
  std::array<WarpClipVertex, 4> out;
  REQUIRE(clip_near(tri, out) == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(out[k].p_clip == tri[k].p_clip);
    CHECK(out[k].weights == tri[k].weights);
  }
}

TEST_CASE("near clipping drops a triangle entirely nearer than near or behind the eye",
          "[warped]") {
  // z < -w at every vertex; the last one is behind the eye (w < 0).
  const std::array<WarpClipVertex, 3> tri{vertex({0, 0, -1.5, 1}, 0), vertex({1, 0, -2, 1.5}, 1),
                                          vertex({0, 1, -1, -0.5}, 2)};
  std::array<WarpClipVertex, 4> out;
  CHECK(clip_near(tri, out) == 0);
}

TEST_CASE("near clipping cuts off a vertex behind the eye into a quad on the near plane",
          "[warped]") {
  // v2 is behind the eye (w = -1): dividing it would fold it across the image.
  const std::array<WarpClipVertex, 3> tri{vertex({-1, 0, 1, 2}, 0), vertex({1, 0, 1, 2}, 1),
                                          vertex({0, 2, -3, -1}, 2)};
  std::array<WarpClipVertex, 4> out;
  REQUIRE(clip_near(tri, out) == 4);
  // The winding is kept: v0, v1, then the crossing on v1 -> v2, then the one on v2 -> v0.
  CHECK(out[0].p_clip == tri[0].p_clip);
  CHECK(out[1].p_clip == tri[1].p_clip);
  for (int k = 2; k < 4; ++k) {
    const glm::dvec4& p = out[k].p_clip;
    CHECK(p.z + p.w == Approx(0.0).margin(1e-12));  // on the near plane z = -w
    CHECK(p.w > 0.0);                               // in front of the eye: divisible
    CHECK(out[k].weights.x + out[k].weights.y + out[k].weights.z == Approx(1.0));
    const glm::dvec4 q = from_weights(tri, out[k].weights);
    for (int c = 0; c < 4; ++c) CHECK(q[c] == Approx(p[c]).margin(1e-12));
  }
  // d = z + w is 3 at v0, v1 and -4 at v2: the crossings are 3/7 of the way towards v2.
  CHECK(out[2].weights.z == Approx(3.0 / 7.0));
  CHECK(out[3].weights.z == Approx(3.0 / 7.0));
  CHECK(out[2].weights.x == Approx(0.0).margin(1e-15));
  CHECK(out[3].weights.y == Approx(0.0).margin(1e-15));
}

TEST_CASE("near clipping with two vertices behind the plane leaves a smaller triangle",
          "[warped]") {
  const std::array<WarpClipVertex, 3> tri{vertex({0, 0, 1, 2}, 0), vertex({1, 0, -3, 1}, 1),
                                          vertex({0, 1, -3, 1}, 2)};
  std::array<WarpClipVertex, 4> out;
  REQUIRE(clip_near(tri, out) == 3);
  CHECK(out[0].p_clip == tri[0].p_clip);
  CHECK(out[1].p_clip.z + out[1].p_clip.w == Approx(0.0).margin(1e-12));
  CHECK(out[2].p_clip.z + out[2].p_clip.w == Approx(0.0).margin(1e-12));
}

TEST_CASE("a shared edge clipped from either triangle gives the same new vertex", "[warped]") {
  // Edge a (inside) - b (outside), walked a -> b by one triangle and b -> a by the other.
  const glm::dvec4 a(0.3, -0.2, 0.7, 1.9), b(-0.4, 0.6, -2.5, 0.2), c1(1, 1, 1, 3), c2(-1, 1, 1, 3);
  std::array<WarpClipVertex, 4> out1, out2;
  REQUIRE(clip_near({vertex(a, 0), vertex(b, 1), vertex(c1, 2)}, out1) == 4);
  REQUIRE(clip_near({vertex(b, 0), vertex(a, 1), vertex(c2, 2)}, out2) == 4);
  // Triangle 1: a, crossing(a, b), crossing(c1, b), c1. Triangle 2: crossing(a, b), a, c2,
  // crossing(c2, b).
  CHECK(out1[1].p_clip == out2[0].p_clip);  // bit-identical, so no crack between them
}

TEST_CASE("NDC barycentrics become perspective-correct: weights proportional to 1/w", "[warped]") {
  // One whole triangle whose corners are at eye depths 1, 2 and 4. At its screen-space
  // centroid (u = v = 1/3) the surface weights are (1/1, 1/2, 1/4) / (7/4) and the eye
  // depth is 1 / ((1/1 + 1/2 + 1/4) / 3) = 12/7.
  WarpedMesh mesh;
  mesh.p_ndc = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 0}};
  mesh.w_clip = {1.0f, 2.0f, 4.0f};
  mesh.pieces = {{0, 1, 2}};
  mesh.prim = {17};
  mesh.corners = {-1};
  const WarpedHitPoint hit = warped_hit_point(mesh, 0, 1.0f / 3.0f, 1.0f / 3.0f);
  CHECK(hit.prim == 17);
  CHECK(hit.b1 == Approx((1.0 / 2.0) / (7.0 / 4.0)).epsilon(1e-6));
  CHECK(hit.b2 == Approx((1.0 / 4.0) / (7.0 / 4.0)).epsilon(1e-6));
  CHECK(hit.depth == Approx(12.0 / 7.0).epsilon(1e-6));
  // Not the screen-space weights: without the divide by w they would be 1/3 each.
  CHECK(std::abs(hit.b2 - 1.0 / 3.0) > 0.1);
}

TEST_CASE("a hit on a clipped piece names the original triangle and its weights", "[warped]") {
  // A piece whose corners stand for the original vertices 1, the midpoint of 1-2, and 2.
  WarpedMesh mesh;
  mesh.p_ndc = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  mesh.w_clip = {2.0f, 2.0f, 2.0f};  // equal w: screen weights are surface weights
  mesh.pieces = {{0, 1, 2}};
  mesh.prim = {5};
  mesh.corners = {0};
  mesh.corner_weights = {{0, 1, 0}, {0, 0.5, 0.5}, {0, 0, 1}};
  const WarpedHitPoint hit = warped_hit_point(mesh, 0, 0.5f, 0.25f);
  // Piece weights (0.25, 0.5, 0.25) -> original (0, 0.25 + 0.25, 0.25 + 0.25).
  CHECK(hit.prim == 5);
  CHECK(hit.b1 == Approx(0.5));
  CHECK(hit.b2 == Approx(0.5));
  CHECK(hit.depth == Approx(2.0));
}

TEST_CASE("the warped explainer crosses what the pinhole explainer crosses", "[warped]") {
  // The same pixel's ray before and after the warp: the same triangles at the same eye depth
  // (to float rounding in NDC), and each names the render's own hit. (Compared as sets: the
  // near box's bottom face lies in the floor's plane, so two crossings can tie in t.)
  // near_crossing.json's triangles are clipped at the near plane: pieces name their triangle.
  for (const char* name : {"warp_row.json", "near_crossing.json"}) {
    const Scene scene = load_scene(scene_path(name));
    const Frame frame = make_frame(scene, RenderOptions{});
    const EmbreeScene pinhole(frame, render_scene_options(frame, true));
    const WarpedScene warped(frame, render_scene_options(frame, true));
    std::size_t crossings = 0;
    for (int y = 10; y < frame.height(); y += 55)
      for (int x = 10; x < frame.width(); x += 55) {
        const ivec2 pixel(x, y);
        INFO(name << " " << pixel.x << "," << pixel.y);
        const raycast::RayExplanation a = raycast::explain_pixel(pinhole, pixel);
        const raycast::RayExplanation b = raycast::explain_pixel(warped, pixel, true);
        CHECK(b.warped);
        CHECK(b.matches_render);
        REQUIRE(a.crossings.size() == b.crossings.size());
        for (std::size_t i = 0; i < b.crossings.size(); ++i)
          if (i > 0) CHECK(b.crossings[i - 1].t_ndc <= b.crossings[i].t_ndc);
        const auto by_triangle = [](const raycast::Crossing& p, const raycast::Crossing& q) {
          return std::pair(p.object, p.prim) < std::pair(q.object, q.prim);
        };
        std::vector<raycast::Crossing> pa = a.crossings, pb = b.crossings;
        std::sort(pa.begin(), pa.end(), by_triangle);
        std::sort(pb.begin(), pb.end(), by_triangle);
        for (std::size_t i = 0; i < pa.size(); ++i) {
          CHECK(pa[i].object == pb[i].object);
          CHECK(pa[i].prim == pb[i].prim);
          CHECK(std::abs(pa[i].t - pb[i].t) <= 1e-4f * pa[i].t);
        }
        crossings += b.crossings.size();
        CHECK(b.objects.size() == frame.objects.size());  // every object, the missed ones too
      }
    CHECK(crossings > 10);
  }
}

TEST_CASE("warped-space hits match the perspective ray caster's, hit for hit", "[warped]") {
  // near_crossing: a wall and a box through the near plane (clipped pieces); checker_plane:
  // a floor receding to the horizon (w varies by 50x, so NDC barycentrics are far off).
  for (const char* name : {"near_crossing.json", "checker_plane.json", "overlap.json"}) {
    INFO(name);
    const Scene scene = load_scene(scene_path(name));
    RenderOptions options;
    const Frame frame = make_frame(scene, options);
    RaycastOptions ray_options;
    ray_options.robust = true;
    const HitBuffer reference = raycast::raycast(frame, ray_options);
    EmbreeSceneOptions scene_options = render_scene_options(frame, true);
    const WarpedScene warped(frame, scene_options);
    const HitBuffer hits = raycast_warped(warped);
    if (std::string(name) == "near_crossing.json") CHECK(warped.triangles_clipped() > 0);

    // The point each hit names, projected to the image, must be the pixel centre, for both
    // casters, and the two the same point, to a hundredth of a pixel (a sampling mistake such as
    // rays through pixel corners is half a pixel off). Not to a thousandth: in NDC a vertex close
    // to the eye lands far outside the image (checker_plane's near corners at w ~ 0.3 have
    // |x_ndc| ~ 40, where float resolves 4e-6, 6e-4 pixel at 320 wide), and Embree's float
    // barycentrics on such a huge warped triangle put the warped hit up to 3.2e-3 pixel off the
    // centre near the horizon (the pinhole caster, in world space: 5e-4).
    auto window_point = [&](const Hit& h) {
      const ShadedObject& object = frame.objects[std::size_t(h.object)];
      const uvec3& tri = object.indices(std::size_t(h.prim));
      const vec3 p_world = (1.0f - h.b1 - h.b2) * object.p_world[tri[0]] +
                           h.b1 * object.p_world[tri[1]] + h.b2 * object.p_world[tri[2]];
      return vec2(frame.camera.project(p_world));
    };
    int surface = 0, same = 0, different = 0;
    double max_px = 0.0, max_depth_rel = 0.0, max_a = 0.0, max_w = 0.0;
    for (int y = 0; y < frame.height(); ++y) {
      for (int x = 0; x < frame.width(); ++x) {
        const Hit& a = reference.at(x, y);
        const Hit& b = hits.at(x, y);
        if (a.background() && b.background()) continue;
        ++surface;
        if (a.object != b.object || a.prim != b.prim) {
          ++different;  // a tie on a shared edge or a crossing; compare classifies them
          continue;
        }
        ++same;
        max_px = std::max(max_px, double(glm::length(window_point(a) - window_point(b))));
        const vec2 centre(x + 0.5f, y + 0.5f);
        max_a = std::max(max_a, double(glm::length(window_point(a) - centre)));
        max_w = std::max(max_w, double(glm::length(window_point(b) - centre)));
        max_depth_rel = std::max(max_depth_rel, double(std::abs(a.depth - b.depth) / a.depth));
      }
    }
    INFO("surface pixels " << surface << ", same triangle " << same << ", different " << different
                           << ", max distance " << max_px << " px, max depth rel " << max_depth_rel
                           << ", off the pixel centre: pinhole " << max_a << " px, warped " << max_w
                           << " px");
    CHECK(surface > frame.width() * frame.height() / 10);
    CHECK(different <= std::max(3, surface / 1000));
    CHECK(max_a < 1e-2);
    CHECK(max_w < 1e-2);
    CHECK(max_px < 1e-2);
    CHECK(max_depth_rel < 2e-5);
  }
}

TEST_CASE("warped culling drops the back faces the shared facing names", "[warped]") {
  const Scene scene = load_scene(scene_path("overlap.json"));
  RenderOptions options;
  options.cull = CullMode::Back;
  const Frame frame = make_frame(scene, options);
  std::size_t back = 0, total = 0;
  for (const ShadedObject& object : frame.objects) {
    total += object.triangle_count();
    for (const TriangleOut& t : object.triangles) back += t.front_facing ? 0 : 1;
  }
  const WarpedScene warped(frame, render_scene_options(frame, false));
  CHECK(back > 0);
  CHECK(warped.triangles_culled() == back);
  CHECK(warped.triangles_kept() + warped.triangles_clipped() + warped.triangles_dropped() +
            warped.triangles_culled() ==
        total);
}
