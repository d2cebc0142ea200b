// `--set POINTER=VALUE` (common/scene_overrides.h): JSON Pointer edits of a scene before the
// loader reads it. An edit changes exactly the value it names; a bad pointer or value gets one
// message naming the pointer and the edit, from the loader when the value is the problem.
#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "common/error.h"
#include "common/scene_loader.h"
#include "common/scene_overrides.h"
#include "tests/cli_support.h"

using namespace rayster;
using namespace rayster::testing;

namespace {

Scene edited(const std::vector<std::string>& sets, const std::string& path = "") {
  return load_scene_with_overrides(path, parse_overrides(sets));
}

// The message of the InputError that loading with `sets` throws ("" if none).
std::string refusal(const std::vector<std::string>& sets, const std::string& path = "") {
  try {
    (void)edited(sets, path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const Material& material_named(const Scene& s, const std::string& name) {
  for (const Material& m : s.materials)
    if (m.name == name) return m;
  FAIL("no material " << name);
  return s.materials[0];
}

}  // namespace

TEST_CASE("a scene edit (--set) changes exactly the values it names", "[overrides]") {
  const Scene base = default_scene();
  const Scene s = edited({"/camera/near=0.25", "/lights/1/spot_cutoff=30",
                          "/materials/red plastic/shininess=7", "/camera/eye=[1, 2, 9]"});
  CHECK(s.camera.near == 0.25f);
  CHECK(base.camera.near != 0.25f);
  CHECK(s.lights[1].spot_cutoff == 30.0f);
  CHECK(s.lights[0].spot_cutoff == base.lights[0].spot_cutoff);
  CHECK(material_named(s, "red plastic").shininess == 7.0f);
  CHECK(material_named(s, "floor").shininess == material_named(base, "floor").shininess);
  CHECK(s.camera.eye == vec3(1, 2, 9));
  CHECK(s.camera.far == base.camera.far);
  CHECK(s.path.empty());  // still the built-in scene
}

TEST_CASE("scene edits (--set) apply in order, the last one wins", "[overrides]") {
  CHECK(edited({"/camera/near=0.2", "/camera/near=0.3"}).camera.near == 0.3f);
}

TEST_CASE("a scene edit (--set) can add a member and append an array element", "[overrides]") {
  const Scene base = default_scene();
  const Scene s = edited({"/lights/-={\"position\": [0, 5, 0, 1]}"});
  CHECK(s.lights.size() == base.lights.size() + 1);
  CHECK(s.lights.back().position == vec4(0, 5, 0, 1));
  const Scene t = edited({"/lights/2={\"position\": [0, 4, 0, 1]}"});  // index == size appends
  CHECK(t.lights.size() == base.lights.size() + 1);
}

TEST_CASE("a scene edit (--set) on a scene file keeps its folder for relative paths",
          "[overrides]") {
  const std::string path = std::string(RAYSTER_TEST_DIR) + "/../scenes/default.json";
  const Scene s = edited({"/camera/fovy=60"}, path);
  CHECK(s.camera.fovy == 60.0f);
  CHECK(s.path == path);
}

TEST_CASE("a value the loader refuses gets the loader's message and names the edit",
          "[overrides]") {
  const std::string m = refusal({"/camera/near=-1"});
  CHECK(m ==
        "<default scene>: /camera/near: expected a positive number, got -1 (--set "
        "/camera/near=-1)");
  CHECK(refusal({"/camera/near=80"}).find("/camera/far: near (80) must be less than far") !=
        std::string::npos);
  CHECK(refusal({"/camera/fovy=\"wide\""}).find("/camera/fovy: expected a number") !=
        std::string::npos);
  CHECK(refusal({"/camera/nera=1"}).find("unknown field \"nera\"") != std::string::npos);
}

TEST_CASE("a pointer to a place that does not exist is refused, naming it", "[overrides]") {
  CHECK(refusal({"/lights/9/spot_cutoff=30"}) ==
        "<default scene>: /lights/9/spot_cutoff: index 9 is out of range: /lights has 2 "
        "element(s) (--set /lights/9/spot_cutoff=30)");
  CHECK(refusal({"/camera/near/x=1"}).find("/camera/near is a number, not an object or array") !=
        std::string::npos);
  CHECK(refusal({"/nothing/here=1"}).find("no field \"nothing\" at the top") != std::string::npos);
  CHECK(refusal({"/lights/01/spot_cutoff=1"}).find("is not an array index") != std::string::npos);
}

TEST_CASE("a malformed --set is refused before any scene is read", "[overrides]") {
  const auto message = [](const std::string& text) {
    try {
      (void)parse_override(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message("/camera/near").find("expected POINTER=VALUE") != std::string::npos);
  CHECK(message("camera/near=1").find("must start with '/'") != std::string::npos);
  CHECK(message("/camera/~2=1").find("is not a JSON Pointer") != std::string::npos);
  CHECK(message("/camera/near=abc").find("is not JSON") != std::string::npos);
  CHECK(message(std::string(5000, '/') + "=1").find("longer than") != std::string::npos);
  // fuzz/corpus/set/pointer_not_utf8.txt: a field name that is not UTF-8 once made the
  // edited document fail to serialise (an internal error, not a message).
  CHECK(message("/came\x8e\x9e=1").find("is not UTF-8 text") != std::string::npos);
  CHECK(message("/came\x8e\x9e=1").find('\n') == std::string::npos);
  CHECK(parse_override("/a~1b/c~0d=\"x=y\"").value == "x=y");  // only the first '=' splits
}

TEST_CASE("override_arguments gives a command line a shell reads back", "[overrides]") {
  CHECK(override_arguments(
            parse_overrides({"/camera/near=0.5", "/materials/red plastic/name=\"it's\""})) ==
        " --set '/camera/near=0.5' --set '/materials/red plastic/name=\"it'\\''s\"'");
}

TEST_CASE("every subcommand that reads a scene takes --set", "[overrides][cli]") {
  TempDir dir;
  const Run info = run_rayster(dir, "info --set /camera/near=0.75");
  REQUIRE(info.exit_code == 0);
  CHECK(info.out.find("near 0.75") != std::string::npos);
  const Run a = run_rayster(dir, "raycast --size 64x48 --explain 32,24 --json");
  const Run b =
      run_rayster(dir, "raycast --size 64x48 --explain 32,24 --json --set /camera/fovy=20");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(a.out != b.out);
  check_refused("raster --size 64x48 -o out.png --set /camera/near=-1",
                "/camera/near: expected a positive number, got -1 (--set /camera/near=-1)");
  check_refused("raycast --size 64x48 -o out.png --set /lights/5/position=[0,0,0,1]",
                "index 5 is out of range");
  check_refused("compare --size 64x48 --out cmp --set /camera/far=0", "/camera/far");
  check_refused("info --set /camera=", "is not JSON");
}
