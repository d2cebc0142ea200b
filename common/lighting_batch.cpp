// lighting_batch.cpp: shade_opengl over a batch (lighting_batch.h). The equation's lines are
// lighting_equation.h's, the very ones lighting.cpp runs for one point; only the loop order
// differs: here "for each light: for each point", so that the inner loop is straight-line code
// over arrays, which GCC vectorizes (calling libmvec's vector exp2f and log2f). shade_opengl is
// compiled for three instruction sets (AVX-512, AVX2, baseline SSE2) and the loader picks the
// best the machine has, so one binary runs everywhere at its best.
#include "common/lighting_batch.h"

#include "common/lighting_equation.h"

namespace rayster {

namespace {

// The arrays never overlap (__restrict says so), which lets the compiler vectorize; the helpers
// are inlined into shade_opengl, so that each of its three versions vectorizes them its way.

// sum[i] <- e_m + a_m A_global
[[gnu::always_inline]] inline void start_sum(vec3 base, int count, float* __restrict r, float* __restrict g,
                      float* __restrict b) {
  for (int i = 0; i < count; ++i) {
    r[i] = base.x;
    g[i] = base.y;
    b[i] = base.z;
  }
}

// sum[i] += att_i spot_i (a_m a_i + max(n.VP, 0) d_m d_i + f_i max(n.h, 0)^s_m s_m s_i)
// for one kind of light and viewer, fixed at compile time.
template <bool kLocalViewer, bool kDirectional, bool kSpot>
[[gnu::always_inline]] inline void add_light(const lighting::MaterialTerms k, const EyeLight light, int count, const float* __restrict px, const float* __restrict py,
                      const float* __restrict pz, const float* __restrict nx,
                      const float* __restrict ny, const float* __restrict nz,
                      float* __restrict r, float* __restrict g, float* __restrict b) {
  for (int i = 0; i < count; ++i) {
    const vec3 p(px[i], py[i], pz[i]);
    const vec3 N(nx[i], ny[i], nz[i]);
    const vec3 V = lighting::viewer_direction(kLocalViewer, p);
    const LightTerms t = lighting::light_terms(k, light, {kDirectional, kSpot}, p, N, V);
    const vec3 c = t.ambient + t.diffuse + t.specular;
    r[i] += c.x;
    g[i] += c.y;
    b[i] += c.z;
  }
}

// add_light for this light's kind and the light model's viewer. (A directional light has no
// spot, lights_to_eye says so: three kinds of light, two viewers.)
template <bool kLocalViewer>
[[gnu::always_inline]] inline void add_light(const lighting::MaterialTerms& k, const EyeLight& light, int count,
                      Vec3Arrays p, Vec3Arrays n, Vec4Out sum) {
  const lighting::LightKind kind = lighting::kind_of(light);
  if (kind.directional)
    add_light<kLocalViewer, true, false>(k, light, count, p.x, p.y, p.z, n.x, n.y, n.z, sum.r,
                                         sum.g, sum.b);
  else if (kind.spot)
    add_light<kLocalViewer, false, true>(k, light, count, p.x, p.y, p.z, n.x, n.y, n.z, sum.r,
                                         sum.g, sum.b);
  else
    add_light<kLocalViewer, false, false>(k, light, count, p.x, p.y, p.z, n.x, n.y, n.z, sum.r,
                                          sum.g, sum.b);
}

// Each channel clamped to [0, 1]; alpha is d_m's.
[[gnu::always_inline]] inline void clamp_sum(const Material& m, int count, float* __restrict r, float* __restrict g,
                      float* __restrict b, float* __restrict a) {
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

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void shade_opengl(const Material& m, const LightModel& model, std::span<const EyeLight> lights,
                  int count, Vec3Arrays p_eye, Vec3Arrays n_eye, Vec4Out color) {
  start_sum(lighting::scene_terms(m, model), count, color.r, color.g, color.b);
  const lighting::MaterialTerms k = lighting::material_terms(m);
  for (const EyeLight& light : lights) {
    if (model.local_viewer)
      add_light<true>(k, light, count, p_eye, n_eye, color);
    else
      add_light<false>(k, light, count, p_eye, n_eye, color);
  }
  clamp_sum(m, count, color.r, color.g, color.b, color.a);
}

}  // namespace rayster
