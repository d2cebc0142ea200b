// Image I/O: the 8-bit rule, the AOV channels, atomic writes.
#include <OpenImageIO/imagebuf.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "common/image_io.h"

using namespace rayster;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  fs::path dir =
      fs::temp_directory_path() / ("rayster-test-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
std::size_t file_count(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST_CASE("8-bit values are round(clamp(c) * 255)", "[image]") {
  CHECK(to_8bit(0.0f) == 0);
  CHECK(to_8bit(1.0f) == 255);
  CHECK(to_8bit(-0.5f) == 0);
  CHECK(to_8bit(3.0f) == 255);
  CHECK(to_8bit(0.5f) == 128);  // 127.5 rounds up
  CHECK(to_8bit(100.4f / 255.0f) == 100);
  CHECK(to_8bit(100.6f / 255.0f) == 101);
}

TEST_CASE("the PNG holds the colour rounded to 8 bits, the EXR every AOV exactly", "[image]") {
  const fs::path dir = fresh_dir("roundtrip");
  Framebuffer fb(3, 2, vec3(0.1f, 0.2f, 0.3f));
  fb.color[0] = {0.25f, 0.5f, 1.0f, 1.0f};
  fb.z[0] = 4.5f;
  fb.object_id[0] = 2;
  fb.prim_id[0] = 1234567;
  fb.normal[0] = {0.0f, 0.6f, 0.8f};
  fb.color[5] = {2.0f, -1.0f, 0.3f, 1.0f};

  write_png(fb, (dir / "a.png").string());
  OIIO::ImageBuf png((dir / "a.png").string());
  REQUIRE(png.read(0, 0, true, OIIO::TypeDesc::UINT8));
  REQUIRE(png.spec().nchannels == 3);
  const auto* px = static_cast<const std::uint8_t*>(png.localpixels());
  CHECK(int(px[0]) == 64);   // 0.25 * 255 = 63.75
  CHECK(int(px[1]) == 128);  // 127.5
  CHECK(int(px[2]) == 255);
  CHECK(int(px[3]) == 26);    // background 0.1 * 255 = 25.5
  CHECK(int(px[15]) == 255);  // pixel 5 clamped
  CHECK(int(px[16]) == 0);
  CHECK(int(px[17]) == 77);  // 76.5

  write_exr(fb, (dir / "a.exr").string());
  const Framebuffer back = read_exr((dir / "a.exr").string());
  CHECK(back.width == 3);
  CHECK(back.height == 2);
  CHECK(back.color == fb.color);
  CHECK(back.z[0] == 4.5f);
  CHECK(std::isinf(back.z[1]));
  CHECK(back.object_id == fb.object_id);
  CHECK(back.prim_id == fb.prim_id);
  CHECK(back.normal == fb.normal);
  CHECK(file_count(dir) == 2);  // no temporary files left behind
  fs::remove_all(dir);
}

TEST_CASE("a failed write leaves the existing file as it was and no temporary file", "[image]") {
  const fs::path dir = fresh_dir("atomic");
  const fs::path target = dir / "keep.png";
  std::ofstream(target) << "precious";
  REQUIRE_THROWS_AS(write_atomically(target.string(),
                                     [](const std::string& tmp) {
                                       std::ofstream(tmp) << "half";
                                       throw std::runtime_error("disk full");
                                     }),
                    InputError);
  std::ifstream in(target);
  std::string content;
  in >> content;
  CHECK(content == "precious");
  CHECK(file_count(dir) == 1);
  fs::remove_all(dir);
}

TEST_CASE("output paths in a missing folder or naming a folder are refused before rendering",
          "[image]") {
  const fs::path dir = fresh_dir("paths");
  CHECK_THROWS_WITH(check_output_path((dir / "nope" / "x.png").string()),
                    Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(check_output_path(dir.string()), Catch::Contains("is a folder"));
  CHECK_NOTHROW(check_output_path((dir / "x.png").string()));
  fs::remove_all(dir);
}

TEST_CASE("an EXR without Rayster's channels is refused naming the missing channel", "[image]") {
  const fs::path dir = fresh_dir("channels");
  OIIO::ImageBuf rgb(OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT));
  REQUIRE(rgb.write((dir / "rgb.exr").string()));
  CHECK_THROWS_WITH(read_exr((dir / "rgb.exr").string()), Catch::Contains("channel A"));
  fs::remove_all(dir);
}

TEST_CASE("IDs stored as 'all bits set' or negative read back as the background", "[image]") {
  const fs::path dir = fresh_dir("ids");
  OIIO::ImageSpec spec(3, 1, 10, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R", "G", "B", "A", "Z", "objectID", "primID", "N.x", "N.y", "N.z"};
  OIIO::ImageBuf image(spec);
  const float ids[3] = {4294967295.0f, -1.0f, 7.0f};
  for (int x = 0; x < 3; ++x) {
    image.setpixel(x, 0, 0, std::vector<float>{0, 0, 0, 0, 1, ids[x], ids[x], 0, 0, 1}.data());
  }
  REQUIRE(image.write((dir / "ids.exr").string()));
  const Framebuffer fb = read_exr((dir / "ids.exr").string());
  CHECK(fb.object_id == AovArray<std::int32_t>{-1, -1, 7});
  CHECK(fb.prim_id == AovArray<std::int32_t>{-1, -1, 7});
  fs::remove_all(dir);
}
