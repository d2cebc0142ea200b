// test_hardening.cpp: hostile input (docs/hardening.md): every refusal is one readable line,
// and files that are not regular files (devices, FIFOs, folders) are refused without reading
// them, so nothing hangs or fills the memory.
#include <OpenImageIO/imagebuf.h>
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

namespace {

// A scene that reads a mesh (tri.obj) and a texture (NAME, any image format OIIO writes),
// written into `dir`; returns the scene's path.
std::string scene_with_inputs(const TempDir& dir, const std::string& texture) {
  fs::copy_file(std::string(RAYSTER_SOURCE_DIR) + "/scenes/textures/checker.png", dir / "c.png");
  if (fs::path(texture).extension() == ".png") {
    fs::copy_file(dir / "c.png", dir / texture);
  } else {  // the same image as EXR, through the program's own converter of the PNG
    OIIO::ImageBuf png(dir / "c.png");
    REQUIRE(png.write(dir / texture));
  }
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                    "f 1/1 2/2 3/3\n";
  std::ofstream(dir / "scene.json") << R"({
    "camera": { "eye": [0.3, 0.3, 3], "center": [0.3, 0.3, 0] },
    "materials": { "t": { "texture": ")" + texture +
                                           R"(" } },
    "objects": [ { "mesh": "tri.obj", "material": "t" } ] })";
  return dir / "scene.json";
}

// `args` (run in `dir`) is refused with one line naming `phrase`, and `input` is unchanged.
void check_input_kept(const TempDir& dir, const std::string& args, const std::string& input,
                      const std::string& phrase) {
  const std::string before = rayster::testing::read_text(dir.path / input);
  const auto files_before = rayster::testing::files_in(dir.path);
  const auto run = rayster::testing::run_rayster(dir, args);
  INFO("rayster " << args << "\nstderr: " << run.err);
  CHECK(run.exit_code == 2);
  CHECK(rayster::testing::line_count(run.err) == 1);
  CHECK_THAT(run.err, Contains(phrase));
  CHECK(rayster::testing::read_text(dir.path / input) == before);
  CHECK(rayster::testing::files_in(dir.path) == files_before);  // nothing written
}

}  // namespace

TEST_CASE("an output onto a file the scene reads is refused, by identity", "[hardening][cli]") {
  TempDir dir("collide");
  scene_with_inputs(dir, "tex.png");
  // -o onto the texture, directly, through a symbolic link and through a hard link.
  check_input_kept(dir, "raster scene.json -o tex.png", "tex.png", "which this run reads");
  fs::create_symlink("tex.png", dir.path / "link.png");
  check_input_kept(dir, "raycast scene.json -o link.png", "tex.png", "which this run reads (as");
  fs::create_hard_link(dir.path / "tex.png", dir.path / "hard.png");
  check_input_kept(dir, "raster scene.json -o ./hard.png", "tex.png", "refusing to overwrite");
  // The scene itself and its mesh, under other names (hard links with the output's extension).
  fs::create_hard_link(dir.path / "scene.json", dir.path / "scene.png");
  check_input_kept(dir, "raster scene.json -o scene.png", "scene.json", "-o");
  fs::create_hard_link(dir.path / "tri.obj", dir.path / "tri.exr");
  check_input_kept(dir, "raster scene.json --aov tri.exr -o out.png", "tri.obj", "--aov");
  check_input_kept(dir, "raycast scene.json --terms tri.exr -o out.png", "tri.obj", "--terms");
  check_input_kept(dir, "raster scene.json --terms tri.exr -o out.png", "tri.obj", "--terms");
  fs::create_hard_link(dir.path / "tri.obj", dir.path / "geometry.json");
  check_input_kept(dir, "info scene.json --geometry geometry.json", "tri.obj", "--geometry");
}

TEST_CASE("a folder output holding a file the scene reads under a name written is refused",
          "[hardening][cli]") {
  {  // compare --out DIR: the texture is DIR/a.png, which compare writes
    TempDir dir("collide");
    scene_with_inputs(dir, "a.png");
    check_input_kept(dir, "compare scene.json --size 16x12 --out .", "a.png",
                     "refusing to write a.png into this folder");
  }
  {  // raster --steps DIR: the texture is DIR/color_0001.png, the first frame's name
    TempDir dir("collide");
    scene_with_inputs(dir, "color_0001.png");
    check_input_kept(dir, "raster scene.json --size 16x12 --steps . -o out.png", "color_0001.png",
                     "--steps");
  }
  {  // raycast --steps DIR: the same, for the ray caster's frames
    TempDir dir("collide");
    scene_with_inputs(dir, "color_0001.png");
    check_input_kept(dir, "raycast scene.json --size 16x12 --steps . -o out.png", "color_0001.png",
                     "--steps");
  }
  {  // convert -o: the .ray file through a hard link named as the output
    TempDir dir("collide");
    std::ofstream(dir / "s.ray") << "SBT-raytracer 1.0\nsphere { }\n";
    fs::create_hard_link(dir.path / "s.ray", dir.path / "s.json");
    check_input_kept(dir, "convert s.ray -o s.json", "s.ray", "refusing to overwrite");
  }
  {  // a folder that holds the scene's files under other names is fine
    TempDir dir("collide");
    scene_with_inputs(dir, "tex.png");
    const auto run = rayster::testing::run_rayster(dir, "compare scene.json --size 16x12 --out .");
    INFO(run.err);
    CHECK(run.exit_code != 2);
    CHECK(fs::is_regular_file(dir.path / "report.json"));
  }
}

TEST_CASE("a render over the memory budget is refused before it allocates", "[hardening][cli]") {
  using rayster::testing::check_refused;
  // 4096 x 4096 with AOVs: 104 bytes a pixel, about 1.6 GiB; refused within 500 MiB.
  check_refused("raster --size 4096x4096 --aov out.exr -o out.png --memory-budget 500M",
                "a 4096x4096 render with AOVs needs about 1.6 GiB for its buffers, over the "
                "memory budget of 500.0 MiB");
  // Without AOVs, 40 bytes a pixel: 640 MiB.
  check_refused("raycast --size 4096x4096 -o out.png --memory-budget 600M",
                "needs about 640.0 MiB");
  // --steps keeps its animation frames: 1000 x 1000 at every 50 triangles is 104 frames.
  check_refused("raster --size 1000x1000 --steps frames --every 50 -o out.png --memory-budget 1G",
                "--steps at 1000x1000 (104 animation frames) needs about 1.2 GiB");
  // compare holds both renders with every AOV and its maps: 256 bytes a pixel, 768 MiB here.
  check_refused("compare --size 2048x1536 --out d --memory-budget 500M",
                "a 2048x1536 compare needs about 768.0 MiB for its buffers");
  // --terms adds a float RGB layer a term: the built-in scene's 2 lights make 9 layers, 108
  // bytes a pixel on the render's 40: 592 MiB at 2048x2048, refused within 500 MiB (the
  // render alone, 160 MiB, would fit).
  check_refused("raycast --size 2048x2048 -o out.png --terms t.exr --memory-budget 500M",
                "a 2048x2048 render and --terms needs about 592.0 MiB");
  check_refused("raster -o out.png --memory-budget 0", "expected a size such as 512M");
  check_refused("raster -o out.png --memory-budget 12Q", "expected a size such as 512M");
  // The same render within a budget that fits it is drawn.
  TempDir dir("budget");
  const auto run =
      rayster::testing::run_rayster(dir, "raster --size 64x48 -o out.png --memory-budget 1M");
  CHECK(run.exit_code == 0);
  CHECK(fs::is_regular_file(dir.path / "out.png"));
}

TEST_CASE("an OBJ whose faces would not fit the memory budget is refused before it is parsed",
          "[hardening][cli][obj]") {
  using rayster::testing::check_refused;
  // 20,000 faces of 8 bytes each: a 160 kB file that would take megabytes to load
  // (common/obj_loader.cpp, check_load_memory; docs/hardening.md, "OBJ meshes").
  TempDir input("obj-budget");
  {
    std::ofstream obj(input / "repeated.obj");
    obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 20000; ++i) obj << "f 1 2 3\n";
    std::ofstream scene(input / "scene.json");
    scene << R"({"camera": {"eye": [0.3, 0.3, 2], "center": [0.3, 0.3, 0], "up": [0, 1, 0]},
                 "objects": [{"mesh": "repeated.obj"}]})";
  }
  check_refused("raster \"" + input / "scene.json" + "\" -o out.png --memory-budget 2M",
                "repeated.obj: its 20000 faces (60000 corners) need about");
  check_refused("info \"" + input / "scene.json" + "\" --memory-budget 2M",
                "over the memory budget");
  // Within a budget that holds it, the same scene renders.
  TempDir dir("obj-budget-ok");
  const auto run = rayster::testing::run_rayster(
      dir, "raster \"" + input / "scene.json" + "\" --size 32x24 -o out.png --memory-budget 64M");
  INFO(run.err);
  CHECK(run.exit_code == 0);
  CHECK(fs::is_regular_file(dir.path / "out.png"));
}
