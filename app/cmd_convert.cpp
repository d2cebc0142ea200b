// cmd_convert.cpp: `rayster convert SCENE.ray -o SCENE.json`: a Trace-project scene written as
// Rayster's own JSON scene (docs/ray-format.md, "Converting"), so a class can go on editing it
// in Rayster's format. Built-in shapes stay shapes (with their turn into Trace's frame in the
// transform); meshes (trimesh, polymesh, cone frustums) go to OBJ files in a folder beside the
// JSON. The converted scene gives the same hits as the .ray file (tests/test_ray_convert.cpp).
//
// Also here: --ray-dialect, which every command that reads a scene takes.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/options.h"
#include "common/error.h"
#include "common/image_io.h"
#include "common/input_file.h"
#include "common/ray_loader.h"
#include "common/scene_loader.h"

namespace rayster::app {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json array(vec3 v) {
  return {v.x, v.y, v.z};
}
json array(vec4 v) {
  return {v.x, v.y, v.z, v.w};
}

// An OBJ file with one v, vt and vn per mesh vertex, faces in primID order; the shortest text
// that reads back as the same float.
void write_obj(const Mesh& mesh, const std::string& path, const std::string& title) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << "# " << title << "\n";
    for (const vec3& p : mesh.positions) out << fmt::format("v {} {} {}\n", p.x, p.y, p.z);
    for (const vec2& t : mesh.texcoords) out << fmt::format("vt {} {}\n", t.x, t.y);
    for (const vec3& n : mesh.normals) out << fmt::format("vn {} {} {}\n", n.x, n.y, n.z);
    for (const uvec3& t : mesh.triangles)
      out << fmt::format("f {0}/{0}/{0} {1}/{1}/{1} {2}/{2}/{2}\n", t.x + 1, t.y + 1, t.z + 1);
    if (!out) throw std::runtime_error("write failed");
  });
}

json material_json(const Material& m, const fs::path& folder) {
  json j = {{"emission", array(m.emission)},
            {"ambient", array(m.ambient)},
            {"diffuse", array(m.diffuse)},
            {"specular", array(m.specular)},
            {"shininess", m.shininess}};
  if (m.texture) {
    j["texture"] = fs::relative(fs::absolute(m.texture->name()), fs::absolute(folder)).string();
    j["texture_filter"] = m.texture_filter == TextureFilter::Nearest ? "nearest" : "bilinear";
  }
  return j;
}

json light_json(const Light& l) {
  return {{"name", l.name},
          {"position", array(l.position)},
          {"ambient", array(l.ambient)},
          {"diffuse", array(l.diffuse)},
          {"specular", array(l.specular)},
          {"constant_attenuation", l.constant_attenuation},
          {"linear_attenuation", l.linear_attenuation},
          {"quadratic_attenuation", l.quadratic_attenuation}};
}

void convert(const std::string& input, const std::string& output) {
  check_output_path(output);
  const Scene scene = load_scene(input);
  if (!scene.ray_import)
    throw InputError(input, "", "not a .ray scene (its first word is not SBT-raytracer)");
  const RayImport& ray = *scene.ray_import;
  const fs::path out(output);
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  const std::string mesh_folder = out.stem().string() + "_meshes";
  // Neither the JSON nor a mesh may replace the .ray file or a texture it reads.
  check_not_an_input(output, "-o");
  check_folder_not_inputs((folder / mesh_folder).string(), {"*.obj"}, "-o");

  json materials = json::object();
  for (const Material& m : scene.materials) materials[m.name] = material_json(m, folder);
  json lights = json::array();
  for (const Light& l : scene.lights) lights.push_back(light_json(l));
  json objects = json::array();
  std::size_t meshes = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    json j = {{"name", o.name}, {"material", scene.materials.at(std::size_t(o.material)).name}};
    if (i < ray.shape_json.size() && !ray.shape_json[i].empty()) {
      j["shape"] = json::parse(ray.shape_json[i]);
    } else {
      fs::create_directories(folder / mesh_folder);
      const std::string name = fmt::format("{}/{}.obj", mesh_folder, i);
      write_obj(o.mesh, (folder / name).string(),
                fmt::format("{} from {} ({})", o.name, input, o.source));
      j["mesh"] = name;
      ++meshes;
    }
    const float* m = glm::value_ptr(o.model);
    j["transform"] = json::array({{{"matrix", std::vector<float>(m, m + 16)}}});
    objects.push_back(j);
  }
  const CameraSettings& c = scene.camera;
  const json document = {{"image",
                          {{"width", scene.image.width},
                           {"height", scene.image.height},
                           {"background", array(scene.image.background)}}},
                         {"camera",
                          {{"eye", array(c.eye)},
                           {"center", array(c.center)},
                           {"up", array(c.up)},
                           {"fovy", c.fovy},
                           {"near", c.near},
                           {"far", c.far}}},
                         {"light_model",
                          {{"ambient", array(scene.light_model.ambient)},
                           {"local_viewer", scene.light_model.local_viewer},
                           {"two_side", scene.light_model.two_side}}},
                         {"lights", lights},
                         {"materials", materials},
                         {"objects", objects}};

  std::string header = fmt::format("// Converted by `rayster convert` from {} (dialect {}).\n",
                                   fs::path(input).filename().string(), to_string(ray.dialect));
  for (const RayImport::Note& n : ray.approximations)
    header += fmt::format("// approximated: {}\n", n.what);
  const std::string text = header + document.dump(2) + "\n";
  write_atomically(output, [&](const std::string& tmp) {
    std::ofstream file(tmp, std::ios::binary);
    file << text;
    if (!file) throw std::runtime_error("write failed");
  });
  fmt::print(
      "wrote {} ({} objects{})\n", output, scene.objects.size(),
      meshes ? fmt::format(", {} meshes in {}/", meshes, (folder / mesh_folder).string()) : "");
}

}  // namespace

void add_convert_command(CLI::App& app) {
  struct Args {
    std::string scene, output;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Write a Trace-project .ray scene as a Rayster JSON scene (docs/ray-format.md)");
  no_empty_path(cmd->add_option("scene", args->scene, "The .ray file"))->required();
  no_empty_path(cmd->add_option("-o,--output", args->output,
                                "The JSON scene to write (OBJ meshes beside it)"))
      ->required();
  cmd->callback([args] { convert(args->scene, args->output); });
}

void add_ray_dialect_option(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({})) {
    if (!sub->get_subcommands({}).empty()) {
      add_ray_dialect_option(*sub);
      continue;
    }
    sub->add_option_function<std::string>(
        "--ray-dialect",
        [](const std::string& text) {
          ray_import_defaults().dialect = parse_ray_dialect(text, "--ray-dialect");
        },
        "How a .ray scene is read: auto (default: from its syntax), g1, g2-uw or g2-ut "
        "(docs/ray-format.md)");
  }
}

}  // namespace rayster::app
