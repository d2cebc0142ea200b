// `rayster raycast/raster --terms OUT.exr`: the lighting equation's terms as EXR layers
// (app/terms_export.h). The terms must add up to the rendered colour (Phong: one evaluation
// per pixel, clamped once), both renderers must write the same layers, and a bad name is
// refused before anything is written.
#include <OpenImageIO/imagebuf.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/image_io.h"
#include "tests/cli_support.h"

namespace {

using namespace rayster::testing;

const std::string kScenes = std::string(RAYSTER_TEST_DIR) + "/../scenes/";

struct Terms {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> names;
  std::vector<float> pixels;
  float at(int i, int c) const { return pixels[std::size_t(i) * channels + c]; }
};

Terms read_terms(const std::string& path) {
  OIIO::ImageBuf image(path);
  REQUIRE(image.read(0, 0, true, OIIO::TypeDesc::FLOAT));
  Terms t;
  t.width = image.spec().width;
  t.height = image.spec().height;
  t.channels = image.spec().nchannels;
  t.names = image.spec().channelnames;
  t.pixels.resize(std::size_t(t.width) * t.height * t.channels);
  REQUIRE(image.get_pixels(image.roi(), OIIO::TypeDesc::FLOAT, t.pixels.data()));
  return t;
}

}  // namespace

TEST_CASE("rayster raycast --terms writes one RGB layer per term that adds up to the colour",
          "[terms][cli]") {
  TempDir dir;
  // lights.json: four lights of every kind, two-sided lighting, attenuation and spots.
  const Run run =
      run_rayster(dir, "raycast " + kScenes + "lights.json --shading phong --size 80x60 -q -o " +
                           (dir / "out.png") + " --aov " + (dir / "out.exr") + " --terms " +
                           (dir / "terms.exr"));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const Terms t = read_terms(dir / "terms.exr");
  const rayster::Framebuffer fb = rayster::read_exr(dir / "out.exr");
  REQUIRE(t.width == 80);
  REQUIRE(t.height == 60);
  REQUIRE(t.channels == 3 * (2 + 3 * 4));
  CHECK(t.names[0] == "emission.R");
  CHECK(t.names[3] == "global_ambient.R");
  CHECK(t.names[6] == "light0_ambient.R");
  CHECK(t.names[10] == "light0_diffuse.G");
  CHECK(t.names[t.channels - 1] == "light3_specular.B");
  int surface = 0;
  float worst = 0.0f, background_max = 0.0f;
  for (int i = 0; i < t.width * t.height; ++i) {
    if (fb.object_id[std::size_t(i)] < 0) {
      for (int c = 0; c < t.channels; ++c)
        background_max = std::max(background_max, std::abs(t.at(i, c)));
      continue;
    }
    ++surface;
    for (int rgb = 0; rgb < 3; ++rgb) {
      float sum = 0.0f;
      for (int layer = 0; layer < t.channels / 3; ++layer) sum += t.at(i, 3 * layer + rgb);
      worst =
          std::max(worst, std::abs(std::clamp(sum, 0.0f, 1.0f) - fb.color[std::size_t(i)][rgb]));
    }
  }
  CHECK(surface > 1000);
  CHECK(worst < 1e-5f);
  CHECK(background_max == 0.0f);
}

TEST_CASE("rayster raster --terms writes the same layers as the ray caster", "[terms][cli]") {
  TempDir dir;
  const std::string common = kScenes + "checker_plane.json --size 64x48 -q";
  REQUIRE(run_rayster(
              dir, "raycast " + common + " -o " + (dir / "a.png") + " --terms " + (dir / "a.exr"))
              .exit_code == 0);
  REQUIRE(run_rayster(dir,
                      "raster " + common + " -o " + (dir / "b.png") + " --terms " + (dir / "b.exr"))
              .exit_code == 0);
  const Terms a = read_terms(dir / "a.exr"), b = read_terms(dir / "b.exr");
  CHECK(a.names == b.names);
  CHECK(a.names.back() == "texture.B");  // the checkerboard's texel layer
  REQUIRE(a.pixels.size() == b.pixels.size());
  int close = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    close += std::abs(a.pixels[i] - b.pixels[i]) < 1e-4f;
  // Equal but for the odd texel boundary a pixel centre lies on (nearest filtering).
  CHECK(close > int(a.pixels.size() * 99 / 100));
}

TEST_CASE("rayster raycast --terms refuses a name that is not .exr, and writes nothing",
          "[terms][cli]") {
  TempDir dir;
  const Run run = run_rayster(dir, "raycast --size 32x24 -o out.png --terms terms.png");
  CHECK(run.exit_code == 2);
  CHECK(run.err.find("--terms") != std::string::npos);
  CHECK(run.err.find(".exr") != std::string::npos);
  CHECK(files_in(dir.path) == 0);
}
