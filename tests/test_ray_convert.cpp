// test_ray_convert.cpp: `rayster convert` run as a student would: the JSON scene it writes
// renders the same image as the .ray file, in both renderers; and the loader's warning lines
// on a render command (docs/ray-format.md, "Converting" and "What is approximated").
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli_support.h"

namespace {

using namespace rayster::testing;

const std::string kRayDir = std::string(RAYSTER_TEST_DIR) + "/ray/";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

TEST_CASE("convert: the JSON scene renders the same image as the .ray file", "[ray][cli]") {
  // Every test scene: shapes stay shapes, trimeshes and cone frustums go to OBJ files, G1 and
  // G2 materials, a quaternion camera.
  const std::string name =
      GENERATE(as<std::string>{}, "g2_primitives", "trimesh", "dialects", "g1_named");
  TempDir dir("convert");
  const std::string ray = kRayDir + name + ".ray";
  const Run converted = run_rayster(dir, "convert \"" + ray + "\" -o " + name + ".json");
  INFO(name << "\nstdout: " << converted.out << "\nstderr: " << converted.err);
  REQUIRE(converted.exit_code == 0);
  CHECK(converted.out.find("wrote " + name + ".json") != std::string::npos);
  REQUIRE(fs::is_regular_file(dir.path / (name + ".json")));

  for (const std::string renderer : {"raycast", "raster"}) {
    INFO(renderer);
    const Run from_ray = run_rayster(dir, renderer + " \"" + ray + "\" -q --size 96x72 -o ray.png");
    const Run from_json =
        run_rayster(dir, renderer + " " + name + ".json -q --size 96x72 -o json.png");
    INFO("stderr (.ray): " << from_ray.err << "\nstderr (.json): " << from_json.err);
    REQUIRE(from_ray.exit_code == 0);
    REQUIRE(from_json.exit_code == 0);
    CHECK(from_json.err.empty());  // the JSON scene has no .ray import to warn about
    OIIO::ImageBuf a(dir / "ray.png"), b(dir / "json.png");
    REQUIRE(a.read());
    REQUIRE(b.read());
    // Not an empty frame: the scene's objects are in view.
    std::vector<float> background(std::size_t(a.nchannels()));
    CHECK_FALSE(OIIO::ImageBufAlgo::isConstantColor(a, 0.0f, background));
    const auto diff = OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f);
    CHECK(diff.nfail == 0);
    CHECK(diff.maxerror == 0.0);
  }
}

TEST_CASE("convert: refuses a JSON input and writes nothing", "[ray][cli]") {
  check_refused("convert \"" + std::string(RAYSTER_SOURCE_DIR) + "/scenes/default.json\" -o x.json",
                "not a .ray scene");
}

TEST_CASE("ray: a render prints the loader's warnings, one line each, then the approximations",
          "[ray][cli]") {
  TempDir dir("ray-warnings");
  // Two unknown blocks (skipped), two objects and a light (no shadows: an approximation).
  {
    std::ofstream out(dir.path / "warn.ray");
    out << "SBT-raytracer 1.0\n"
           "point_light { position = (0, 4, 4); color = (1, 1, 1); }\n"
           "spot_light { position = (0, 4, 4); }\n"
           "torus { }\n"
           "sphere { }\n"
           "translate(2, 0, 0, box { })\n";
  }
  const Run r = run_rayster(dir, "raycast warn.ray --size 32x24 -o out.png");
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = lines_of(r.err);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] ==
        "rayster: warning: warn.ray: line 3, column 1: unknown block \"spot_light\" "
        "skipped");
  CHECK(lines[1] ==
        "rayster: warning: warn.ray: line 4, column 1: unknown block \"torus\" skipped");
  CHECK(starts_with(lines[2], "rayster: warning: warn.ray: approximated:"));
  CHECK(lines[2].find("shadows (sphere@5, box@6)") != std::string::npos);
  CHECK(lines[2].find("`rayster info warn.ray` lists them") != std::string::npos);
  CHECK(fs::is_regular_file(dir.path / "out.png"));
}

TEST_CASE("ray: more than five warnings are summed up in one line", "[ray][cli]") {
  TempDir dir("ray-warnings");
  {
    std::ofstream out(dir.path / "many.ray");
    out << "SBT-raytracer 1.0\n";
    for (int i = 0; i < 8; ++i) out << "area_light { }\n";
    out << "sphere { }\n";
  }
  const Run r = run_rayster(dir, "raster many.ray --size 32x24 -o out.png");
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = lines_of(r.err);
  // Five warnings, the count of the rest; one object and no light: nothing approximated.
  REQUIRE(lines.size() == 6);
  for (int i = 0; i < 5; ++i)
    CHECK(lines[std::size_t(i)] ==
          fmt::format("rayster: warning: many.ray: line {}, column 1: unknown block "
                      "\"area_light\" skipped",
                      i + 2));
  CHECK(lines[5] ==
        "rayster: warning: many.ray: 3 more warnings (`rayster info many.ray` lists "
        "them)");
}
