// raster/reference.cpp, the z-buffer loop as the slide reads it, against the render's fast
// loop (raster/raster.h: bins, tiles, 8 pixels at a time): the same visibility buffer, bit
// for bit, on every scene of scenes/ and of the tests' scenes, in both interpolation modes,
// with and without the depth test; and the fast loop's image does not depend on its bin size.
// Counters of the reference loop against a scene counted by hand.
#include <algorithm>
#include <bit>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/scene_loader.h"
#include "raster/raster.h"
#include "raster/reference.h"
#include "tests/scene_files.h"

using namespace rayster;
using namespace rayster::raster;

namespace {

Scene scene_at(const std::string& path, int width, int height) {
  Scene scene = load_scene(path);
  scene.image.width = width;
  scene.image.height = height;
  return scene;
}

// The number of pixels whose hits differ in any field (bit for bit).
std::size_t differing_pixels(const HitBuffer& a, const HitBuffer& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Hit p = a[i], q = b[i];
    const auto bits = [](float f) { return std::bit_cast<std::uint32_t>(f); };
    if (p.object != q.object || p.prim != q.prim || bits(p.depth) != bits(q.depth) ||
        bits(p.b1) != bits(q.b1) || bits(p.b2) != bits(q.b2))
      ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("the reference z-buffer loop gives the fast loop's hits bit for bit on every scene",
          "[raster][reference]") {
  const std::vector<std::string> scenes = rayster::testing::all_scene_files();
  REQUIRE(scenes.size() >= 20);
  for (const std::string& path : scenes) {
    // 203x117: not a multiple of the bins or of rasterize.cpp's blocks of 8 pixels.
    for (const auto& [w, h] : {std::pair{320, 240}, std::pair{203, 117}}) {
      for (const Interpolation interp : {Interpolation::Perspective, Interpolation::Affine}) {
        for (const bool depth_test : {true, false}) {
          INFO(path << " " << w << "x" << h << " " << to_string(interp)
                    << (depth_test ? "" : " --no-depth-test"));
          const Scene scene = scene_at(path, w, h);
          RenderOptions ro;
          ro.interp = interp;
          ro.cull = depth_test ? CullMode::None : CullMode::Back;  // both culling modes too
          const Frame frame = make_frame(scene, ro);
          RasterOptions options;
          options.depth_test = depth_test;
          const HitBuffer reference = rasterize_reference(frame, options);
          const HitBuffer fast = rasterize(frame, options);
          CHECK(differing_pixels(reference, fast) == 0);
          std::size_t covered = 0;
          for (std::size_t i = 0; i < reference.size(); ++i)
            covered += reference.object[i] != kBackground;
          CHECK(covered > 0);  // every scene shows something
        }
      }
    }
  }
}

TEST_CASE("the reference loop honours --order: the fast loop's hits in every order",
          "[raster][reference][order]") {
  // Without the depth test the last triangle drawn wins, so the order shows in most pixels;
  // with it, only where two fragments tie. Either way both loops must agree bit for bit.
  for (const char* name : {"overlap.json", "interpenetrating.json", "warp_row.json"}) {
    const Scene scene = scene_at(std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name, 203, 117);
    const Frame frame = make_frame(scene, RenderOptions{});
    for (const bool depth_test : {true, false}) {
      RasterOptions submission;
      submission.depth_test = depth_test;
      const HitBuffer in_submission = rasterize_reference(frame, submission);
      for (const Order order : {Order{DrawOrder::Reverse, 0}, Order{DrawOrder::Shuffle, 5}}) {
        INFO(name << " " << to_string(order) << (depth_test ? "" : " --no-depth-test"));
        RasterOptions options = submission;
        options.order = order;
        const HitBuffer reference = rasterize_reference(frame, options);
        CHECK(differing_pixels(reference, rasterize(frame, options)) == 0);
        if (!depth_test) CHECK(differing_pixels(reference, in_submission) > 100);
      }
    }
  }
}

TEST_CASE("the fast loop's image does not depend on its bin size", "[raster][reference]") {
  for (const char* name : {"zfight.json", "interpenetrating.json", "dense_mesh.json",
                           "near_crossing.json", "teapot.json"}) {
    INFO(name);
    const Scene scene = scene_at(std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name, 301, 203);
    const Frame frame = make_frame(scene, RenderOptions{});
    const HitBuffer binned128 = rasterize(frame, RasterOptions{});
    for (const int side : {8, 40, 64, 120}) {
      INFO("bins of " << side << "x" << side);
      RasterOptions options;
      options.bin_size = side;
      CHECK(differing_pixels(rasterize(frame, options), binned128) == 0);
    }
  }
}

// Two squares facing the camera (fovy 90 on a 16x16 image: x_window = 8 + 8 x / d), the far
// one 8x8 pixels (window [4, 12]), the near one 4x4 pixels (window [6, 10]) in front of its
// middle; each square is two triangles. The squares' edges lie on pixel edges, never on a
// centre, so each covers exactly its area in pixels.
Scene two_squares(bool far_first) {
  const std::string far_square = R"({ "name": "far", "shape": { "type": "plane", "size": 2 },
      "transform": [ { "translate": [0, 0, -2] }, { "rotate": { "angle": 90, "axis": [1, 0, 0] } } ] })";
  const std::string near_square = R"({ "name": "near", "shape": { "type": "plane", "size": 0.5 },
      "transform": [ { "translate": [0, 0, -1] }, { "rotate": { "angle": 90, "axis": [1, 0, 0] } } ] })";
  const std::string objects =
      far_first ? far_square + ", " + near_square : near_square + ", " + far_square;
  return parse_scene(R"({ "image": { "width": 16, "height": 16 },
      "camera": { "eye": [0, 0, 0], "center": [0, 0, -1], "fovy": 90, "near": 0.5, "far": 10 },
      "objects": [ )" + objects +
                         " ] }",
                     "two_squares.json");
}

TEST_CASE("the reference loop counts what it does", "[raster][reference][counters]") {
  RasterOptions options;
  SECTION("far square first: the near one overwrites 16 of its pixels") {
    const Scene scene = two_squares(true);  // the frame points at it
    const Frame frame = make_frame(scene, RenderOptions{});
    RenderCounters c;
    rasterize_reference(frame, options, &c);
    CHECK(c.triangles_in == 4);
    CHECK(c.triangles_culled == 0);
    CHECK(c.triangles_clipped == 0);
    CHECK(c.triangles_setup == 4);
    CHECK(c.fragments_tested == 64 + 16);
    CHECK(c.fragments_passed == 64 + 16);
    CHECK(c.fragments_failed == 0);
    CHECK(c.pixels_shaded == 64);
    CHECK(c.overdraw() == Approx(80.0 / 64.0));
    CHECK(c.rays == 0);
  }
  SECTION("near square first: 16 of the far one's fragments fail the depth test") {
    const Scene scene = two_squares(false);
    const Frame frame = make_frame(scene, RenderOptions{});
    RenderCounters c;
    rasterize_reference(frame, options, &c);
    CHECK(c.triangles_setup == 4);
    CHECK(c.fragments_tested == 80);
    CHECK(c.fragments_passed == 64);
    CHECK(c.fragments_failed == 16);
    CHECK(c.pixels_shaded == 64);
    CHECK(c.overdraw() == 1.0);
  }
  SECTION("without the depth test every fragment is written") {
    options.depth_test = false;
    const Scene scene = two_squares(false);
    const Frame frame = make_frame(scene, RenderOptions{});
    RenderCounters c;
    rasterize_reference(frame, options, &c);
    CHECK(c.fragments_passed == 80);
    CHECK(c.fragments_failed == 0);
    CHECK(c.pixels_shaded == 64);
  }
  SECTION("seen from behind, --cull back drops all four triangles") {
    Scene scene = two_squares(true);
    scene.camera.eye = vec3(0.0f, 0.0f, -3.0f);
    scene.camera.center = vec3(0.0f, 0.0f, 0.0f);
    RenderOptions ro;
    ro.cull = CullMode::Back;
    const Frame frame = make_frame(scene, ro);
    RenderCounters c;
    rasterize_reference(frame, options, &c);
    CHECK(c.triangles_in == 4);
    CHECK(c.triangles_culled == 4);
    CHECK(c.triangles_setup == 0);
    CHECK(c.pixels_shaded == 0);
  }
}
