// The compare logic on small hand-made AOV framebuffers whose right classes are known pixel by
// pixel: the geometry helpers, every class and kind (with a tiny scene of known triangles for
// the tie classes, and without one, by the image-based rules), the colour statistics, the
// gate, the per-term decomposition and the mutation catalogue.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/fragment_stage.h"
#include "common/frame.h"
#include "compare/classify.h"
#include "compare/color_stats.h"
#include "compare/compare.h"
#include "compare/depth_precision.h"
#include "compare/geometry.h"
#include "compare/mutations.h"
#include "compare/shading_ties.h"
#include "compare/terms.h"

using namespace rayster;
using namespace rayster::compare;

namespace {

// The test scene: the eye at the origin looking down -z, fovy 90, an 8x8 image, so that at
// eye depth d the image spans [-d, d] in x and y and pixel centre (i + 0.5, j + 0.5) looks
// along ((i + 0.5) / 4 - 1, 1 - (j + 0.5) / 4, -1).
//
//   object 0 "quad", at depth 2, corners on the pixel centres (1.5, 1.5) .. (6.5, 6.5):
//     T0 = (P00, P10, P01): below the diagonal (pixels with y > x)
//     T1 = (P10', P11, P01'): above it (y < x); P10', P01' are split copies of P10, P01
//        (same positions, other indices), so T0 and T1 share their diagonal by position only
//     T2 = (P11'', Q1, Q2): a sliver right of the quad sharing only the corner P11 with T1
//     the diagonal runs through the centres of pixels (1, 1) .. (6, 6)
//   object 1 "wall", at depth 3, behind the quad's left half (pixel columns 0-3)
//   object 2 "slope", the plane z = -2 - (x - 0.25), crossing the quad's plane along x = 0.25,
//     which is pixel column 4's centre line
constexpr int kSize = 8;

Object make_object(const std::string& name, std::vector<vec3> positions,
                   std::vector<uvec3> triangles) {
  Object o;
  o.name = name;
  o.mesh.positions = std::move(positions);
  o.mesh.normals.assign(o.mesh.positions.size(), vec3(0.0f, 0.0f, 1.0f));
  o.mesh.texcoords.assign(o.mesh.positions.size(), vec2(0.0f));
  o.mesh.triangles = std::move(triangles);
  return o;
}

Scene test_scene() {
  Scene s;
  s.image.width = kSize;
  s.image.height = kSize;
  s.camera.eye = vec3(0.0f);
  s.camera.center = vec3(0.0f, 0.0f, -1.0f);
  s.camera.up = vec3(0.0f, 1.0f, 0.0f);
  s.camera.fovy = 90.0f;
  s.camera.near = 0.5f;
  s.camera.far = 10.0f;
  s.materials = {Material{}};
  const float z = -2.0f, e = 1.25f;
  const vec3 p00(-e, -e, z), p10(e, -e, z), p11(e, e, z), p01(-e, e, z);
  s.objects.push_back(make_object(
      "quad", {p00, p10, p01, p10, p11, p01, p11, vec3(1.75f, 1.25f, z), vec3(1.75f, 1.75f, z)},
      {uvec3(0, 1, 2), uvec3(3, 4, 5), uvec3(6, 7, 8)}));
  s.objects.push_back(make_object(
      "wall", {vec3(-4, -4, -3), vec3(-0.25f, -4, -3), vec3(-0.25f, 4, -3), vec3(-4, 4, -3)},
      {uvec3(0, 1, 2), uvec3(0, 2, 3)}));
  s.objects.push_back(make_object(
      "slope", {vec3(-0.75f, -2, -1), vec3(1.25f, -2, -3), vec3(0.25f, 2, -2)}, {uvec3(0, 1, 2)}));
  return s;
}

// What a correct renderer sees at each pixel of the test scene.
Hit truth(int x, int y) {
  Hit h;
  const bool in_quad = x >= 1 && x <= 6 && y >= 1 && y <= 6;
  if (in_quad) {
    h.object = 0;
    h.prim = y >= x ? 0 : 1;  // on the diagonal either would do; say T0
    h.depth = 2.0f;
  } else if (x <= 3) {
    h.object = 1;
    h.prim = 0;
    h.depth = 3.0f;
  }
  return h;
}

Framebuffer framebuffer_of_truth() {
  Framebuffer fb(kSize, kSize, vec3(0.0f));
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Hit h = truth(x, y);
      const std::size_t i = fb.index(x, y);
      fb.object_id[i] = h.object;
      fb.prim_id[i] = h.prim;
      fb.z[i] = h.depth;
      if (!h.background()) fb.color[i] = vec4(0.5f, 0.5f, 0.5f, 1.0f);
    }
  }
  return fb;
}

void set(Framebuffer& fb, int x, int y, int object, int prim, float depth) {
  const std::size_t i = fb.index(x, y);
  fb.object_id[i] = object;
  fb.prim_id[i] = prim;
  fb.z[i] = depth;
  fb.color[i] = object < 0 ? vec4(0.0f) : vec4(0.5f, 0.5f, 0.5f, 1.0f);
}

Detail at(const Classification& c, int x, int y) {
  return c.detail[std::size_t(y) * std::size_t(c.width) + std::size_t(x)];
}

RenderOptions options() {
  RenderOptions o;
  o.threads = 1;
  return o;
}

}  // namespace

TEST_CASE("clipping keeps the part of a triangle in front of the near plane", "[compare]") {
  const Scene scene = test_scene();
  const Camera camera(scene.camera, kSize, kSize);
  auto clip = [&](vec3 p_eye) { return dvec4(camera.projection() * vec4(p_eye, 1.0f)); };
  // In front: three corners, where the viewport puts them.
  const dvec4 front[3] = {clip({-1.25f, -1.25f, -2}), clip({1.25f, -1.25f, -2}),
                          clip({-1.25f, 1.25f, -2})};
  const ImagePolygon t = clip_and_project(front, camera);
  REQUIRE(t.count == 3);
  CHECK(t.v[0].x == Approx(1.5));
  CHECK(t.v[0].y == Approx(6.5));
  CHECK(t.v[2].y == Approx(1.5));
  // Across the near plane (depth 0.5): one corner behind the eye becomes two on the plane.
  const dvec4 across[3] = {clip({0, 0, -2}), clip({1, 0, -2}), clip({0, 0, 1})};
  CHECK(clip_and_project(across, camera).count == 4);
  // Entirely nearer than near: nothing.
  const dvec4 behind[3] = {clip({0, 0, -0.1f}), clip({1, 0, -0.1f}), clip({0, 1, 0.5f})};
  CHECK(clip_and_project(behind, camera).count == 0);
}

TEST_CASE("distances to segments and polygon boundaries, and inside for either winding",
          "[compare]") {
  CHECK(distance_to_segment({0, 1}, {-1, 0}, {1, 0}) == Approx(1.0));
  CHECK(distance_to_segment({3, 0}, {-1, 0}, {1, 0}) == Approx(2.0));  // past the end
  ImagePolygon square;
  square.count = 4;
  square.v = {dvec2(0, 0), dvec2(2, 0), dvec2(2, 2), dvec2(0, 2)};
  CHECK(distance_to_boundary({1, 0.5}, square) == Approx(0.5));
  CHECK(inside({1, 1}, square));
  std::swap(square.v[1], square.v[3]);  // the other winding
  CHECK(inside({1, 1}, square));
  CHECK_FALSE(inside({3, 1}, square));
  CHECK(distance_to_boundary({0, 0}, ImagePolygon{}) == kFar);
}

TEST_CASE("triangles share corners by index or by position (split vertices)", "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  CHECK(g.shared_corners(0, 0, 1).count == 2);  // the diagonal, by position only
  CHECK(g.shared_corners(0, 1, 2).count == 1);  // the corner P11
  CHECK(g.shared_corners(0, 0, 2).count == 0);
  // Outline edges: those no triangle of the same facing shares. T0's diagonal (edge 1) is
  // inside the quad, so is T1's (edge 2); their other edges are the quad's outline.
  const unsigned planes = (1u << kNearPlane) | (1u << kFarPlane);
  CHECK(g.outline_edges(0, 0) == (planes | 0b101u));
  CHECK(g.outline_edges(0, 1) == (planes | 0b011u));
  CHECK(g.outline_edges(0, 2) == (planes | 0b111u));
  CHECK(g.contains(0, 2));
  CHECK_FALSE(g.contains(0, 3));
  CHECK_FALSE(g.contains(3, 0));
  // A plane facing the eye changes depth slowly; the slope much faster.
  CHECK(g.depth_gradient(0, 0, {4.5, 5.5}) < 0.05);
  CHECK(g.depth_gradient(2, 0, {4.5, 5.5}) > 0.3);
}

TEST_CASE("identical AOVs agree everywhere, background included", "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const Framebuffer a = framebuffer_of_truth();
  const Classification c = classify(a, a, &g, kTolerances, 1);
  CHECK(c.count(PixelClass::Agree) == c.pixel_count());
  CHECK(at(c, 7, 7) == Detail::BothBackground);
  CHECK(at(c, 3, 5) == Detail::SameTriangle);
  CHECK(c.covered == 36 + 14);  // the quad, and the wall in columns 0-3 around it
}

TEST_CASE("every class and kind on the pixels where it belongs, checked against the scene",
          "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  set(b, 3, 3, 0, 1, 2.0f);        // on the diagonal: T1 instead of T0
  set(b, 6, 1, 0, 2, 2.0f);        // on the corner P11 (a: T1): T2, which shares only that corner
  set(b, 5, 3, 0, 0, 2.0f);        // above the diagonal, two pixels off it: T0 instead of T1
  set(b, 2, 5, 0, 2, 2.0f);        // T2, which has no corner in common with T0
  set(b, 6, 4, -1, -1, INFINITY);  // on the quad's right edge (x = 6.5): background
  set(b, 7, 4, 0, 1, 2.0f);        // right of the quad: b covers a pixel nobody should
  set(b, 1, 4, 1, 0, 3.0f);        // on the quad's left edge: b sees the wall behind it
  set(b, 2, 4, 1, 0, 3.0f);        // a pixel inside the quad: the wall cannot be in front
  set(b, 4, 5, 2, 0, 2.0f);        // on the line where the slope crosses the quad: equal depth
  set(b, 5, 4, 2, 0, 2.8f);        // the slope one column off the crossing, 0.8 further away
  set(b, 3, 6, 0, 0, 2.1f);        // the same triangle 5% further away
  set(b, 4, 6, 0, 0, 2.0f * (1.0f + 1e-6f));  // ... and a float's worth further: equal

  const Classification c = classify(a, b, &g, kTolerances, 1);
  CHECK(c.geometry_checked);
  CHECK(at(c, 3, 3) == Detail::SharedEdge);
  CHECK(at(c, 6, 1) == Detail::SharedVertex);
  CHECK(at(c, 5, 3) == Detail::OtherTriangle);
  CHECK(at(c, 2, 5) == Detail::OtherTriangle);
  CHECK(at(c, 6, 4) == Detail::SilhouetteA);
  CHECK(at(c, 7, 4) == Detail::CoverageB);
  CHECK(at(c, 1, 4) == Detail::SilhouetteOverA);
  CHECK(at(c, 2, 4) == Detail::OtherObject);
  CHECK(at(c, 4, 5) == Detail::Crossing);
  CHECK(at(c, 5, 4) == Detail::OtherObject);
  CHECK(at(c, 3, 6) == Detail::Depth);
  CHECK(at(c, 4, 6) == Detail::SameTriangle);
  CHECK(c.count(PixelClass::EdgeTie) == 2);
  CHECK(c.count(PixelClass::SilhouetteTie) == 2);
  CHECK(c.count(PixelClass::CrossingTie) == 1);
  CHECK(c.count(PixelClass::Mismatch) == 6);
  CHECK(c.max_tie_distance_px < 1e-4);
  // The same with the sides swapped: the kinds that name a side swap too.
  const Classification s = classify(b, a, &g, kTolerances, 1);
  CHECK(at(s, 6, 4) == Detail::SilhouetteB);
  CHECK(at(s, 7, 4) == Detail::CoverageA);
  CHECK(at(s, 1, 4) == Detail::SilhouetteOverB);
}

TEST_CASE("seeing past a surface through an edge inside it is a crack, not a tie", "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  set(b, 4, 4, -1, -1, INFINITY);  // on the quad's diagonal: background through the quad
  set(b, 2, 2, 1, 0, 3.0f);        // on the diagonal again: the wall behind the quad
  const Classification c = classify(a, b, &g, kTolerances, 1);
  CHECK(at(c, 4, 4) == Detail::CrackInB);
  CHECK(at(c, 2, 2) == Detail::CrackInB);
  CHECK(class_of(Detail::CrackInB) == PixelClass::Mismatch);
  CHECK(at(classify(b, a, &g, kTolerances, 1), 4, 4) == Detail::CrackInA);
}

TEST_CASE("a surface cut by the near plane has an outline where its depth is near", "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  // Pretend the slope reaches the near plane at pixel (4, 5): a sees it there at depth near,
  // b (which clipped it a hair earlier) the quad behind it.
  set(a, 4, 5, 2, 0, scene.camera.near * (1.0f + 1e-6f));
  const Classification c = classify(a, b, &g, kTolerances, 1);
  CHECK(at(c, 4, 5) == Detail::SilhouetteOverA);
  // At depth 1 (not near), the same pair is a mismatch: the slope does not reach the pixel's
  // outline there.
  set(a, 4, 5, 2, 0, 1.0f);
  CHECK(at(classify(a, b, &g, kTolerances, 1), 4, 5) == Detail::OtherObject);
}

TEST_CASE("without a scene the ties follow the image-based rules", "[compare]") {
  const Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  set(b, 3, 3, 0, 1, 2.0f);        // T1 instead of T0 on the diagonal: both show both nearby
  set(b, 2, 5, 0, 2, 2.0f);        // T2 appears nowhere near in a: a mismatch
  set(b, 6, 4, -1, -1, INFINITY);  // the quad's outline: background next door in a
  set(b, 7, 4, 0, 1, 2.0f);        // coverage... but b's own neighbour (6, 4) is T1 in a: outline
  set(b, 4, 4, -1, -1, INFINITY);  // a hole in the middle of the quad: coverage
  const Classification c = classify(a, b, nullptr, kTolerances, 1);
  CHECK_FALSE(c.geometry_checked);
  CHECK(at(c, 3, 3) == Detail::NearbyTriangle);
  CHECK(at(c, 2, 5) == Detail::OtherTriangle);
  CHECK(at(c, 6, 4) == Detail::SilhouetteA);
  CHECK(at(c, 7, 4) == Detail::SilhouetteB);  // the weakness docs/compare.md warns about
  CHECK(at(c, 4, 4) == Detail::CoverageA);
}

TEST_CASE("AOVs that name triangles the scene does not have are bad input", "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  set(b, 2, 2, 0, 9, 2.0f);
  CHECK_THROWS_AS(classify(a, b, &g, kTolerances, 1), InputError);
  const Framebuffer small(4, 4, vec3(0.0f));
  CHECK_THROWS_AS(classify(a, small, nullptr, kTolerances, 1), InputError);
}

TEST_CASE("depths are equal within the relative tolerance, more on steep surfaces", "[compare]") {
  const Tolerances& t = kTolerances;
  CHECK(depths_equal(2.0, 2.0 * (1.0 + 0.5 * t.depth_rel), t));
  CHECK_FALSE(depths_equal(2.0, 2.0 * (1.0 + 2.0 * t.depth_rel), t));
  CHECK(depths_equal(2.0, 2.0 * (1.0 + 2.0 * t.depth_rel), t, 1.0));  // 1 unit per pixel
  CHECK_FALSE(depths_equal(2.0, INFINITY, t));
}

TEST_CASE("the colour statistics cover the agreeing pixels only", "[compare]") {
  Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  b.color[b.index(3, 5)].x += 0.01f;    // agreeing, over the bound (1/255)
  b.color[b.index(5, 2)].y += 0.002f;   // agreeing, under it
  set(b, 5, 3, 0, 0, 2.0f);             // not agreeing (another triangle) ...
  b.color[b.index(5, 3)] = vec4(1.0f);  // ... so its colour is not compared
  const Classification c = classify(a, b, nullptr, kTolerances, 1);
  const std::size_t agree = c.count(Detail::SameTriangle);
  ColorDifference d = color_difference(a, b, c, kTolerances, 1);
  const ColorStats& s = d.stats;
  CHECK(s.pixels == agree);
  CHECK(s.max == Approx(0.01).epsilon(1e-4));
  CHECK(s.max_at == ivec2(3, 5));
  CHECK(s.over_bound == 1);
  const double rms = std::sqrt((0.01 * 0.01 + 0.002 * 0.002) / (3.0 * double(agree)));
  CHECK(s.rms == Approx(rms).epsilon(1e-3));
  CHECK(s.psnr_db == Approx(20.0 * std::log10(1.0 / rms)).epsilon(1e-3));
  add_per_pixel(d, a, 1);
  const auto* px = static_cast<const float*>(d.per_pixel.localpixels());
  CHECK(px[a.index(5, 2)] == Approx(0.002).epsilon(1e-3));
  CHECK(px[a.index(5, 3)] == 0.0f);  // not compared
}

TEST_CASE("the gate passes identical AOVs and fails on one mismatch or one bright pixel",
          "[compare]") {
  const Framebuffer a = framebuffer_of_truth();
  CompareInput in;
  in.a.fb = &a;
  in.b.fb = &a;
  in.threads = 1;
  CompareResult r = run_compare(in);
  CHECK(r.agree);
  CHECK(r.worst.empty());
  CHECK(std::isinf(r.color.stats.psnr_db));

  Framebuffer b = framebuffer_of_truth();
  set(b, 2, 5, 0, 2, 2.0f);
  in.b.fb = &b;
  r = run_compare(in);
  CHECK_FALSE(r.agree);
  REQUIRE_FALSE(r.worst.empty());
  CHECK(r.worst.front().p == ivec2(2, 5));
  CHECK(r.worst.front().detail == Detail::OtherTriangle);

  Framebuffer bright = framebuffer_of_truth();
  bright.color[bright.index(3, 5)].z += 2.0f / 255.0f;
  in.b.fb = &bright;
  r = run_compare(in);
  CHECK_FALSE(r.agree);
  const auto failed =
      std::count_if(r.checks.begin(), r.checks.end(), [](const Check& k) { return !k.pass; });
  CHECK(failed == 2);  // colour max and colour RMS
}

TEST_CASE("the worst pixels are spread out, mismatches first", "[compare]") {
  Framebuffer a(64, 64, vec3(0.0f));
  Framebuffer b(64, 64, vec3(0.0f));
  for (int x = 0; x < 64; ++x) set(b, x, 10, 0, 0, 1.0f);  // a row of coverage mismatches
  const Classification c = classify(a, b, nullptr, kTolerances, 1);
  ColorDifference d = color_difference(a, b, c, kTolerances, 1);
  add_per_pixel(d, a, 1);
  const std::vector<WorstPixel> w = worst_pixels(c, d);
  REQUIRE(w.size() == std::size_t(kWorstMismatches));
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j) CHECK(std::abs(w[i].p.x - w[j].p.x) >= 10);
}

TEST_CASE("re-shaded per-term colours add up to the rendered colour", "[compare]") {
  Scene scene = test_scene();
  Light light;
  light.position = vec4(1.0f, 2.0f, 1.0f, 1.0f);
  light.ambient = vec4(0.1f, 0.1f, 0.1f, 1.0f);
  light.diffuse = vec4(0.5f, 0.4f, 0.3f, 1.0f);
  light.specular = vec4(0.3f, 0.3f, 0.3f, 1.0f);
  Light dim;  // a directional light from the eye
  dim.diffuse = vec4(0.2f, 0.2f, 0.2f, 1.0f);
  dim.specular = vec4(0.1f, 0.1f, 0.1f, 1.0f);
  scene.lights = {light, dim};
  scene.materials[0].specular = vec4(0.2f, 0.2f, 0.2f, 1.0f);
  scene.materials[0].shininess = 10.0f;
  scene.materials[0].diffuse = vec4(0.4f, 0.4f, 0.4f, 1.0f);
  Hit hit;
  hit.object = 0;
  hit.prim = 0;
  hit.b1 = 0.3f;
  hit.b2 = 0.2f;
  hit.depth = 2.0f;
  for (ShadingMode mode : {ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong}) {
    RenderOptions o = options();
    o.shading = mode;
    const Frame frame(scene, o);
    const std::vector<vec3> terms = hit_terms(frame, hit, false);
    REQUIRE(terms.size() == 2 + 3 * 2);
    vec3 sum(0.0f);
    for (const vec3& t : terms) sum += t;
    const vec4 color = shade_hit(frame, hit).color;  // no clamping happens with these values
    INFO(to_string(mode));
    CHECK(sum.x == Approx(color.x).margin(1e-5));
    CHECK(sum.y == Approx(color.y).margin(1e-5));
    CHECK(sum.z == Approx(color.z).margin(1e-5));
  }
}

TEST_CASE("the mutation catalogue names each mutation once and sets only its renderer",
          "[compare]") {
  std::set<std::string_view> names;
  for (const Mutation& m : mutation_catalogue()) {
    CHECK(names.insert(m.name).second);
    const MutatedOptions o = apply(&m, RenderOptions{}, raster::RasterOptions{});
    const bool raycast_changed =
        o.raycast.mutations.pixel_corner_rays || o.raycast.mutations.no_near_clip;
    const bool raster_changed =
        o.raster.interp != Interpolation::Perspective || !o.raster_only.depth_test;
    CHECK(raycast_changed == (m.renderer == "raycast"));
    CHECK(raster_changed == (m.renderer == "raster"));
  }
  CHECK(names.count("affine") == 1);
  CHECK(names.count("pixel-corner") == 1);
  CHECK(names.count("no-depth-test") == 1);
  CHECK(names.count("no-near-clip") == 1);
  CHECK_THROWS_AS(find_mutation("no-such-thing"), InputError);
  // Without a mutation, --interp affine still reaches the rasterizer only.
  RenderOptions base;
  base.interp = Interpolation::Affine;
  const MutatedOptions o = apply(nullptr, base, raster::RasterOptions{});
  CHECK(o.raycast.interp == Interpolation::Perspective);
  CHECK(o.raster.interp == Interpolation::Affine);
}

TEST_CASE("the negative suite runs every mutation of the catalogue", "[compare]") {
  std::ifstream in(std::string(RAYSTER_TEST_DIR) + "/equivalence.cmake");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const auto begin = s.find("set(RAYSTER_MUTATIONS ");
  REQUIRE(begin != std::string::npos);
  const std::string list = s.substr(begin, s.find(')', begin) - begin) + " ";
  std::size_t listed = 0;
  for (const Mutation& m : mutation_catalogue()) {
    INFO(m.name);
    const std::string word = std::string(" ").append(m.name).append(" ");
    CHECK(list.find(word) != std::string::npos);
    ++listed;
  }
  // ... and nothing else: one name per catalogue entry.
  CHECK(std::count(list.begin(), list.end(), ' ') == std::ptrdiff_t(listed) + 1);
}

TEST_CASE("a colour jump at one and the same point is a shading tie, at two points it is not",
          "[compare]") {
  const Scene scene = test_scene();
  const Frame frame(scene, options());
  Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  HitBuffer ha(kSize, kSize), hb(kSize, kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      ha.set(x, y, truth(x, y));
      hb.set(x, y, truth(x, y));
    }
  // Pixel (2, 5) on T0: both hits at the same barycentrics, but b's colour jumped (as at a
  // texel boundary under nearest filtering).
  ha.b1[ha.index(2, 5)] = hb.b1[hb.index(2, 5)] = 0.2f;
  ha.b2[ha.index(2, 5)] = 0.3f;
  hb.b2[hb.index(2, 5)] = 0.3f + 1e-7f;
  b.color[b.index(2, 5)].x = 0.9f;
  // Pixel (3, 5): the same jump, but b's point is a pixel away: a real difference.
  ha.b1[ha.index(3, 5)] = 0.2f;
  hb.b1[hb.index(3, 5)] = 0.4f;
  b.color[b.index(3, 5)].x = 0.9f;
  CHECK(hit_separation_px(frame, ha.at(2, 5), frame, hb.at(2, 5)) < 1e-5);
  CHECK(hit_separation_px(frame, ha.at(3, 5), frame, hb.at(3, 5)) > 0.5);

  CompareInput in;
  in.a = {"a", "", &a, &frame, &ha, ""};
  in.b = {"b", "", &b, &frame, &hb, ""};
  in.threads = 1;
  const CompareResult r = run_compare(in);
  CHECK(at(r.classes, 2, 5) == Detail::ShadingTie);
  CHECK(at(r.classes, 3, 5) == Detail::SameTriangle);
  CHECK(r.color.stats.max == Approx(0.4).epsilon(1e-4));  // (3, 5) only: the tie is not compared
  CHECK(r.color.stats.max_at == ivec2(3, 5));
  CHECK_FALSE(r.agree);
  REQUIRE(r.terms);                   // the hits give the per-term maps too
  CHECK(r.terms->names.size() == 2);  // emission and global ambient: the scene has no lights
}

namespace {

// The test scene with coincident surfaces added (docs/compare.md, "Classes", coplanar ties):
//   object 0 "quad" gains T3, the same triangle as T0 (a duplicated face), and T4, T0 with
//     its winding reversed;
//   object 3 "twin", a separate object whose one triangle is T0 again (two objects on one plane);
//   object 4 "lifted", T0 a hundredth of a unit nearer the eye: parallel, not coplanar.
Scene coplanar_scene() {
  Scene s = test_scene();
  Object& quad = s.objects[0];
  quad.mesh.triangles.push_back(uvec3(0, 1, 2));
  quad.mesh.triangles.push_back(uvec3(0, 2, 1));
  const float z = -2.0f, e = 1.25f;
  s.objects.push_back(
      make_object("twin", {vec3(-e, -e, z), vec3(e, -e, z), vec3(-e, e, z)}, {uvec3(0, 1, 2)}));
  const float zl = z + 0.01f;
  s.objects.push_back(make_object("lifted", {vec3(-e, -e, zl), vec3(e, -e, zl), vec3(-e, e, zl)},
                                  {uvec3(0, 1, 2)}));
  return s;
}

}  // namespace

TEST_CASE("triangles on one plane are coplanar, whatever their object or winding", "[compare]") {
  const Scene scene = coplanar_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const double rel = kTolerances.coplanar_rel;
  CHECK(g.coplanar(0, 0, 0, 3, rel));        // duplicated face
  CHECK(g.coplanar(0, 0, 0, 4, rel));        // reversed winding
  CHECK(g.coplanar(0, 0, 0, 1, rel));        // the other half of the quad (adjacent, same plane)
  CHECK(g.coplanar(0, 0, 3, 0, rel));        // another object on the same plane
  CHECK_FALSE(g.coplanar(0, 0, 4, 0, rel));  // 0.01 nearer: parallel planes
  CHECK_FALSE(g.coplanar(0, 0, 2, 0, rel));  // the slope crosses the quad
  // A duplicate of T0 does not make T0's outline edges inner edges (it does not continue the
  // surface); the reversed copy, of the other facing, does not either.
  const unsigned planes = (1u << kNearPlane) | (1u << kFarPlane);
  CHECK(g.outline_edges(0, 0) == (planes | 0b101u));
}

TEST_CASE("coincident surfaces are coplanar ties, crossing ones still crossing ties", "[compare]") {
  const Scene scene = coplanar_scene();
  const Frame frame(scene, options());
  const SceneGeometry g(frame, kTolerances.position_rel);
  const Framebuffer a = framebuffer_of_truth();  // T0 below the diagonal
  Framebuffer b = framebuffer_of_truth();
  set(b, 2, 5, 0, 3, 2.0f);          // the duplicated face
  set(b, 2, 4, 0, 4, 2.0f);          // the reversed copy
  set(b, 3, 5, 3, 0, 2.0f);          // the twin object on the same plane
  set(b, 1, 3, 3, 0, 2.0f);          // ... on T0's outline edge (x = 1.5): still coplanar
  set(b, 4, 5, 2, 0, 2.0f);          // the slope where it crosses the quad: a crossing
  set(b, 3, 6, 4, 0, 2.0f - 0.01f);  // the lifted copy, in front: not a tie
  const Classification c = classify(a, b, &g, kTolerances, 1);
  CHECK(at(c, 2, 5) == Detail::Coplanar);
  CHECK(at(c, 2, 4) == Detail::Coplanar);
  CHECK(at(c, 3, 5) == Detail::Coplanar);
  CHECK(at(c, 1, 3) == Detail::Coplanar);
  CHECK(at(c, 4, 5) == Detail::Crossing);
  CHECK(at(c, 3, 6) == Detail::OtherObject);
  CHECK(c.count(PixelClass::CoplanarTie) == 4);
  CHECK(c.count(PixelClass::CrossingTie) == 1);
  CHECK(c.count(PixelClass::EdgeTie) == 0);  // the duplicate is no longer an "edge tie"
  CHECK(class_of(Detail::Coplanar) == PixelClass::CoplanarTie);
  CHECK(key(PixelClass::CoplanarTie) == "coplanar_tie");
  // Without a scene there is no plane to check: the image-based rules as before.
  const Classification plain = classify(a, b, nullptr, kTolerances, 1);
  CHECK(plain.count(PixelClass::CoplanarTie) == 0);
}

TEST_CASE("coplanar ties pass the gate when their colours agree, and fail it when they do not",
          "[compare]") {
  const Scene scene = coplanar_scene();
  const Frame frame(scene, options());
  const Framebuffer a = framebuffer_of_truth();
  Framebuffer b = framebuffer_of_truth();
  // A whole area of coincident surfaces: every pixel of T0 (below the diagonal) from the twin.
  std::size_t twin = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      if (truth(x, y).object == 0 && truth(x, y).prim == 0 && y > x) {
        set(b, x, y, 3, 0, 2.0f);
        ++twin;
      }
  CompareInput in;
  in.a.fb = &a;
  in.b.fb = &b;
  in.geometry = &frame;
  in.threads = 1;
  CompareResult r = run_compare(in);
  CHECK(r.classes.count(Detail::Coplanar) == twin);
  CHECK(twin > 10);  // far more than any tie fraction of 50 covered pixels allows
  CHECK(r.agree);
  CHECK(r.coplanar_color.pixels == twin);
  CHECK(r.coplanar_color.max == 0.0);

  // The twin in another colour (another material): which surface each renderer reports now
  // shows, and the gate fails on that check alone.
  b.color[b.index(2, 5)] = vec4(0.9f, 0.1f, 0.1f, 1.0f);
  r = run_compare(in);
  CHECK_FALSE(r.agree);
  CHECK(r.coplanar_color.max == Approx(0.4).epsilon(1e-4));
  CHECK(r.coplanar_color.max_at == ivec2(2, 5));
  std::vector<std::string> failed;
  for (const Check& k : r.checks)
    if (!k.pass) failed.push_back(k.name);
  CHECK(failed == std::vector<std::string>{"coplanar tie colours"});
  CHECK(r.color.stats.max == 0.0);  // the agreeing pixels' colours are untouched
}

TEST_CASE("the depth-precision diagnosis: window depth rounding to the far value", "[compare]") {
  Scene scene = test_scene();
  {
    const Frame frame(scene, options());
    const Camera& camera = frame.camera;
    CHECK(window_depth(camera, scene.camera.near) == Approx(0.0).margin(1e-6));
    CHECK(window_depth(camera, scene.camera.far) == Approx(1.0));
    CHECK(window_depth(camera, 2.0) < window_depth(camera, 3.0));
  }
  const Framebuffer a = framebuffer_of_truth();
  const Framebuffer empty(kSize, kSize, vec3(0.0f));  // a rasterizer that drew nothing
  CompareInput in;
  in.a.fb = &a;
  in.b.fb = &empty;
  in.threads = 1;

  // near 0.5, far 10: the depths are far apart in window depth; the coverage mismatches are
  // not the z-buffer's doing.
  {
    const Frame frame(scene, options());
    in.geometry = &frame;
    const CompareResult r = run_compare(in);
    REQUIRE(r.depth_precision);
    CHECK(r.depth_precision->at_far == 0);
    CHECK_FALSE(r.depth_precision->limits());
    CHECK(r.depth_precision->ratio == Approx(20.0));
  }
  // near 1e-9, far 1e9: at depths 2 and 3, window depth is 1 - 5e-10 or so, 1.0 as a float:
  // every covered pixel, and so every mismatch, is the z-buffer's precision.
  scene.camera.near = 1e-9f;
  scene.camera.far = 1e9f;
  {
    const Frame frame(scene, options());
    CHECK(window_depth(frame.camera, 2.0) == 1.0f);
    in.geometry = &frame;
    const CompareResult r = run_compare(in);
    REQUIRE(r.depth_precision);
    const DepthPrecision& p = *r.depth_precision;
    CHECK(p.covered == 50);
    CHECK(p.at_far == 50);
    CHECK(p.mismatches == r.classes.count(PixelClass::Mismatch));
    CHECK(p.explained == p.mismatches);
    CHECK(p.limits());
    CHECK(p.ratio == Approx(1e18).epsilon(1e-6));
    CHECK(describe(p).find("cannot separate") != std::string::npos);
    CHECK_FALSE(r.agree);
  }
  // Two surfaces whose window depths are a float or two apart cannot be ordered by a
  // z-buffer: a sees the quad (depth 2), b the wall behind it (depth 3), at near 5e-7, where
  // z_w is about 1 - 2.5e-7 and 1 - 1.7e-7 (a float step below 1 is 6e-8).
  scene.camera.near = 5e-7f;
  scene.camera.far = 1e4f;
  {
    const Frame frame(scene, options());
    const float z2 = window_depth(frame.camera, 2.0), z3 = window_depth(frame.camera, 3.0);
    const auto up = [](float v, int n) {
      for (int k = 0; k < n; ++k) v = std::nextafter(v, 2.0f);
      return v;
    };
    REQUIRE(up(z3, 2) < 1.0f);  // more than two floats below 1: not "at the far value"
    REQUIRE(z2 < z3);
    REQUIRE(up(z2, 2) >= z3);  // within two floats of each other
    Framebuffer b = framebuffer_of_truth();
    set(b, 2, 4, 1, 0, 3.0f);  // b sees the wall through the quad
    in.b.fb = &b;
    in.geometry = &frame;
    const CompareResult r = run_compare(in);
    REQUIRE(r.depth_precision);
    CHECK(r.classes.count(PixelClass::Mismatch) == 1);
    CHECK(r.depth_precision->merged == 1);
    CHECK(r.depth_precision->explained == 1);
    CHECK(r.depth_precision->limits());
  }
}
