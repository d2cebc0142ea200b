// cmd_raycast.cpp: `rayster raycast [SCENE] -o OUT.png [--aov OUT.exr] [--shading ...]
// [--size WxH] [--threads N] [--cull none|back] [--robust] [--terms OUT.exr]
// [--path fast|reference] [--counters [--json]] [--warped] [--explain X,Y [--json]]
// [--steps DIR [--every N]]`.
//
// The shared work (options, scene, outputs) is app/render_cli.h's; this file only builds the
// Embree scene, renders or explains, and hands the framebuffer back.
#include <fmt/core.h>

#include <memory>

#include "app/commands.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/input_file.h"
#include "common/steps_io.h"
#include "raycast/embree_scene.h"
#include "raycast/explain.h"
#include "raycast/raycaster.h"
#include "raycast/reference.h"
#include "raycast/steps.h"
#include "raycast/warped.h"

namespace rayster::app {

namespace {

struct RaycastArgs {
  RenderArgs render;
  bool robust = false;
  bool warped = false;  // --warped: parallel rays in NDC (raycast/warped.h)
  std::string steps;    // --steps DIR ("" = none)
  int every = 1;
  bool every_given = false;
};

// --warped: the scene warped into NDC and cast with parallel rays (raycast/warped.h).
void run_warped(RaycastArgs& args) {
  if (args.render.path != "fast" || args.render.counters)
    throw InputError("", args.render.counters ? "--counters" : "--path",
                     "cannot be combined with --warped (the warped caster has one path)");
  if (!args.steps.empty())
    throw InputError("", "--steps",
                     "cannot be combined with --warped (the steps follow the perspective caster's "
                     "tiles)");
  const Scene scene = prepare(args.render);
  const Frame frame = make_frame(scene, args.render.options);
  const raycast::WarpedScene warped(frame, raycast::render_scene_options(frame, args.robust));
  if (!args.render.quiet && !args.render.json)
    fmt::print(
        "warped into NDC: {} triangles whole, {} clipped at the near plane, {} dropped "
        "(nearer than near), {} culled; {} pieces cast with parallel rays\n",
        warped.triangles_kept(), warped.triangles_clipped(), warped.triangles_dropped(),
        warped.triangles_culled(), warped.piece_count());
  if (args.render.explain_pixel) {
    const raycast::RayExplanation e =
        raycast::explain_pixel(warped, *args.render.explain_pixel, args.robust);
    if (args.render.json)
      fmt::print("{}\n", raycast::to_json(e, frame).dump(2));
    else
      fmt::print("{}", raycast::to_string(e, frame));
    if (args.render.output.empty() && args.render.terms.empty()) return;
  }
  raycast::RaycastOptions options;
  static_cast<OutputOptions&>(options) = args.render.outputs();  // the PNG: the colour only
  options.robust = args.robust;
  options.progress = !args.render.quiet;
  HitBuffer hits;  // the visibility buffer, kept only for --terms
  const Framebuffer fb =
      raycast::render_warped(warped, options, args.render.needs_hits() ? &hits : nullptr);
  write_outputs(args.render, fb);
  write_terms(args.render, frame, hits);
}

void run_raycast(RaycastArgs& args) {
  if (args.warped) return run_warped(args);
  // Everything that can be wrong with the input is found here, before any work.
  const Scene scene = prepare(args.render);
  const Frame frame = make_frame(scene, args.render.options);
  const raycast::StepsOptions steps{args.steps, args.every};
  if (args.every_given && args.steps.empty())
    throw InputError("", "--every", "goes with --steps DIR");
  if (!args.steps.empty()) {
    raycast::check_steps(steps, raycast::step_tiles(frame).size());
    // raycast/steps.h lists what --steps writes
    check_folder_not_inputs(args.steps, {"color_*.png", "steps.gif"}, "--steps");
  }
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, args.robust));

  if (args.render.explain_pixel) {
    const raycast::RayExplanation e = raycast::explain_pixel(embree, *args.render.explain_pixel);
    if (args.render.json) {
      fmt::print("{}\n", raycast::to_json(e, frame).dump(2));
    } else {
      fmt::print("{}", raycast::to_string(e, frame));
    }
  }
  const bool reference = args.render.options.path == RenderPath::Reference;
  if (args.render.renders()) {
    raycast::RaycastOptions options;
    static_cast<OutputOptions&>(options) = args.render.outputs();  // the PNG: the colour only
    options.robust = args.robust;
    options.progress = !args.render.quiet && !args.render.json;
    HitBuffer hits;  // the visibility buffer, kept only for --terms
    HitBuffer* keep = options.keep_hits ? &hits : nullptr;
    RenderCounters counters;
    const Framebuffer fb =
        reference ? raycast::render_reference(embree, options.aovs, keep,
                                              args.render.counters ? &counters : nullptr)
                  : raycast::render(embree, options, keep);
    RenderArgs out = args.render;
    out.quiet = args.render.quiet || args.render.json;
    write_outputs(out, fb);
    write_terms(out, frame, hits);
    if (args.render.counters) {
      if (args.render.json)
        fmt::print("{}\n", to_json(counters, "raycast").dump(2));
      else
        fmt::print("{}", to_string(counters, "raycast"));
    }
  }
  if (!args.steps.empty()) {
    const std::size_t frames = raycast::write_steps(embree, steps);
    if (!args.render.quiet && !args.render.json)
      fmt::print("wrote {} step(s) to {}/ (color_NNNN.png, steps.gif)\n", frames, args.steps);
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
  add_path_options(*cmd, args->render);
  cmd->add_flag("--robust", args->robust,
                "Embree's robust mode (RTC_SCENE_FLAG_ROBUST): watertight (no ray slips through a "
                "shared edge), 10-20% slower");
  add_terms_option(*cmd, args->render);
  cmd->add_flag(
      "--warped", args->warped,
      "Warp the scene into NDC (the projective transform, near-clipped before the "
      "divide) and cast parallel rays there, one per pixel centre (seed: \"warp all of "
      "space so that all the rays are parallel\"); with --explain, the parallel ray explained");
  no_empty_path(cmd->add_option(
      "--steps", args->steps,
      "Write the image after every tile (or every N) to this folder, in the order the "
      "render hands its tiles out, plus steps.gif"));
  cmd->add_option("--every", args->every,
                  fmt::format("With --steps: tiles ({0}x{0} pixels) per frame (at most {1} frames)",
                              raycast::kRaycastTileSize, kMaxStepFrames))
      ->each([args](const std::string&) { args->every_given = true; })
      ->capture_default_str();
  cmd->callback([args] { run_raycast(*args); });
}

}  // namespace rayster::app
