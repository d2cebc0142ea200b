// Tier 3 and the tools around the pipeline: identical framebuffers for any thread count,
// --no-depth-test's "last writer wins", --explain telling the render's own story, --steps.
#include <tbb/global_control.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "common/error.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "raster/explain.h"
#include "raster/raster.h"
#include "raster/rasterize.h"
#include "raster/reference.h"
#include "raster/steps.h"

using namespace rayster;
namespace fs = std::filesystem;

namespace {

Framebuffer render_with_threads(const Scene& scene, RenderOptions options, int threads,
                                const raster::RasterOptions& ro, HitBuffer* hits) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  std::size_t(threads));
  options.threads = threads;
  const Frame frame = make_frame(scene, options);
  return raster::render(frame, ro, hits);
}

template <class T>
bool same_bytes(const AovArray<T>& a, const AovArray<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_framebuffer(const Framebuffer& a, const Framebuffer& b) {
  return same_bytes(a.color, b.color) && same_bytes(a.z, b.z) &&
         same_bytes(a.object_id, b.object_id) && same_bytes(a.prim_id, b.prim_id) &&
         same_bytes(a.normal, b.normal);
}

// Many small triangles overlapping in depth: spheres in a row, each partly behind the next.
Scene crowded_scene() {
  Scene scene = default_scene();
  scene.image.width = 300;
  scene.image.height = 200;
  for (int i = 0; i < 6; ++i) {
    Object ball;
    ball.name = "ball " + std::to_string(i);
    ball.mesh = tessellate(SphereShape{0.5f, 48, 24});
    ball.model = glm::translate(mat4(1.0f), vec3(-1.5f + 0.45f * float(i), 0.5f, -0.3f * float(i)));
    scene.objects.push_back(std::move(ball));
  }
  return scene;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() /
           ("rayster-raster-test-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST_CASE("the rasterizer's framebuffer is identical for 1 and 2 threads", "[raster]") {
  const Scene scene = crowded_scene();
  for (ShadingMode mode : {ShadingMode::Gouraud, ShadingMode::Phong}) {
    for (bool depth_test : {true, false}) {
      RenderOptions options;
      options.shading = mode;
      raster::RasterOptions ro;
      ro.depth_test = depth_test;
      HitBuffer h1, h2;
      const Framebuffer one = render_with_threads(scene, options, 1, ro, &h1);
      const Framebuffer two = render_with_threads(scene, options, 2, ro, &h2);
      CHECK(h1 == h2);
      CHECK(same_framebuffer(one, two));
    }
  }
}

TEST_CASE("a reused Rasterizer gives the same image as a fresh one", "[raster]") {
  const Scene scene = crowded_scene();
  const Frame frame = make_frame(scene, RenderOptions{});
  raster::Rasterizer reused;
  reused.render(frame);
  Scene other = scene;
  other.camera.eye = vec3(2.0f, 3.0f, 4.0f);  // a different frame in between
  const Frame frame2 = make_frame(other, RenderOptions{});
  reused.render(frame2);
  const Framebuffer& again = reused.render(frame);
  CHECK(same_framebuffer(again, raster::render(frame)));
}

TEST_CASE("without the depth test the last triangle drawn wins", "[raster]") {
  // Two overlapping quads: the near one first, the far one second.
  Scene scene;
  scene.image.width = 64;
  scene.image.height = 48;
  scene.materials = {Material{}};
  for (float z : {1.0f, -1.0f}) {
    Object q;
    q.name = z > 0 ? "near" : "far";
    q.mesh = tessellate(PlaneShape{2.0f, 1});
    q.model = glm::rotate(glm::translate(mat4(1.0f), vec3(0.0f, 0.0f, z)), glm::radians(90.0f),
                          vec3(1.0f, 0.0f, 0.0f));
    scene.objects.push_back(std::move(q));
  }
  const Frame frame = make_frame(scene, RenderOptions{});
  raster::RasterOptions off;
  off.depth_test = false;
  const HitBuffer with = raster::rasterize(frame);
  const HitBuffer without = raster::rasterize(frame, off);
  const Hit& centre_with = with.at(32, 24);
  const Hit& centre_without = without.at(32, 24);
  CHECK(centre_with.object == 0);     // the z-buffer keeps the near quad
  CHECK(centre_without.object == 1);  // drawn last, the far quad covers it
}

TEST_CASE("explain reports the render's own winner and Hit", "[raster]") {
  const Scene scene = crowded_scene();
  RenderOptions options;
  options.shading = ShadingMode::Gouraud;
  const Frame frame = make_frame(scene, options);
  const HitBuffer hits = raster::rasterize(frame);
  for (const ivec2 pixel : {ivec2(150, 100), ivec2(10, 10), ivec2(120, 90), ivec2(200, 140)}) {
    const raster::RasterExplanation e = raster::explain_pixel(frame, {}, pixel);
    const Hit& h = hits.at(pixel.x, pixel.y);
    CHECK(e.matches_render);
    CHECK(e.hit.object == h.object);
    CHECK(e.hit.prim == h.prim);
    CHECK(e.hit.depth == h.depth);
    CHECK(e.winner.has_value() == !h.background());
    for (std::size_t i = 1; i < e.triangles.size(); ++i)
      CHECK(e.triangles[i - 1].sequence < e.triangles[i].sequence);  // submission order
    // Every passing depth test had a smaller depth than the buffer held.
    for (const auto& t : e.triangles)
      for (const auto& p : t.pieces)
        if (p.tested) CHECK(p.passed == (p.fragment.depth < p.stored_depth));
    const nlohmann::json j = raster::to_json(e, frame);
    CHECK(j["triangles"].size() == e.triangles.size());
    CHECK(j.contains("winner"));
    CHECK(!raster::to_string(e, frame).empty());
  }
}

TEST_CASE("explain walks the reference loop and shows the z plane stepping", "[raster]") {
  const Scene scene = crowded_scene();
  const Frame frame = make_frame(scene, RenderOptions{});
  std::size_t fragments = 0;
  for (const ivec2 pixel : {ivec2(150, 100), ivec2(120, 90), ivec2(200, 140)}) {
    const raster::RasterExplanation e = raster::explain_pixel(frame, {}, pixel);
    for (const auto& t : e.triangles) {
      for (const auto& p : t.pieces) {
        if (p.setup.degenerate) continue;
        // The numbers are the reference loop's own, and the fast loop's (probe_fragment).
        const raster::PixelPlanes planes = raster::pixel_planes(p.setup);
        const raster::PixelFragment f = raster::fragment_at(planes, pixel.x, pixel.y);
        const raster::FragmentProbe probe = raster::probe_fragment(p.setup, pixel.x, pixel.y);
        CHECK(p.fragment.covered == f.covered);
        CHECK(p.fragment.covered == probe.covered);
        CHECK(p.fragment.depth == probe.depth);
        for (int k = 0; k < 3; ++k) CHECK(p.fragment.e[k] == probe.e[k]);
        fragments += f.covered;
        // One pixel right adds dz/dx: the stepped value and the plane's agree to rounding
        // (one double's last bits), and are the same float, what the z-buffer stores.
        CHECK(p.dzdx == planes.dzdx);
        CHECK(p.dzdy == planes.dzdy);
        CHECK(p.z_right_stepped == p.fragment.z + p.dzdx);
        CHECK(p.z_right_direct ==
              raster::plane_at_pixel(planes.z, planes.dzdx, planes.dzdy, pixel.x + 1, pixel.y));
        CHECK(std::abs(p.z_right_stepped - p.z_right_direct) <=
              4 * std::numeric_limits<double>::epsilon());
        CHECK(float(p.z_right_stepped) == float(p.z_right_direct));
      }
    }
    const nlohmann::json j = raster::to_json(e, frame);
    CHECK(j["loop"] == "raster/reference.cpp");
    CHECK(j["triangles"][0]["pieces"][0].contains("z_plane"));
    CHECK(j.contains("tile"));  // kept for the viewer
  }
  CHECK(fragments > 3);
}

TEST_CASE("explain refuses a pixel outside the image", "[raster]") {
  const Scene scene = crowded_scene();
  const Frame frame = make_frame(scene, RenderOptions{});
  CHECK_THROWS_AS(raster::explain_pixel(frame, {}, ivec2(300, 0)), InputError);
  CHECK_THROWS_AS(raster::explain_pixel(frame, {}, ivec2(-1, 5)), InputError);
}

TEST_CASE("steps write one colour and one depth frame per N triangles and a contact sheet",
          "[raster]") {
  Scene scene = default_scene();
  scene.image.width = 96;
  scene.image.height = 72;
  const Frame frame = make_frame(scene, RenderOptions{});
  TempDir dir;
  raster::StepsOptions steps{(dir.path / "steps").string(), 1000};
  raster::check_steps(steps, scene.triangle_count());
  const raster::StepsResult r = raster::write_steps(frame, {}, steps);
  const std::size_t frames = (scene.triangle_count() + 999) / 1000;
  CHECK(r.frames == frames);
  for (std::size_t f = 1; f <= frames; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%04zu", f);
    CHECK(fs::exists(dir.path / "steps" / (std::string("color_") + name + ".png")));
    CHECK(fs::exists(dir.path / "steps" / (std::string("depth_") + name + ".png")));
  }
  CHECK(fs::exists(dir.path / "steps" / "contact_sheet.png"));
  // The last frame is the finished image.
  const std::string final_png = (dir.path / "final.png").string();
  write_png(raster::render(frame), final_png);
  char last[32];
  std::snprintf(last, sizeof last, "color_%04zu.png", frames);
  OIIO::ImageBuf a((dir.path / "steps" / last).string()), b(final_png);
  REQUIRE(a.read(0, 0, true, OIIO::TypeDesc::UINT8));
  REQUIRE(b.read(0, 0, true, OIIO::TypeDesc::UINT8));
  CHECK(std::memcmp(a.localpixels(), b.localpixels(), 96 * 72 * 3) == 0);
}

TEST_CASE("steps refuse --every 0 and too many frames, and write nothing", "[raster]") {
  TempDir dir;
  const std::string folder = (dir.path / "steps").string();
  CHECK_THROWS_AS(raster::check_steps({folder, 0}, 100), InputError);
  CHECK_THROWS_AS(raster::check_steps({folder, 1}, raster::kMaxStepFrames + 1), InputError);
  CHECK_NOTHROW(raster::check_steps({folder, 2}, raster::kMaxStepFrames + 1));
  CHECK_THROWS_AS(raster::check_steps({(dir.path / "no" / "such").string(), 1}, 10), InputError);
  CHECK(!fs::exists(folder));
}
