#include "common/shading_explain.h"

#include <fmt/core.h>

#include "common/fragment_stage.h"
#include "common/image_io.h"

namespace rayster {

using nlohmann::json;

json to_json(vec2 v) {
  return json::array({v.x, v.y});
}
json to_json(vec3 v) {
  return json::array({v.x, v.y, v.z});
}
json to_json(vec4 v) {
  return json::array({v.x, v.y, v.z, v.w});
}

// lecture 10: --explain prints every term of the equation for one pixel
ShadingExplanation explain_shading(const Frame& frame, const Hit& hit) {
  const ShadedObject& object = frame.objects[std::size_t(hit.object)];
  const Uniforms& u = object.uniforms;
  const uvec3& tri = object.indices(std::size_t(hit.prim));

  ShadingExplanation e;
  e.mode = frame.options.shading;
  e.hit = hit;
  e.weights = {1.0f - hit.b1 - hit.b2, hit.b1, hit.b2};
  for (int k = 0; k < 3; ++k) {
    e.vertex_index[k] = tri[k];
    e.vertices[k] = object.varyings[tri[k]];
  }
  e.in = fragment_inputs(frame, hit);
  e.out = shade_hit(frame, hit);

  const bool flip = frame.scene->light_model.two_side && !e.in.triangle.front_facing;
  switch (e.mode) {
    case ShadingMode::Flat: {  // lit once, at the centroid, with the face normal
      const Varyings& a = e.vertices[0];
      e.lit_point_eye = (a.p_eye + e.vertices[1].p_eye + e.vertices[2].p_eye) / 3.0f;
      e.lit_normal_eye = e.in.triangle.face_normal;
      e.terms =
          lighting_terms(*u.material, *u.light_model, u.lights, e.lit_point_eye, e.lit_normal_eye);
      break;
    }
    case ShadingMode::Gouraud: {  // lit at each vertex; the colours are blended
      std::array<LightingTerms, 3> vt;
      for (int k = 0; k < 3; ++k) {
        const vec3 n = flip ? -e.vertices[k].n_eye : e.vertices[k].n_eye;
        vt[k] = lighting_terms(*u.material, *u.light_model, u.lights, e.vertices[k].p_eye, n);
      }
      e.vertex_terms = vt;
      e.lit_point_eye = e.in.varyings.p_eye;
      e.lit_normal_eye = e.out.n_eye;
      break;
    }
    case ShadingMode::Phong: {  // lit at the fragment with the interpolated, renormalized normal
      e.lit_point_eye = e.in.varyings.p_eye;
      e.lit_normal_eye = e.out.n_eye;
      e.terms =
          lighting_terms(*u.material, *u.light_model, u.lights, e.lit_point_eye, e.lit_normal_eye);
      break;
    }
  }
  if (u.material->texture)
    e.texel = u.material->texture->sample(e.in.varyings.uv, u.material->texture_filter);
  for (int c = 0; c < 4; ++c) e.rgba8[c] = to_8bit(e.out.color[c]);
  return e;
}

namespace {

std::string light_name(const Frame& frame, std::size_t i) {
  const std::string& name = frame.scene->lights[i].name;
  return name.empty() ? fmt::format("light {}", i) : fmt::format("light {} \"{}\"", i, name);
}

std::string terms_text(const LightingTerms& t, const Frame& frame, const std::string& indent) {
  std::string s;
  s += fmt::format("{}emission        e_m            = {}\n", indent, to_string(t.emission));
  s += fmt::format("{}global ambient  a_m * A_global = {}\n", indent, to_string(t.global_ambient));
  for (std::size_t i = 0; i < t.lights.size(); ++i) {
    const LightTerms& l = t.lights[i];
    s += fmt::format("{}{}: attenuation {:.6g}, spot {:.6g}, n.VP {:.6g}, n.h {:.6g}\n", indent,
                     light_name(frame, i), l.attenuation, l.spot, l.n_dot_vp, l.n_dot_h);
    s += fmt::format("{}  ambient  {}\n", indent, to_string(l.ambient));
    s += fmt::format("{}  diffuse  {}\n", indent, to_string(l.diffuse));
    s += fmt::format("{}  specular {}\n", indent, to_string(l.specular));
  }
  s += fmt::format("{}sum {}  ->  clamped {}\n", indent, to_string(t.sum), to_string(t.color));
  return s;
}

json terms_json(const LightingTerms& t, const Frame& frame) {
  json lights = json::array();
  for (std::size_t i = 0; i < t.lights.size(); ++i) {
    const LightTerms& l = t.lights[i];
    lights.push_back({{"light", i},
                      {"name", frame.scene->lights[i].name},
                      {"attenuation", l.attenuation},
                      {"spot", l.spot},
                      {"n_dot_vp", l.n_dot_vp},
                      {"n_dot_h", l.n_dot_h},
                      {"vp", to_json(l.vp)},
                      {"h", to_json(l.h)},
                      {"ambient", to_json(l.ambient)},
                      {"diffuse", to_json(l.diffuse)},
                      {"specular", to_json(l.specular)}});
  }
  return {{"emission", to_json(t.emission)},
          {"global_ambient", to_json(t.global_ambient)},
          {"lights", lights},
          {"sum", to_json(t.sum)},
          {"color", to_json(t.color)}};
}

}  // namespace

std::string to_string(const ShadingExplanation& e, const Frame& frame) {
  const Object& object = *frame.objects[std::size_t(e.hit.object)].object;
  std::string s;
  s += fmt::format("Shading ({}): object {} \"{}\", triangle {}, front-facing: {}\n",
                   to_string(e.mode), e.hit.object, object.name, e.hit.prim,
                   e.in.triangle.front_facing ? "yes" : "no");
  s += fmt::format("  barycentric weights (w0, w1, w2) = ({:.6g}, {:.6g}, {:.6g})\n", e.weights[0],
                   e.weights[1], e.weights[2]);
  for (int k = 0; k < 3; ++k) {
    const Varyings& v = e.vertices[k];
    s += fmt::format("  vertex {} (mesh vertex {}): v_e {} n_e {} uv {}", k, e.vertex_index[k],
                     to_string(v.p_eye), to_string(v.n_eye), to_string(v.uv));
    if (e.mode == ShadingMode::Gouraud) s += fmt::format(" colour {}", to_string(v.color));
    s += "\n";
  }
  s += fmt::format("  interpolated: v_e^p {} n_e^p {} uv {}\n", to_string(e.in.varyings.p_eye),
                   to_string(e.in.varyings.n_eye), to_string(e.in.varyings.uv));
  switch (e.mode) {
    case ShadingMode::Flat:
      s += fmt::format("  lit once at the centroid {} with the face normal {}:\n",
                       to_string(e.lit_point_eye), to_string(e.lit_normal_eye));
      s += terms_text(*e.terms, frame, "    ");
      break;
    case ShadingMode::Gouraud:
      s += "  vertex shader lit each vertex (the old pipeline):\n";
      for (int k = 0; k < 3; ++k) {
        s += fmt::format("   vertex {}:\n", k);
        s += terms_text((*e.vertex_terms)[k], frame, "    ");
      }
      s += fmt::format("  fragment shader: color <- c^p = {}\n", to_string(e.in.varyings.color));
      break;
    case ShadingMode::Phong:
      s += fmt::format("  fragment shader: N <- normalize(n_e^p) = {}, lit at v_e^p:\n",
                       to_string(e.lit_normal_eye));
      s += terms_text(*e.terms, frame, "    ");
      break;
  }
  if (e.texel) s += fmt::format("  texture at uv: {} (GL_MODULATE)\n", to_string(*e.texel));
  s += fmt::format("  final colour {}  ->  8-bit ({}, {}, {}, {})\n", to_string(e.out.color),
                   e.rgba8[0], e.rgba8[1], e.rgba8[2], e.rgba8[3]);
  s += fmt::format("  shading normal N (eye space) {}\n", to_string(e.out.n_eye));
  return s;
}

json to_json(const ShadingExplanation& e, const Frame& frame) {
  json vertices = json::array();
  for (int k = 0; k < 3; ++k) {
    const Varyings& v = e.vertices[k];
    json jv = {{"mesh_vertex", e.vertex_index[k]},
               {"p_eye", to_json(v.p_eye)},
               {"n_eye", to_json(v.n_eye)},
               {"uv", to_json(v.uv)},
               {"color", to_json(v.color)}};
    if (e.vertex_terms) jv["lighting"] = terms_json((*e.vertex_terms)[k], frame);
    vertices.push_back(jv);
  }
  json j = {{"mode", to_string(e.mode)},
            {"object", e.hit.object},
            {"object_name", frame.objects[std::size_t(e.hit.object)].object->name},
            {"prim", e.hit.prim},
            {"front_facing", e.in.triangle.front_facing},
            {"weights", {e.weights[0], e.weights[1], e.weights[2]}},
            {"vertices", vertices},
            {"interpolated",
             {{"p_eye", to_json(e.in.varyings.p_eye)},
              {"n_eye", to_json(e.in.varyings.n_eye)},
              {"uv", to_json(e.in.varyings.uv)},
              {"color", to_json(e.in.varyings.color)}}},
            {"lit_point_eye", to_json(e.lit_point_eye)},
            {"lit_normal_eye", to_json(e.lit_normal_eye)},
            {"color", to_json(e.out.color)},
            {"color8", {e.rgba8[0], e.rgba8[1], e.rgba8[2], e.rgba8[3]}},
            {"normal_eye", to_json(e.out.n_eye)}};
  if (e.terms) j["lighting"] = terms_json(*e.terms, frame);
  if (e.texel) j["texel"] = to_json(*e.texel);
  return j;
}

}  // namespace rayster
