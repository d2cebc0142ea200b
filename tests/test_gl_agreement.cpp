// OpenGL (OSMesa, llvmpipe) as the third opinion: our rasterizer must agree with it on every
// scene in scenes/ in gouraud mode (docs/gl.md, "Agreement"; compare/gl_agreement.h):
//   visibility  the same (objectID, primID) on >= 99.5% of the pixels
//   colour      within 1/255 on >= 99% of the pixels whose 3x3 neighbourhood shows the same
//               triangle in both, and within 2/255 on all of them.
// One ctest per scene (tests/gl_agreement.cmake sets RAYSTER_GL_SCENE and RAYSTER_GL_SIZE),
// so a new scene file is a new test. Built only with OSMesa (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "common/frame.h"
#include "common/scene_loader.h"
#include "compare/gl_agreement.h"
#include "gl/renderer.h"
#include "raster/raster.h"

using namespace rayster;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

}  // namespace

TEST_CASE("gl agrees with the rasterizer on one scene (gouraud)", "[.][gl-scene]") {
  const std::string path = env("RAYSTER_GL_SCENE");
  REQUIRE(!path.empty());  // set by tests/gl_agreement.cmake
  Scene scene = load_scene(path);
  if (!env("RAYSTER_GL_SIZE").empty()) {
    int w = 0, h = 0;
    REQUIRE(std::sscanf(env("RAYSTER_GL_SIZE").c_str(), "%dx%d", &w, &h) == 2);
    scene.image.width = w;
    scene.image.height = h;
  }
  RenderOptions options;
  options.shading = ShadingMode::Gouraud;
  const Frame frame = make_frame(scene, options);
  const Framebuffer ours = raster::render(frame);
  gl::GlRenderer renderer(frame);
  const Framebuffer gl = renderer.render();
  const compare::GlAgreement a = compare::gl_agreement(ours, gl);

  INFO(path << " at " << scene.image.width << "x" << scene.image.height << ": same triangle on "
            << a.id_fraction() * 100 << "% of pixels; " << a.interior << " interior pixels, "
            << a.within_1_fraction() * 100 << "% within 1/255, " << a.within_2 << " within 2/255, "
            << "max " << a.max_color_diff * 255 << "/255 at " << a.worst.x << "," << a.worst.y
            << "; max relative depth difference " << a.max_depth_rel << ", max normal difference "
            << a.max_normal_diff);
  CHECK(renderer.pass_depth_differences() == 0);  // the ID pass covered what the colour pass did
  CHECK(a.id_fraction() >= 0.995);
  CHECK(a.interior > 0);
  CHECK(a.within_1_fraction() >= 0.99);
  CHECK(a.within_2_all());
  WARN("gl agreement " << path << ": ids " << a.id_fraction() * 100 << "%, colour within 1/255 "
                       << a.within_1_fraction() * 100 << "% of " << a.interior
                       << " interior pixels, max " << a.max_color_diff * 255 << "/255");
}
