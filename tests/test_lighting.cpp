// test_lighting.cpp: the OpenGL lighting model (common/lighting.h; seed: "Shading in OpenGL"),
// term by term. Every expected number is worked out by hand in the comments beside it.
//
//   color = e_m + a_m * A_global
//         + sum_i att_i * spot_i * ( a_m * a_i + max(n.VP, 0) * d_m * d_i
//                                  + f_i * max(n.h, 0)^s_m * s_m * s_i )
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "common/lighting.h"
#include "common/lighting_batch.h"
#include "common/lighting_equation.h"
#include "tests/check_near.h"

using namespace rayster;

namespace {

constexpr float kEps = 1e-5f;

// A light fixed to the camera (eye frame), so the numbers below are eye-space numbers.
Light eye_light(vec4 position) {
  Light l;
  l.position = position;
  l.frame = LightFrame::Eye;
  return l;
}

std::vector<EyeLight> to_eye(const Light& l) {
  return lights_to_eye({&l, 1}, mat4(1.0f));
}

// The seed's glMaterialfv block.
Material seed_material() {
  Material m;
  m.emission = {0.1f, 0.15f, 0.05f, 1.0f};  // ke
  m.ambient = {0.1f, 0.15f, 0.1f, 1.0f};    // ka
  m.diffuse = {0.3f, 0.3f, 0.2f, 1.0f};     // kd
  m.specular = {0.2f, 0.2f, 0.2f, 1.0f};    // ks
  m.shininess = 50.0f;                      // ns
  return m;
}

// The seed's glLightfv block for GL_LIGHT0.
Light seed_light0() {
  Light l = eye_light({1.0f, 1.0f, 1.0f, 0.0f});  // pos0: w = 0, directional
  l.ambient = {0.1f, 0.1f, 0.1f, 1.0f};           // La0
  l.diffuse = {1.0f, 1.0f, 1.0f, 1.0f};           // Ld0
  l.specular = {1.0f, 1.0f, 1.0f, 1.0f};          // Ls0
  l.constant_attenuation = 1.0f;                  // a0
  l.linear_attenuation = 0.5f;                    // b0
  l.quadratic_attenuation = 0.25f;                // c0
  l.spot_direction = {-1.0f, -1.0f, 0.0f};        // S0
  l.spot_cutoff = 45.0f;                          // beta0
  l.spot_exponent = 2.0f;                         // e0
  return l;
}

}  // namespace

TEST_CASE("the seed's material and light0 block: a directional light ignores attenuation and spot",
          "[lighting]") {
  const Material m = seed_material();
  LightModel model;
  model.ambient = {0.2f, 0.2f, 0.2f, 1.0f};  // La
  const std::vector<EyeLight> lights = to_eye(seed_light0());

  SECTION("lit head-on with the highlight at its peak (local viewer)") {
    // P = (-1, -1, -1), n = (1, 1, 1)/sqrt(3). VP = normalize(pos0.xyz) = (1, 1, 1)/sqrt(3).
    // Local viewer: V = normalize(-P) = (1, 1, 1)/sqrt(3) = VP, so h = VP: n.VP = n.h = 1.
    model.local_viewer = true;
    const vec3 p(-1.0f), n = glm::normalize(vec3(1.0f));
    const LightingTerms t = lighting_terms(m, model, lights, p, n);
    CHECK_NEAR(t.emission, vec3(0.1f, 0.15f, 0.05f));         // k_e
    CHECK_NEAR(t.global_ambient, vec3(0.02f, 0.03f, 0.02f));  // k_a * La = ka * 0.2
    REQUIRE(t.lights.size() == 1);
    const LightTerms& l = t.lights[0];
    // Were attenuation applied: r = |P| = sqrt(3), 1/(1 + 0.5 sqrt(3) + 0.25 * 3) = 0.382;
    // were the spot applied: c = (-VP).normalize(S0) = 2/sqrt(6) = 0.816 >= cos 45 = 0.707,
    // c^2 = 0.667. The seed: "the attenuation and spotlight terms are ignored".
    CHECK(l.attenuation == 1.0f);
    CHECK(l.spot == 1.0f);
    CHECK(l.n_dot_vp == Approx(1.0f));
    CHECK(l.n_dot_h == Approx(1.0f));
    CHECK_NEAR(l.ambient, vec3(0.01f, 0.015f, 0.01f));  // k_a * La0 = ka * 0.1
    CHECK_NEAR(l.diffuse, vec3(0.3f, 0.3f, 0.2f));      // 1 * kd * Ld0
    CHECK_NEAR(l.specular, vec3(0.2f, 0.2f, 0.2f));     // f = 1, 1^50 * ks * Ls0
    // 0.1 + 0.02 + 0.01 + 0.3 + 0.2 = 0.63; 0.15 + 0.03 + 0.015 + 0.3 + 0.2 = 0.695;
    // 0.05 + 0.02 + 0.01 + 0.2 + 0.2 = 0.48; alpha = kd's alpha = 1.
    CHECK_NEAR(t.color, vec4(0.63f, 0.695f, 0.48f, 1.0f));
    CHECK_NEAR(shade_opengl(m, model, lights, p, n), t.color);
  }

  SECTION("a surface facing the viewer at infinity, the light 54.7 degrees off its normal") {
    // P = (0, 0, -5), n = (0, 0, 1); viewer at infinity: V = (0, 0, 1).
    // n.VP = 1/sqrt(3) = 0.5773503.
    // h = normalize(VP + V) bisects VP and V, so n.h = V.h = cos(theta/2) with
    // cos(theta) = VP.V = 1/sqrt(3): n.h = sqrt((1 + 0.5773503)/2) = 0.8880738.
    // n.h^50 = exp(50 * ln 0.8880738) = exp(50 * -0.1187004) = exp(-5.935020) = 0.0026452.
    const vec3 p(0.0f, 0.0f, -5.0f), n(0.0f, 0.0f, 1.0f);
    const LightingTerms t = lighting_terms(m, model, lights, p, n);
    const LightTerms& l = t.lights[0];
    CHECK(l.attenuation == 1.0f);  // r would be |(1,1,1) - P| here: still ignored
    CHECK(l.spot == 1.0f);
    CHECK(l.n_dot_vp == Approx(0.5773503f));
    CHECK(l.n_dot_h == Approx(0.8880738f));
    CHECK_NEAR(l.ambient, vec3(0.01f, 0.015f, 0.01f));
    // kd * 0.5773503 = (0.3, 0.3, 0.2) * 0.5773503 = (0.1732051, 0.1732051, 0.1154701)
    CHECK_NEAR(l.diffuse, vec3(0.1732051f, 0.1732051f, 0.1154701f));
    // ks * 0.0026452 = 0.2 * 0.0026452 = 0.00052903
    CHECK_NEAR(l.specular, vec3(0.00052903f));
    // r: 0.1 + 0.02 + 0.01 + 0.1732051 + 0.0005290 = 0.3037341
    // g: 0.15 + 0.03 + 0.015 + 0.1732051 + 0.0005290 = 0.3687341
    // b: 0.05 + 0.02 + 0.01 + 0.1154701 + 0.0005290 = 0.1959991
    CHECK_NEAR(t.color, vec4(0.3037341f, 0.3687341f, 0.1959991f, 1.0f));
  }
}

TEST_CASE("a positional light is attenuated by 1/(k0 + k1 r + k2 r^2) at its distance",
          "[lighting]") {
  Light light = eye_light({0.0f, 2.0f, -2.0f, 1.0f});
  light.ambient = {0.3f, 0.3f, 0.3f, 1.0f};   // a_i
  light.diffuse = {0.6f, 0.6f, 0.6f, 1.0f};   // d_i
  light.specular = {0.9f, 0.9f, 0.9f, 1.0f};  // s_i
  light.constant_attenuation = 1.0f;
  light.linear_attenuation = 0.5f;
  light.quadratic_attenuation = 0.25f;
  Material m;  // a_m = 0.2, d_m = 0.8 (OpenGL's defaults)
  m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  m.shininess = 2.0f;
  const LightModel model;  // A_global = 0.2, viewer at infinity

  // P = (0, 0, -2): the light is r = 2 straight up, VP = (0, 1, 0).
  // att = 1/(1 + 0.5 * 2 + 0.25 * 4) = 1/3.
  // n = (0, 0.6, 0.8): n.VP = 0.6. V = (0, 0, 1): h = (0, 1, 1)/sqrt(2),
  // n.h = 1.4/sqrt(2), n.h^2 = 1.96/2 = 0.98.
  const vec3 p(0.0f, 0.0f, -2.0f), n(0.0f, 0.6f, 0.8f);
  const std::vector<EyeLight> lights = to_eye(light);
  const LightingTerms t = lighting_terms(m, model, lights, p, n);
  const LightTerms& l = t.lights[0];
  CHECK(l.attenuation == Approx(1.0f / 3.0f));
  CHECK(l.spot == 1.0f);
  CHECK_NEAR(l.vp, vec3(0.0f, 1.0f, 0.0f));
  CHECK(l.n_dot_vp == Approx(0.6f));
  CHECK(l.n_dot_h == Approx(1.4f / std::sqrt(2.0f)));
  CHECK_NEAR(t.emission, vec3(0.0f));
  CHECK_NEAR(t.global_ambient, vec3(0.04f));  // 0.2 * 0.2
  CHECK_NEAR(l.ambient, vec3(0.02f));         // (1/3) * 0.2 * 0.3
  CHECK_NEAR(l.diffuse, vec3(0.096f));        // (1/3) * 0.6 * 0.8 * 0.6
  CHECK_NEAR(l.specular, vec3(0.147f));       // (1/3) * 0.98 * 0.5 * 0.9
  // 0.04 + 0.02 + 0.096 + 0.147 = 0.303
  CHECK_NEAR(t.color, vec4(0.303f, 0.303f, 0.303f, 1.0f));

  SECTION("the position is homogeneous: (0, 4, -4, 2) is the same point") {
    Light l2 = light;
    l2.position = {0.0f, 4.0f, -4.0f, 2.0f};
    CHECK_NEAR(shade_opengl(m, model, to_eye(l2), p, n), vec4(0.303f, 0.303f, 0.303f, 1.0f));
  }
}

TEST_CASE("a spotlight gives c^exponent inside its cone and nothing outside", "[lighting]") {
  // A light at the eye pointing down -z, cutoff 40 degrees (cos 40 = 0.7660), exponent 2.
  Light light = eye_light({0.0f, 0.0f, 0.0f, 1.0f});
  light.ambient = {0.25f, 0.25f, 0.25f, 1.0f};
  light.spot_direction = {0.0f, 0.0f, -1.0f};
  light.spot_cutoff = 40.0f;
  light.spot_exponent = 2.0f;
  Material m;  // a_m = 0.2, s_m = 0
  m.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  const LightModel model;  // A_global = 0.2: 0.04 from the global ambient everywhere

  SECTION("inside the cone") {
    // P = (3, 0, -4): r = 5, VP = (-0.6, 0, 0.8); n = VP so n.VP = 1; att = 1/(1) = 1.
    // c = (-VP).(0, 0, -1) = (0.6, 0, -0.8).(0, 0, -1) = 0.8 >= 0.766: spot = 0.8^2 = 0.64.
    const vec3 p(3.0f, 0.0f, -4.0f), n(-0.6f, 0.0f, 0.8f);
    const LightingTerms t = lighting_terms(m, model, to_eye(light), p, n);
    const LightTerms& l = t.lights[0];
    CHECK(l.attenuation == Approx(1.0f));
    CHECK(l.spot == Approx(0.64f));
    CHECK_NEAR(l.ambient, vec3(0.032f));                      // 0.64 * 0.2 * 0.25
    CHECK_NEAR(l.diffuse, vec3(0.32f));                       // 0.64 * 1 * 0.5 * 1
    CHECK_NEAR(l.specular, vec3(0.0f));                       // s_m = 0
    CHECK_NEAR(t.color, vec4(0.392f, 0.392f, 0.392f, 1.0f));  // 0.04 + 0.032 + 0.32
  }

  SECTION("outside the cone, even the light's ambient is cut") {
    // P = (4, 0, -3): VP = (-0.8, 0, 0.6), n = VP; c = 0.6 < 0.766: spot = 0.
    const vec3 p(4.0f, 0.0f, -3.0f), n(-0.8f, 0.0f, 0.6f);
    const LightingTerms t = lighting_terms(m, model, to_eye(light), p, n);
    CHECK(t.lights[0].spot == 0.0f);
    CHECK_NEAR(t.lights[0].ambient, vec3(0.0f));
    CHECK_NEAR(t.lights[0].diffuse, vec3(0.0f));
    CHECK_NEAR(t.color, vec4(0.04f, 0.04f, 0.04f, 1.0f));  // the global ambient only
  }

  SECTION("exponent 0 makes the cone uniform") {
    // Same point as inside: 0.8^0 = 1; 0.04 + 0.2 * 0.25 + 0.5 = 0.59.
    light.spot_exponent = 0.0f;
    const vec3 p(3.0f, 0.0f, -4.0f), n(-0.6f, 0.0f, 0.8f);
    const LightingTerms t = lighting_terms(m, model, to_eye(light), p, n);
    CHECK(t.lights[0].spot == 1.0f);
    CHECK_NEAR(t.color, vec4(0.59f, 0.59f, 0.59f, 1.0f));
  }

  SECTION("the cone includes its edge: cutoff 0 still lights the axis, c = cos 0 = 1") {
    // P = (0, 0, -2) on the axis: VP = (0, 0, 1), c = 1 >= cos(0) = 1: spot = 1^2 = 1.
    // n = VP: 0.04 + 0.2 * 0.25 + 0.5 = 0.59. Off the axis nothing: c < 1.
    light.spot_cutoff = 0.0f;
    const vec3 p(0.0f, 0.0f, -2.0f), n(0.0f, 0.0f, 1.0f);
    CHECK(lighting_terms(m, model, to_eye(light), p, n).lights[0].spot == 1.0f);
    CHECK_NEAR(shade_opengl(m, model, to_eye(light), p, n), vec4(0.59f, 0.59f, 0.59f, 1.0f));
    CHECK(lighting_terms(m, model, to_eye(light), vec3(0.1f, 0.0f, -2.0f), n).lights[0].spot ==
          0.0f);
  }

  SECTION("cutoff 90 with exponent 0 lights the rim: c = 0 and 0^0 = 1") {
    // P = (2, 0, 0) beside the light: VP = (-1, 0, 0), c = (1, 0, 0).(0, 0, -1) = 0, and
    // cos(radians(90)) in float is -4.4e-8, so c is inside; 0^0 = 1. n = VP: 0.04 + 0.05 + 0.5.
    light.spot_cutoff = 90.0f;
    light.spot_exponent = 0.0f;
    const vec3 p(2.0f, 0.0f, 0.0f), n(-1.0f, 0.0f, 0.0f);
    CHECK(lighting_terms(m, model, to_eye(light), p, n).lights[0].spot == 1.0f);
    CHECK_NEAR(shade_opengl(m, model, to_eye(light), p, n), vec4(0.59f, 0.59f, 0.59f, 1.0f));
    // With exponent 2 the rim is dark: 0^2 = 0.
    light.spot_exponent = 2.0f;
    CHECK(lighting_terms(m, model, to_eye(light), p, n).lights[0].spot == 0.0f);
  }
}

TEST_CASE("a local viewer moves the highlight: V = normalize(-P) instead of (0, 0, 1)",
          "[lighting]") {
  // A directional light straight along +z, VP = (0, 0, 1); n = (0, 0, 1); P = (3, 0, -4).
  const std::vector<EyeLight> lights = to_eye(eye_light({0.0f, 0.0f, 1.0f, 0.0f}));
  Material m;
  m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  m.shininess = 2.0f;
  LightModel model;
  const vec3 p(3.0f, 0.0f, -4.0f), n(0.0f, 0.0f, 1.0f);

  SECTION("viewer at infinity") {
    // V = (0, 0, 1) = VP: h = (0, 0, 1), n.h = 1, specular = 1^2 * 0.5 * 1 = 0.5.
    model.local_viewer = false;
    const LightTerms l = lighting_terms(m, model, lights, p, n).lights[0];
    CHECK(l.n_dot_h == Approx(1.0f));
    CHECK_NEAR(l.specular, vec3(0.5f));
    CHECK_NEAR(l.diffuse, vec3(0.8f));  // n.VP = 1, d_m = 0.8
  }
  SECTION("local viewer") {
    // V = normalize(-P) = (-3, 0, 4)/5 = (-0.6, 0, 0.8). VP + V = (-0.6, 0, 1.8),
    // |VP + V| = sqrt(0.36 + 3.24) = sqrt(3.6); n.h = 1.8/sqrt(3.6), n.h^2 = 3.24/3.6 = 0.9.
    // specular = 0.9 * 0.5 * 1 = 0.45; the diffuse term does not depend on V.
    model.local_viewer = true;
    const LightTerms l = lighting_terms(m, model, lights, p, n).lights[0];
    CHECK(l.n_dot_h == Approx(1.8f / std::sqrt(3.6f)));
    CHECK_NEAR(l.specular, vec3(0.45f));
    CHECK_NEAR(l.diffuse, vec3(0.8f));
  }
}

TEST_CASE("a light behind the surface gives no diffuse and no highlight, even with shininess 0",
          "[lighting]") {
  Material m;  // s_m^0 = 1 would light the whole surface if f were ignored
  m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  m.shininess = 0.0f;
  const LightModel model;
  const vec3 p(0.0f, 0.0f, -3.0f), n(0.0f, 0.0f, 1.0f);

  SECTION("n.VP < 0") {
    // VP = (0, 0.6, -0.8): n.VP = -0.8, so f = 0 and max(n.VP, 0) = 0.
    // h = normalize((0, 0.6, 0.2)): n.h = 0.2/sqrt(0.4) = 0.316 > 0 (n.h^0 would be 1).
    Light light = eye_light({0.0f, 0.6f, -0.8f, 0.0f});
    light.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    const LightTerms l = lighting_terms(m, model, to_eye(light), p, n).lights[0];
    CHECK(l.n_dot_vp == Approx(-0.8f));
    CHECK(l.n_dot_h > 0.0f);
    CHECK_NEAR(l.diffuse, vec3(0.0f));
    CHECK_NEAR(l.specular, vec3(0.0f));
    CHECK_NEAR(l.ambient, vec3(0.02f));  // the light's ambient still counts: 0.2 * 0.1
  }
  SECTION("grazing, n.VP = 0") {
    // VP = (1, 0, 0): n.VP = 0, f = 0 (f needs n.VP > 0); n.h = 1/sqrt(2).
    const LightTerms l =
        lighting_terms(m, model, to_eye(eye_light({1.0f, 0.0f, 0.0f, 0.0f})), p, n).lights[0];
    CHECK(l.n_dot_vp == Approx(0.0f).margin(1e-7));
    CHECK_NEAR(l.specular, vec3(0.0f));
  }
}

TEST_CASE("shininess 0 gives specular s_m * s_i wherever n.VP > 0, pow(0, 0) included",
          "[lighting]") {
  Material m;
  m.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  m.shininess = 0.0f;

  SECTION("an ordinary lit point") {
    // VP = (0.6, 0, 0.8), n = (0, 0, 1), V = (0, 0, 1): n.h = 1.8/sqrt(3.6) = 0.949; ^0 = 1.
    const LightModel model;
    const LightTerms l = lighting_terms(m, model, to_eye(eye_light({0.6f, 0.0f, 0.8f, 0.0f})),
                                        vec3(0.0f, 0.0f, -3.0f), vec3(0.0f, 0.0f, 1.0f))
                             .lights[0];
    CHECK_NEAR(l.specular, vec3(0.5f));  // 1 * 0.5 * 1
    CHECK_NEAR(l.diffuse, vec3(0.64f));  // 0.8 * 0.8
  }
  SECTION("where n.h = 0 exactly") {
    // Light direction (3, 4, 0)/5 = (0.6, 0.8, 0); local viewer at P = (3, 0, -4):
    // V = (-3, 0, 4)/5 = (-0.6, 0, 0.8); VP + V = (0, 0.8, 0.8). With n = (1, 0, 0):
    // n.VP = 0.6 > 0 but n.h = 0, and max(0, 0)^0 = 1: specular = 0.5.
    LightModel model;
    model.local_viewer = true;
    const LightTerms l = lighting_terms(m, model, to_eye(eye_light({3.0f, 4.0f, 0.0f, 0.0f})),
                                        vec3(3.0f, 0.0f, -4.0f), vec3(1.0f, 0.0f, 0.0f))
                             .lights[0];
    CHECK(l.n_dot_h == Approx(0.0f).margin(1e-6));
    CHECK(l.n_dot_vp == Approx(0.6f));
    CHECK_NEAR(l.specular, vec3(0.5f));
    CHECK_NEAR(l.diffuse, vec3(0.48f));  // 0.6 * 0.8
  }
}

TEST_CASE("each channel is clamped to [0, 1] after the sum; alpha is the diffuse alpha",
          "[lighting]") {
  Material m;
  m.emission = {0.9f, 0.1f, 0.0f, 1.0f};
  m.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  m.diffuse = {0.8f, 0.8f, 0.8f, 0.5f};
  LightModel model;
  model.ambient = {0.0f, 0.0f, 0.0f, 1.0f};
  Light light = eye_light({0.0f, 0.0f, 1.0f, 0.0f});
  light.diffuse = {1.0f, 1.0f, -1.0f, 1.0f};  // OpenGL allows negative light colours
  // n.VP = 1: sum = (0.9 + 0.8, 0.1 + 0.8, 0 - 0.8) = (1.7, 0.9, -0.8).
  const vec3 p(0.0f, 0.0f, -1.0f), n(0.0f, 0.0f, 1.0f);
  const LightingTerms t = lighting_terms(m, model, to_eye(light), p, n);
  CHECK_NEAR(t.sum, vec3(1.7f, 0.9f, -0.8f));
  CHECK_NEAR(t.color, vec4(1.0f, 0.9f, 0.0f, 0.5f));
  CHECK_NEAR(shade_opengl(m, model, to_eye(light), p, n), vec4(1.0f, 0.9f, 0.0f, 0.5f));
}

TEST_CASE("world-frame lights go through the view; eye-frame lights stay as given", "[lighting]") {
  // The camera at (2, 0, 0) looking down world +x, up +y (glm::lookAt):
  //   f = (1, 0, 0), s = f x up = (0, 0, 1), u = s x f = (0, 1, 0);
  //   eye = (s.(p - eye), u.(p - eye), -f.(p - eye)) = (p.z, p.y, 2 - p.x) for a point,
  //   (d.z, d.y, -d.x) for a direction.
  const mat4 view =
      glm::lookAt(vec3(2.0f, 0.0f, 0.0f), vec3(3.0f, 0.0f, 0.0f), vec3(0.0f, 1.0f, 0.0f));
  std::vector<Light> lights(6);
  lights[0].position = {2.0f, 0.0f, 5.0f, 1.0f};   // world point -> (5, 0, 0, 1)
  lights[0].spot_direction = {0.0f, 0.0f, -1.0f};  // world -z -> eye (-1, 0, 0)
  lights[0].spot_cutoff = 60.0f;                   // cos 60 = 0.5
  lights[1].position = {3.0f, 0.0f, 0.0f, 0.0f};   // world +x, length 3 -> eye (0, 0, -1, 0)
  lights[1].spot_cutoff = 60.0f;                   // ignored: directional
  lights[2].position = {4.0f, 0.0f, 10.0f, 2.0f};  // -> (10, 0, 2*2 - 4, 2): w kept
  lights[3].position = {0.0f, 0.0f, 2.0f, 0.0f};   // eye frame: normalized -> (0, 0, 1, 0)
  lights[3].frame = LightFrame::Eye;
  lights[4].position = {1.0f, 2.0f, 3.0f, 1.0f};   // eye frame: as given
  lights[4].spot_direction = {0.0f, 3.0f, -4.0f};  // normalized -> (0, 0.6, -0.8)
  lights[4].frame = LightFrame::Eye;
  lights[5].position = {0.0f, 0.0f, 0.0f, 1.0f};  // world origin -> (0, 0, 2, 1); cutoff 180
  const std::vector<EyeLight> e = lights_to_eye(lights, view);
  REQUIRE(e.size() == 6);
  CHECK_NEAR(e[0].position, vec4(5.0f, 0.0f, 0.0f, 1.0f));
  CHECK_NEAR(e[0].spot_direction, vec3(-1.0f, 0.0f, 0.0f));
  CHECK(e[0].cos_cutoff == Approx(0.5f));
  CHECK(e[0].spot);
  CHECK_NEAR(e[1].position, vec4(0.0f, 0.0f, -1.0f, 0.0f));
  CHECK_FALSE(e[1].spot);
  CHECK_NEAR(e[2].position, vec4(10.0f, 0.0f, 0.0f, 2.0f));
  CHECK_NEAR(e[3].position, vec4(0.0f, 0.0f, 1.0f, 0.0f));
  CHECK_NEAR(e[4].position, vec4(1.0f, 2.0f, 3.0f, 1.0f));
  CHECK_NEAR(e[4].spot_direction, vec3(0.0f, 0.6f, -0.8f));
  CHECK_NEAR(e[5].position, vec4(0.0f, 0.0f, 2.0f, 1.0f));
  CHECK_FALSE(e[5].spot);

  SECTION("the same numbers light differently in the two frames") {
    // Light direction (0, 0, 1, 0): in the world frame it is world +z = eye +x; in the eye
    // frame it is eye +z. A surface with eye normal (1, 0, 0) (d_m = 0.8, d_i = 1,
    // a_m * A_global = 0.04, a_i = 0):
    //   world frame: n.VP = 1 -> 0.04 + 0.8 = 0.84;  eye frame: n.VP = 0 -> 0.04.
    Light world;
    world.position = {0.0f, 0.0f, 1.0f, 0.0f};
    Light eye = world;
    eye.frame = LightFrame::Eye;
    const Material m;
    const LightModel model;
    const vec3 p(0.0f, 0.0f, -1.0f), n(1.0f, 0.0f, 0.0f);
    CHECK_NEAR(shade_opengl(m, model, lights_to_eye({&world, 1}, view), p, n),
               vec4(0.84f, 0.84f, 0.84f, 1.0f));
    CHECK_NEAR(shade_opengl(m, model, lights_to_eye({&eye, 1}, view), p, n),
               vec4(0.04f, 0.04f, 0.04f, 1.0f));
  }
}

TEST_CASE("lights add up, and no lights leave emission plus global ambient", "[lighting]") {
  Material m;
  m.emission = {0.1f, 0.2f, 0.3f, 1.0f};
  const LightModel model;
  const vec3 p(0.0f, 0.0f, -1.0f), n(0.0f, 0.0f, 1.0f);
  // No lights: e_m + a_m * A_global = (0.1, 0.2, 0.3) + 0.04.
  const LightingTerms none = lighting_terms(m, model, {}, p, n);
  CHECK(none.lights.empty());
  CHECK_NEAR(none.color, vec4(0.14f, 0.24f, 0.34f, 1.0f));
  // Two directional lights along +z, d_i = 0.25 each: 0.14 + 2 * 0.8 * 0.25 = 0.54 (red).
  Light l = eye_light({0.0f, 0.0f, 1.0f, 0.0f});
  l.diffuse = {0.25f, 0.25f, 0.25f, 1.0f};
  const std::vector<Light> two{l, l};
  const std::vector<EyeLight> lights = lights_to_eye(two, mat4(1.0f));
  const LightingTerms t = lighting_terms(m, model, lights, p, n);
  CHECK(t.lights.size() == 2);
  CHECK_NEAR(t.color, vec4(0.54f, 0.64f, 0.74f, 1.0f));
}

TEST_CASE("the powers: whole exponents by squaring, others through exp2 and log2, agree with pow",
          "[lighting]") {
  using lighting::pow_0_0_is_1;
  CHECK(lighting::whole_exponent(40.0f) == 40);
  CHECK(lighting::whole_exponent(1.0f) == 1);
  CHECK(lighting::whole_exponent(128.0f) == 128);
  for (float e : {0.0f, 0.5f, 40.5f, 129.0f, -3.0f}) CHECK(lighting::whole_exponent(e) == 0);

  // Each product of the squaring rounds once, and squaring doubles the error so far: x^n is
  // within about n rounding steps (n * 2^-24, relative) of the exact power.
  for (int n : {1, 2, 3, 7, 10, 40, 64, 127, 128}) {
    for (int i = 1; i <= 100; ++i) {
      const float x = float(i) / 100.0f;
      const double exact = std::pow(double(x), double(n));
      const float got = pow_0_0_is_1(x, float(n));
      INFO("x = " << x << ", n = " << n);
      if (exact <= 0x1p-126) {
        CHECK(got <= 0x1p-126f);  // at or under the smallest normal float: 0, or about it
      } else {
        CHECK(std::abs(got - exact) <= exact * (double(n) + 1.0) * 0x1p-24);
      }
    }
    CHECK(pow_0_0_is_1(0.0f, float(n)) == 0.0f);
    CHECK(pow_0_0_is_1(1.0f, float(n)) == 1.0f);
  }
  // 0.05^30 = 9.3e-40 is under 2^-126: 0, not a denormal.
  CHECK(pow_0_0_is_1(0.05f, 30.0f) == 0.0f);
  CHECK(pow_0_0_is_1(0.05f, 29.0f) > 0.0f);  // 1.9e-38, just over it
  // A fractional exponent, and 0^0 = 1.
  for (float x : {0.1f, 0.5f, 0.9f}) {
    CHECK(pow_0_0_is_1(x, 2.5f) == Approx(std::pow(x, 2.5f)).epsilon(1e-6));
  }
  CHECK(pow_0_0_is_1(0.0f, 0.0f) == 1.0f);
  CHECK(pow_0_0_is_1(0.5f, 0.0f) == 1.0f);
}

// The batch (lighting_batch.h: powers by squaring or exp2/log2 with floors, regrouped colour
// products, fused multiply-adds where the instruction set has them) against the one-point
// reference (lighting.cpp: std::pow, branches), on random points, normals, materials and
// lights of every kind, whole and fractional exponents. They cannot be bit-identical (another
// power, another order of products); this measures how far apart they are and holds the bound.
TEST_CASE("the batch lighting agrees with the one-point reference to a stated bound",
          "[lighting]") {
  std::mt19937 random(15);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), signed_unit(-1.0f, 1.0f);
  const auto colour = [&] { return vec4(unit(random), unit(random), unit(random), 1.0f); };
  const auto direction = [&] {
    vec3 d(0.0f);
    while (glm::length(d) < 0.1f)
      d = vec3(signed_unit(random), signed_unit(random), signed_unit(random));
    return glm::normalize(d);
  };
  constexpr int kPoints = 256;
  float max_error = 0.0f;
  for (int round = 0; round < 200; ++round) {
    Material m;
    m.emission = 0.1f * colour();
    m.ambient = colour();
    m.diffuse = colour();
    m.specular = colour();
    const float shininess[] = {0.0f, 1.0f, 40.0f, 128.0f, 7.3f, 60.5f};
    m.shininess = shininess[round % 6];
    LightModel model;
    model.ambient = 0.2f * colour();
    model.local_viewer = round % 2 == 0;
    std::vector<Light> lights(3);
    lights[0] = eye_light(vec4(direction(), 0.0f));  // directional
    lights[1] = eye_light(vec4(3.0f * direction(), 1.0f));
    lights[1].linear_attenuation = unit(random);
    lights[1].quadratic_attenuation = unit(random);
    lights[2] = eye_light(vec4(2.0f * direction(), 1.0f));  // a spot
    lights[2].spot_direction = direction();
    lights[2].spot_cutoff = 20.0f + 70.0f * unit(random);
    lights[2].spot_exponent = round % 3 == 0 ? 2.5f : float(round % 5);
    for (Light& l : lights) {
      l.ambient = 0.3f * colour();
      l.diffuse = colour();
      l.specular = colour();
    }
    const std::vector<EyeLight> eye = lights_to_eye(lights, mat4(1.0f));
    std::vector<float> px(kPoints), py(kPoints), pz(kPoints), nx(kPoints), ny(kPoints), nz(kPoints),
        r(kPoints), g(kPoints), b(kPoints), a(kPoints);
    for (int i = 0; i < kPoints; ++i) {
      const vec3 p = vec3(signed_unit(random), signed_unit(random), -1.0f - 4.0f * unit(random));
      const vec3 n = direction();
      px[i] = p.x, py[i] = p.y, pz[i] = p.z, nx[i] = n.x, ny[i] = n.y, nz[i] = n.z;
    }
    shade_opengl(m, model, eye, kPoints, {px.data(), py.data(), pz.data()},
                 {nx.data(), ny.data(), nz.data()}, {r.data(), g.data(), b.data(), a.data()});
    for (int i = 0; i < kPoints; ++i) {
      const vec4 want =
          shade_opengl(m, model, eye, vec3(px[i], py[i], pz[i]), vec3(nx[i], ny[i], nz[i]));
      const vec4 got(r[i], g[i], b[i], a[i]);
      for (int c = 0; c < 4; ++c) max_error = std::max(max_error, std::abs(got[c] - want[c]));
    }
  }
  // Where the difference comes from: n.h is normalized two ways (h / |h| against h * (1 / |h|))
  // and differs by an ulp or two (2^-23 relative at most); the highlight max(n.h, 0)^s_m
  // multiplies a relative error by the exponent, at most 128 (GL's range). So a colour may
  // differ by up to 128 * 2 * 2^-23 = 3.1e-5; the rest (exp2f/log2f against powf, fused
  // products) is a few ulp (the measured difference: docs/performance.md).
  INFO("largest difference " << max_error);
  CHECK(max_error <= 128.0f * 2.0f * 0x1p-23f);
  CHECK(max_error > 0.0f);  // they are different code (if not, this test is not needed)
}

// Degenerate but finite inputs (docs/conventions.md, "Degenerate lights"): a positional light
// exactly at the lit point has no direction, and with no constant attenuation its 1/(k0 + k1 r
// + k2 r^2) is 1/0; a local viewer at the lit point (a Gouraud vertex at the eye) has no
// direction either. None of them may make NaN, in the reference or in the batch.
TEST_CASE("a light at the point, infinite attenuation, a viewer at the point: no NaN",
          "[lighting][hardening]") {
  struct Case {
    const char* what;
    vec4 light_position;
    float k0, k1;
    vec3 point;
    bool local_viewer;
  };
  const Case cases[] = {
      {"light at the point", {0.0f, 0.0f, -2.0f, 1.0f}, 1.0f, 0.0f, {0.0f, 0.0f, -2.0f}, false},
      {"light at the point, k0 = 0",
       {0.0f, 0.0f, -2.0f, 1.0f},
       0.0f,
       1.0f,
       {0.0f, 0.0f, -2.0f},
       true},
      {"light a denormal distance away, k0 = 0",
       {1e-39f, 0.0f, 0.0f, 1.0f},
       0.0f,
       1.0f,
       {0.0f, 0.0f, 0.0f},
       false},
      {"local viewer at the point", {0.0f, 1.0f, 0.0f, 1.0f}, 1.0f, 0.0f, {0.0f, 0.0f, 0.0f}, true},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    Material m = seed_material();
    m.shininess = 0.0f;  // pow(n.h, 0) = 1: a NaN half vector would show
    LightModel model;
    model.local_viewer = c.local_viewer;
    Light l = eye_light(c.light_position);
    l.constant_attenuation = c.k0;
    l.linear_attenuation = c.k1;
    l.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    const std::vector<EyeLight> eye = to_eye(l);
    const vec3 n(0.0f, 1.0f, 0.0f);
    const LightingTerms t = lighting_terms(m, model, eye, c.point, n);
    for (int i = 0; i < 3; ++i) {
      CHECK(std::isfinite(t.lights[0].vp[i]));
      CHECK(std::isfinite(t.lights[0].h[i]));
      CHECK(!std::isnan(t.sum[i]));
    }
    CHECK(std::isfinite(t.lights[0].attenuation));
    const vec4 want = shade_opengl(m, model, eye, c.point, n);
    float r, g, b, a;
    shade_opengl(m, model, eye, 1, {&c.point.x, &c.point.y, &c.point.z}, {&n.x, &n.y, &n.z},
                 {&r, &g, &b, &a});
    const vec4 got(r, g, b, a);
    for (int i = 0; i < 4; ++i) {
      CHECK(std::isfinite(want[i]));
      CHECK(std::isfinite(got[i]));
      CHECK(got[i] == Approx(want[i]).margin(1e-5));
    }
  }
}
