// `rayster info --vertex OBJECT:INDEX` and `--geometry FILE` (lecture 03, "3D Geometry
// Pipeline"): one vertex followed through every space, against the matrices worked out here
// with GLM from the scene's own camera and transform.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/camera.h"
#include "common/scene_loader.h"
#include "tests/cli_support.h"

namespace {

using namespace rayster;
using namespace rayster::testing;

const std::string kWarpRow = std::string(RAYSTER_TEST_DIR) + "/../scenes/warp_row.json";
const std::string kNearCrossing = std::string(RAYSTER_TEST_DIR) + "/../scenes/near_crossing.json";

void check_close(const nlohmann::json& got, const glm::dvec4& want, int n) {
  REQUIRE(got.is_array());
  REQUIRE(int(got.size()) == n);
  for (int i = 0; i < n; ++i)
    CHECK(got[i].get<double>() == Approx(want[i]).margin(1e-5).epsilon(1e-5));
}

}  // namespace

TEST_CASE(
    "rayster info --vertex follows one vertex through object, world, eye, clip, NDC and window",
    "[info][cli]") {
  TempDir dir;
  const Run r = run_rayster(dir, "info " + kWarpRow + " --vertex near_box:19 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);

  const Scene scene = load_scene(kWarpRow);
  const Object& box = scene.objects.at(1);
  REQUIRE(box.name == "near_box");
  const Camera cam(scene.camera, scene.image.width, scene.image.height);
  const glm::vec4 object(box.mesh.positions.at(19), 1.0f);
  const glm::vec4 world = box.model * object;
  const glm::vec4 eye = cam.view() * world;
  const glm::vec4 clip = cam.projection() * eye;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  const glm::vec3 window = cam.ndc_to_window(ndc);

  CHECK(j["object_name"] == "near_box");
  CHECK(j["vertex"] == 19);
  check_close(j["object"], glm::dvec4(object), 3);
  check_close(j["world"], glm::dvec4(world), 3);
  check_close(j["eye"], glm::dvec4(eye), 3);
  CHECK(j["eye_depth"].get<double>() == Approx(-eye.z));
  check_close(j["clip"], glm::dvec4(clip), 4);
  CHECK(j["clip"][3].get<double>() == Approx(-eye.z));  // w = eye depth
  REQUIRE(j["in_front"] == true);
  check_close(j["ndc"], glm::dvec4(glm::dvec3(ndc), 0.0), 3);
  check_close(j["window"], glm::dvec4(glm::dvec3(window), 0.0), 3);

  // The same numbers as a table, one row per space, in pipeline order.
  const Run t = run_rayster(dir, "info " + kWarpRow + " --vertex 1:19");
  REQUIRE(t.exit_code == 0);
  std::size_t at = 0;
  for (const char* row :
       {"\n  object ", "\n  world ", "\n  eye ", "\n  clip ", "\n  NDC ", "\n  window "}) {
    const std::size_t found = t.out.find(row, at);
    INFO(row << "\n" << t.out);
    CHECK(found != std::string::npos);
    at = found == std::string::npos ? at : found;
  }
}

TEST_CASE("rayster info --vertex says a vertex behind the eye has no NDC", "[info][cli]") {
  TempDir dir;
  // near_crossing.json's box vertex 8 (-0.5, 0.5, 0.5) is just behind the eye (clip w < 0).
  const Run r = run_rayster(dir, "info " + kNearCrossing + " --vertex box:8 --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["clip"][3].get<double>() < 0.0);
  CHECK(j["in_front"] == false);
  CHECK(j["ndc"].is_null());
  CHECK(j["window"].is_null());
}

TEST_CASE("rayster info --geometry writes every triangle and vertex in every space",
          "[info][cli]") {
  TempDir dir;
  const Run r = run_rayster(dir, "info " + kWarpRow + " --geometry geo.json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(read_text(dir.path / "geo.json"));
  const Scene scene = load_scene(kWarpRow);
  REQUIRE(j["objects"].size() == scene.objects.size());
  for (std::size_t o = 0; o < scene.objects.size(); ++o) {
    CHECK(j["objects"][o]["triangles"].size() == scene.objects[o].mesh.triangles.size());
    for (const char* space : {"object", "world", "eye", "clip", "ndc", "window"})
      CHECK(j["objects"][o]["vertices"][space].size() == scene.objects[o].mesh.positions.size());
  }
  CHECK(j["camera"]["near"] == Approx(scene.camera.near));
}

TEST_CASE("rayster info --vertex refuses a bad OBJECT:INDEX with one message and exit 2",
          "[info][cli]") {
  for (const auto& [args, phrase] :
       std::vector<std::pair<std::string, std::string>>{{"--vertex nosuch:0", "no object named"},
                                                        {"--vertex near_box:99999", "vertex index"},
                                                        {"--vertex near_box", "OBJECT:INDEX"},
                                                        {"--vertex near_box:-1", "vertex index"}}) {
    check_refused("info " + kWarpRow + " " + args, phrase);
  }
  TempDir dir;
  const Run r = run_rayster(dir, "info --json");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("--vertex") != std::string::npos);
}
