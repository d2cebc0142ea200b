// Must equal common/lighting.cpp to rounding (tests/test_lighting.cpp); speed: docs/performance.md
//
// lighting_batch.cpp: shade_opengl over a batch (lighting_batch.h), the equation's lines from
// lighting_equation.h, looped "for each light: for each point", so that the inner loop is
// straight-line code over arrays. A light's share is three such steps (geometry, powers, sum),
// and the viewer's direction is worked out once for all lights. The powers are loops of their
// own: for a whole exponent one loop per squaring step, for any other one loop calling
// libmvec's vector exp2f and log2f. shade_opengl is built for AVX-512, AVX2 and baseline SSE2;
// the loader picks the machine's best.
#include "common/lighting_batch.h"

#include <algorithm>

#include "common/lighting_equation.h"

namespace rayster {

namespace {

// The arrays never overlap (__restrict says so); the helpers are inlined into each version of
// shade_opengl.

// sum[i] <- e_m + a_m A_global
[[gnu::always_inline]] inline void start_sum(vec3 base, int count, float* __restrict r,
                                             float* __restrict g, float* __restrict b) {
  for (int i = 0; i < count; ++i) {
    r[i] = base.x;
    g[i] = base.y;
    b[i] = base.z;
  }
}

// A chunk's intermediate values, one array per quantity.
constexpr int kChunk = 256;  // points lit together (a fragment batch: fragment_batch.h)
struct Scratch {
  alignas(64) float vx[kChunk], vy[kChunk], vz[kChunk];  // V, with a local viewer
  alignas(64) float att[kChunk], cos_spot[kChunk], n_dot_vp[kChunk], n_dot_h[kChunk];
  alignas(64) float base[kChunk], squares[kChunk], cone[kChunk];  // the powers'
  alignas(64) float spot[kChunk], highlight[kChunk];
};

// V[i] <- normalize(-p[i]): the local viewer's direction, once for every light.
[[gnu::always_inline]] inline void viewer_directions(int count, const float* __restrict px,
                                                     const float* __restrict py,
                                                     const float* __restrict pz,
                                                     float* __restrict vx, float* __restrict vy,
                                                     float* __restrict vz) {
  for (int i = 0; i < count; ++i) {
    const vec3 V = lighting::viewer_direction(true, vec3(px[i], py[i], pz[i]));
    vx[i] = V.x;
    vy[i] = V.y;
    vz[i] = V.z;
  }
}

// Step 1 of a light's share (lighting_equation.h), for one kind of light and viewer fixed at
// compile time: its geometry at each point.
template <bool kLocalViewer, bool kDirectional, bool kSpot>
[[gnu::always_inline]] inline void geometry(const EyeLight& light, int count, Vec3Arrays p,
                                            Vec3Arrays n, Scratch& s) {
  const float* __restrict px = p.x;
  const float* __restrict py = p.y;
  const float* __restrict pz = p.z;
  const float* __restrict nx = n.x;
  const float* __restrict ny = n.y;
  const float* __restrict nz = n.z;
  const float* __restrict vx = s.vx;
  const float* __restrict vy = s.vy;
  const float* __restrict vz = s.vz;
  float* __restrict att = s.att;
  float* __restrict cos_spot = s.cos_spot;
  float* __restrict n_dot_vp = s.n_dot_vp;
  float* __restrict n_dot_h = s.n_dot_h;
  for (int i = 0; i < count; ++i) {
    const vec3 V = kLocalViewer ? vec3(vx[i], vy[i], vz[i]) : vec3(0.0f, 0.0f, 1.0f);
    const lighting::LightGeometry g = lighting::light_geometry(
        light, {kDirectional, kSpot}, vec3(px[i], py[i], pz[i]), vec3(nx[i], ny[i], nz[i]), V);
    if constexpr (!kDirectional) att[i] = g.att;
    if constexpr (kSpot) cos_spot[i] = g.cos_spot;
    n_dot_vp[i] = g.n_dot_vp;
    n_dot_h[i] = g.n_dot_h;
  }
}

// r[i] <- r[i] b[i] and b[i] <- b[i] b[i]: one step of the squaring (lighting_equation.h) for
// every point.
[[gnu::always_inline]] inline void multiply_all(int count, float* __restrict r,
                                                const float* __restrict b) {
  for (int i = 0; i < count; ++i) r[i] *= b[i];
}
[[gnu::always_inline]] inline void square_all(int count, float* __restrict b) {
  for (int i = 0; i < count; ++i) b[i] *= b[i];
}

// out[i] <- pow_0_0_is_1(x[i], e), the exponent the same for every point: for a whole exponent
// the squaring's steps, each one loop over the points (`b` holds the squares); any other, one
// loop of pow_exp2 (libmvec's vector calls).
[[gnu::always_inline]] inline void powers_of(int count, const float* __restrict x, float e,
                                             float* __restrict out, float* __restrict b) {
  const int n = lighting::whole_exponent(e);
  if (n == 0) {
    for (int i = 0; i < count; ++i) out[i] = lighting::pow_exp2(x[i], e);
    return;
  }
  const float floor = lighting::whole_floor(n);
  for (int i = 0; i < count; ++i) {
    out[i] = 1.0f;
    b[i] = lighting::whole_base(x[i], floor);
  }
  lighting::squaring_steps(
      n, [&] { multiply_all(count, out, b); }, [&] { square_all(count, b); });
}

// Step 2: the powers, in loops of their own.
template <bool kSpot>
[[gnu::always_inline]] inline void powers(const lighting::MaterialTerms& k, const EyeLight& light,
                                          int count, Scratch& s) {
  const float* __restrict cos_spot = s.cos_spot;
  const float* __restrict n_dot_h = s.n_dot_h;
  float* __restrict base = s.base;
  float* __restrict cone = s.cone;
  float* __restrict spot = s.spot;
  for (int i = 0; i < count; ++i) base[i] = lighting::highlight_base(n_dot_h[i]);
  powers_of(count, base, k.n_s, s.highlight, s.squares);  // max(n.h, 0)^s_m
  if constexpr (kSpot) {
    for (int i = 0; i < count; ++i) base[i] = lighting::cone_base(cos_spot[i]);
    powers_of(count, base, light.spot_exponent, cone, s.squares);  // max(c, 0)^e_j
    for (int i = 0; i < count; ++i) {
      spot[i] = lighting::spot_factor(light, {false, true}, cos_spot[i], cone[i]);
    }
  }
}

// Step 3: sum[i] += att_i spot_i (a_m a_i + max(n.VP, 0) d_m d_i + f_i max(n.h, 0)^s_m s_m s_i)
template <bool kDirectional, bool kSpot>
[[gnu::always_inline]] inline void add_terms(const lighting::MaterialTerms& k,
                                             const EyeLight& light, int count, const Scratch& s,
                                             Vec4Out sum) {
  const float* __restrict att = s.att;
  const float* __restrict n_dot_vp = s.n_dot_vp;
  const float* __restrict spot = s.spot;
  const float* __restrict highlight = s.highlight;
  float* __restrict r = sum.r;
  float* __restrict g = sum.g;
  float* __restrict b = sum.b;
  for (int i = 0; i < count; ++i) {
    lighting::LightGeometry geometry;
    geometry.att = kDirectional ? 1.0f : att[i];
    geometry.n_dot_vp = n_dot_vp[i];
    const LightTerms t =
        lighting::combine_terms(k, light, geometry, kSpot ? spot[i] : 1.0f, highlight[i]);
    const vec3 c = t.ambient + t.diffuse + t.specular;
    r[i] += c.x;
    g[i] += c.y;
    b[i] += c.z;
  }
}

// One light's share at `count` points (at most kChunk) added to sum, for one kind of light
// and viewer fixed at compile time.
template <bool kLocalViewer, bool kDirectional, bool kSpot>
[[gnu::always_inline]] inline void add_light(const lighting::MaterialTerms& k,
                                             const EyeLight& light, int count, Vec3Arrays p,
                                             Vec3Arrays n, Scratch& s, Vec4Out sum) {
  geometry<kLocalViewer, kDirectional, kSpot>(light, count, p, n, s);
  powers<kSpot>(k, light, count, s);
  add_terms<kDirectional, kSpot>(k, light, count, s, sum);
}

// add_light for this light's kind and the light model's viewer. (A directional light has no
// spot, lights_to_eye says so: three kinds of light, two viewers.)
template <bool kLocalViewer>
[[gnu::always_inline]] inline void add_light(const lighting::MaterialTerms& k,
                                             const EyeLight& light, int count, Vec3Arrays p,
                                             Vec3Arrays n, Scratch& s, Vec4Out sum) {
  const lighting::LightKind kind = lighting::kind_of(light);
  if (kind.directional)
    add_light<kLocalViewer, true, false>(k, light, count, p, n, s, sum);
  else if (kind.spot)
    add_light<kLocalViewer, false, true>(k, light, count, p, n, s, sum);
  else
    add_light<kLocalViewer, false, false>(k, light, count, p, n, s, sum);
}

// Each channel clamped to [0, 1]; alpha is d_m's.
[[gnu::always_inline]] inline void clamp_sum(const Material& m, int count, float* __restrict r,
                                             float* __restrict g, float* __restrict b,
                                             float* __restrict a) {
  const float alpha = m.diffuse.w;
  for (int i = 0; i < count; ++i) {
    const vec4 c = lighting::clamp_color(vec3(r[i], g[i], b[i]), alpha);
    r[i] = c.x;
    g[i] = c.y;
    b[i] = c.z;
    a[i] = c.w;
  }
}

}  // namespace

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void shade_opengl(
    const Material& m, const LightModel& model, std::span<const EyeLight> lights, int count,
    Vec3Arrays p_eye, Vec3Arrays n_eye, Vec4Out color) {
  const lighting::MaterialTerms k = lighting::material_terms(m);
  Scratch s;
  for (int at = 0; at < count; at += kChunk) {  // a chunk of points at a time
    const int n = std::min(kChunk, count - at);
    const Vec3Arrays p{p_eye.x + at, p_eye.y + at, p_eye.z + at};
    const Vec3Arrays N{n_eye.x + at, n_eye.y + at, n_eye.z + at};
    const Vec4Out sum{color.r + at, color.g + at, color.b + at, color.a + at};
    start_sum(lighting::scene_terms(m, model), n, sum.r, sum.g, sum.b);
    if (model.local_viewer) viewer_directions(n, p.x, p.y, p.z, s.vx, s.vy, s.vz);
    for (const EyeLight& light : lights) {
      if (model.local_viewer)
        add_light<true>(k, light, n, p, N, s, sum);
      else
        add_light<false>(k, light, n, p, N, s, sum);
    }
    clamp_sum(m, n, sum.r, sum.g, sum.b, sum.a);
  }
}

}  // namespace rayster
