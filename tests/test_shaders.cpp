// test_shaders.cpp: the shader programs (common/shader_program.h, flat.h, gouraud.h, phong.h;
// seed: "Old pipeline", "Programmable pipeline"). Expected numbers are worked out by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "common/flat.h"
#include "common/gouraud.h"
#include "common/phong.h"
#include "common/shader_program.h"
#include "tests/check_near.h"

using namespace rayster;

namespace {

constexpr float kEps = 1e-5f;

// One draw call's state: one eye-frame light, OpenGL's default light model. The Uniforms that
// uniforms() returns point into this object: they follow later changes to its material and
// light model (not to model_view, which they copy).
struct DrawCall {
  Material material;
  LightModel light_model;
  std::vector<EyeLight> lights;
  mat4 model_view{1.0f};

  explicit DrawCall(const Light& light) : lights(lights_to_eye({&light, 1}, mat4(1.0f))) {}
  Uniforms uniforms() const {
    Uniforms u;
    u.model_view = model_view;  // rigid in these tests: the normal matrix stays the identity
    u.material = &material;
    u.light_model = &light_model;
    u.lights = lights;
    return u;
  }
};

// The light of test_lighting's attenuation case: at (0, 2, -2) in eye space, k = (1, 0.5, 0.25),
// a_i = 0.3, d_i = 0.6, s_i = 0.9; the material adds s_m = 0.5, shininess 2. At P = (0, 0, -2)
// with n = (0, 0.6, 0.8) it gives (worked out there):
//   r = 2, att = 1/(1 + 1 + 1) = 1/3; n.VP = 0.6; n.h^2 = (1.4/sqrt(2))^2 = 0.98;
//   0.04 + (1/3)(0.2 * 0.3 + 0.6 * 0.8 * 0.6 + 0.98 * 0.5 * 0.9) = 0.04 + 0.02 + 0.096 + 0.147
//   = 0.303.
// Lit with -n: n.VP = -0.6, so no diffuse and no highlight: 0.04 + 0.02 = 0.06.
Light attenuated_light() {
  Light l;
  l.frame = LightFrame::Eye;
  l.position = {0.0f, 2.0f, -2.0f, 1.0f};
  l.ambient = {0.3f, 0.3f, 0.3f, 1.0f};
  l.diffuse = {0.6f, 0.6f, 0.6f, 1.0f};
  l.specular = {0.9f, 0.9f, 0.9f, 1.0f};
  l.constant_attenuation = 1.0f;
  l.linear_attenuation = 0.5f;
  l.quadratic_attenuation = 0.25f;
  return l;
}
const vec4 kLitFront(0.303f, 0.303f, 0.303f, 1.0f);
const vec4 kLitBack(0.06f, 0.06f, 0.06f, 1.0f);

DrawCall attenuated_scene() {
  DrawCall s(attenuated_light());
  s.material.specular = {0.5f, 0.5f, 0.5f, 1.0f};
  s.material.shininess = 2.0f;
  return s;
}

FragmentIn at_vertex(const VertexOut& v, const TriangleOut& tri) {
  FragmentIn in;
  in.varyings = interpolate(v.varyings, v.varyings, v.varyings, 1.0f, 0.0f, 0.0f);
  in.triangle = tri;
  return in;
}

}  // namespace

TEST_CASE("the normal matrix keeps normals perpendicular under non-uniform scale, unit length",
          "[shaders]") {
  // Object: the plane x + y = const has normal (1, 1, 0)/sqrt(2) and tangent (1, -1, 0).
  // Model-view scale(1, 4, 1): the tangent becomes (1, -4, 0). The normal matrix, the inverse
  // transpose of diag(1, 4, 1), is diag(1, 1/4, 1): (1, 1, 0)/sqrt(2) -> (1, 0.25, 0)/sqrt(2),
  // length sqrt(1.0625/2) = 0.729 (hence GL_NORMALIZE); normalized: (4, 1, 0)/sqrt(17)
  // = (0.9701425, 0.2425356, 0), and (4, 1, 0).(1, -4, 0) = 4 - 4 = 0.
  // (Transforming the normal by the model-view itself would give (1, 4, 0), not perpendicular.)
  Uniforms u;
  u.model_view = glm::scale(mat4(1.0f), vec3(1.0f, 4.0f, 1.0f));
  u.normal_matrix = mat3(1.0f, 0.0f, 0.0f, 0.0f, 0.25f, 0.0f, 0.0f, 0.0f, 1.0f);
  // perspective(90 degrees, aspect 1, near 1, far 3): x, y unchanged;
  // z_clip = (f + n)/(n - f) z + 2 f n/(n - f) = -2 z - 3; w_clip = -z.
  u.projection = glm::perspective(glm::radians(90.0f), 1.0f, 1.0f, 3.0f);
  const VertexIn in{vec3(1.0f, 0.5f, -2.0f), glm::normalize(vec3(1.0f, 1.0f, 0.0f)),
                    vec2(0.25f, 0.75f)};
  const VertexOut out = transform_vertex(in, u);
  const vec3 n_e = out.varyings.n_eye;
  CHECK_NEAR(n_e, vec3(4.0f, 1.0f, 0.0f) / std::sqrt(17.0f));
  CHECK(glm::length(n_e) == Approx(1.0f));
  CHECK(glm::dot(n_e, vec3(1.0f, -4.0f, 0.0f)) == Approx(0.0f).margin(1e-6));
  // v_e = (1, 4 * 0.5, -2) = (1, 2, -2); clip = (1, 2, -2 * -2 - 3, 2) = (1, 2, 1, 2).
  CHECK_NEAR(out.varyings.p_eye, vec3(1.0f, 2.0f, -2.0f));
  CHECK_NEAR(out.p_clip, vec4(1.0f, 2.0f, 1.0f, 2.0f));
  CHECK_NEAR(out.varyings.uv, vec2(0.25f, 0.75f));

  SECTION("a rotated, non-uniformly scaled, translated model-view") {
    // The property itself for a general affine model-view: n_e is unit and perpendicular to
    // both tangents after the transform, with the normal matrix computed as frame.cpp does.
    u.model_view = glm::translate(mat4(1.0f), vec3(1.0f, -2.0f, -5.0f)) *
                   glm::rotate(mat4(1.0f), glm::radians(30.0f), vec3(0.0f, 0.0f, 1.0f)) *
                   glm::scale(mat4(1.0f), vec3(1.0f, 4.0f, 0.5f));
    u.normal_matrix = glm::transpose(glm::inverse(mat3(u.model_view)));
    const vec3 n = glm::normalize(vec3(1.0f, 1.0f, 1.0f));
    const vec3 t1(1.0f, -1.0f, 0.0f), t2(0.0f, 1.0f, -1.0f);  // both perpendicular to n
    const vec3 n_e2 = transform_vertex({vec3(0.0f), n, vec2(0.0f)}, u).varyings.n_eye;
    CHECK(glm::length(n_e2) == Approx(1.0f));
    CHECK(glm::dot(n_e2, mat3(u.model_view) * t1) == Approx(0.0f).margin(1e-6));
    CHECK(glm::dot(n_e2, mat3(u.model_view) * t2) == Approx(0.0f).margin(1e-6));
  }
}

TEST_CASE("a triangle is front-facing when it runs counter-clockwise as seen from the eye",
          "[shaders]") {
  // At z = -1: (0,0) -> (1,0) -> (0,1) is counter-clockwise on screen (x right, y up).
  // (v1 - v0) x (v2 - v0) = (1, 0, 0) x (0, 1, 0) = (0, 0, 1); . v0 = (0, 0, -1) -> -1 < 0.
  const vec3 a(0.0f, 0.0f, -1.0f), b(1.0f, 0.0f, -1.0f), c(0.0f, 1.0f, -1.0f);
  CHECK(is_front_facing(a, b, c));
  CHECK_FALSE(is_front_facing(a, c, b));  // clockwise: (0, 0, -1) . v0 = +1
  CHECK(is_front_facing(b, c, a));        // the same order from another start

  SECTION("edge-on to the view axis, off to the side") {
    // In the plane x = -2: v0 = (-2, 0, -1), v1 = (-2, 0, -3), v2 = (-2, 1, -2).
    // (v1 - v0) x (v2 - v0) = (0, 0, -2) x (0, 1, -1) = (2, 0, 0): its z is 0, so "n.z > 0"
    // cannot decide; . v0 = -4 < 0: front. On screen (x/-z, y/-z): (-2, 0), (-0.667, 0),
    // (-1, 0.5), signed area (1.333)(0.5) - (0)(1) > 0: counter-clockwise indeed.
    const vec3 p0(-2.0f, 0.0f, -1.0f), p1(-2.0f, 0.0f, -3.0f), p2(-2.0f, 1.0f, -2.0f);
    CHECK(is_front_facing(p0, p1, p2));
    CHECK_FALSE(is_front_facing(p0, p2, p1));
  }
}

TEST_CASE("flat shading lights the triangle once at its centroid with the face normal",
          "[shaders]") {
  // A light at (0, 0, 1) with quadratic attenuation k2 = 1/16 only (k0 = k1 = 0), a_i = 0,
  // s_i irrelevant (s_m = 0). d_m = 0.5; a_m * A_global = 0.2 * 0.2 = 0.04.
  Light light;
  light.frame = LightFrame::Eye;
  light.position = {0.0f, 0.0f, 1.0f, 1.0f};
  light.constant_attenuation = 0.0f;
  light.quadratic_attenuation = 1.0f / 16.0f;
  DrawCall s(light);
  s.material.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
  const Uniforms u = s.uniforms();  // points at s: later changes to s's material show through

  // v_e0 = (-1, -1, -3), v_e1 = (2, -1, -3), v_e2 = (-1, 2, -3): centroid (0, 0, -3).
  // Face normal: (3, 0, 0) x (0, 3, 0) = (0, 0, 9) -> (0, 0, 1), front-facing.
  // The vertex normals (0, 1, 0) are ignored.
  // At the centroid: r = 4, att = 1/(16/16) = 1, VP = (0, 0, 1), n.VP = 1:
  //   0.04 + 0.5 = 0.54.
  // (At v_e0 it would be r^2 = 18, att = 16/18, n.VP = 4/sqrt(18): 0.04 + 0.419 = 0.459.)
  const vec3 up(0.0f, 1.0f, 0.0f);
  const VertexOut a = flat::vertex_shader({vec3(-1.0f, -1.0f, -3.0f), up, vec2(0.0f, 0.0f)}, u);
  const VertexOut b = flat::vertex_shader({vec3(2.0f, -1.0f, -3.0f), up, vec2(1.0f, 0.0f)}, u);
  const VertexOut c = flat::vertex_shader({vec3(-1.0f, 2.0f, -3.0f), up, vec2(0.0f, 1.0f)}, u);
  const TriangleOut tri = flat::triangle_stage(a.varyings, b.varyings, c.varyings, u);
  CHECK(tri.front_facing);
  CHECK_NEAR(tri.face_normal, vec3(0.0f, 0.0f, 1.0f));
  CHECK_NEAR(tri.flat_color, vec4(0.54f, 0.54f, 0.54f, 1.0f));

  SECTION("every fragment gets the triangle's colour and normal") {
    FragmentIn in;
    in.varyings = interpolate(a.varyings, b.varyings, c.varyings, 0.6f, 0.3f, 0.1f);
    in.triangle = tri;
    const FragmentOut out = flat::fragment_shader(in, u);
    CHECK_NEAR(out.color, vec4(0.54f, 0.54f, 0.54f, 1.0f));
    CHECK_NEAR(out.n_eye, vec3(0.0f, 0.0f, 1.0f));
  }
  SECTION("the texture modulates it at the interpolated uv") {
    // 2 x 1 texture, nearest: s in [0, 0.5) reads (1, 0.5, 0.25, 1), [0.5, 1) (0.5, 1, 1, 0.5).
    // Weights (0.5, 0.25, 0.25): uv = 0.25 (1, 0) + 0.25 (0, 1) = (0.25, 0.25): the left texel.
    // 0.54 * (1, 0.5, 0.25, 1) = (0.54, 0.27, 0.135, 1).
    s.material.texture = std::make_shared<const Texture>(
        2, 1, std::vector<vec4>{{1.0f, 0.5f, 0.25f, 1.0f}, {0.5f, 1.0f, 1.0f, 0.5f}});
    s.material.texture_filter = TextureFilter::Nearest;
    FragmentIn in;
    in.varyings = interpolate(a.varyings, b.varyings, c.varyings, 0.5f, 0.25f, 0.25f);
    in.triangle = tri;
    CHECK_NEAR(flat::fragment_shader(in, u).color, vec4(0.54f, 0.27f, 0.135f, 1.0f));
  }
  SECTION("a back face keeps its normal without two_side and flips it with two_side") {
    // Reversed order: the face normal is (0, 0, -1), pointing away from the eye.
    const TriangleOut back = flat::triangle_stage(a.varyings, c.varyings, b.varyings, u);
    CHECK_FALSE(back.front_facing);
    // two_side false: lit with (0, 0, -1): n.VP = -1, no diffuse: 0.04.
    CHECK_NEAR(back.face_normal, vec3(0.0f, 0.0f, -1.0f));
    CHECK_NEAR(back.flat_color, vec4(0.04f, 0.04f, 0.04f, 1.0f));
    // two_side true: lit with -(0, 0, -1) = (0, 0, 1): 0.54 again.
    s.light_model.two_side = true;
    const TriangleOut back2 = flat::triangle_stage(a.varyings, c.varyings, b.varyings, u);
    CHECK_NEAR(back2.face_normal, vec3(0.0f, 0.0f, 1.0f));
    CHECK_NEAR(back2.flat_color, vec4(0.54f, 0.54f, 0.54f, 1.0f));
  }
}

TEST_CASE("Gouraud's vertex colour is the lighting at the vertex", "[shaders]") {
  DrawCall s = attenuated_scene();
  // Object (0, 0, 0) with model-view translate(0, 0, -2): v_e = (0, 0, -2), n_e = (0, 0.6, 0.8).
  s.model_view = glm::translate(mat4(1.0f), vec3(0.0f, 0.0f, -2.0f));
  const Uniforms u = s.uniforms();
  const VertexIn in{vec3(0.0f), vec3(0.0f, 0.6f, 0.8f), vec2(0.0f)};
  const VertexOut v = gouraud::vertex_shader(in, u);
  CHECK_NEAR(v.varyings.p_eye, vec3(0.0f, 0.0f, -2.0f));
  CHECK_NEAR(v.varyings.n_eye, vec3(0.0f, 0.6f, 0.8f));
  CHECK_NEAR(v.varyings.color, kLitFront);  // 0.303, worked out above attenuated_light()

  SECTION("with two_side the back colour is lit with -N") {
    s.light_model.two_side = true;
    const VertexOut v2 = gouraud::vertex_shader(in, u);
    CHECK_NEAR(v2.varyings.color, kLitFront);
    CHECK_NEAR(v2.varyings.color_back, kLitBack);  // 0.06
  }
  SECTION("the fragment shader reads the interpolated colour") {
    // Halfway between this vertex (0.303) and one coloured 0.103: 0.203.
    VertexOut dark = v;
    dark.varyings.color = vec4(0.103f, 0.103f, 0.103f, 1.0f);
    FragmentIn f;
    f.varyings = interpolate(v.varyings, dark.varyings, dark.varyings, 0.5f, 0.25f, 0.25f);
    CHECK_NEAR(gouraud::fragment_shader(f, u).color, vec4(0.203f, 0.203f, 0.203f, 1.0f));
  }
}

TEST_CASE("a Phong fragment at a vertex equals Gouraud's colour at that vertex", "[shaders]") {
  DrawCall s = attenuated_scene();
  const Uniforms u = s.uniforms();
  const VertexIn in{vec3(0.0f, 0.0f, -2.0f), vec3(0.0f, 0.6f, 0.8f), vec2(0.0f)};
  const VertexOut g = gouraud::vertex_shader(in, u);
  const VertexOut p = phong::vertex_shader(in, u);
  CHECK_NEAR(p.varyings.p_eye, vec3(0.0f, 0.0f, -2.0f));  // v_e and n_e attached as varyings
  CHECK_NEAR(p.varyings.n_eye, vec3(0.0f, 0.6f, 0.8f));
  const FragmentOut f = phong::fragment_shader(at_vertex(p, TriangleOut{}), u);
  CHECK_NEAR(f.color, g.varyings.color);
  CHECK_NEAR(f.color, kLitFront);  // 0.303 by hand
  CHECK_NEAR(f.n_eye, vec3(0.0f, 0.6f, 0.8f));

  SECTION("between vertices Phong renormalizes the blended normal") {
    // Normals (0, 0.6, 0.8) and (0, -0.6, 0.8) blended half and half: (0, 0, 0.8) -> (0, 0, 1).
    VertexOut q = p;
    q.varyings.n_eye = vec3(0.0f, -0.6f, 0.8f);
    FragmentIn mid;
    mid.varyings = interpolate(p.varyings, q.varyings, q.varyings, 0.5f, 0.25f, 0.25f);
    CHECK_NEAR(phong::fragment_shader(mid, u).n_eye, vec3(0.0f, 0.0f, 1.0f));
  }
}

TEST_CASE("two_side flips the normal and the colour of back faces", "[shaders]") {
  DrawCall s = attenuated_scene();
  const Uniforms u = s.uniforms();
  // Clockwise as seen from the eye: (0, 0, -2), (0, 1, -2), (1, 0, -2):
  // (0, 1, 0) x (1, 0, 0) = (0, 0, -1); . (0, 0, -2) = 2 > 0: a back face.
  const vec3 n(0.0f, 0.6f, 0.8f);
  const VertexIn i0{vec3(0.0f, 0.0f, -2.0f), n, vec2(0.0f)};
  const VertexIn i1{vec3(0.0f, 1.0f, -2.0f), n, vec2(0.0f)};
  const VertexIn i2{vec3(1.0f, 0.0f, -2.0f), n, vec2(0.0f)};

  for (bool two_side : {false, true}) {
    s.light_model.two_side = two_side;
    CAPTURE(two_side);
    // Gouraud: with two_side the fragment reads color_back (0.06), its normal negated;
    // without, color (0.303) and the normal as it is.
    {
      const VertexOut a = gouraud::vertex_shader(i0, u), b = gouraud::vertex_shader(i1, u),
                      c = gouraud::vertex_shader(i2, u);
      const TriangleOut tri = gouraud::triangle_stage(a.varyings, b.varyings, c.varyings, u);
      CHECK_FALSE(tri.front_facing);
      const FragmentOut f = gouraud::fragment_shader(at_vertex(a, tri), u);
      CHECK_NEAR(f.color, two_side ? kLitBack : kLitFront);
      CHECK_NEAR(f.n_eye, two_side ? -n : n);
    }
    // Phong: N = -normalize(n_e^p) with two_side, lit with it: the same two colours.
    {
      const VertexOut a = phong::vertex_shader(i0, u), b = phong::vertex_shader(i1, u),
                      c = phong::vertex_shader(i2, u);
      const TriangleOut tri = phong::triangle_stage(a.varyings, b.varyings, c.varyings, u);
      CHECK_FALSE(tri.front_facing);
      const FragmentOut f = phong::fragment_shader(at_vertex(a, tri), u);
      CHECK_NEAR(f.color, two_side ? kLitBack : kLitFront);
      CHECK_NEAR(f.n_eye, two_side ? -n : n);
    }
  }
}

TEST_CASE("modulate_texture multiplies colour and alpha by the texel, or passes without one",
          "[shaders]") {
  Material m;
  const vec4 lit(0.5f, 0.4f, 1.0f, 0.8f);
  CHECK_NEAR(modulate_texture(lit, m, vec2(0.3f, 0.7f)), lit);  // no texture: unchanged
  // 1 x 1 texture (0.5, 0.5, 0.2, 0.5): (0.25, 0.2, 0.2, 0.4) at any uv.
  m.texture = std::make_shared<const Texture>(1, 1, std::vector<vec4>{{0.5f, 0.5f, 0.2f, 0.5f}});
  CHECK_NEAR(modulate_texture(lit, m, vec2(0.3f, 0.7f)), vec4(0.25f, 0.2f, 0.2f, 0.4f));
}

TEST_CASE("the dispatchers run the program the shading mode names", "[shaders]") {
  DrawCall s = attenuated_scene();
  const Uniforms u = s.uniforms();
  const VertexIn in{vec3(0.0f, 0.0f, -2.0f), vec3(0.0f, 0.6f, 0.8f), vec2(0.0f)};
  // Only Gouraud lights in the vertex shader; flat and Phong leave the colour at 0.
  CHECK_NEAR(run_vertex_shader(ShadingMode::Gouraud, in, u).varyings.color, kLitFront);
  CHECK_NEAR(run_vertex_shader(ShadingMode::Phong, in, u).varyings.color, vec4(0.0f));
  CHECK_NEAR(run_vertex_shader(ShadingMode::Flat, in, u).varyings.color, vec4(0.0f));
  // Flat's fragment shader returns the triangle's colour; Phong's lights (0.303).
  const VertexOut v = run_vertex_shader(ShadingMode::Phong, in, u);
  TriangleOut tri;
  tri.flat_color = vec4(0.1f, 0.2f, 0.3f, 1.0f);
  CHECK_NEAR(run_fragment_shader(ShadingMode::Flat, at_vertex(v, tri), u).color, tri.flat_color);
  CHECK_NEAR(run_fragment_shader(ShadingMode::Phong, at_vertex(v, tri), u).color, kLitFront);
  // The triangle stage: only flat computes a colour.
  const VertexIn i1{vec3(1.0f, 0.0f, -2.0f), vec3(0.0f, 0.6f, 0.8f), vec2(0.0f)};
  const VertexIn i2{vec3(0.0f, 1.0f, -2.0f), vec3(0.0f, 0.6f, 0.8f), vec2(0.0f)};
  const VertexOut a = run_vertex_shader(ShadingMode::Flat, in, u);
  const VertexOut b = run_vertex_shader(ShadingMode::Flat, i1, u);
  const VertexOut c = run_vertex_shader(ShadingMode::Flat, i2, u);
  CHECK(run_triangle_stage(ShadingMode::Flat, a.varyings, b.varyings, c.varyings, u).flat_color.w ==
        1.0f);
  CHECK(
      run_triangle_stage(ShadingMode::Phong, a.varyings, b.varyings, c.varyings, u).flat_color.w ==
      0.0f);
}
