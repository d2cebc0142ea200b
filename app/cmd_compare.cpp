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
//       writes docs/conventions.md's channels); --scene lets the tie classes be checked against the
//       scene's triangles (without it they follow the image-based rules).
//   rayster compare [SCENE] --against IMAGE [--as raster|raycast] [--out DIR] [--shading ...]
//                   [--size WxH] [--cull none|back]
//       grading: IMAGE, made by another renderer (a student's), against Rayster's render of
//       SCENE; verdict, diagnosis and worst pixels (compare/against.h, docs/grading.md).
//   rayster compare --list-mutations
//   rayster compare [SCENE] --out DIR --with-gl [...]
//       scene mode with a third render by real OpenGL (app/gl_render.h, docs/gl.md): the ray
//       caster vs rasterizer report in DIR as always, plus DIR/raycast-gl/ and DIR/raster-gl/
//       (each classified with OpenGL's known differences, compare/gl_differences.h) and
//       DIR/pairs.json, one summary row per pair.
//
// Exit code 0 when the renders agree within compare/tolerances.h, 1 when they do not, 2 for
// bad input (nothing is rendered or written then).
#include <fmt/core.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/gl_render.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "common/data_dir.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/input_file.h"
#include "common/scene_loader.h"
#include "common/scene_overrides.h"
#include "compare/against.h"
#include "compare/compare.h"
#include "compare/gl_agreement.h"
#include "compare/gl_differences.h"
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
  std::string against;  // --against IMAGE
  std::string as;       // --as raster|raycast
  int threads = 0;
  std::string memory_budget;  // --memory-budget (app/options.h): set for the process as parsed
  std::string path = "fast";  // --path: which code renders both images
  float color_scale = 0.0f;
  bool list_mutations = false;
  bool quiet = false;
  bool with_gl = false;
  std::vector<std::string> set;  // --set POINTER=VALUE (common/scene_overrides.h)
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
  // What compare writes into DIR (common/input_file.h: the scene's files are refused by
  // identity; write_atomically checks each file once more).
  check_folder_not_inputs(dir,
                          {"a.png", "b.png", "classes.png", "color_diff.png", "depth_diff.png",
                           "renders.png", "terms.png", "against.png", "rayster.png", "*.exr",
                           "report.json", "report.html", "pairs.json", "against.json", "depth.png"},
                          "--out");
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

// What scene mode holds at once, per pixel (docs/hardening.md, "Memory budget"): both renders
// with every AOV (their hit buffers, framebuffers and EXR images), and compare's own per-pixel
// classes, statistics and 8-bit maps, kCompareMapBytes.
constexpr std::uint64_t kCompareMapBytes = 48;
std::uint64_t compare_bytes_per_pixel() {
  return 2 * render_bytes_per_pixel(true) + kCompareMapBytes;
}

// Scene mode and --against render SCENE as `rayster raycast` and `rayster raster` do: the
// options parsed, the scene loaded, edited (--set) and sized by the same prepare().
Scene prepare_scene(const CompareArgs& args, const std::string& scene_path,
                    RenderOptions& options) {
  RenderArgs render;
  render.scene_path = scene_path;
  render.shading = args.shading.empty() ? "phong" : args.shading;
  render.size = args.size;
  render.cull = args.cull;
  render.threads = args.threads;
  render.path = args.path;
  render.set = args.set;
  render.quiet = args.quiet;
  render.output_required = false;  // compare writes its own folder (--out)
  render.bytes_per_pixel = compare_bytes_per_pixel();
  render.budget_what = "compare";
  Scene scene = prepare(render);
  options = render.options;
  options.interp = parse_interp(args.interp);
  return scene;
}

[[noreturn]] void exit_disagree() {
  // Everything is written; leave with the disagreement's own exit code (main returns it).
  throw ExitStatus{compare::kExitDisagree};
}

// `pending`: files still being written (scene mode's EXRs), waited for before the report.
void finish(const CompareArgs& args, const compare::CompareInput& in,
            tbb::task_group* pending = nullptr) {
  const compare::CompareResult r = compare::run_compare(in);
  if (pending) pending->wait();
  const std::string report = compare::write_report(in, r, args.out);
  if (!args.quiet) fmt::print("{}", compare::summary_text(in, r, report));
  if (!r.agree) exit_disagree();
}

// One pair with OpenGL as b: classified with GL's tolerances, its known differences counted
// against the standard ones, the report in `dir`. Returns the summary row.
nlohmann::json compare_with_gl(const CompareArgs& args, const compare::CompareInput& ours,
                               const compare::AovSet& side, const GlRender& gl,
                               const compare::AovSet& gl_side, bool flat_differs,
                               const std::string& dir_name) {
  compare::CompareInput in = ours;
  in.a = side;
  in.b = gl_side;
  in.mutation = nullptr;
  const std::string dir = (fs::path(args.out) / dir_name).string();
  prepare_output_folder(dir);
  const compare::Tolerances tol = compare::gl_tolerances(gl.subpixel_bits);
  const compare::CompareResult strict = compare::run_compare(in);
  compare::CompareResult r = compare::run_compare(in, tol);
  const compare::GlAgreement agreement = compare::gl_agreement(*side.fb, gl.fb);
  in.known = compare::gl_known_differences(strict, r, agreement, gl.subpixel_bits, flat_differs);
  const std::string report = compare::write_report(in, r, dir, tol);
  if (!args.quiet) fmt::print("\n{}", compare::summary_text(in, r, report));
  return {{"pair", dir_name},
          {"a", side.label},
          {"b", gl_side.label},
          {"agree", r.agree},
          {"mismatches", r.classes.count(compare::PixelClass::Mismatch)},
          {"same_triangle_fraction", agreement.id_fraction()},
          {"interior_within_1_255_fraction", agreement.within_1_fraction()},
          {"interior_max_color_diff", agreement.max_color_diff},
          {"color_max", r.color.stats.max},
          {"known_differences", in.known.size()},
          {"report", report}};
}

void run_scene_mode(const CompareArgs& args) {
  if (!args.scene.empty())
    throw InputError(
        "", "--scene",
        "is for file mode (A.exr B.exr); in scene mode give the scene as the argument");
  const compare::Mutation* mutation =
      args.mutate.empty() ? nullptr : &compare::find_mutation(args.mutate);
  if (args.out.empty()) throw InputError("", "--out", "an output folder is required (--out DIR)");

  // Everything that can be wrong with the input is found before anything is written.
  // Without a SCENE a mutation runs on the scene that demonstrates it (its catalogue entry).
  std::string scene_path = args.inputs.empty() ? "" : args.inputs[0];
  if (scene_path.empty() && mutation && !mutation->scene.empty()) {
    scene_path = data_path(mutation->scene).string();
    std::error_code ec;
    if (!fs::exists(scene_path, ec))
      throw InputError(
          scene_path, "--mutate",
          fmt::format("the scene of mutation {} is not here; give a SCENE", mutation->name));
  }
  RenderOptions base;
  const Scene scene = prepare_scene(args, scene_path, base);
  // --with-gl: the third render first, so that a build without OpenGL, or a scene GL cannot
  // draw (too many lights), fails before anything is written.
  if (args.with_gl && mutation)
    throw InputError("", "--with-gl",
                     "does not go with --mutate (a mutation changes one of our renderers)");
  std::unique_ptr<Frame> gl_frame;
  std::optional<GlRender> gl;
  if (args.with_gl) {
    gl_frame = std::make_unique<Frame>(scene, base);
    gl = render_with_gl(*gl_frame, "--with-gl");
  }
  prepare_output_folder(args.out);
  const compare::MutatedOptions options = compare::apply(mutation, base, raster::RasterOptions{});
  const compare::RenderedPair pair = compare::render_both(scene, options);
  // The AOV files are written while the compare runs (each EXR encodes on one thread).
  tbb::task_group exrs;
  exrs.run([&] { write_exr(pair.raycast, (fs::path(args.out) / "raycast.exr").string()); });
  exrs.run([&] { write_exr(pair.raster, (fs::path(args.out) / "raster.exr").string()); });

  const int w = scene.image.width, h = scene.image.height;
  const std::string shading = to_string(base.shading);
  // The edits (--set) are part of every command shown, so each one renders this scene.
  const std::string cull = (base.cull == CullMode::Back ? " --cull back" : "") +
                           override_arguments(parse_overrides(args.set));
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
  in.a = {"ray caster",       render_command("raycast", scene_path, shading, w, h, raycast_extra),
          &pair.raycast,      pair.raycast_frame.get(),
          &pair.raycast_hits, render_command("raycast", scene_path, shading, w, h, raycast_extra)};
  in.b = {"rasterizer",      render_command("raster", scene_path, shading, w, h, raster_extra),
          &pair.raster,      pair.raster_frame.get(),
          &pair.raster_hits, render_command("raster", scene_path, shading, w, h, raster_extra)};
  if (mutation)
    in.a.source +=
        mutation->renderer == "raycast" ? fmt::format("  [mutation {}]", mutation->name) : "";
  if (mutation)
    in.b.source +=
        mutation->renderer == "raster" ? fmt::format("  [mutation {}]", mutation->name) : "";
  in.geometry = pair.raycast_frame.get();
  if (!gl) return finish(args, in, &exrs);

  // Three renders, three pairs: ours as always in --out, each of ours against OpenGL beside it.
  exrs.run([&] { write_exr(gl->fb, (fs::path(args.out) / "gl.exr").string()); });
  const compare::CompareResult r = compare::run_compare(in);
  exrs.wait();
  const std::string report = compare::write_report(in, r, args.out);
  if (!args.quiet) fmt::print("{}", compare::summary_text(in, r, report));
  // "OpenGL (llvmpipe)": the implementation's name without its details (the report has them).
  const compare::AovSet gl_side{
      fmt::format("OpenGL ({})", gl->renderer.substr(0, gl->renderer.find(" ("))),
      render_command("gl", scene_path, shading, w, h, cull) +
          fmt::format("  [{}; {}]", gl->renderer, gl->version),
      &gl->fb,
      nullptr,
      nullptr,
      ""};
  const bool flat_differs =
      base.shading == ShadingMode::Flat && compare::flat_lighting_differs(scene);
  nlohmann::json rows = nlohmann::json::array();
  rows.push_back({{"pair", "raycast-raster"},
                  {"a", in.a.label},
                  {"b", in.b.label},
                  {"agree", r.agree},
                  {"mismatches", r.classes.count(compare::PixelClass::Mismatch)},
                  {"color_max", r.color.stats.max},
                  {"report", report}});
  rows.push_back(compare_with_gl(args, in, in.a, *gl, gl_side, flat_differs, "raycast-gl"));
  rows.push_back(compare_with_gl(args, in, in.b, *gl, gl_side, flat_differs, "raster-gl"));
  const nlohmann::json doc = {
      {"tool", "rayster compare --with-gl"}, {"scene", in.scene},         {"shading", shading},
      {"gl_renderer", gl->renderer},         {"gl_version", gl->version}, {"pairs", rows}};
  write_atomically((fs::path(args.out) / "pairs.json").string(),
                   [&](const std::string& tmp) { std::ofstream(tmp) << doc.dump(2) << "\n"; });
  bool all = true;
  if (!args.quiet)
    fmt::print("\nrayster compare --with-gl: {} ({})\n  {:<16} {:>10} {:>14} {:>12}  {}\n",
               in.scene, gl->renderer, "pair", "mismatches", "same triangle", "colour max",
               "verdict");
  for (const nlohmann::json& row : rows) {
    all = all && row["agree"].get<bool>();
    if (args.quiet) continue;
    const std::string same =
        row.contains("same_triangle_fraction")
            ? fmt::format("{:.3f}%", row["same_triangle_fraction"].get<double>() * 100.0)
            : "-";
    fmt::print("  {:<16} {:>10} {:>14} {:>8.3g}/255  {}\n", row["pair"].get<std::string>(),
               row["mismatches"].get<std::size_t>(), same, row["color_max"].get<double>() * 255.0,
               row["agree"].get<bool>() ? "agree" : "DISAGREE");
  }
  if (!all) exit_disagree();
}

void run_file_mode(const CompareArgs& args) {
  if (!args.size.empty())
    throw InputError("", "--size", "is for scene mode; in file mode the files give the size");
  if (!args.mutate.empty())
    throw InputError("", "--mutate", "is for scene mode (it changes a renderer)");
  if (args.with_gl)
    throw InputError("", "--with-gl", "is for scene mode (it renders the scene with OpenGL)");
  const std::string& path_a = args.inputs[0];
  const std::string& path_b = args.inputs[1];
  if (args.out.empty()) throw InputError("", "--out", "an output folder is required (--out DIR)");
  // Both files at once: OpenEXR decodes one file on few threads.
  // When both are bad, the first file's error is the one reported, as before.
  std::optional<Framebuffer> read_a, read_b;
  std::exception_ptr error_a, error_b;
  tbb::parallel_invoke(
      [&] {
        try {
          read_a.emplace(read_exr(path_a));
        } catch (...) {
          error_a = std::current_exception();
        }
      },
      [&] {
        try {
          read_b.emplace(read_exr(path_b));
        } catch (...) {
          error_b = std::current_exception();
        }
      });
  if (error_a) std::rethrow_exception(error_a);
  if (error_b) std::rethrow_exception(error_b);
  const Framebuffer& a = *read_a;
  const Framebuffer& b = *read_b;
  if (a.width != b.width || a.height != b.height)
    throw InputError(path_b, "",
                     fmt::format("is {}x{} but {} is {}x{}: the AOVs must be the same size",
                                 b.width, b.height, path_a, a.width, a.height));
  // The scene (optional): its triangles for the tie classes, at the files' size.
  std::optional<Scene> scene;
  std::unique_ptr<Frame> frame;
  RenderOptions options;
  if (!args.shading.empty()) options.shading = parse_shading(args.shading);
  if (!args.scene.empty()) {
    scene = load_scene_with_overrides(args.scene, parse_overrides(args.set));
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
  in.a = {fs::path(path_a).filename().string(),
          path_a,
          &a,
          nullptr,
          nullptr,
          render_command("raycast", scene_word, args.shading, a.width, a.height, " --robust")};
  in.b = {fs::path(path_b).filename().string(),
          path_b,
          &b,
          nullptr,
          nullptr,
          render_command("raster", scene_word, args.shading, a.width, a.height,
                         args.interp == "affine" ? " --interp affine" : "")};
  if (in.a.label == in.b.label) {
    in.a.label = "a: " + in.a.label;
    in.b.label = "b: " + in.b.label;
  }
  finish(args, in);
}

// --against IMAGE: Rayster renders the scene and grades IMAGE against it (compare/against.h).
void run_against_mode(const CompareArgs& args) {
  if (args.inputs.size() > 1 || (args.inputs.size() == 1 && is_exr(args.inputs[0])))
    throw InputError("", "--against", "takes one SCENE (or none, for the built-in scene)");
  if (!args.mutate.empty()) throw InputError("", "--mutate", "does not go with --against");
  if (args.with_gl) throw InputError("", "--with-gl", "does not go with --against");
  if (!args.scene.empty())
    throw InputError("", "--scene", "does not go with --against: give the scene as the argument");
  if (args.interp != "perspective")
    throw InputError("", "--interp", "does not go with --against (Rayster renders correctly)");
  const std::string scene_path = args.inputs.empty() ? "" : args.inputs[0];
  RenderOptions options;
  const Scene scene = prepare_scene(args, scene_path, options);
  const compare::GradedImage image = compare::read_graded_image(args.against);
  if (image.fb.width != scene.image.width || image.fb.height != scene.image.height)
    throw InputError(
        args.against, "--against",
        fmt::format("is {}x{} but the scene renders {}x{} (--size WxH renders "
                    "another size)",
                    image.fb.width, image.fb.height, scene.image.width, scene.image.height));
  if (!args.out.empty()) prepare_output_folder(args.out);
  const std::string renderer = args.as.empty() ? "raycast" : args.as;
  const compare::Reference reference = compare::render_reference(scene, options, renderer);
  const std::string shading = to_string(options.shading);
  const std::string extra = (options.cull == CullMode::Back ? " --cull back" : std::string()) +
                            (renderer == "raycast" ? " --robust" : "") +
                            override_arguments(parse_overrides(args.set));
  compare::GradeInput in;
  in.reference = &reference;
  in.image = &image;
  in.scene = scene_path;
  in.shading = shading;
  in.as = args.as;
  in.explain_base = render_command(renderer.c_str(), scene_path, shading, scene.image.width,
                                   scene.image.height, extra);
  in.render_mutated = [&](const compare::Mutation& m) {
    return compare::render_reference(scene, options, renderer, &m).fb;
  };
  in.threads = args.threads;
  const compare::GradeResult r = compare::grade(in);
  if (!args.out.empty()) compare::write_grade(in, r, args.out);
  if (!args.quiet) fmt::print("{}", compare::grade_text(in, r));
  if (!r.pass) exit_disagree();
}

void run_compare_command(const CompareArgs& args) {
  if (args.list_mutations) {
    fmt::print("{}", compare::catalogue_text());
    return;
  }
  if (!args.against.empty()) return run_against_mode(args);
  if (!args.as.empty()) throw InputError("", "--as", "goes with --against IMAGE");
  parse_interp(args.interp);  // checked in both modes
  const std::size_t n = args.inputs.size();
  const std::size_t exr =
      std::size_t(std::count_if(args.inputs.begin(), args.inputs.end(), is_exr));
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
  no_empty_path(
      cmd->add_option("inputs", args->inputs,
                      "SCENE (JSON; default: the built-in scene), or two AOV files A.exr B.exr"))
      ->expected(1, 2);
  no_empty_path(cmd->add_option("--out", args->out,
                                "Output folder for the maps and reports (created if missing)"));
  cmd->add_option("--scene", args->scene,
                  "File mode: the scene the AOVs were rendered from (checks the ties)");
  cmd->add_option("--shading", args->shading,
                  "Interpolation mode: flat, gouraud or phong (default phong)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}));
  cmd->add_option("--interp", args->interp, "The rasterizer's interpolation: perspective or affine")
      ->check(CLI::IsMember({"perspective", "affine"}))
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Scene mode: image size WxH, overriding the scene's");
  cmd->add_option("--cull", args->cull, "Back-face culling in both renderers: none or back")
      ->check(CLI::IsMember({"none", "back"}))
      ->capture_default_str();
  cmd->add_option("--path", args->path,
                  "Scene mode: which code renders both images: fast (the default) or reference "
                  "(the loops as the lectures write them)")
      ->capture_default_str();
  add_threads_option(*cmd, args->threads);
  add_memory_budget_option(*cmd, args->memory_budget);
  cmd->add_option(
      "--mutate", args->mutate,
      "Scene mode: a deliberate mistake from the mutation catalogue (--list-mutations)");
  cmd->add_flag("--list-mutations", args->list_mutations, "Print the mutation catalogue and exit");
  cmd->add_option("--color-scale", args->color_scale,
                  "Draw the colour-difference heat maps linearly from 0 to this (default: log "
                  "scale 1e-8 .. 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--with-gl", args->with_gl,
                "Scene mode: also render with real OpenGL (OSMesa) and compare it with both "
                "(DIR/raycast-gl/, DIR/raster-gl/, DIR/pairs.json; docs/gl.md)");
  cmd->add_option("--against", args->against,
                  "Grade IMAGE (PNG, EXR with or without Rayster's AOVs; another renderer's, a "
                  "student's) against Rayster's render of SCENE: verdict, diagnosis, worst pixels "
                  "(docs/grading.md)");
  cmd->add_option("--as", args->as,
                  "With --against: the kind of renderer that made IMAGE, raster or raycast "
                  "(Rayster's reference and the diagnosis's words; default raycast)")
      ->check(CLI::IsMember({"raster", "raycast"}));
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing but errors");
  add_set_option(*cmd, args->set);
  cmd->callback([args] { run_compare_command(*args); });
}

}  // namespace rayster::app
