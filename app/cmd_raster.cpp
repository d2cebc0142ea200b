// cmd_raster.cpp: `rayster raster [SCENE] -o OUT.png [--aov OUT.exr] [--shading ...]
// [--interp perspective|affine] [--size WxH] [--threads N] [--cull none|back]
// [--no-depth-test] [--terms OUT.exr] [--path fast|reference] [--counters [--json]]
// [--explain X,Y [--json]] [--steps DIR [--every N]]
// [--order submission|reverse|shuffle[:SEED]] [--profile ROW]`.
//
// The shared work (options, scene, outputs) is app/render_cli.h's; this file adds the
// rasterizer's own options, renders, explains or writes the steps (raster/, docs/raster.md).
#include <fmt/core.h>

#include <charconv>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/input_file.h"
#include "common/memory_budget.h"
#include "raster/explain.h"
#include "raster/raster.h"
#include "raster/reference.h"
#include "raster/steps.h"

namespace rayster::app {

namespace {

struct RasterArgs {
  RenderArgs render;
  std::string interp = "perspective";
  bool no_depth_test = false;
  std::string steps;  // --steps DIR ("" = none)
  int every = 1;
  bool every_given = false;
  std::string order = "submission";
};

// "submission", "reverse", "shuffle" or "shuffle:SEED" (a whole number).
raster::Order parse_order(const std::string& text) {
  using raster::DrawOrder;
  if (text == "submission") return {DrawOrder::Submission, 0};
  if (text == "reverse") return {DrawOrder::Reverse, 0};
  if (text == "shuffle") return {DrawOrder::Shuffle, 1};
  if (text.starts_with("shuffle:")) {
    const std::string seed = text.substr(8);
    std::uint64_t value = 0;
    const char* end = seed.data() + seed.size();
    auto [ptr, ec] = std::from_chars(seed.data(), end, value);
    if (!seed.empty() && ec == std::errc() && ptr == end) return {DrawOrder::Shuffle, value};
  }
  throw InputError("", "--order",
                   fmt::format("expected submission, reverse, shuffle or shuffle:SEED (SEED a "
                               "whole number), got \"{}\"",
                               text));
}

void run_raster(RasterArgs& args) {
  // Everything that can be wrong with the input is found here, before any work or output.
  const Interpolation interp = parse_interp(args.interp);
  Scene scene = prepare(args.render);
  args.render.options.interp = interp;
  raster::RasterOptions options;
  options.depth_test = !args.no_depth_test;
  options.order = parse_order(args.order);
  raster::StepsOptions steps{args.steps, args.every};
  if (args.every_given && args.steps.empty())
    throw InputError("", "--every", "goes with --steps DIR");
  if (!args.steps.empty()) raster::check_steps(steps, scene.triangle_count());
  if (!args.steps.empty()) {
    // What --steps holds on top of the render: per pixel the step's colour frame, its mask
    // and depth images (8-bit RGB each), the depth and coverage kept from the last step, and
    // the animation's frames (two images side by side, 8-bit RGB, and the GIF writer's copy
    // of them), up to raster::kMaxAnimationFrames of them.
    const std::uint64_t pixels =
        std::uint64_t(scene.image.width) * std::uint64_t(scene.image.height);
    const std::uint64_t frames = std::min<std::uint64_t>(
        raster::kMaxAnimationFrames, (scene.triangle_count() + std::size_t(args.every) - 1) /
                                             std::size_t(std::max(1, args.every)) +
                                         1);
    check_memory_budget(
        pixels * (render_bytes_per_pixel(false) + 3 * 3 + 4 + 1 + 4) + frames * pixels * 12,
        memory_budget(),  // --memory-budget's, set as it was parsed (app/options.h)
        fmt::format("--steps at {}x{} ({} animation frames)", scene.image.width, scene.image.height,
                    frames),
        "--steps");
  }
  if (!args.steps.empty())  // raster/steps.h lists what --steps writes
    check_folder_not_inputs(
        args.steps, {"color_*.png", "mask_*.png", "depth_*.png", "contact_sheet.png", "steps.gif"},
        "--steps");

  // --threads N: every parallel loop of the frame (the shared vertex stage included) runs
  // with at most N workers (the limit is applied by the option itself, app/options.h).
  const Frame frame = make_frame(scene, args.render.options);
  const bool quiet = args.render.quiet || args.render.json;
  if (args.render.explain_pixel) {
    const raster::RasterExplanation e =
        raster::explain_pixel(frame, options, *args.render.explain_pixel);
    if (args.render.json)
      fmt::print("{}\n", raster::to_json(e, frame).dump(2));
    else
      fmt::print("{}", raster::to_string(e, frame));
  }
  const bool reference = args.render.options.path == RenderPath::Reference;
  if (args.render.renders()) {
    raster::RasterOptions render_options = options;
    // The visibility buffer for --terms only, the colour only for a PNG.
    static_cast<OutputOptions&>(render_options) = args.render.outputs();
    raster::Rasterizer rasterizer(render_options);
    Framebuffer reference_fb;
    HitBuffer reference_hits;
    RenderCounters counters;
    if (reference)
      reference_fb = raster::render_reference(frame, render_options, &reference_hits,
                                              args.render.counters ? &counters : nullptr);
    const Framebuffer& fb = reference ? reference_fb : rasterizer.render(frame);
    const HitBuffer& hits = reference ? reference_hits : rasterizer.hits();
    RenderArgs out = args.render;
    out.quiet = quiet;
    write_outputs(out, fb);
    write_terms(out, frame, hits);
    if (args.render.counters) {
      if (args.render.json)
        fmt::print("{}\n", to_json(counters, "raster").dump(2));
      else
        fmt::print("{}", to_string(counters, "raster"));
    }
  }
  if (!args.steps.empty()) {
    const raster::StepsResult r = raster::write_steps(frame, options, steps);
    if (!quiet) {
      fmt::print(
          "wrote {} step(s) to {}/ (color_NNNN.png, mask_NNNN.png, depth_NNNN.png, "
          "contact_sheet.png, steps.gif)\n",
          r.frames, args.steps);
      if (!r.labels) fmt::print("note: no font found, the depth scale has no labels\n");
    }
  }
}

}  // namespace

void add_raster_command(CLI::App& app) {
  auto args = std::make_shared<RasterArgs>();
  CLI::App* cmd = app.add_subcommand(
      "raster",
      "Z-buffer rasterization (seed: \"warp all of space so that all the rays are parallel, then "
      "drop z and draw\", keeping z for visibility): clip, divide, viewport, edge functions, "
      "z-buffer");
  add_render_options(*cmd, args->render);
  add_path_options(*cmd, args->render);
  cmd->add_option("--interp", args->interp,
                  "How varyings are blended across a triangle: perspective (correct) or affine "
                  "(linear in screen space, the artifact the seed warns about)")
      ->capture_default_str();  // checked by parse_interp: one message, exit 2
  cmd->add_flag("--no-depth-test", args->no_depth_test,
                "Draw without the z-buffer: triangles in submission order, the last one wins");
  no_empty_path(cmd->add_option(
      "--steps", args->steps,
      "Write the colour and depth buffers after every triangle (or every N) to this "
      "folder, plus a contact sheet"));
  cmd->add_option("--every", args->every,
                  fmt::format("With --steps: triangles per frame (at most {} frames)",
                              raster::kMaxStepFrames))
      ->each([args](const std::string&) { args->every_given = true; })
      ->capture_default_str();
  cmd->add_option("--order", args->order,
                  "The order the triangles are drawn in: submission (object by object, primID "
                  "by primID), reverse, or shuffle[:SEED]; the final image is the same in every "
                  "order (with --steps the frames are not)")
      ->capture_default_str();
  add_terms_option(*cmd, args->render);
  cmd->callback([args] { run_raster(*args); });
}

}  // namespace rayster::app
