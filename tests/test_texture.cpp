// test_texture.cpp: texture reading and sampling (common/texture.h; seed: "Texture mapping and
// the z-buffer"): GL_REPEAT, GL_NEAREST and GL_LINEAR with texel centres at (i + 0.5)/size,
// t = 0 on the bottom row of the image file.
#include <OpenImageIO/imageio.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/texture.h"
#include "tests/check_near.h"

using namespace rayster;

namespace {

constexpr float kEps = 1e-6f;

// A 2 x 2 texture, rows from the bottom (t = 0) up:
//   top    (j = 1):  T01 = green           T11 = blue, alpha 0
//   bottom (j = 0):  T00 = black           T10 = red
// Texel centres: s = 0.25 (i = 0), 0.75 (i = 1); t likewise.
const vec4 T00(0.0f, 0.0f, 0.0f, 1.0f), T10(1.0f, 0.0f, 0.0f, 1.0f);
const vec4 T01(0.0f, 1.0f, 0.0f, 1.0f), T11(0.0f, 0.0f, 1.0f, 0.0f);
Texture two_by_two() {
  return Texture(2, 2, {T00, T10, T01, T11}, "2x2");
}

// A fresh directory under the system's temporary directory, removed afterwards.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "rayster_test_texture_XXXXXX");
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Writes 8-bit pixels, top row first (as image files store them), with OpenImageIO.
void write_image(const std::string& file, int w, int h, int channels,
                 const std::vector<unsigned char>& pixels) {
  auto out = OIIO::ImageOutput::create(file);
  REQUIRE(out);
  OIIO::ImageSpec spec(w, h, channels, OIIO::TypeDesc::UINT8);
  if (channels == 2 || channels == 4) {
    spec.alpha_channel = channels - 1;
    spec.attribute("oiio:UnassociatedAlpha", 1);  // store the colour values as given
  }
  REQUIRE(out->open(file, spec));
  REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
  REQUIRE(out->close());
}

}  // namespace

TEST_CASE("texel(i, j) counts rows from the bottom", "[texture]") {
  const Texture t = two_by_two();
  CHECK(t.width() == 2);
  CHECK(t.height() == 2);
  CHECK_NEAR(t.texel(0, 0), T00);
  CHECK_NEAR(t.texel(1, 0), T10);
  CHECK_NEAR(t.texel(0, 1), T01);
  CHECK_NEAR(t.texel(1, 1), T11);
}

TEST_CASE("nearest and bilinear both give the texel itself at its centre", "[texture]") {
  const Texture t = two_by_two();
  for (TextureFilter f : {TextureFilter::Nearest, TextureFilter::Bilinear}) {
    CAPTURE(int(f));
    CHECK_NEAR(t.sample({0.25f, 0.25f}, f), T00);
    CHECK_NEAR(t.sample({0.75f, 0.25f}, f), T10);
    CHECK_NEAR(t.sample({0.25f, 0.75f}, f), T01);
    CHECK_NEAR(t.sample({0.75f, 0.75f}, f), T11);
  }
}

TEST_CASE("nearest picks the texel whose square holds (s, t); a midpoint goes up", "[texture]") {
  const Texture t = two_by_two();
  const TextureFilter f = TextureFilter::Nearest;
  // i = floor(s * 2): s = 0.4999 -> 0; s = 0.5 -> floor(1.0) = 1.
  CHECK_NEAR(t.sample({0.4999f, 0.25f}, f), T00);
  CHECK_NEAR(t.sample({0.5f, 0.25f}, f), T10);
  CHECK_NEAR(t.sample({0.25f, 0.5f}, f), T01);  // j = floor(0.5 * 2) = 1
  CHECK_NEAR(t.sample({0.5f, 0.5f}, f), T11);
  CHECK_NEAR(t.sample({0.0f, 0.0f}, f), T00);  // the corner texel's own corner
}

TEST_CASE("bilinear blends the four nearest texel centres", "[texture]") {
  const Texture t = two_by_two();
  const TextureFilter f = TextureFilter::Bilinear;
  // s = 0.5, t = 0.25: u = 0.5 * 2 - 0.5 = 0.5, halfway between centres 0 and 1; v = 0:
  // (T00 + T10)/2 = (0.5, 0, 0, 1).
  CHECK_NEAR(t.sample({0.5f, 0.25f}, f), vec4(0.5f, 0.0f, 0.0f, 1.0f));
  // s = 0.25, t = 0.5: (T00 + T01)/2 = (0, 0.5, 0, 1).
  CHECK_NEAR(t.sample({0.25f, 0.5f}, f), vec4(0.0f, 0.5f, 0.0f, 1.0f));
  // The middle: (T00 + T10 + T01 + T11)/4 = (1, 1, 1, 3)/4.
  CHECK_NEAR(t.sample({0.5f, 0.5f}, f), vec4(0.25f, 0.25f, 0.25f, 0.75f));
  // s = 0.375: u = 0.75 - 0.5 = 0.25: 0.75 T00 + 0.25 T10 = (0.25, 0, 0, 1).
  CHECK_NEAR(t.sample({0.375f, 0.25f}, f), vec4(0.25f, 0.0f, 0.0f, 1.0f));
}

TEST_CASE("texture coordinates repeat outside [0, 1], negatives included", "[texture]") {
  const Texture t = two_by_two();
  const TextureFilter n = TextureFilter::Nearest;
  // fract(1.25) = 0.25, fract(-0.75) = -0.75 - (-1) = 0.25: T00's column.
  CHECK_NEAR(t.sample({1.25f, 0.25f}, n), T00);
  CHECK_NEAR(t.sample({-0.75f, 0.25f}, n), T00);
  // fract(-0.25) = 0.75: T10's column; fract(-1.25) = 0.75 in t: the top row.
  CHECK_NEAR(t.sample({-0.25f, 0.25f}, n), T10);
  CHECK_NEAR(t.sample({0.25f, -1.25f}, n), T01);
  CHECK_NEAR(t.sample({2.75f, 3.75f}, n), T11);

  SECTION("bilinear wraps its neighbours across the edge") {
    const TextureFilter b = TextureFilter::Bilinear;
    // s = 0.125: u = 0.25 - 0.5 = -0.25, between centre -1 (wraps to column 1) and column 0,
    // weight 0.75 on column 0: 0.25 T10 + 0.75 T00 = (0.25, 0, 0, 1).
    CHECK_NEAR(t.sample({0.125f, 0.25f}, b), vec4(0.25f, 0.0f, 0.0f, 1.0f));
    // s = 0 and s = 1 sit halfway between column 1's centre and column 0's (wrapped).
    CHECK_NEAR(t.sample({0.0f, 0.25f}, b), vec4(0.5f, 0.0f, 0.0f, 1.0f));
    CHECK_NEAR(t.sample({1.0f, 0.25f}, b), vec4(0.5f, 0.0f, 0.0f, 1.0f));
    // t = 0: v = -0.5, halfway between the top row (j = -1, wrapped) and the bottom row;
    // at column 0's centre s = 0.25: (T00 + T01)/2 = (0, 0.5, 0, 1).
    CHECK_NEAR(t.sample({0.25f, 0.0f}, b), vec4(0.0f, 0.5f, 0.0f, 1.0f));
    // A whole period later the same value: s = -2.875 = 0.125 - 3.
    CHECK_NEAR(t.sample({-2.875f, 0.25f}, b), vec4(0.25f, 0.0f, 0.0f, 1.0f));
  }
}

TEST_CASE("a loaded image has t = 0 on its bottom row, values as stored / 255", "[texture]") {
  TempDir dir;
  const std::string file = (dir.path / "rows.png").string();
  // 2 x 3 RGB, top row first in the file:
  //   row 0 (top):    red           white
  //   row 1:          green         (51, 102, 153)
  //   row 2 (bottom): blue          black
  write_image(file, 2, 3, 3,
              {255, 0, 0, 255, 255, 255,  //
               0, 255, 0, 51, 102, 153,   //
               0, 0, 255, 0, 0, 0});
  const auto tex = Texture::load(file);
  REQUIRE(tex);
  CHECK(tex->width() == 2);
  CHECK(tex->height() == 3);
  CHECK(tex->name() == file);
  // Bottom row first, alpha 1 for a 3-channel file.
  CHECK_NEAR(tex->texel(0, 0), vec4(0.0f, 0.0f, 1.0f, 1.0f));  // blue
  CHECK_NEAR(tex->texel(1, 0), vec4(0.0f, 0.0f, 0.0f, 1.0f));  // black
  CHECK_NEAR(tex->texel(0, 2), vec4(1.0f, 0.0f, 0.0f, 1.0f));  // red
  // No gamma: 51/255 = 0.2, 102/255 = 0.4, 153/255 = 0.6.
  CHECK_NEAR(tex->texel(1, 1), vec4(0.2f, 0.4f, 0.6f, 1.0f));
  // t = 0.1: j = floor(0.3) = 0, the bottom row; t = 0.9: j = floor(2.7) = 2, the top row.
  CHECK_NEAR(tex->sample({0.25f, 0.1f}, TextureFilter::Nearest), vec4(0.0f, 0.0f, 1.0f, 1.0f));
  CHECK_NEAR(tex->sample({0.25f, 0.9f}, TextureFilter::Nearest), vec4(1.0f, 0.0f, 0.0f, 1.0f));
}

TEST_CASE("grey, grey-alpha and RGBA files become RGBA, alpha not premultiplied", "[texture]") {
  TempDir dir;
  SECTION("1 channel is grey") {
    const std::string file = (dir.path / "grey.png").string();
    write_image(file, 1, 1, 1, {51});
    CHECK_NEAR(Texture::load(file)->texel(0, 0), vec4(0.2f, 0.2f, 0.2f, 1.0f));
  }
  SECTION("2 channels are grey and alpha") {
    const std::string file = (dir.path / "grey_alpha.png").string();
    write_image(file, 1, 1, 2, {102, 51});
    // Premultiplied it would read 0.4 * 0.2 = 0.08.
    CHECK_NEAR(Texture::load(file)->texel(0, 0), vec4(0.4f, 0.4f, 0.4f, 0.2f));
  }
  SECTION("4 channels are RGBA as stored") {
    const std::string file = (dir.path / "rgba.png").string();
    write_image(file, 1, 1, 4, {51, 102, 255, 51});
    // Premultiplied it would read (0.04, 0.08, 0.2, 0.2).
    CHECK_NEAR(Texture::load(file)->texel(0, 0), vec4(0.2f, 0.4f, 1.0f, 0.2f));
  }
}

TEST_CASE("a texture that cannot be read throws InputError naming the file", "[texture]") {
  TempDir dir;
  SECTION("missing") {
    const std::string file = (dir.path / "no_such_texture.png").string();
    try {
      Texture::load(file);
      FAIL("no exception");
    } catch (const InputError& e) {
      CHECK(e.file() == file);
      CHECK_THAT(e.what(), Catch::Contains("no_such_texture.png"));
      CHECK_FALSE(e.problem().empty());
    }
  }
  SECTION("not an image") {
    const std::string file = (dir.path / "not_an_image.png").string();
    std::ofstream(file) << "this is text, not a PNG\n";
    try {
      Texture::load(file);
      FAIL("no exception");
    } catch (const InputError& e) {
      CHECK(e.file() == file);
      CHECK_THAT(e.what(), Catch::Contains("not_an_image.png"));
    }
  }
}

TEST_CASE("a texture made in memory must have width * height texels", "[texture]") {
  CHECK_THROWS(Texture(2, 2, std::vector<vec4>(3)));
  CHECK_THROWS(Texture(0, 1, std::vector<vec4>{}));
  CHECK_NOTHROW(Texture(3, 1, std::vector<vec4>(3)));
}
