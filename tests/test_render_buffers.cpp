// The render path's buffers: each tile's hits are found into a tile-sized HitBuffer and its AOVs
// assembled in a FramebufferTile, then stored into the image's buffers with streaming stores;
// the image's visibility buffer is kept only when asked (keep_hits), the AOVs other than the
// colour only when asked (aovs); the vertex stage can rerun into the arrays of the last frame
// (Frame::update). None of that may change a pixel. Sizes that are not multiples of the tiles
// (or of 4 pixels, so that rows start at every alignment) are included.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/fragment_stage.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "raster/raster.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"

using namespace rayster;

namespace {

Scene scene_at(const std::string& name, int width, int height) {
  Scene scene = load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name);
  scene.image.width = width;
  scene.image.height = height;
  return scene;
}

template <class V>
bool same_bytes(const V& a, const V& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

// Every pixel of `fb` against the one-fragment path at its hit (or the clear values).
void check_against_shade_hit(const Frame& frame, const HitBuffer& hits, const Framebuffer& fb) {
  const vec4 background(frame.scene->image.background, 0.0f);
  for (int y = 0; y < hits.height; ++y) {
    for (int x = 0; x < hits.width; ++x) {
      const Hit& hit = hits.at(x, y);
      const std::size_t i = fb.index(x, y);
      INFO("pixel " << x << "," << y);
      if (hit.background()) {
        REQUIRE(fb.color[i] == background);
        REQUIRE(fb.z[i] == std::numeric_limits<float>::infinity());
        REQUIRE(fb.object_id[i] == kBackground);
        REQUIRE(fb.prim_id[i] == kBackground);
        REQUIRE(fb.normal[i] == vec3(0.0f));
        continue;
      }
      const FragmentOut expected = shade_hit(frame, hit);
      const vec4 d = glm::abs(fb.color[i] - expected.color);
      REQUIRE(glm::max(glm::max(d.x, d.y), glm::max(d.z, d.w)) <= 1e-5f);
      REQUIRE(fb.normal[i] == expected.n_eye);
      REQUIRE(fb.z[i] == hit.depth);
      REQUIRE(fb.object_id[i] == hit.object);
      REQUIRE(fb.prim_id[i] == hit.prim);
    }
  }
}

}  // namespace

TEST_CASE("the ray caster's tile buffers: every AOV, the colour only, the kept hits",
          "[raycast][fragment_stage]") {
  const auto [w, h] = GENERATE(std::pair{37, 23}, std::pair{130, 70}, std::pair{64, 64});
  INFO(w << "x" << h);
  const Scene scene = scene_at("overlap.json", w, h);
  RenderOptions options;
  options.shading = ShadingMode::Phong;
  const Frame frame = make_frame(scene, options);
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
  const HitBuffer direct = raycast::raycast(embree);  // hits written straight into the image's

  raycast::RaycastOptions ro;
  ro.progress = false;
  raycast::Raycaster all;
  const Framebuffer& fb = all.render(embree, ro);
  REQUIRE(fb.has_aovs());
  CHECK(all.hits() == direct);  // stored tile by tile from the tile buffers
  check_against_shade_hit(frame, direct, fb);

  ro.aovs = false;
  ro.keep_hits = false;
  raycast::Raycaster colour;
  const Framebuffer& c = colour.render(embree, ro);
  CHECK_FALSE(c.has_aovs());
  CHECK(c.z.empty());
  CHECK(same_bytes(c.color, fb.color));
  CHECK(colour.hits().size() == 0);
  // A colour-only framebuffer has no EXR to give.
  CHECK_THROWS_AS(write_exr(c, (std::filesystem::temp_directory_path() / "never.exr").string()),
                  std::logic_error);
  // Rendering again into the kept buffers gives the same image.
  CHECK(same_bytes(colour.render(embree, ro).color, fb.color));
}

TEST_CASE("the rasterizer's tile buffers: every AOV, the colour only, the kept hits",
          "[raster][fragment_stage]") {
  const auto [w, h] = GENERATE(std::pair{37, 23}, std::pair{130, 70}, std::pair{64, 64});
  const ShadingMode mode = GENERATE(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong);
  INFO(w << "x" << h << " " << to_string(mode));
  const Scene scene = scene_at("lights.json", w, h);
  RenderOptions options;
  options.shading = mode;
  const Frame frame = make_frame(scene, options);
  const HitBuffer direct = raster::rasterize(frame);  // stage 10 straight into the image's

  raster::Rasterizer all;
  const Framebuffer& fb = all.render(frame);
  REQUIRE(fb.has_aovs());
  CHECK(all.hits() == direct);
  check_against_shade_hit(frame, direct, fb);

  raster::RasterOptions ro;
  ro.aovs = false;
  ro.keep_hits = false;
  raster::Rasterizer colour(ro);
  const Framebuffer& c = colour.render(frame);
  CHECK_FALSE(c.has_aovs());
  CHECK(same_bytes(c.color, fb.color));
  CHECK(colour.hits().size() == 0);
}

// The fragment stage collects a row's fragments 16 at a time: a block on one triangle reads
// the triangle's vertices once, any other block gathers each fragment's. Both ways, in every
// program, give what the one-fragment path gives: a scene of big triangles (checker_plane, two
// textured triangles: rows of one triangle) and one of triangles about a pixel in size
// (dense_mesh, textured: a new triangle every few pixels).
TEST_CASE("the fragment stage's two ways of collecting a block agree with shade_hit",
          "[raster][fragment_stage]") {
  const std::string name =
      GENERATE(std::string("checker_plane.json"), std::string("dense_mesh.json"));
  const ShadingMode mode = GENERATE(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong);
  INFO(name << " " << to_string(mode));
  const Scene scene = scene_at(name, 130, 70);
  RenderOptions options;
  options.shading = mode;
  const Frame frame = make_frame(scene, options);
  const HitBuffer hits = raster::rasterize(frame);

  // Which kind of block the scene has: the longest row run of one triangle, and how many
  // neighbours on one object see different triangles.
  int longest = 0, changes = 0, pairs = 0;
  for (int y = 0; y < hits.height; ++y) {
    int run = 1;
    for (int x = 1; x < hits.width; ++x) {
      const Hit a = hits.at(x - 1, y), b = hits.at(x, y);
      const bool same_object = !a.background() && a.object == b.object;
      run = same_object && a.prim == b.prim ? run + 1 : 1;
      longest = std::max(longest, same_object ? run : 0);
      changes += same_object && a.prim != b.prim ? 1 : 0;
      pairs += same_object ? 1 : 0;
    }
  }
  if (name == "checker_plane.json") {
    CHECK(longest >= 64);  // rows of whole blocks on one triangle
  } else {
    CHECK(changes >= pairs / 4);  // a triangle every 4 pixels or less: few blocks on one
  }

  raster::Rasterizer r;
  check_against_shade_hit(frame, hits, r.render(frame));
}

TEST_CASE("Frame::update reruns the vertex stage into the last frame's arrays", "[vertex_stage]") {
  Scene scene = scene_at("lights.json", 64, 48);
  RenderOptions options;
  options.shading = ShadingMode::Gouraud;
  Frame frame = make_frame(scene, options);
  const Varyings* storage = frame.objects.front().varyings.data();

  // The next frame: the camera and a light have moved.
  scene.camera.eye += vec3(0.3f, -0.2f, 0.5f);
  scene.lights.front().position += vec4(0.5f, 0.0f, 0.0f, 0.0f);
  frame.update();
  const Frame fresh = make_frame(scene, options);

  CHECK(frame.objects.front().varyings.data() == storage);  // no new allocation
  CHECK(frame.camera.view() == fresh.camera.view());
  REQUIRE(frame.objects.size() == fresh.objects.size());
  for (std::size_t o = 0; o < frame.objects.size(); ++o) {
    const ShadedObject& a = frame.objects[o];
    const ShadedObject& b = fresh.objects[o];
    INFO("object " << o);
    CHECK(same_bytes(a.p_clip, b.p_clip));
    CHECK(same_bytes(a.varyings, b.varyings));
    CHECK(same_bytes(a.p_world, b.p_world));
    REQUIRE(a.triangles.size() == b.triangles.size());
    for (std::size_t t = 0; t < a.triangles.size(); ++t) {
      REQUIRE(a.triangles[t].front_facing == b.triangles[t].front_facing);
    }
    CHECK(a.uniforms.lights.data() == frame.lights.data());  // the uniforms see this frame's lights
  }
  // And it renders the same image as the fresh frame.
  CHECK(same_bytes(raster::render(frame).color, raster::render(fresh).color));
}

TEST_CASE("AOV arrays are cache-line aligned, and those of megabytes start on a 2 MB page",
          "[fragment_stage]") {
  const auto address = [](const void* p) { return reinterpret_cast<std::uintptr_t>(p); };
  const Framebuffer small(37, 23, vec3(0.0f));
  for (const void* p :
       {static_cast<const void*>(small.color.data()), static_cast<const void*>(small.z.data()),
        static_cast<const void*>(small.normal.data())}) {
    CHECK(address(p) % 64 == 0);
  }
  const Framebuffer large(1280, 720, vec3(0.0f));  // colour 14.7 MB, Z 3.7 MB
  CHECK(address(large.color.data()) % (2u << 20) == 0);
  CHECK(address(large.z.data()) % (2u << 20) == 0);
  CHECK(large.color[large.index(1279, 719)] == vec4(0.0f));  // cleared to the end
  CHECK(large.z[large.pixel_count() - 1] == std::numeric_limits<float>::infinity());
}
