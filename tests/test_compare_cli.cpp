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

// The coincident-surface and depth-precision scenes of tests/data/coplanar/.
std::string coplanar(const std::string& name) {
  return std::string(RAYSTER_SOURCE_DIR) + "/tests/data/coplanar/" + name;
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
       {"a.png", "b.png", "renders.png", "classes.png", "depth.png", "depth_diff.png",
        "color_diff.png", "terms.png", "raycast.exr", "raster.exr", "report.json", "report.html"})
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

TEST_CASE("compare: coincident faces are coplanar ties and agree when they look the same",
          "[compare][cli]") {
  const TempDir dir;
  for (const char* name : {"duplicate_face.json", "reversed_face.json", "overlapping_quads.json"}) {
    for (const char* shading : {"phong", "gouraud"}) {
      INFO(name << " " << shading);
      const std::string out = dir / (std::string(name) + shading);
      const Run run = compare(dir, coplanar(name) + " --shading " + shading + " --out " + out);
      INFO(run.out << run.err);
      CHECK(run.exit_code == 0);
      CHECK(run.out.find("coplanar tie") != std::string::npos);
      const auto j = nlohmann::json::parse(read_text(out + "/report.json"));
      // Both renderers see the one plane, each reporting one of the coincident triangles: a
      // whole area of such pixels, neither an edge nor a crossing, which passes the gate
      // because the colours agree.
      CHECK(j["classes"]["coplanar_tie"].get<int>() > 20);
      CHECK(j["details"]["coplanar"] == j["classes"]["coplanar_tie"]);
      CHECK(j["classes"]["edge_tie"].get<int>() <= 3);
      CHECK(j["classes"]["crossing_tie"] == 0);
      CHECK(j["classes"]["mismatch"] == 0);
      CHECK(j["coplanar_color"]["max"].get<double>() <= 1.0 / 255.0);
      CHECK(read_text(out + "/report.html").find("coincident surfaces") != std::string::npos);
    }
  }
}

TEST_CASE("compare: coplanar ties whose colours differ fail the gate", "[compare][cli]") {
  const TempDir dir;
  {
    INFO("two coplanar quads of different materials");
    const Run run =
        compare(dir, coplanar("overlapping_quads_materials.json") + " --out " + (dir / "mat"));
    INFO(run.out << run.err);
    CHECK(run.exit_code == 1);
    CHECK(run.out.find("failed: coplanar tie colours") != std::string::npos);
    const auto j = nlohmann::json::parse(read_text(dir / "mat/report.json"));
    CHECK(j["classes"]["coplanar_tie"].get<int>() > 20);
    CHECK(j["classes"]["mismatch"] == 0);
    CHECK(j["coplanar_color"]["max"].get<double>() > 0.1);  // red against blue
    bool failed = false;
    for (const auto& check : j["checks"])
      if (check["name"] == "coplanar tie colours") failed = !check["pass"].get<bool>();
    CHECK(failed);
  }
  {
    INFO("a face and its reversed copy under flat shading: the face normals point apart");
    const Run run =
        compare(dir, coplanar("reversed_face.json") + " --shading flat --out " + (dir / "flat"));
    CHECK(run.exit_code == 1);
    CHECK(run.out.find("failed: coplanar tie colours") != std::string::npos);
  }
}

TEST_CASE("compare: interpenetrating surfaces are not coplanar ties", "[compare][cli]") {
  const TempDir dir;
  // Surfaces through each other at an angle meet along curves, not over areas: no pixel of
  // theirs is on two coplanar triangles (test_compare.cpp checks a crossing tie pixel by pixel).
  const Run run =
      compare(dir, scene("interpenetrating.json") + " --size 160x120 --out " + (dir / "out"));
  INFO(run.out << run.err);
  CHECK(run.exit_code == 0);
  const auto j = nlohmann::json::parse(read_text(dir / "out/report.json"));
  CHECK(j["classes"]["coplanar_tie"] == 0);
}

TEST_CASE("compare: a depth buffer that cannot hold the depths is named in the verdict",
          "[compare][cli]") {
  const TempDir dir;
  // near 1e-9, far 1e9: the rasterizer's window depth rounds to 1 everywhere and it draws
  // nothing; the ray caster sees the sphere.
  const Run run = compare(dir, coplanar("depth_precision.json") + " --out " + (dir / "out"));
  INFO(run.out << run.err);
  CHECK(run.exit_code == 1);
  CHECK(run.out.find("verdict: DISAGREE: the z-buffer (float window depth) cannot separate") !=
        std::string::npos);
  CHECK(run.out.find("far/near = 1e+18") != std::string::npos);
  CHECK(run.out.find("on 100% of the covered pixels") != std::string::npos);
  const auto j = nlohmann::json::parse(read_text(dir / "out/report.json"));
  const auto& p = j["depth_precision"];
  CHECK(p["limits"] == true);
  CHECK(p["far_near_ratio"].get<double>() == Approx(1e18).epsilon(1e-6));
  CHECK(p["at_far_fraction"] == 1.0);
  CHECK(p["mismatches_explained"] == j["classes"]["mismatch"]);
  CHECK(j["classes"]["mismatch"].get<int>() > 100);
  const std::string html = read_text(dir / "out/report.html");
  CHECK(html.find("<h2>Depth precision</h2>") != std::string::npos);
  CHECK(html.find("cannot separate") != std::string::npos);
  // An ordinary scene: the diagnosis is there, and says nothing is wrong.
  const Run ok = compare(dir, scene("seed_block.json") + " --size 64x48 --out " + (dir / "ok"));
  CHECK(ok.exit_code == 0);
  const auto k = nlohmann::json::parse(read_text(dir / "ok/report.json"));
  CHECK(k["depth_precision"]["limits"] == false);
  CHECK(k["depth_precision"]["at_far"] == 0);
}
