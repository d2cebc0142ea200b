// The render path shades fragments in batches (common/fragment_batch.h, lighting_batch.h) and
// lights Gouraud vertices in runs; --explain and the tests read the single-fragment path
// (shade_hit, the programs' scalar shaders). The two are the same program: here every rendered
// pixel is checked against shade_hit at its hit, and every Gouraud vertex colour against the
// scalar vertex shader, on scenes with every kind of light, two-sided lighting, a local viewer
// and a texture, in every shading mode.
//
// The two may differ only in rounding: fused multiply-adds in the batch's lighting, and for a
// fractional exponent libmvec's vector exp2f and log2f against glibc's scalar ones (each within
// a couple of ulp), far below 1e-5 on colours in [0, 1]. Whole exponents (every scene's) are
// worked out by squaring; each scene is also run with its exponents made fractional, so that
// the other way to a power is checked as well.
#include <algorithm>
#include <catch2/catch.hpp>
#include <iterator>
#include <string>

#include "common/fragment_stage.h"
#include "common/frame.h"
#include "common/gouraud.h"
#include "common/lighting_equation.h"
#include "common/scene_loader.h"
#include "common/transpose.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"

using namespace rayster;

namespace {

constexpr float kTolerance = 1e-5f;

float max_abs(vec4 a, vec4 b) {
  const vec4 d = glm::abs(a - b);
  return glm::max(glm::max(d.x, d.y), glm::max(d.z, d.w));
}

float max_abs(vec3 a, vec3 b) {
  const vec3 d = glm::abs(a - b);
  return glm::max(d.x, glm::max(d.y, d.z));
}

Scene scene_file(const std::string& name) {
  return load_scene(std::string(RAYSTER_SOURCE_DIR) + "/scenes/" + name);
}

}  // namespace

TEST_CASE("batched shading matches shade_hit at every pixel", "[fragment_stage]") {
  const std::string name = GENERATE(std::string("lights.json"), std::string("checker_plane.json"),
                                    std::string("default.json"));
  const ShadingMode mode = GENERATE(ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong);
  const bool fractional = GENERATE(false, true);
  INFO(name << " " << to_string(mode) << (fractional ? ", fractional exponents" : ""));
  RenderOptions options;
  options.shading = mode;
  Scene scene = scene_file(name);
  if (fractional) {  // shininess and spot exponents half a step off the whole numbers
    for (Material& m : scene.materials) {
      m.shininess += 0.5f;
      REQUIRE(lighting::whole_exponent(m.shininess) == 0);
    }
    for (Light& l : scene.lights) l.spot_exponent += 0.5f;
  }
  const Frame frame = make_frame(scene, options);  // keeps a pointer to the scene
  raycast::RaycastOptions ropt;
  ropt.progress = false;
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, false));
  HitBuffer hits;
  const Framebuffer fb = raycast::render(embree, ropt, &hits);

  std::size_t surface = 0;
  float worst_color = 0.0f, worst_normal = 0.0f;
  for (int y = 0; y < hits.height; ++y) {
    for (int x = 0; x < hits.width; ++x) {
      const Hit& hit = hits.at(x, y);
      const std::size_t i = fb.index(x, y);
      if (hit.background()) {
        REQUIRE(fb.object_id[i] == kBackground);
        continue;
      }
      ++surface;
      const FragmentOut expected = shade_hit(frame, hit);
      worst_color = std::max(worst_color, max_abs(fb.color[i], expected.color));
      worst_normal = std::max(worst_normal, max_abs(fb.normal[i], expected.n_eye));
      REQUIRE(fb.object_id[i] == hit.object);
      REQUIRE(fb.prim_id[i] == hit.prim);
      REQUIRE(fb.z[i] == hit.depth);
    }
  }
  INFO("surface pixels " << surface << ", worst colour " << worst_color << ", worst normal "
                         << worst_normal);
  CHECK(surface > std::size_t(hits.width) * hits.height / 4);
  CHECK(worst_color <= kTolerance);
  CHECK(worst_normal == 0.0f);  // normalize and flip are the same lines in both paths
}

TEST_CASE("Gouraud vertex colours lit in runs match the scalar vertex shader", "[vertex_stage]") {
  const std::string name = GENERATE(std::string("lights.json"), std::string("default.json"));
  INFO(name);
  RenderOptions options;
  options.shading = ShadingMode::Gouraud;
  const Scene scene = scene_file(name);
  const Frame frame = make_frame(scene, options);
  std::size_t vertices = 0;
  float worst = 0.0f;
  for (const ShadedObject& o : frame.objects) {
    const Mesh& mesh = o.object->mesh;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
      const VertexIn in{mesh.positions[i], mesh.normals[i], mesh.texcoords[i]};
      const VertexOut expected = gouraud::vertex_shader(in, o.uniforms);
      worst = std::max(worst, max_abs(o.varyings[i].color, expected.varyings.color));
      worst = std::max(worst, max_abs(o.varyings[i].color_back, expected.varyings.color_back));
      REQUIRE(o.varyings[i].p_eye == expected.varyings.p_eye);
      REQUIRE(o.p_clip[i] == expected.p_clip);
      ++vertices;
    }
  }
  INFO("vertices " << vertices << ", worst colour " << worst);
  CHECK(vertices > 100);
  CHECK(worst <= kTolerance);
}

// The fragment stage's step from each fragment's blended vertex floats to the batch's arrays.
TEST_CASE("transpose_8x8 turns 8 rows of 8 floats into 8 columns, at any offset",
          "[fragment_stage]") {
  float rows[64];
  for (int j = 0; j < 64; ++j)
    rows[j] = float(100 * (j / 8) + j % 8);  // row r, column c: 100 r + c
  float columns[8][11];
  for (auto& column : columns) std::fill(std::begin(column), std::end(column), -1.0f);
  float* out[8];
  for (int k = 0; k < 8; ++k) out[k] = columns[k];
  transpose_8x8(rows, out, 3);
  for (int k = 0; k < 8; ++k) {
    for (int j = 0; j < 8; ++j) CHECK(columns[k][3 + j] == float(100 * j + k));
    for (int j : {0, 1, 2}) CHECK(columns[k][j] == -1.0f);  // nothing before the offset
  }
}
