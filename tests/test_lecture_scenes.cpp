// The lecture scenes that stand for something exact: scenes/seed_block.json must carry the
// seed's glMaterial / glLight block exactly as tests/data/scenes/seed.json does (whose values
// test_scene_loader.cpp checks against the seed, line by line), so that lecture 10's
// decomposition is the seed's own example.
#include <catch2/catch.hpp>
#include <string>

#include "common/scene_loader.h"

namespace {

const std::string kTestDir = RAYSTER_TEST_DIR;

}  // namespace

TEST_CASE("scenes/seed_block.json holds the seed's glMaterial and glLight values exactly",
          "[scene][lectures]") {
  using namespace rayster;
  const Scene seed = load_scene(kTestDir + "/data/scenes/seed.json");
  const Scene block = load_scene(kTestDir + "/../scenes/seed_block.json");

  CHECK(block.light_model.ambient == seed.light_model.ambient);            // La
  CHECK(block.light_model.local_viewer == seed.light_model.local_viewer);  // OpenGL's default
  CHECK(block.light_model.two_side == seed.light_model.two_side);
  REQUIRE(block.lights.size() == 1);
  REQUIRE(seed.lights.size() == 1);
  const Light& a = block.lights[0];
  const Light& b = seed.lights[0];
  CHECK(a.name == b.name);
  CHECK(a.ambient == b.ambient);                              // La0
  CHECK(a.diffuse == b.diffuse);                              // Ld0
  CHECK(a.specular == b.specular);                            // Ls0
  CHECK(a.position == b.position);                            // pos0
  CHECK(a.constant_attenuation == b.constant_attenuation);    // a0
  CHECK(a.linear_attenuation == b.linear_attenuation);        // b0
  CHECK(a.quadratic_attenuation == b.quadratic_attenuation);  // c0
  CHECK(a.spot_direction == b.spot_direction);                // S0
  CHECK(a.spot_cutoff == b.spot_cutoff);                      // beta0
  CHECK(a.spot_exponent == b.spot_exponent);                  // e0
  CHECK(a.frame == b.frame);

  // Every object wears the seed's material.
  REQUIRE(seed.materials.size() == 2);
  const Material& ms = seed.materials[1];
  for (const Object& object : block.objects) {
    const Material& m = block.materials.at(std::size_t(object.material));
    CHECK(m.name == ms.name);
    CHECK(m.emission == ms.emission);    // ke
    CHECK(m.ambient == ms.ambient);      // ka
    CHECK(m.diffuse == ms.diffuse);      // kd
    CHECK(m.specular == ms.specular);    // ks
    CHECK(m.shininess == ms.shininess);  // ns
    CHECK(m.texture == nullptr);
  }
}
