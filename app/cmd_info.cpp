// rayster info [SCENE]: what was loaded: objects and triangle counts, lights with their
// frames, materials, and the camera with its matrices.
//
//   --vertex OBJECT:INDEX   one vertex followed through every space of the 3D geometry
//                           pipeline (seed: "3D Geometry Pipeline"), as a table (--json: one
//                           JSON document). OBJECT is the object's name or objectID, INDEX the
//                           vertex's index in the object's mesh.
//   --geometry FILE.json    every object's triangles and vertices in every space, for plots
//                           (lectures/figures/fig_02_*.py draws the warp from it).
//
// The numbers are the renderers' own: the vertex stage of the shared Frame (object -> world ->
// eye -> clip) and the rasterizer's perspective divide and viewport (raster/viewport.h).
#include <fmt/core.h>

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "common/camera.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/input_file.h"
#include "common/ray_loader.h"
#include "common/scene_loader.h"
#include "common/scene_overrides.h"
#include "raster/viewport.h"

namespace rayster::app {
namespace {

// One vertex in every space. NDC and window exist only in front of the eye (w > 0).
struct VertexSpaces {
  vec3 p_object, p_world, p_eye;
  vec4 p_clip;
  bool in_front = false;  // w_clip > 0: the divide is defined
  glm::dvec3 p_ndc{0.0};
  vec3 p_window{0.0f};
  float inv_w = 0.0f;
};

// lecture 03: one vertex through every space
VertexSpaces follow_vertex(const Frame& frame, std::size_t object, std::size_t index) {
  const ShadedObject& so = frame.objects[object];
  VertexSpaces v;
  v.p_object = so.object->mesh.positions[index];
  v.p_world = so.p_world[index];       // model matrix (vertex stage)
  v.p_eye = so.varyings[index].p_eye;  // model-view matrix (vertex shader's v_e)
  v.p_clip = so.p_clip[index];         // projection (gl_Position)
  v.in_front = v.p_clip.w > 0.0f;
  if (v.in_front) {
    const raster::NdcVertex ndc =
        raster::perspective_divide({glm::dvec4(v.p_clip), glm::dvec3(0.0)});
    const raster::WindowVertex win = raster::viewport(frame.camera, ndc);
    v.p_ndc = ndc.p_ndc;
    v.p_window = win.p_window;
    v.inv_w = win.inv_w;
  }
  return v;
}

// "OBJECT:INDEX" -> (objectID, vertex index); throws InputError naming --vertex.
std::pair<std::size_t, std::size_t> parse_vertex(const Scene& scene, const std::string& text) {
  const auto bad = [&](const std::string& problem) {
    return InputError("", "--vertex " + text, problem);
  };
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw bad("expected OBJECT:INDEX (an object's name or objectID, a vertex index), e.g. box:0");
  const std::string name = text.substr(0, colon), number = text.substr(colon + 1);
  std::optional<std::size_t> object;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name) object = i;
  if (!object) {
    std::size_t id = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), id);
    if (ec == std::errc() && end == name.data() + name.size() && id < scene.objects.size())
      object = id;
  }
  if (!object) {
    std::string names;
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      names += fmt::format("{}{} \"{}\"", i ? ", " : "", i, scene.objects[i].name);
    throw bad("no object named or numbered \"" + name + "\"; the scene has " + names);
  }
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), index);
  const std::size_t count = scene.objects[*object].mesh.positions.size();
  if (ec != std::errc() || end != number.data() + number.size() || index >= count)
    throw bad(fmt::format(
        "vertex index must be a whole number from 0 to {} (object \"{}\" has {} vertices)",
        count - 1, scene.objects[*object].name, count));
  return {*object, index};
}

nlohmann::json json_vec(vec3 v) {
  return {v.x, v.y, v.z};
}
nlohmann::json json_vec(vec4 v) {
  return {v.x, v.y, v.z, v.w};
}
nlohmann::json json_vec(glm::dvec3 v) {
  return {v.x, v.y, v.z};
}

nlohmann::json to_json(const VertexSpaces& v) {
  nlohmann::json j = {{"object", json_vec(v.p_object)}, {"world", json_vec(v.p_world)},
                      {"eye", json_vec(v.p_eye)},       {"eye_depth", -v.p_eye.z},
                      {"clip", json_vec(v.p_clip)},     {"in_front", v.in_front}};
  j["ndc"] = v.in_front ? json_vec(v.p_ndc) : nlohmann::json(nullptr);
  j["window"] = v.in_front ? json_vec(v.p_window) : nlohmann::json(nullptr);
  return j;
}

void print_vertex_table(const Frame& frame, std::size_t object, std::size_t index,
                        const VertexSpaces& v) {
  const Camera& cam = frame.camera;
  const CameraSettings& c = cam.settings();
  fmt::print("Vertex {} of object {} \"{}\" through the 3D geometry pipeline (image {}x{})\n\n",
             index, object, frame.objects[object].object->name, cam.width(), cam.height());
  const auto row = [](const char* space, const std::string& value, const std::string& how) {
    fmt::print("  {:<7} {:<48} {}\n", space, value, how);
  };
  row("space", "coordinates", "how the vertex got there");
  row("object", to_string(v.p_object), "the mesh, as loaded");
  row("world", to_string(v.p_world), "model matrix (the object's transform list)");
  row("eye", to_string(v.p_eye), "view matrix: lookAt(eye, center, up)");
  row("clip", to_string(v.p_clip),
      fmt::format("projection: perspective({}, {}/{}, {}, {})", c.fovy, cam.width(), cam.height(),
                  c.near, c.far));
  if (!v.in_front) {
    row("NDC", "(none: clip w <= 0, behind the eye)", "divide by w: undefined here");
    row("window", "(none)", "");
    fmt::print("\n  eye depth d = -z_eye = {}; clip w = {}\n", -v.p_eye.z, v.p_clip.w);
    fmt::print(
        "  The vertex is behind the eye: the rasterizer clips its triangles at the near plane\n"
        "  in clip space, before the divide (raster/clip.h).\n");
    return;
  }
  row("NDC", to_string(vec3(v.p_ndc)), "divide by w: the warp (view volume -> [-1, 1]^3)");
  row("window", to_string(v.p_window), "viewport: pixels (y down), depth in [0, 1]");
  fmt::print("\n  eye depth d = -z_eye = {} = clip w\n", -v.p_eye.z);
  fmt::print("  1/w = {} (kept for perspective-correct interpolation)\n", v.inv_w);
  const bool inside =
      std::abs(v.p_ndc.x) <= 1.0 && std::abs(v.p_ndc.y) <= 1.0 && std::abs(v.p_ndc.z) <= 1.0;
  if (inside)
    fmt::print("  It lands in pixel ({}, {}), inside the view volume.\n", int(v.p_window.x),
               int(v.p_window.y));
  else
    fmt::print(
        "  It lies outside the view volume (NDC outside [-1, 1]): clipping and the image bounds\n"
        "  deal with it.\n");
}

// Every object's triangles and every vertex in every space, one JSON document.
// lecture 02: every vertex in every space
nlohmann::json geometry_json(const Frame& frame) {
  const Camera& cam = frame.camera;
  const CameraSettings& c = cam.settings();
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t o = 0; o < frame.objects.size(); ++o) {
    const ShadedObject& so = frame.objects[o];
    nlohmann::json spaces = {
        {"object", nlohmann::json::array()}, {"world", nlohmann::json::array()},
        {"eye", nlohmann::json::array()},    {"clip", nlohmann::json::array()},
        {"ndc", nlohmann::json::array()},    {"window", nlohmann::json::array()}};
    for (std::size_t i = 0; i < so.vertex_count(); ++i) {
      const nlohmann::json v = to_json(follow_vertex(frame, o, i));
      for (const char* s : {"object", "world", "eye", "clip", "ndc", "window"})
        spaces[s].push_back(v[s]);
    }
    nlohmann::json triangles = nlohmann::json::array();
    for (const uvec3& t : so.object->mesh.triangles) triangles.push_back({t.x, t.y, t.z});
    objects.push_back({{"name", so.object->name},
                       {"objectID", o},
                       {"triangles", triangles},
                       {"vertices", spaces}});
  }
  return {{"image", {{"width", cam.width()}, {"height", cam.height()}}},
          {"camera",
           {{"eye", json_vec(c.eye)},
            {"center", json_vec(c.center)},
            {"up", json_vec(c.up)},
            {"fovy", c.fovy},
            {"near", c.near},
            {"far", c.far}}},
          {"objects", objects}};
}

}  // namespace

void add_info_command(CLI::App& app) {
  struct Args {
    std::string scene_path;
    std::string size;
    std::string vertex;
    bool json = false;
    std::string geometry;
    std::vector<std::string> set;
    std::string memory_budget;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("info", "Print what a scene contains: objects, lights, materials, camera");
  no_empty_path(cmd->add_option("scene", args->scene_path,
                                "Scene file (JSON or .ray); default: the built-in scene"));
  cmd->add_option("--size", args->size, "Image size WxH, overriding the scene's");
  cmd->add_option("--vertex", args->vertex,
                  "OBJECT:INDEX: follow one vertex (object name or objectID, mesh vertex index) "
                  "through object, world, eye, clip, NDC and window space");
  cmd->add_flag("--json", args->json, "With --vertex: print one JSON document");
  no_empty_path(
      cmd->add_option("--geometry", args->geometry,
                      "FILE.json: write every object's triangles and vertices in every space"));
  add_set_option(*cmd, args->set);
  add_memory_budget_option(*cmd, args->memory_budget);
  cmd->callback([args] {
    if (args->json && args->vertex.empty()) throw InputError("", "--json", "--json needs --vertex");
    Scene scene = load_scene_with_overrides(args->scene_path, parse_overrides(args->set));
    if (!args->size.empty()) {
      const ivec2 size = parse_size(args->size, "--size");
      scene.image.width = size.x;
      scene.image.height = size.y;
    }
    std::optional<std::pair<std::size_t, std::size_t>> vertex;
    if (!args->vertex.empty()) vertex = parse_vertex(scene, args->vertex);
    if (!args->geometry.empty()) check_output_path(args->geometry);
    if (!args->geometry.empty()) check_not_an_input(args->geometry, "--geometry");

    if (!vertex && args->geometry.empty()) {
      fmt::print("{}", to_string(scene));
      fmt::print("{}", to_string(Camera(scene.camera, scene.image.width, scene.image.height)));
      if (scene.ray_import) fmt::print("{}", scene.ray_import->to_string());  // a .ray scene
      return;
    }
    const Frame frame = make_frame(scene, RenderOptions{});
    if (vertex) {
      const VertexSpaces v = follow_vertex(frame, vertex->first, vertex->second);
      if (args->json) {
        nlohmann::json j = to_json(v);
        j["objectID"] = vertex->first;
        j["object_name"] = frame.objects[vertex->first].object->name;
        j["vertex"] = vertex->second;
        fmt::print("{}\n", j.dump(2));
      } else {
        print_vertex_table(frame, vertex->first, vertex->second, v);
      }
    }
    if (!args->geometry.empty()) {
      const std::string text = geometry_json(frame).dump();
      write_atomically(args->geometry, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text << '\n';
        if (!out) throw std::runtime_error("write failed");
      });
      if (!vertex) fmt::print("wrote {} ({} objects)\n", args->geometry, frame.objects.size());
    }
  });
}

}  // namespace rayster::app
