// rayster info [SCENE]: what was loaded: objects and triangle counts, lights with their
// frames, materials, and the camera with its matrices.
#include <fmt/core.h>

#include "app/commands.h"
#include "app/render_cli.h"
#include "common/camera.h"
#include "common/scene_loader.h"

namespace rayster::app {

void add_info_command(CLI::App& app) {
  struct Args {
    std::string scene_path;
    std::string size;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("info", "Print what a scene contains: objects, lights, materials, camera");
  cmd->add_option("scene", args->scene_path, "Scene file (JSON); default: the built-in scene");
  cmd->add_option("--size", args->size, "Image size WxH, overriding the scene's");
  cmd->callback([args] {
    Scene scene = args->scene_path.empty() ? default_scene() : load_scene(args->scene_path);
    if (!args->size.empty()) {
      const ivec2 size = parse_size(args->size, "--size");
      scene.image.width = size.x;
      scene.image.height = size.y;
    }
    fmt::print("{}", to_string(scene));
    fmt::print("{}", to_string(Camera(scene.camera, scene.image.width, scene.image.height)));
  });
}

}  // namespace rayster::app
