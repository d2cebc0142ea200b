// cmd_raycast.cpp: `rayster raycast [SCENE] -o OUT.png [--aov OUT.exr] [--shading ...]
// [--size WxH] [--threads N] [--cull none|back] [--robust] [--explain X,Y [--json]]`.
//
// The shared work (options, scene, outputs) is app/render_cli.h's; this file only builds the
// Embree scene, renders or explains, and hands the framebuffer back.
#include <fmt/core.h>

#include <memory>

#include "app/commands.h"
#include "app/render_cli.h"
#include "common/frame.h"
#include "raycast/embree_scene.h"
#include "raycast/explain.h"
#include "raycast/raycaster.h"

namespace rayster::app {

namespace {

struct RaycastArgs {
  RenderArgs render;
  bool robust = false;
};

void run_raycast(RaycastArgs& args) {
  // Everything that can be wrong with the input is found here, before any work.
  const Scene scene = prepare(args.render);
  const Frame frame = make_frame(scene, args.render.options);
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, args.robust));

  if (args.render.explain_pixel) {
    const raycast::RayExplanation e = raycast::explain_pixel(embree, *args.render.explain_pixel);
    if (args.render.json) {
      fmt::print("{}\n", raycast::to_json(e, frame).dump(2));
    } else {
      fmt::print("{}", raycast::to_string(e, frame));
    }
  }
  if (!args.render.output.empty()) {
    raycast::RaycastOptions options;
    options.robust = args.robust;
    options.progress = !args.render.quiet && !args.render.json;
    const Framebuffer fb = raycast::render(embree, options);
    write_outputs(args.render, fb);
  }
}

}  // namespace

void add_raycast_command(CLI::App& app) {
  auto args = std::make_shared<RaycastArgs>();
  CLI::App* cmd = app.add_subcommand(
      "raycast",
      "Ray casting (seed: \"For each pixel center P_ij: send ray from eye through P_ij, "
      "intersect ray with each object, select nearest intersection\"), with Embree");
  add_render_options(*cmd, args->render);
  cmd->add_flag("--robust", args->robust,
                "Embree's robust mode (RTC_SCENE_FLAG_ROBUST): watertight (no ray slips through a "
                "shared edge), 10-20% slower");
  cmd->callback([args] { run_raycast(*args); });
}

}  // namespace rayster::app
