// scene.cpp: the scene's totals and its printer (`rayster info`; the camera matrices are
// printed beside it by to_string(Camera)).
#include "common/scene.h"

#include <fmt/core.h>

#include <sstream>
#include <string_view>

namespace rayster {

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const Object& object : objects) n += object.mesh.triangle_count();
  return n;
}

namespace {

// Every line of `block` with `prefix` in front; the first line also gets `title`.
std::string indent(const std::string& block, const std::string& prefix,
                   const std::string& title = "") {
  std::istringstream in(block);
  std::string s, line;
  for (bool first = true; std::getline(in, line); first = false)
    s += prefix + (first ? title : "") + line + "\n";
  return s;
}

std::string field(std::string_view name, const std::string& value) {
  return fmt::format("{:<13}{}\n", name, value);
}

std::string object_block(const Object& o, const std::vector<Material>& materials) {
  const std::string material =
      o.material >= 0 && std::size_t(o.material) < materials.size()
          ? fmt::format("\"{}\" ({})", materials[std::size_t(o.material)].name, o.material)
          : fmt::format("({}, out of range)", o.material);
  std::string s = fmt::format("\"{}\": {}\n", o.name, o.source);
  s += "  " + field("material", material);
  s += "  " + field("mesh", fmt::format("{} vertices, {} triangles", o.mesh.vertex_count(),
                                        o.mesh.triangle_count()));
  s += "  " + field("model", "object -> world (the transform list, left to right)");
  return s + to_string(o.model, "    ");
}

}  // namespace

std::string to_string(const Scene& scene) {
  const ImageSettings& im = scene.image;
  const CameraSettings& c = scene.camera;
  std::string s = field("scene", scene.path.empty() ? "(built-in default scene)" : scene.path);
  s += field("image",
             fmt::format("{} x {}, background {}", im.width, im.height, to_string(im.background)));
  s += field("camera", fmt::format("eye {}, center {}, up {}", to_string(c.eye),
                                   to_string(c.center), to_string(c.up)));
  s += field("", fmt::format("fovy {} degrees, aspect {:.6g}, near {}, far {}", c.fovy,
                             double(im.width) / im.height, c.near, c.far));
  s += to_string(scene.light_model);
  s += field("lights", std::to_string(scene.lights.size()));
  for (std::size_t i = 0; i < scene.lights.size(); ++i)
    s += indent(to_string(scene.lights[i]), "  ", fmt::format("light {} ", i));
  s += field("materials", std::to_string(scene.materials.size()));
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    s += indent(to_string(scene.materials[i]), "  ", fmt::format("material {} ", i));
  s += field("objects", std::to_string(scene.objects.size()));
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    s +=
        indent(object_block(scene.objects[i], scene.materials), "  ", fmt::format("object {} ", i));
    vertices += scene.objects[i].mesh.vertex_count();
  }
  s += field("totals", fmt::format("{} objects, {} vertices, {} triangles, {} lights, {} "
                                   "materials",
                                   scene.objects.size(), vertices, scene.triangle_count(),
                                   scene.lights.size(), scene.materials.size()));
  if (!scene.warnings.empty()) {
    s += field("warnings", std::to_string(scene.warnings.size()));
    for (const std::string& w : scene.warnings) s += "  " + w + "\n";
  }
  return s;
}

}  // namespace rayster
