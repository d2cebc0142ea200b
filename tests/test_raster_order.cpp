// --order: the z-buffer's lesson, that the final image does not depend on the order the
// triangles are drawn in, checked on every scene of scenes/ (image and every AOV, bit for
// bit), except where two triangles have exactly the same depth at a pixel; and --profile ROW,
// the CSV of one scanline, checked against the AOVs the same render writes.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "common/frame.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "raster/explain.h"
#include "raster/raster.h"
#include "raster/steps.h"
#include "tests/cli_support.h"

using namespace rayster;
namespace fs = std::filesystem;

namespace {

template <class T>
bool same_bytes(const AovArray<T>& a, const AovArray<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool pixel_differs(const Framebuffer& a, const Framebuffer& b, std::size_t i) {
  return std::memcmp(&a.color[i], &b.color[i], sizeof(vec4)) != 0 || a.z[i] != b.z[i] ||
         a.object_id[i] != b.object_id[i] || a.prim_id[i] != b.prim_id[i] ||
         std::memcmp(&a.normal[i], &b.normal[i], sizeof(vec3)) != 0;
}

// Pixels where two framebuffers differ in any AOV.
std::size_t differing_pixels(const Framebuffer& a, const Framebuffer& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) n += pixel_differs(a, b, i);
  return n;
}

Framebuffer render_in(const Frame& frame, raster::Order order, bool depth_test = true) {
  raster::RasterOptions o;
  o.order = order;
  o.depth_test = depth_test;
  return raster::render(frame, o);
}

const raster::Order kSubmission{raster::DrawOrder::Submission, 0};
const raster::Order kReverse{raster::DrawOrder::Reverse, 0};
const raster::Order kShuffle{raster::DrawOrder::Shuffle, 7};

}  // namespace

TEST_CASE("every drawing order gives the same image and AOVs on every scene", "[raster][order]") {
  // Where two surfaces meet at a pixel centre (cornell_box.json's corners, interpenetrating.json's
  // crossing) both can have the same depth there; GL_LESS keeps the first drawn, so such a
  // pixel depends on the order. warp_row.json's box bottom in the floor's plane (lecture 05's
  // z-fighting streaks) is hidden behind the box's front face in the final image.
  for (const auto& entry : fs::directory_iterator(fs::path(RAYSTER_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().filename().string());
    const Scene scene = load_scene(entry.path().string());
    RenderOptions options;
    options.shading = ShadingMode::Phong;
    const Frame frame = make_frame(scene, options);
    const Framebuffer submission = render_in(frame, kSubmission);
    for (const raster::Order& order : {kReverse, kShuffle}) {
      INFO(raster::to_string(order));
      const Framebuffer other = render_in(frame, order);
      // A pixel may differ only where two triangles tie in depth there (the first drawn
      // keeps it: z < stored fails on a tie): the same depth, another triangle.
      std::size_t ties = 0;
      for (std::size_t i = 0; i < other.pixel_count(); ++i) {
        if (!pixel_differs(submission, other, i)) continue;
        const bool tie = std::abs(submission.z[i] - other.z[i]) <= 1e-6f * submission.z[i] &&
                         (submission.object_id[i] != other.object_id[i] ||
                          submission.prim_id[i] != other.prim_id[i]);
        ties += tie;
        if (!tie)
          FAIL_CHECK("pixel " << i % other.width << "," << i / other.width << ": object "
                              << submission.object_id[i] << " prim " << submission.prim_id[i]
                              << " Z " << submission.z[i] << " against object "
                              << other.object_id[i] << " prim " << other.prim_id[i] << " Z "
                              << other.z[i]);
      }
      CHECK(ties <= 2);  // ties are rare: a pixel centre exactly on a line where two surfaces meet
    }
  }
}

TEST_CASE("the drawing order is really changed: without the depth test the last one wins",
          "[raster][order]") {
  const Scene scene = load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/overlap.json");
  const Frame frame = make_frame(scene, RenderOptions{});
  const Framebuffer submission = render_in(frame, kSubmission, false);
  const Framebuffer reverse = render_in(frame, kReverse, false);
  const Framebuffer shuffle = render_in(frame, kShuffle, false);
  CHECK(differing_pixels(submission, reverse) > 100);
  CHECK(differing_pixels(submission, shuffle) > 100);
  CHECK(differing_pixels(reverse, shuffle) > 100);
  // The same seed, the same order; another seed, another one.
  CHECK(differing_pixels(shuffle, render_in(frame, kShuffle, false)) == 0);
  CHECK(differing_pixels(shuffle, render_in(frame, {raster::DrawOrder::Shuffle, 8}, false)) > 100);
}

TEST_CASE("order_bins puts every bin in the asked order, pieces together", "[raster][order]") {
  const Scene scene = load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/near_crossing.json");
  const Frame frame = make_frame(scene, RenderOptions{});
  raster::FrameGeometry g;
  raster::bin_frame(frame, g);
  const std::vector<raster::BinEntry> submission = g.bins.entries;
  for (const raster::Order& order : {kReverse, kShuffle}) {
    raster::bin_frame(frame, g);
    raster::order_bins(g, order);
    REQUIRE(g.position.size() == g.triangle_count);
    for (std::size_t t = 0; t < g.bins.tiles.size(); ++t) {
      const auto bin = g.bins.bin(t);
      for (std::size_t k = 1; k < bin.size(); ++k)
        CHECK(g.draw_position(bin[k - 1]) <= g.draw_position(bin[k]));
      if (order.kind == raster::DrawOrder::Reverse)
        for (std::size_t k = 1; k < bin.size(); ++k)
          CHECK(g.sequence(bin[k - 1]) >= g.sequence(bin[k]));
    }
    CHECK(g.bins.entries.size() == submission.size());
  }
}

TEST_CASE("rayster raster --order and --profile on the command line", "[raster][order]") {
  using namespace rayster::testing;
  TempDir dir;
  const std::string scene = std::string(RAYSTER_SOURCE_DIR) + "/scenes/mach_bands.json";
  const Run a =
      run_rayster(dir, "raster \"" + scene + "\" --order shuffle:3 --aov a.exr -o a.png -q");
  REQUIRE(a.exit_code == 0);
  const Run p = run_rayster(dir, "raster \"" + scene + "\" --order reverse --profile 120");
  INFO(p.err);
  REQUIRE(p.exit_code == 0);
  const Framebuffer fb = read_exr((dir.path / "a.exr").string());
  std::istringstream lines(p.out);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "x,y,R,G,B,A,Z,objectID,primID,N.x,N.y,N.z");
  int x = 0;
  while (std::getline(lines, line)) {
    INFO(line);
    float r, g, b, al, z, nx, ny, nz;
    int px, py, object, prim;
    char zs[16] = {};
    REQUIRE(std::sscanf(line.c_str(), "%d,%d,%f,%f,%f,%f,%15[^,],%d,%d,%f,%f,%f", &px, &py, &r, &g,
                        &b, &al, zs, &object, &prim, &nx, &ny, &nz) == 12);
    z = std::string(zs) == "inf" ? INFINITY : std::stof(zs);
    const std::size_t i = fb.index(x, 120);
    CHECK(px == x);
    CHECK(py == 120);
    CHECK(r == fb.color[i].x);  // the shortest round-trip digits read back to the same float
    CHECK(b == fb.color[i].z);
    CHECK(z == fb.z[i]);
    CHECK(object == fb.object_id[i]);
    CHECK(prim == fb.prim_id[i]);
    CHECK(ny == fb.normal[i].y);
    ++x;
  }
  CHECK(x == fb.width);
  const Run rc = run_rayster(dir, "raycast \"" + scene + "\" --profile 0");
  CHECK(rc.exit_code == 0);
  CHECK(line_count(rc.out) == fb.width + 1);
  for (const char* bad : {"raster --order sideways -o b.png", "raster --order shuffle:x -o b.png",
                          "raster --size 64x48 --profile 48", "raster --profile -1",
                          "raster --profile row", "raster --profile 3 --explain 1,1"}) {
    INFO(bad);
    const Run r = run_rayster(dir, bad);
    CHECK(r.exit_code == 2);
    CHECK(line_count(r.err) == 1);
  }
}

TEST_CASE("explain follows --order: the same winner, the triangles met in drawing order",
          "[raster][order]") {
  // At this pixel of overlap.json the cube's front face and the sphere both cover it; in
  // reverse order the sphere is met first, and the winner is the same.
  const Scene scene = load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/overlap.json");
  const Frame frame = make_frame(scene, RenderOptions{});
  const raster::RasterExplanation submitted = raster::explain_pixel(frame, {}, {160, 120});
  raster::RasterOptions reverse;
  reverse.order = kReverse;
  const raster::RasterExplanation reversed = raster::explain_pixel(frame, reverse, {160, 120});
  REQUIRE(submitted.triangles.size() == reversed.triangles.size());
  REQUIRE(submitted.triangles.size() > 2);
  for (std::size_t i = 1; i < reversed.triangles.size(); ++i)
    CHECK(reversed.triangles[i - 1].sequence > reversed.triangles[i].sequence);
  CHECK(reversed.matches_render);
  CHECK(submitted.hit.object == reversed.hit.object);
  CHECK(submitted.hit.prim == reversed.hit.prim);
  CHECK(submitted.final_depth == reversed.final_depth);
  CHECK(raster::to_string(reversed, frame).find("in drawing order reverse") != std::string::npos);
}

TEST_CASE("steps masks show each step's passed and failed fragments and steps.gif has every step",
          "[raster][order]") {
  using namespace rayster::testing;
  TempDir dir;
  const std::string scene = std::string(RAYSTER_SOURCE_DIR) + "/scenes/warp_row.json";
  const Run r = run_rayster(dir, "raster \"" + scene + "\" -o w.png --steps st -q");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // Pixels of the mask in the pass (green) and fail (red) colours.
  auto count = [&](int frame) {
    OIIO::ImageBuf mask((dir.path / "st" / fmt::format("mask_{:04d}.png", frame)).string());
    std::array<int, 2> n{0, 0};
    for (int y = 0; y < mask.spec().height; ++y)
      for (int x = 0; x < mask.spec().width; ++x) {
        float c[3];
        mask.getpixel(x, y, c, 3);
        n[0] += c[1] > 0.8f && c[0] < 0.3f;   // green: passed
        n[1] += c[0] > 0.85f && c[1] < 0.3f;  // red: failed
      }
    return n;
  };
  // Frame 2: the floor's second triangle, over nothing: every fragment passes.
  const auto floor = count(2);
  CHECK(floor[0] > 1000);
  CHECK(floor[1] == 0);
  // Frame 14: the near box's back side, behind its front: every fragment fails.
  const auto back = count(14);
  CHECK(back[0] == 0);
  CHECK(back[1] > 500);
  // Frame 10: the box's bottom in the floor's plane: mostly fails, z-fighting passes some.
  const auto bottom = count(10);
  CHECK(bottom[0] > 0);
  CHECK(bottom[1] > bottom[0]);
  auto gif = OIIO::ImageInput::open((dir.path / "st" / "steps.gif").string());
  REQUIRE(gif);
  int subimages = 0;
  while (gif->seek_subimage(subimages, 0)) ++subimages;
  CHECK(subimages == 38);
}
