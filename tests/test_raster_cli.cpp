// `rayster raster` as a student runs it: outputs appear, --explain --json is one JSON document,
// --threads does not change the image, and bad input gets one message, exit code 2 and no
// files.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "tests/cli_support.h"

namespace fs = std::filesystem;

using namespace rayster::testing;

TEST_CASE("rayster raster writes the PNG and the AOV file", "[raster]") {
  TempDir dir;
  const Run r = run_rayster(dir, "raster --size 160x120 -o out.png --aov out.exr");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::file_size(dir.path / "out.png") > 0);
  CHECK(fs::file_size(dir.path / "out.exr") > 0);
}

TEST_CASE("rayster raster gives the same image for --threads 1 and 2", "[raster]") {
  TempDir dir;
  REQUIRE(run_rayster(dir, "raster --size 200x150 --shading gouraud --threads 1 -o one.png")
              .exit_code == 0);
  REQUIRE(run_rayster(dir, "raster --size 200x150 --shading gouraud --threads 2 -o two.png")
              .exit_code == 0);
  CHECK(read_text(dir.path / "one.png") == read_text(dir.path / "two.png"));
}

TEST_CASE("rayster raster --explain --json prints one JSON document", "[raster]") {
  TempDir dir;
  const Run r = run_rayster(dir, "raster --size 160x120 --explain 80,70 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["renderer"] == "raster");
  CHECK(j["pixel"] == nlohmann::json::array({80, 70}));
  CHECK(j["matches_render"] == true);
  CHECK(j.contains("triangles"));
  CHECK(files_in(dir.path) == 0);
}

TEST_CASE("rayster raster --explain prints the stages in words", "[raster]") {
  TempDir dir;
  const Run r = run_rayster(dir, "raster --size 160x120 --explain 80,70");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("depth test") != std::string::npos);
  CHECK(r.out.find("Winner") != std::string::npos);
}

TEST_CASE("rayster raster --steps writes numbered frames", "[raster]") {
  TempDir dir;
  const Run r = run_rayster(dir, "raster --size 64x48 -o out.png --steps frames --every 2000 -q");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(dir.path / "frames" / "color_0001.png"));
  CHECK(fs::exists(dir.path / "frames" / "depth_0001.png"));
  CHECK(fs::exists(dir.path / "frames" / "contact_sheet.png"));
}

TEST_CASE("rayster raster refuses bad input with one message, exit 2 and no files", "[raster]") {
  check_refused("raster no_such_scene.json -o out.png", "no_such_scene.json");
  check_refused("raster --explain 640,10 -o out.png", "--explain");
  check_refused("raster --explain 5,-1", "--explain");
  check_refused("raster --size 0x0 -o out.png", "--size");
  check_refused("raster -o no_such_folder/out.png", "no_such_folder");
  check_refused("raster -o out.png --steps frames --every 0", "--every");
  check_refused("raster -o out.png --steps frames --every 1", "--every");  // > 2000 frames
  check_refused("raster -o out.png --every 5", "--every");                 // without --steps
  check_refused("raster -o out.png --interp sideways", "--interp");
}

TEST_CASE("rayster raster refuses a broken scene file, naming it", "[raster]") {
  TempDir dir;
  {
    std::ofstream bad(dir / "broken.json");
    bad << "{ \"objects\": [ { \"shape\": { \"type\": \"sphere\" } ], }\n";
  }
  const Run r = run_rayster(dir, "raster broken.json -o out.png");
  CHECK(r.exit_code == 2);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find("broken.json") != std::string::npos);
  CHECK(!fs::exists(dir.path / "out.png"));
}

TEST_CASE("rayster bench raster --json reports every measurement", "[raster]") {
  TempDir dir;
  const Run r = run_rayster(dir, "bench raster fill-1 --repeats 1 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"].size() == 2);  // 1 and 2 threads
  for (const auto& row : j["results"]) {
    CHECK(row["scene"] == "fill-1");
    CHECK(row["frame_ms"]["median"].get<double>() > 0.0);
    CHECK(row["raster_all_aovs_ms"]["median"].get<double>() > 0.0);
    CHECK(row.contains("mtris_per_s"));
  }
  CHECK(run_rayster(dir, "bench raster --repeats 0").exit_code == 2);
}
