// Must equal common/lighting.cpp to rounding (tests/test_lighting.cpp); speed: docs/performance.md
//
// lighting_equation.h: one light's share of docs/conventions.md's lighting equation, shaped for
// lighting_batch.cpp (a batch of points in structure-of-arrays form, one light at a time): the
// share split into three branch-free steps, powers by repeated squaring or through exp2 and
// log2 with floors, colour products grouped once per light.
#pragma once

#include <cmath>
#include <limits>

#include "common/lighting.h"

// libmvec's vector exp2f and log2f, for the batch's loops (glibc declares them only under
// -ffast-math; docs/performance.md).
extern "C" float exp2f(float) noexcept __attribute__((__simd__("notinbranch")));
extern "C" float log2f(float) noexcept __attribute__((__simd__("notinbranch")));

namespace rayster::lighting {

// x^e for x >= 0, with 0^0 = 1 stated rather than left to the maths library. docs/conventions.md:
// "max(n.h, 0)^s_m with s_m = 0 is 1": with shininess 0 the highlight is f_i * s_m * s_i over
// the whole lit side, and a spot exponent of 0 gives a uniform cone.
//
// Two ways, chosen by the exponent (the same for every point of a batch):
//   - a whole exponent n in [1, 128], as GL_SHININESS and GL_SPOT_EXPONENT nearly always are:
//     repeated squaring (pow_whole), a handful of products;
//   - any other: 2^(e log2 x) (pow_exp2), the identity a pow function uses inside.
// Both are within a few parts in 10^6 of powf (each product or call rounds once), and both
// give 0 for powers under 2^-126 (the smallest normal float, 1e-38): x at or under
// floor = 2^(-126 / e) gives 0, so that no product or vector call meets a denormal or a 0.

// The whole exponents worked out by squaring (GL's range for both exponents is [0, 128]).
inline constexpr int kMaxWholeExponent = 128;

// n if e is a whole number in [1, kMaxWholeExponent], else 0.
inline int whole_exponent(float e) {
  return e >= 1.0f && e <= float(kMaxWholeExponent) && e == std::floor(e) ? int(e) : 0;
}

// The steps of x^n by repeated squaring, n >= 1: with r = 1 and b = x, for each bit of n from
// the lowest, multiply() (r <- r b) if it is set, then square() (b <- b b) while higher bits
// remain. x^40: b = x, x^2, x^4, x^8 (r = x^8), x^16, x^32 (r = x^40). One definition for the
// single point (pow_whole) and the batch (lighting_batch.cpp), so the two multiply alike.
template <class Multiply, class Square>
inline void squaring_steps(int n, Multiply&& multiply, Square&& square) {
  for (int bits = n;;) {
    if (bits & 1) multiply();
    bits >>= 1;
    if (bits == 0) return;
    square();
  }
}

// floor for a whole exponent n: x <= floor means x^n <= 2^-126.
inline float whole_floor(int n) {
  return ::exp2f(-126.0f / float(n));
}
// The squaring's starting b: x, or 0 at or under floor (so that b b never goes denormal).
inline float whole_base(float x, float floor) {
  return x > floor ? x : 0.0f;
}

// x^n for a whole exponent n >= 1 (whole_exponent), by squaring.
inline float pow_whole(float x, int n) {
  float r = 1.0f, b = whole_base(x, whole_floor(n));
  squaring_steps(
      n, [&] { r *= b; }, [&] { b *= b; });
  return r;
}

// x^e as 2^(e log2 x), branch-free (`keep` is a product, not a select: docs/performance.md
// says why).
inline float pow_exp2(float x, float e) {
  const float floor = ::exp2f(-126.0f / e);  // one call for a whole batch (e = 0: floor 0)
  const float p = ::exp2f(e * ::log2f(x > floor ? x : floor));
  const float keep = x > floor ? 1.0f : 0.0f;
  return e == 0.0f ? 1.0f : p * keep;
}

inline float pow_0_0_is_1(float x, float e) {
  const int n = whole_exponent(e);
  return n > 0 ? pow_whole(x, n) : pow_exp2(x, e);
}

// V: towards the viewer. A local viewer looks from the eye (the seed's V <- normalize(-v_e));
// otherwise the viewer is at infinity on +z, OpenGL's default.
// At the eye itself (a Gouraud vertex there) there is no direction: the view axis +z is taken.
inline vec3 viewer_direction(bool local_viewer, vec3 p_eye) {
  const float d2 = glm::dot(p_eye, p_eye);
  const vec3 towards_eye = -p_eye * (1.0f / std::sqrt(d2));
  return local_viewer && d2 > 0.0f ? towards_eye : vec3(0.0f, 0.0f, 1.0f);
}

// The material's colours as the equation names them.
struct MaterialTerms {
  vec3 k_a, k_d, k_s;  // a_m, d_m, s_m (rgb)
  float n_s;           // the shininess exponent
};

inline MaterialTerms material_terms(const Material& m) {
  return {vec3(m.ambient), vec3(m.diffuse), vec3(m.specular), m.shininess};
}

// What kind of light it is. The batch path knows it at compile time (one loop per kind), so
// that no choice between kinds is left inside the loop over points.
struct LightKind {
  bool directional;  // position.w == 0
  bool spot;         // positional with a cutoff other than 180
};

inline LightKind kind_of(const EyeLight& light) {
  return {light.position.w == 0.0f, light.spot};
}

// One light's share is worked out in three steps, which the batch path runs as loops of their
// own:
//   light_geometry   where the light is from the point: att, n.VP, n.h, the spot's cosine
//   pow_0_0_is_1     the two powers: max(c, 0)^e_j (spot_factor: in the cone or not) and
//                    max(n.h, 0)^s_m
//   combine_terms    att_i * spot_i * ( a_m a_i + max(n.VP, 0) d_m d_i + f_i max(n.h, 0)^s_m s_m
//   s_i )
// light_terms is the three in a row, for one point.

// The light's geometry at a point: every factor of its share but the two powers.
struct LightGeometry {
  float att = 1.0f;       // att_i
  float cos_spot = 0.0f;  // c = (-VP) . S_j (spots only)
  float n_dot_vp = 0.0f;  // n.VP (unclamped)
  float n_dot_h = 0.0f;   // n.h (unclamped)
  vec3 vp{0.0f};          // L_j = VP, unit, towards the light
  vec3 h{0.0f};           // H_j, the half vector
};

// The geometry of one light at eye-space point p_eye with unit normal N and viewer direction V.
inline LightGeometry light_geometry(const EyeLight& light, LightKind kind, vec3 p_eye, vec3 N,
                                    vec3 V) {
  // L_j = VP: unit vector from P towards the light; r_j its distance (positional lights).
  // Directional: position.xyz is already the unit direction (lights_to_eye), and the seed says
  // "the attenuation and spotlight terms are ignored": att = spot = 1.
  // (Every factor is computed and then selected, never skipped: the batch runs it for every
  // point at once. A vector is normalized with one division, 1 / length, and three products.)
  const bool directional = kind.directional;
  // GL_POSITION is homogeneous: the light sits at xyz / w.
  const vec3 to_light = vec3(light.position) / (directional ? 1.0f : light.position.w) - p_eye;
  const float r = glm::length(to_light);
  LightGeometry g;
  // A light at the point itself (r under the smallest normal float) has no direction: VP = 0.
  const float inv_r = r >= std::numeric_limits<float>::min() ? 1.0f / r : 0.0f;
  g.vp = directional ? vec3(light.position) : to_light * inv_r;
  // 1 / (a_j + b_j r_j + c_j r_j^2), the largest float where it is 1/0 (at the light, k0 = 0)
  const float falloff = std::min(1.0f / (light.k0 + light.k1 * r + light.k2 * r * r),
                                 std::numeric_limits<float>::max());
  g.att = directional ? 1.0f : falloff;
  // c = (-VP) . S_j, the cosine of the angle off the spot's axis.
  g.cos_spot = glm::dot(-g.vp, light.spot_direction);

  // H_j = normalize(L_j + V). L_j = -V (light exactly behind the viewer's line) has no half
  // vector; take h = 0 there, so the highlight is 0 (or 1 with shininess 0, as for n.h = 0).
  const vec3 half = g.vp + V;
  const float half_len = glm::length(half);
  g.h = half_len > 0.0f ? half * (1.0f / half_len) : vec3(0.0f);

  g.n_dot_vp = glm::dot(N, g.vp);
  g.n_dot_h = glm::dot(N, g.h);
  return g;
}

// The bases of the two powers: max(c, 0) for the spot (cos(radians(90)) in float is -4e-8,
// and pow of a negative is NaN) and max(n.h, 0) for the highlight.
inline float cone_base(float cos_spot) {
  return std::max(cos_spot, 0.0f);
}
inline float highlight_base(float n_dot_h) {
  return std::max(n_dot_h, 0.0f);
}

// spot_i from the cosine c and cone = max(c, 0)^e_j: inside the cone (c >= cos beta_j) cone,
// else 0; 1 for a light that is no spot.
inline float spot_factor(const EyeLight& light, LightKind kind, float c, float cone) {
  const float inside = c >= light.cos_cutoff ? cone : 0.0f;
  return kind.spot ? inside : 1.0f;
}

// One light's share, every factor kept apart, from its geometry and its two powers:
//   att_i * spot_i * ( a_m a_i + max(n.VP, 0) d_m d_i + f_i max(n.h, 0)^s_m s_m s_i )
inline LightTerms combine_terms(const MaterialTerms& m, const EyeLight& light,
                                const LightGeometry& g, float spot, float highlight) {
  // B_j (docs/conventions.md's f_i): 1 on the side of the surface facing the light, else no
  // highlight.
  const float B = g.n_dot_vp > 0.0f ? 1.0f : 0.0f;
  const float scale = g.att * spot;
  LightTerms t;
  // Each colour product (a_m a_i, d_m d_i, s_m s_i) is the same at every point: grouped so,
  // the batch works it out once per light, and each term is one more product per channel.
  t.ambient = scale * (m.k_a * light.ambient);                                 // k_a I_La,j
  t.diffuse = (scale * std::max(g.n_dot_vp, 0.0f)) * (m.k_d * light.diffuse);  // k_d I_Ld,j (N.L)_+
  t.specular = (scale * B * highlight) * (m.k_s * light.specular);  // B_j k_s I_Ls,j (N.H)_+^n_s
  t.attenuation = g.att;
  t.spot = spot;
  t.n_dot_vp = g.n_dot_vp;
  t.n_dot_h = g.n_dot_h;
  t.vp = g.vp;
  t.h = g.h;
  return t;
}

// One light at eye-space point p_eye with unit normal N and viewer direction V, every factor
// kept apart in the result.
inline LightTerms light_terms(const MaterialTerms& m, const EyeLight& light, LightKind kind,
                              vec3 p_eye, vec3 N, vec3 V) {
  const LightGeometry g = light_geometry(light, kind, p_eye, N, V);
  const float cone = pow_0_0_is_1(cone_base(g.cos_spot), light.spot_exponent);
  const float highlight = pow_0_0_is_1(highlight_base(g.n_dot_h), m.n_s);  // max(n.h, 0)^s_m
  return combine_terms(m, light, g, spot_factor(light, kind, g.cos_spot, cone), highlight);
}

// e_m + a_m * A_global: what every point gets before any light.
inline vec3 scene_terms(const Material& m, const LightModel& model) {
  return vec3(m.emission) + vec3(m.ambient) * vec3(model.ambient);
}

// Each channel clamped to [0, 1] (as a fixed-function framebuffer stores it); alpha is d_m's.
inline vec4 clamp_color(vec3 sum, float alpha) {
  return glm::clamp(vec4(sum, alpha), 0.0f, 1.0f);
}

}  // namespace rayster::lighting
