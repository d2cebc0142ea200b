// `rayster compare` as a student runs it: scene mode writes every map and both reports and
// exits 0 when the renderers agree, a mutation makes it exit 1 with the expected class, file
// mode reads AOVs made earlier, and bad input gets one message, exit code 2 and no report.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "common/image_io.h"
#include "tests/cli_support.h"

namespace fs = std::filesystem;

namespace {

using namespace rayster::testing;

Run compare(const TempDir& dir, const std::string& args) {
  return run_rayster(dir, "compare " + args);
}

std::string scene(const std::string& name) {
  return std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name;
}

}  // namespace

TEST_CASE("compare: a scene rendered both ways agrees, with every map and report written",
          "[compare][cli]") {
  const TempDir dir;
  const Run run = compare(
      dir, scene("seed_block.json") + " --shading gouraud --size 64x48 --out " + (dir / "out"));
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  CHECK(run.out.find("verdict: AGREE") != std::string::npos);
  CHECK(run.out.find("report.html") != std::string::npos);
  for (const char* f :
       {"a.png", "b.png", "renders.png", "classes.png", "depth_diff.png", "color_diff.png",
        "terms.png", "raycast.exr", "raster.exr", "report.json", "report.html"})
    CHECK(fs::exists(dir / ("out/" + std::string(f))));
  const auto j = nlohmann::json::parse(read_text(dir / "out/report.json"));
  CHECK(j["verdict"] == "agree");
  CHECK(j["classes"]["mismatch"] == 0);
  CHECK(j["geometry_checked"] == true);
  CHECK(j["shading"] == "gouraud");
  CHECK(j["tolerances"].contains("depth_rel"));
  CHECK(j["pixels"] == 64 * 48);
  const std::string html = read_text(dir / "out/report.html");
  CHECK(html.find("classes.png") != std::string::npos);
  CHECK(html.find("report.json") != std::string::npos);

  SECTION("file mode reads the AOVs back and agrees too, with and without the scene") {
    const std::string a = dir / "out/raycast.exr", b = dir / "out/raster.exr";
    Run files = compare(dir, a + " " + b + " --out " + (dir / "files"));
    CHECK(files.exit_code == 0);
    auto jf = nlohmann::json::parse(read_text(dir / "files/report.json"));
    CHECK(jf["mode"] == "files");
    CHECK(jf["geometry_checked"] == false);
    CHECK(jf["terms"]["available"] == false);
    CHECK_FALSE(fs::exists(dir / "files/terms.png"));
    files = compare(
        dir, a + " " + b + " --scene " + scene("seed_block.json") + " --out " + (dir / "files"));
    CHECK(files.exit_code == 0);
    jf = nlohmann::json::parse(read_text(dir / "files/report.json"));
    CHECK(jf["geometry_checked"] == true);
  }
}

TEST_CASE("compare: a mutation makes the gate fail with the class it expects", "[compare][cli]") {
  const TempDir dir;
  const Run run = compare(
      dir, scene("overlap.json") + " --size 80x60 --mutate no-depth-test --out " + (dir / "out"));
  INFO(run.out << run.err);
  CHECK(run.exit_code == 1);
  CHECK(run.out.find("verdict: DISAGREE") != std::string::npos);
  const auto j = nlohmann::json::parse(read_text(dir / "out/report.json"));
  CHECK(j["verdict"] == "disagree");
  CHECK(j["mutation"]["name"] == "no-depth-test");
  CHECK(j["mutation"]["detected"] == true);
  CHECK(j["details"]["other_object"].get<int>() > 0);
  CHECK_FALSE(j["worst_pixels"].empty());
  CHECK(j["worst_pixels"][0]["explain"][1].get<std::string>().find("--no-depth-test --explain") !=
        std::string::npos);
}

TEST_CASE("compare: bad input is refused with exit code 2 and no report", "[compare][cli]") {
  const TempDir dir;
  const std::string out = " --out " + (dir / "out");
  {
    INFO("one AOV file alone");
    const Run r = compare(dir, (dir / "a.exr") + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("two AOV files") != std::string::npos);
  }
  {
    INFO("AOV files that do not exist");
    CHECK(compare(dir, (dir / "a.exr") + " " + (dir / "b.exr") + out).exit_code == 2);
  }
  {
    INFO("an unknown mutation");
    const Run r = compare(dir, "--mutate no-such-thing" + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("pixel-corner") != std::string::npos);  // the known names are listed
  }
  {
    INFO("--out is a file");
    std::ofstream(dir / "file.txt") << "x";
    CHECK(compare(dir, "--size 8x8 --out " + (dir / "file.txt")).exit_code == 2);
  }
  {
    INFO("no --out");
    CHECK(compare(dir, "--size 8x8").exit_code == 2);
  }
  {
    INFO("AOV files of different sizes, and --mutate in file mode");
    rayster::write_exr(rayster::Framebuffer(4, 4, rayster::vec3(0.0f)), dir / "a.exr");
    rayster::write_exr(rayster::Framebuffer(5, 4, rayster::vec3(0.0f)), dir / "b.exr");
    const Run r = compare(dir, (dir / "a.exr") + " " + (dir / "b.exr") + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("same size") != std::string::npos);
    CHECK(compare(dir, (dir / "a.exr") + " " + (dir / "a.exr") + " --mutate affine" + out)
              .exit_code == 2);
  }
  CHECK_FALSE(fs::exists(dir / "out/report.json"));
  // And the same empty AOVs compared with themselves agree.
  CHECK(compare(dir, (dir / "a.exr") + " " + (dir / "a.exr") + out).exit_code == 0);
}

TEST_CASE("compare --list-mutations prints the catalogue", "[compare][cli]") {
  const TempDir dir;
  const Run r = compare(dir, "--list-mutations");
  CHECK(r.exit_code == 0);
  for (const char* name : {"affine", "pixel-corner", "no-depth-test", "no-near-clip"})
    CHECK(r.out.find(name) != std::string::npos);
}
