// `rayster raycast` as a student runs it: outputs appear, --explain --json is one JSON
// document, --threads does not change the image, and bad input gets one message, exit code 2
// and no files.
#include <OpenImageIO/imagebuf.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "common/image_io.h"
#include "raycast/steps.h"
#include "tests/cli_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rayster::testing;

}  // namespace

TEST_CASE("rayster raycast writes the PNG and the EXR it is asked for", "[raycast][cli]") {
  TempDir dir;
  const Run run = run_rayster(
      dir, "raycast --size 64x48 -q -o " + (dir / "out.png") + " --aov " + (dir / "out.exr"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(fs::file_size(dir / "out.png") > 0);
  const rayster::Framebuffer fb = rayster::read_exr(dir / "out.exr");
  CHECK(fb.width == 64);
  CHECK(fb.height == 48);
}

TEST_CASE("rayster raycast gives the same EXR for --threads 1 and --threads 2", "[raycast][cli]") {
  TempDir dir;
  REQUIRE(run_rayster(dir, "raycast --size 160x120 -q --threads 1 -o " + (dir / "a.png") +
                               " --aov " + (dir / "a.exr"))
              .exit_code == 0);
  REQUIRE(run_rayster(dir, "raycast --size 160x120 -q --threads 2 -o " + (dir / "b.png") +
                               " --aov " + (dir / "b.exr"))
              .exit_code == 0);
  const rayster::Framebuffer a = rayster::read_exr(dir / "a.exr"),
                             b = rayster::read_exr(dir / "b.exr");
  REQUIRE(a.pixel_count() == b.pixel_count());
  bool same = true;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    same = same && a.color[i] == b.color[i] && a.z[i] == b.z[i] &&
           a.object_id[i] == b.object_id[i] && a.prim_id[i] == b.prim_id[i] &&
           a.normal[i] == b.normal[i];
  }
  CHECK(same);
  CHECK(read_text(dir / "a.png") == read_text(dir / "b.png"));
}

TEST_CASE("rayster raycast --explain --json prints one JSON document naming the nearest crossing",
          "[raycast][cli]") {
  TempDir dir;
  const Run run = run_rayster(dir, "raycast --size 64x48 --explain 40,30 --json");
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);  // throws if not one document
  CHECK(j["pixel"] == nlohmann::json::array({40, 30}));
  REQUIRE(j["crossings"].is_array());
  REQUIRE(!j["crossings"].empty());
  const std::size_t nearest = j["nearest"];
  CHECK(j["crossings"][nearest]["prim"] == j["render_hit"]["prim"]);
  CHECK(j["matches_render"] == true);
  CHECK(j["shading"].is_object());
  CHECK(files_in(dir.path) == 0);  // an explain run without -o writes no image
}

TEST_CASE("rayster raycast --explain prints the slide's three steps and the shading",
          "[raycast][cli]") {
  TempDir dir;
  const Run run = run_rayster(dir, "raycast --explain 320,300");
  REQUIRE(run.exit_code == 0);
  const std::size_t one = run.out.find("1. Send ray from eye through pixel centre");
  const std::size_t two = run.out.find("2. Intersect ray with each object");
  const std::size_t three = run.out.find("3. Select nearest intersection");
  const std::size_t shading = run.out.find("\nShading");
  REQUIRE(one != std::string::npos);
  REQUIRE(two != std::string::npos);
  REQUIRE(three != std::string::npos);
  REQUIRE(shading != std::string::npos);
  CHECK(one < two);
  CHECK(two < three);
  CHECK(three < shading);
}

TEST_CASE("bad input to rayster raycast: one message, exit code 2, no files", "[raycast][cli]") {
  TempDir dir;
  const std::string png = dir / "out.png", exr = dir / "out.exr";
  const std::string outputs = " -o " + png + " --aov " + exr;
  std::string args, expect;
  SECTION("a scene with an error") {
    std::ofstream(dir / "bad.json")
        << "{ \"objects\": [ { \"shape\": { \"type\": \"sphere\", \"radius\": -1 } } ] }\n";
    args = "raycast " + (dir / "bad.json") + outputs;
    expect = "bad.json";
  }
  SECTION("a scene file that does not exist") {
    args = "raycast " + (dir / "missing.json") + outputs;
    expect = "missing.json";
  }
  SECTION("--explain outside the image") {
    args = "raycast --size 64x48 --explain 64,10" + outputs;
    expect = "--explain";
  }
  SECTION("--explain with a negative coordinate") {
    args = "raycast --size 64x48 --explain 3,-1" + outputs;
    expect = "--explain";
  }
  SECTION("--size 0x0") {
    args = "raycast --size 0x0" + outputs;
    expect = "--size";
  }
  SECTION("an output folder that does not exist") {
    args = "raycast --size 64x48 -o " + (dir / "no/such/folder/out.png");
    expect = "out.png";
  }
  SECTION("an output path that is a folder") {
    fs::create_directory(dir / "folder.png");
    args = "raycast --size 64x48 -o " + (dir / "folder.png");
    expect = "folder.png";
  }
  const int files_before = files_in(dir.path);
  const Run run = run_rayster(dir, args);
  INFO("rayster " << args << "\nstderr: " << run.err);
  CHECK(run.exit_code == 2);
  CHECK(line_count(run.err) == 1);
  CHECK(run.err.find(expect) != std::string::npos);
  CHECK(run.out.empty());
  CHECK_FALSE(fs::exists(png));
  CHECK_FALSE(fs::exists(exr));
  CHECK(files_in(dir.path) == files_before);
}

TEST_CASE("rayster raycast --steps writes the image tile by tile, the last frame the render",
          "[raycast][cli]") {
  TempDir dir;
  // 150x100 in 64x64 tiles: 3 x 2 tiles, one frame each.
  const Run r = run_rayster(
      dir, "raycast --size 150x100 -q -o " + (dir / "out.png") + " --steps " + (dir / "frames"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const fs::path frames = dir.path / "frames";
  CHECK(fs::exists(frames / "color_0006.png"));
  CHECK_FALSE(fs::exists(frames / "color_0007.png"));
  CHECK(fs::exists(frames / "steps.gif"));
  OIIO::ImageBuf render((dir.path / "out.png").string()),
      last((frames / "color_0006.png").string()), first((frames / "color_0001.png").string());
  REQUIRE(render.read(0, 0, true, OIIO::TypeDesc::UINT8));
  REQUIRE(last.read(0, 0, true, OIIO::TypeDesc::UINT8));
  REQUIRE(first.read(0, 0, true, OIIO::TypeDesc::UINT8));
  CHECK(std::memcmp(render.localpixels(), last.localpixels(), 150 * 100 * 3) == 0);
  // After the first tile: its pixels are the render's, every other pixel has no ray yet.
  const auto* a = static_cast<const std::uint8_t*>(first.localpixels());
  const auto* b = static_cast<const std::uint8_t*>(render.localpixels());
  std::size_t inside_same = 0, outside_grey = 0;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 150; ++x) {
      const std::size_t i = 3 * (std::size_t(y) * 150 + x);
      if (x < 64 && y < 64)
        inside_same += std::memcmp(a + i, b + i, 3) == 0;
      else
        outside_grey +=
            a[i] == rayster::raycast::no_ray_grey(x, y) && a[i + 1] == a[i] && a[i + 2] == a[i];
    }
  CHECK(inside_same == 64 * 64);
  CHECK(outside_grey == 150 * 100 - 64 * 64);
}

TEST_CASE("rayster raycast --steps refuses bad input with one message and no files",
          "[raycast][cli]") {
  check_refused("raycast -o out.png --steps frames --every 0", "--every");
  check_refused("raycast -o out.png --every 2", "--every");  // without --steps
  check_refused("raycast -o out.png --steps frames --warped", "--steps");
  check_refused("raycast -o out.png --steps no_such_folder/frames", "no_such_folder");
}
