// scene_print.cpp: printers for the glMaterial and glLight state (what `rayster info` shows).
// Each returns lines that end in '\n': a title line, then indented "field  value" lines.
#include <fmt/core.h>

#include <string>
#include <string_view>

#include "common/light.h"
#include "common/material.h"

namespace rayster {

namespace {

std::string field(std::string_view name, const std::string& value) {
  return fmt::format("  {:<12} {}\n", name, value);
}

std::string quoted_or_unnamed(const std::string& name) {
  return name.empty() ? "(unnamed)" : fmt::format("\"{}\"", name);
}

const char* light_type(const Light& l) {
  if (l.directional()) return "directional";
  return l.spot() ? "spot" : "positional";
}

}  // namespace

std::string to_string(const LightModel& m) {
  return "light model (glLightModel)\n" + field("ambient", to_string(m.ambient)) +
         field("local_viewer", m.local_viewer ? "true: V = normalize(-P)"
                                              : "false: V = (0, 0, 1), viewer at infinity") +
         field("two_side", m.two_side ? "true: back faces lit with the negated normal"
                                      : "false: back faces lit with their normal as it is");
}

std::string to_string(const Light& l) {
  // The seed: "for directional lights ... the attenuation and spotlight terms are ignored".
  const std::string ignored = l.directional() ? " (ignored: directional)" : "";
  std::string s = fmt::format("{}: {} light, {} frame\n", quoted_or_unnamed(l.name), light_type(l),
                              l.frame == LightFrame::World ? "world" : "eye");
  s += field("position", to_string(l.position) +
                             (l.directional() ? ", w = 0: the direction towards the light" : ""));
  s += field("ambient", to_string(l.ambient));
  s += field("diffuse", to_string(l.diffuse));
  s += field("specular", to_string(l.specular));
  s += field("attenuation",
             fmt::format("constant {}, linear {}, quadratic {}{}", l.constant_attenuation,
                         l.linear_attenuation, l.quadratic_attenuation, ignored));
  s += field("spot", fmt::format("cutoff {}{}, exponent {}, direction {}{}", l.spot_cutoff,
                                 l.spot() ? "" : " (no spot)", l.spot_exponent,
                                 to_string(l.spot_direction), ignored));
  return s;
}

std::string to_string(const Material& m) {
  std::string s = quoted_or_unnamed(m.name) + "\n";
  if (!m.source.empty()) s += field("from", m.source);
  s += field("emission", to_string(m.emission));
  s += field("ambient", to_string(m.ambient));
  s += field("diffuse", to_string(m.diffuse));
  s += field("specular", to_string(m.specular));
  s += field("shininess", fmt::format("{}", m.shininess));
  const char* filter = m.texture_filter == TextureFilter::Nearest ? "nearest" : "bilinear";
  s += field("texture", m.texture ? fmt::format("{}, {} x {}, {}", m.texture->name(),
                                                m.texture->width(), m.texture->height(), filter)
                                  : std::string("none"));
  // A material from a .mtl: what of its entry was used, ignored, and warned about.
  for (const std::string& note : m.notes) {
    const std::size_t colon = note.find(": ");
    const std::string kind = note.substr(0, colon);
    const std::string rest = colon == std::string::npos ? "" : note.substr(colon + 2);
    s += field(kind == "warning" ? "warning" : "MTL " + kind, rest);
  }
  return s;
}

}  // namespace rayster
