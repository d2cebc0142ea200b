#include "compare/terms.h"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

#include "common/fragment_stage.h"
#include "common/tiles.h"

namespace rayster::compare {

namespace {

// Adds w * terms into out (emission, global ambient, per light ambient/diffuse/specular).
void add_terms(std::vector<vec3>& out, const LightingTerms& t, float w) {
  out[0] += w * t.emission;
  out[1] += w * t.global_ambient;
  for (std::size_t l = 0; l < t.lights.size(); ++l) {
    out[2 + 3 * l] += w * t.lights[l].ambient;
    out[3 + 3 * l] += w * t.lights[l].diffuse;
    out[4 + 3 * l] += w * t.lights[l].specular;
  }
}

bool scene_has_texture(const Frame& frame) {
  for (const ShadedObject& o : frame.objects)
    if (o.material && o.material->texture) return true;
  return false;
}

}  // namespace

// lecture 10: the terms at a hit, where each shader program evaluates them
std::vector<vec3> hit_terms(const Frame& frame, const Hit& hit, bool with_texture) {
  const std::size_t lights = frame.lights.size();
  std::vector<vec3> out(2 + 3 * lights + (with_texture ? 1 : 0), vec3(0.0f));
  const ShadedObject& object = frame.objects[std::size_t(hit.object)];
  const Uniforms& u = object.uniforms;
  const FragmentIn in = fragment_inputs(frame, hit);
  const bool flip = u.light_model->two_side && !in.triangle.front_facing;
  const uvec3& tri = object.indices(std::size_t(hit.prim));
  switch (frame.options.shading) {
    case ShadingMode::Flat: {  // lit once at the centroid with the face normal
      const vec3 centroid = (object.varyings[tri[0]].p_eye + object.varyings[tri[1]].p_eye +
                             object.varyings[tri[2]].p_eye) /
                            3.0f;
      add_terms(
          out,
          lighting_terms(*u.material, *u.light_model, u.lights, centroid, in.triangle.face_normal),
          1.0f);
      break;
    }
    case ShadingMode::Gouraud: {  // lit at each vertex; the terms blended like the colour
      const float w[3] = {1.0f - hit.b1 - hit.b2, hit.b1, hit.b2};
      for (int k = 0; k < 3; ++k) {
        const Varyings& v = object.varyings[tri[k]];
        add_terms(out,
                  lighting_terms(*u.material, *u.light_model, u.lights, v.p_eye,
                                 flip ? -v.n_eye : v.n_eye),
                  w[k]);
      }
      break;
    }
    case ShadingMode::Phong: {  // lit at the fragment with the renormalized normal
      vec3 n = normalize_or_zero(in.varyings.n_eye);
      if (flip) n = -n;
      add_terms(out, lighting_terms(*u.material, *u.light_model, u.lights, in.varyings.p_eye, n),
                1.0f);
      break;
    }
  }
  if (with_texture) {
    out.back() = u.material->texture
                     ? vec3(u.material->texture->sample(in.varyings.uv, u.material->texture_filter))
                     : vec3(1.0f);
  }
  return out;
}

TermDifference term_differences(const Frame& frame_a, const HitBuffer& hits_a, const Frame& frame_b,
                                const HitBuffer& hits_b, const Classification& classes,
                                int threads) {
  const bool texture = scene_has_texture(frame_a);
  TermDifference out;
  out.names = {"emission", "global ambient"};
  out.light = {-1, -1};
  for (std::size_t l = 0; l < frame_a.lights.size(); ++l) {
    const std::string& n = frame_a.scene->lights[l].name;
    const std::string label =
        n.empty() ? fmt::format("light {}", l) : fmt::format("light {} ({})", l, n);
    for (const char* term : {"ambient", "diffuse", "specular"}) {
      out.names.push_back(fmt::format("{} {}", label, term));
      out.light.push_back(int(l));
    }
  }
  if (texture) {
    out.names.push_back("texture");
    out.light.push_back(-1);
  }
  const int channels = int(out.names.size());
  const int w = classes.width, h = classes.height;
  out.per_pixel.reset(OIIO::ImageSpec(w, h, channels, OIIO::TypeDesc::FLOAT));
  auto* px = static_cast<float*>(out.per_pixel.localpixels());

  parallel_for_index(std::size_t(h), threads, [&](std::size_t row) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(row) * std::size_t(w) + std::size_t(x);
      float* p = px + i * std::size_t(channels);
      if (classes.detail[i] != Detail::SameTriangle) {
        std::fill(p, p + channels, 0.0f);
        continue;
      }
      const std::vector<vec3> ta = hit_terms(frame_a, hits_a[i], texture);
      const std::vector<vec3> tb = hit_terms(frame_b, hits_b[i], texture);
      for (int c = 0; c < channels; ++c) {
        const vec3 d = glm::abs(ta[std::size_t(c)] - tb[std::size_t(c)]);
        p[c] = std::max(d.x, std::max(d.y, d.z));
      }
    }
  });

  const OIIO::ImageBufAlgo::PixelStats ps =
      OIIO::ImageBufAlgo::computePixelStats(out.per_pixel, {}, threads);
  if (int(ps.max.size()) != channels)
    throw std::runtime_error("term differences: computePixelStats failed");
  const std::size_t agree = classes.count(Detail::SameTriangle);
  for (int c = 0; c < channels; ++c) {
    out.max.push_back(ps.max[std::size_t(c)]);
    out.rms.push_back(agree ? std::sqrt(ps.sum2[std::size_t(c)] / double(agree)) : 0.0);
  }
  return out;
}

}  // namespace rayster::compare
