// cmd_compare.cpp: `rayster compare`, the proof that the two renderers agree (compare/README.md,
// docs/compare.md):
//
//   rayster compare [SCENE] --out DIR [--shading flat|gouraud|phong] [--interp ...]
//                   [--size WxH] [--cull none|back] [--mutate NAME]
//       scene mode: renders SCENE (default: the built-in scene; with --mutate, the scene of
//       that mutation's catalogue entry) with both renderers in this process, then compares;
//       the per-term maps need the hits it keeps.
//   rayster compare A.exr B.exr --out DIR [--scene SCENE] [--shading ...]
//       file mode: compares two AOV files made earlier (by either renderer, or anything that
//       writes DESIGN.md's channels); --scene lets the tie classes be checked against the
//       scene's triangles (without it they follow the image-based rules).
//   rayster compare --list-mutations
//
// Exit code 0 when the renders agree within compare/tolerances.h, 1 when they do not, 2 for
// bad input (nothing is rendered or written then).
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "compare/compare.h"
#include "compare/mutations.h"
#include "compare/render_both.h"
#include "compare/report.h"

namespace rayster::app {

namespace {

namespace fs = std::filesystem;

struct CompareArgs {
  std::vector<std::string> inputs;  // [SCENE] or A.exr B.exr
  std::string out;
  std::string scene;  // --scene (file mode)
  std::string shading;
  std::string interp = "perspective";
  std::string size;
  std::string cull = "none";
  std::string mutate;
  int threads = 0;
  float color_scale = 0.0f;
  bool list_mutations = false;
  bool quiet = false;
};

bool is_exr(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".exr";
}

// A word a shell reads back unchanged.
std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_./-=,:+@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The output folder: created if missing, refused if it is a file or cannot be written.
void prepare_output_folder(const std::string& dir) {
  if (dir.empty()) throw InputError("", "--out", "an output folder is required (--out DIR)");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, "--out", "is a file, not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "--out", fmt::format("cannot create the folder: {}", ec.message()));
  check_output_path((fs::path(dir) / "report.json").string());
}

// "rayster raycast SCENE --shading phong --size 320x240" (before " --explain X,Y").
std::string render_command(const char* renderer, const std::string& scene_path,
                           const std::string& shading, int w, int h, const std::string& extra) {
  std::string cmd = fmt::format("rayster {}", renderer);
  if (!scene_path.empty()) cmd += " " + shell_quote(scene_path);
  if (!shading.empty()) cmd += " --shading " + shading;
  cmd += fmt::format(" --size {}x{}", w, h);
  return cmd + extra;
}

[[noreturn]] void exit_disagree() {
  // main() maps exceptions to exit codes 1 (internal error) and 2 (bad input) only; a
  // disagreement is neither, so leave with its own code once everything is written.
  std::fflush(stdout);
  std::fflush(stderr);
  std::exit(compare::kExitDisagree);
}

void finish(const CompareArgs& args, const compare::CompareInput& in) {
  const compare::CompareResult r = compare::run_compare(in);
  const std::string report = compare::write_report(in, r, args.out);
  if (!args.quiet) fmt::print("{}", compare::summary_text(in, r, report));
  if (!r.agree) exit_disagree();
}

void run_scene_mode(const CompareArgs& args) {
  if (!args.scene.empty())
    throw InputError("", "--scene", "is for file mode (A.exr B.exr); in scene mode give the scene as the argument");
  RenderOptions base;
  base.shading = parse_shading(args.shading.empty() ? "phong" : args.shading);
  base.interp = parse_interp(args.interp);
  base.cull = parse_cull(args.cull);
  base.threads = args.threads;
  const compare::Mutation* mutation = args.mutate.empty() ? nullptr : &compare::find_mutation(args.mutate);
  std::optional<ivec2> size;
  if (!args.size.empty()) size = parse_size(args.size, "--size");
  if (args.out.empty()) throw InputError("", "--out", "an output folder is required (--out DIR)");

  // Everything that can be wrong with the input is found before anything is written.
  // Without a SCENE a mutation runs on the scene that demonstrates it (its catalogue entry).
  std::string scene_path = args.inputs.empty() ? "" : args.inputs[0];
  if (scene_path.empty() && mutation && !mutation->scene.empty()) {
    scene_path = (fs::path(RAYSTER_SOURCE_DIR) / mutation->scene).string();
    std::error_code ec;
    if (!fs::exists(scene_path, ec))
      throw InputError(scene_path, "--mutate",
                       fmt::format("the scene of mutation {} is not here; give a SCENE", mutation->name));
  }
  Scene scene = scene_path.empty() ? default_scene() : load_scene(scene_path);
  if (size) {
    scene.image.width = size->x;
    scene.image.height = size->y;
  }
  prepare_output_folder(args.out);
  const compare::MutatedOptions options = compare::apply(mutation, base, raster::RasterOptions{});
  const compare::RenderedPair pair = compare::render_both(scene, options);
  write_exr(pair.raycast, (fs::path(args.out) / "raycast.exr").string());
  write_exr(pair.raster, (fs::path(args.out) / "raster.exr").string());

  const int w = scene.image.width, h = scene.image.height;
  const std::string shading = to_string(base.shading);
  const std::string cull = base.cull == CullMode::Back ? " --cull back" : "";
  std::string raster_extra = cull;
  if (options.raster.interp == Interpolation::Affine) raster_extra += " --interp affine";
  if (!options.raster_only.depth_test) raster_extra += " --no-depth-test";

  compare::CompareInput in;
  in.mode = "scene";
  in.scene = scene_path.empty() ? "(built-in default scene)" : scene_path;
  in.shading = shading;
  in.interp = to_string(options.raster.interp);
  in.mutation = mutation;
  in.color_scale = args.color_scale;
  in.threads = args.threads;
  const std::string raycast_extra = cull + " --robust";  // as render_both runs it
  in.a = {"ray caster", render_command("raycast", scene_path, shading, w, h, raycast_extra), &pair.raycast,
          pair.raycast_frame.get(), &pair.raycast_hits,
          render_command("raycast", scene_path, shading, w, h, raycast_extra)};
  in.b = {"rasterizer", render_command("raster", scene_path, shading, w, h, raster_extra), &pair.raster,
          pair.raster_frame.get(), &pair.raster_hits,
          render_command("raster", scene_path, shading, w, h, raster_extra)};
  if (mutation) in.a.source += mutation->renderer == "raycast" ? fmt::format("  [mutation {}]", mutation->name) : "";
  if (mutation) in.b.source += mutation->renderer == "raster" ? fmt::format("  [mutation {}]", mutation->name) : "";
  in.geometry = pair.raycast_frame.get();
  finish(args, in);
}

void run_file_mode(const CompareArgs& args) {
  if (!args.size.empty()) throw InputError("", "--size", "is for scene mode; in file mode the files give the size");
  if (!args.mutate.empty()) throw InputError("", "--mutate", "is for scene mode (it changes a renderer)");
  const std::string& path_a = args.inputs[0];
  const std::string& path_b = args.inputs[1];
  if (args.out.empty()) throw InputError("", "--out", "an output folder is required (--out DIR)");
  const Framebuffer a = read_exr(path_a);
  const Framebuffer b = read_exr(path_b);
  if (a.width != b.width || a.height != b.height)
    throw InputError(path_b, "", fmt::format("is {}x{} but {} is {}x{}: the AOVs must be the same size",
                                             b.width, b.height, path_a, a.width, a.height));
  // The scene (optional): its triangles for the tie classes, at the files' size.
  std::optional<Scene> scene;
  std::unique_ptr<Frame> frame;
  RenderOptions options;
  if (!args.shading.empty()) options.shading = parse_shading(args.shading);
  if (!args.scene.empty()) {
    scene = load_scene(args.scene);
    scene->image.width = a.width;
    scene->image.height = a.height;
    frame = std::make_unique<Frame>(*scene, options);
  }
  prepare_output_folder(args.out);
  compare::CompareInput in;
  in.mode = "files";
  in.scene = args.scene;
  in.shading = args.shading.empty() ? "unknown" : args.shading;
  in.interp = args.interp;
  in.color_scale = args.color_scale;
  in.threads = args.threads;
  in.geometry = frame.get();
  // The commands that explain a pixel of this scene in each renderer (SCENE when not given).
  const std::string scene_word = args.scene.empty() ? "SCENE" : args.scene;
  in.a = {fs::path(path_a).filename().string(), path_a, &a, nullptr, nullptr,
          render_command("raycast", scene_word, args.shading, a.width, a.height, " --robust")};
  in.b = {fs::path(path_b).filename().string(), path_b, &b, nullptr, nullptr,
          render_command("raster", scene_word, args.shading, a.width, a.height,
                         args.interp == "affine" ? " --interp affine" : "")};
  if (in.a.label == in.b.label) {
    in.a.label = "a: " + in.a.label;
    in.b.label = "b: " + in.b.label;
  }
  finish(args, in);
}

void run_compare_command(const CompareArgs& args) {
  if (args.list_mutations) {
    fmt::print("{}", compare::catalogue_text());
    return;
  }
  parse_interp(args.interp);  // checked in both modes
  const std::size_t n = args.inputs.size();
  const std::size_t exr = std::size_t(std::count_if(args.inputs.begin(), args.inputs.end(), is_exr));
  if (n <= 1 && exr == 0) return run_scene_mode(args);
  if (n == 2 && exr == 2) return run_file_mode(args);
  throw InputError("", "inputs",
                   "expected a scene file (or nothing, for the built-in scene), or two AOV files "
                   "A.exr B.exr");
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Render a scene both ways (or read two AOV files) and prove they agree: classified "
      "difference maps, report.json, report.html; exit 0 agree, 1 disagree, 2 bad input");
  cmd->add_option("inputs", args->inputs,
                  "SCENE (JSON; default: the built-in scene), or two AOV files A.exr B.exr")
      ->expected(0, 2);
  cmd->add_option("--out", args->out, "Output folder for the maps and reports (created if missing)");
  cmd->add_option("--scene", args->scene, "File mode: the scene the AOVs were rendered from (checks the ties)");
  cmd->add_option("--shading", args->shading, "Interpolation mode: flat, gouraud or phong (default phong)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  cmd->add_option("--interp", args->interp, "The rasterizer's interpolation: perspective or affine")
      ->check(CLI::IsMember({"perspective", "affine"}))
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Scene mode: image size WxH, overriding the scene's");
  cmd->add_option("--cull", args->cull, "Back-face culling in both renderers: none or back")
      ->check(CLI::IsMember({"none", "back"}))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0: one per core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--mutate", args->mutate,
                  "Scene mode: a deliberate mistake from the mutation catalogue (--list-mutations)");
  cmd->add_flag("--list-mutations", args->list_mutations, "Print the mutation catalogue and exit");
  cmd->add_option("--color-scale", args->color_scale,
                  "Draw the colour-difference heat maps linearly from 0 to this (default: log scale 1e-8 .. 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  cmd->callback([args] { run_compare_command(*args); });
}

}  // namespace rayster::app
