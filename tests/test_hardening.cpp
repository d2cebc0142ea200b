// test_hardening.cpp: hostile input (docs/hardening.md): every refusal is one readable line,
// and files that are not regular files (devices, FIFOs, folders) are refused without reading
// them, so nothing hangs or fills the memory.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"
#include "common/input_file.h"
#include "common/obj_loader.h"
#include "common/scene_loader.h"
#include "common/texture.h"
#include "tests/cli_support.h"

namespace {

using namespace rayster;
using Catch::Matchers::Contains;
using rayster::testing::TempDir;
namespace fs = std::filesystem;

// The message parse_scene gives for `text`.
std::string refusal(const std::string& text) {
  try {
    parse_scene(text, "test.json");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("the scene was accepted: " << text.substr(0, 200));
  return "";
}

std::string with_material_name(const std::string& json_name) {
  return R"({ "objects": [ { "shape": { "type": "sphere" }, "material": ")" + json_name +
         R"(" } ] })";
}

void make_fifo(const std::string& path) {
  REQUIRE(mkfifo(path.c_str(), 0600) == 0);
}

}  // namespace

TEST_CASE("control characters in echoed input are escaped, so a message stays one line",
          "[hardening]") {
  const std::string m = refusal(with_material_name(R"(a\nb\rc\u0001d)"));
  CHECK(m.find('\n') == std::string::npos);
  CHECK(m.find('\r') == std::string::npos);
  CHECK_THAT(m, Contains(R"(a\nb\rc\x01d)"));
}

TEST_CASE("bytes that are not UTF-8 are shown as \\xNN; UTF-8 text is kept", "[hardening]") {
  CHECK(printable("caf\xC3\xA9", 100) == "caf\xC3\xA9");
  CHECK(printable("a\xFF"
                  "b",
                  100) == "a\\xffb");
  CHECK(printable("\xC3", 100) == "\\xc3");                         // a sequence cut short
  CHECK(printable("\xC0\xAF", 100) == "\\xc0\\xaf");                // overlong encoding of '/'
  CHECK(printable("\xF0\x9F\x99\x82", 100) == "\xF0\x9F\x99\x82");  // a 4-byte character
}

TEST_CASE("a very long echoed key is cut with an ellipsis", "[hardening]") {
  const std::string key(1 << 20, 'k');
  const std::string m =
      refusal(R"({ "objects": [ { "shape": { "type": "sphere" }, ")" + key + R"(": 1 } ] })");
  CHECK(m.size() < 4 * kMaxMessagePart);
  CHECK_THAT(m, Contains("kkk…"));
  CHECK(printable(std::string(10, 'x'), 4) == "xxxx…");
  CHECK(printable("\xC3\xA9\xC3\xA9\xC3\xA9", 2) == "\xC3\xA9\xC3\xA9…");  // cut between characters
}

TEST_CASE("a scene, mesh or texture path that is a device or a FIFO is refused unread",
          "[hardening]") {
  TempDir dir("hardening");
  const std::string fifo = dir / "pipe";
  make_fifo(fifo);
  // Opening a FIFO for reading would block until a writer comes: these must return at once.
  CHECK_THROWS_WITH(load_scene(fifo), Contains("FIFO") && Contains("not a file"));
  CHECK_THROWS_WITH(load_scene("/dev/zero"), Contains("character device"));
  CHECK_THROWS_WITH(load_obj(fifo), Contains("FIFO"));
  CHECK_THROWS_WITH(load_obj("/dev/zero"), Contains("character device"));
  CHECK_THROWS_WITH(Texture::load("/dev/urandom"), Contains("character device"));
  // Through a link, too.
  fs::create_symlink("/dev/zero", dir / "zero.json");
  CHECK_THROWS_WITH(load_scene(dir / "zero.json"), Contains("character device"));

  const std::string scene = dir / "scene.json";
  std::ofstream(scene) << R"({ "objects": [ { "mesh": "pipe" } ] })";
  CHECK_THROWS_WITH(load_scene(scene), Contains("/objects/0/mesh") && Contains("not a regular"));
  std::ofstream(scene) << R"({ "materials": { "m": { "texture": "/dev/zero" } },
                              "objects": [ { "shape": { "type": "sphere" }, "material": "m" } ] })";
  CHECK_THROWS_WITH(load_scene(scene),
                    Contains("/materials/m/texture") && Contains("not a regular"));
}

TEST_CASE("a file over the size limit is refused before it is read", "[hardening]") {
  TempDir dir("hardening");
  const std::string big = dir / "big.json";
  {
    std::ofstream out(big);
    out << "{}";
  }
  fs::resize_file(big, kMaxSceneFileBytes + 1);  // sparse: no disk space used
  CHECK_THROWS_WITH(load_scene(big), Contains("over the limit of 256.0 MiB"));
  CHECK_THROWS_WITH(read_regular_file("", "the scene", 10), Contains("path is empty"));
}

TEST_CASE("rayster info on a device file is refused with one line, exit 2", "[hardening][cli]") {
  TempDir dir("hardening");
  const auto run = rayster::testing::run_rayster(dir, "info /dev/zero");
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Contains("/dev/zero") && Contains("character device"));
  CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  CHECK(run.out.empty());
}

TEST_CASE("thread counts outside [0, 256] is refused with one line naming the range",
          "[hardening][cli]") {
  using rayster::testing::check_refused;
  for (const char* value : {"-1", "257", "abc", "1.5", "99999999999999999999999999999999999999"}) {
    INFO("--threads " << value);
    check_refused(std::string("raster --threads ") + value + " --size 8x6 -o out.png",
                  "--threads: expected a whole number in [0, 256]");
  }
  check_refused("raycast --threads -1 --size 8x6 -o out.png", "[0, 256]");
  check_refused("compare --threads 1000 --size 8x6 --out maps", "[0, 256]");
  // A long value is cut, not echoed in full.
  TempDir dir("hardening");
  const auto run = rayster::testing::run_rayster(dir, "raster --threads " + std::string(300, '9'));
  CHECK(run.exit_code == 2);
  CHECK(run.err.size() < 160);
}

TEST_CASE("a thread count above the cores renders silently, the same image", "[hardening][cli]") {
  TempDir dir("hardening");
  for (const std::string renderer : {"raster", "raycast"}) {
    INFO(renderer);
    const auto many =
        rayster::testing::run_rayster(dir, renderer + " --threads 256 --size 64x48 -o many.png");
    const auto one =
        rayster::testing::run_rayster(dir, renderer + " --threads 1 --size 64x48 -o one.png");
    CHECK(many.exit_code == 0);
    CHECK(one.exit_code == 0);
    CHECK(many.err.empty());  // no "TBB Warning: The number of workers is currently limited"
    CHECK(rayster::testing::read_text(dir.path / "many.png") ==
          rayster::testing::read_text(dir.path / "one.png"));
  }
}

TEST_CASE("an empty path is refused, not taken for the built-in scene", "[hardening][cli]") {
  using rayster::testing::check_refused;
  check_refused("info \"\"", "scene: the path is empty");
  check_refused("raycast \"\" -o out.png", "scene: the path is empty");
  check_refused("raster -o \"\"", "--output: the path is empty");
  check_refused("raster --aov \"\" -o out.png", "--aov: the path is empty");
  check_refused("compare \"\" --out maps", "inputs: the path is empty");
  check_refused("convert \"\" -o out.json", "scene: the path is empty");
}
