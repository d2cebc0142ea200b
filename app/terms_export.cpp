// terms_export.cpp: `--terms OUT.exr` (see terms_export.h). No lighting here: every number
// comes from compare::hit_terms, which calls common's lighting_terms.
#include "app/terms_export.h"

#include <OpenImageIO/imagebuf.h>
#include <fmt/core.h>

#include <filesystem>

#include "common/error.h"
#include "common/image_io.h"
#include "common/input_file.h"
#include "compare/terms.h"

namespace rayster::app {

namespace {

bool has_texture(const Frame& frame) {
  for (const ShadedObject& o : frame.objects)
    if (o.material && o.material->texture) return true;
  return false;
}

}  // namespace

std::vector<std::string> term_layer_names(const Frame& frame) {
  // The order of compare::hit_terms: emission, global ambient, per light (ambient, diffuse,
  // specular), then the texel.
  std::vector<std::string> names = {"emission", "global_ambient"};
  for (std::size_t l = 0; l < frame.lights.size(); ++l)
    for (const char* term : {"ambient", "diffuse", "specular"})
      names.push_back(fmt::format("light{}_{}", l, term));
  if (has_texture(frame)) names.push_back("texture");
  return names;
}

void check_terms_output(const std::string& path, const std::string& scene_path) {
  namespace fs = std::filesystem;
  if (fs::path(path).extension() != ".exr")
    throw InputError(path, "--terms", "expected a .exr file name");
  check_output_path(path);
  (void)scene_path;                     // loaded already: every file it read is known
  check_not_an_input(path, "--terms");  // the scene, its meshes and textures
}

// lecture 10: --terms, one EXR layer per term of the lighting equation
void write_terms_exr(const Frame& frame, const HitBuffer& hits, const std::string& path) {
  const std::vector<std::string> layers = term_layer_names(frame);
  const bool texture = !layers.empty() && layers.back() == "texture";
  const int channels = 3 * int(layers.size());
  OIIO::ImageSpec spec(hits.width, hits.height, channels, OIIO::TypeDesc::FLOAT);
  spec.channelnames.clear();
  for (const std::string& layer : layers)
    for (const char* c : {"R", "G", "B"}) spec.channelnames.push_back(layer + "." + c);
  // Which light each layer belongs to, by name, for a reader's labels.
  std::string legend;
  for (const std::string& layer : layers) {
    std::string label = layer;
    if (layer.rfind("light", 0) == 0) {
      const std::size_t l = std::stoul(layer.substr(5));
      const std::string& name = frame.scene->lights[l].name;
      if (!name.empty()) label += " (" + name + ")";
    }
    legend += (legend.empty() ? "" : "; ") + label;
  }
  spec.attribute("rayster:terms", legend);
  spec.attribute("rayster:shading", std::string(to_string(frame.options.shading)));
  spec.attribute("compression", "zip");
  OIIO::ImageBuf image(spec);  // zero-initialized: the background is 0 in every term
  auto* px = static_cast<float*>(image.localpixels());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Hit hit = hits[i];
    if (hit.background()) continue;
    const std::vector<vec3> terms = compare::hit_terms(frame, hit, texture);
    float* p = px + std::size_t(channels) * i;
    for (std::size_t t = 0; t < terms.size(); ++t) {
      p[3 * t + 0] = terms[t].x;
      p[3 * t + 1] = terms[t].y;
      p[3 * t + 2] = terms[t].z;
    }
  }
  write_image(image, path);
}

}  // namespace rayster::app
