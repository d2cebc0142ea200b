// bench_raster.cpp: `rayster bench raster [SCENE] [--json] [--repeats N] [--shading MODE]`.
//
// At 1280x720, for 1 and 2 threads, over `repeats` frames after one warm-up frame (min and
// median):
//   frame       what one frame of `rayster raster -o OUT.png` costs, and what llvmpipe's frame
//               produces (a colour buffer, with a z-buffer for visibility): Frame::update (the
//               shared vertex stage, into the arrays of the previous frame) +
//               Rasterizer::render with the colour only (binning, setup, rasterization and
//               depth test, resolve, the shared fragment stage); no file writes
//   vertex      Frame::update alone (part of frame)
//   raster      Rasterizer::render alone (part of frame)
//   all AOVs    Rasterizer::render writing every AOV (what --aov adds), measured separately
//   visibility  Rasterizer::rasterize, measured separately: stages 2-10 without shading
// SCENE is a benchmark scene name (app/bench_scenes.h) or a scene file (rendered at 1280x720);
// without it: fill-1, fill-8, mesh-1k, mesh-100k, mesh-1m, tiny-1m.
//
// In a build with OpenGL, the same run also measures Mesa's llvmpipe on the same scene at the
// same resolution, fixed-function Gouraud (`rayster bench gl`), for LP_NUM_THREADS 1 and 2,
// each in a child process with GLIBC_TUNABLES set (app/llvmpipe_bench.h), and prints the
// ratio of our median frame time to llvmpipe's (below 1: we are faster). --no-gl skips it.
//
// Measuring conditions (docs/performance.md): the Frame (the vertex stage's arrays) and the
// Rasterizer with its buffers (bins, tile scratch, Framebuffer) are made once and reused by
// every frame, as OpenGL keeps its vertex buffers; glibc's malloc is told to keep freed memory
// (no mmap for big blocks, no trimming), as for the llvmpipe reference figures.
#include <fmt/core.h>
#include <malloc.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "app/bench_stats.h"
#include "app/commands.h"
#include "app/gl_render.h"
#include "app/llvmpipe_bench.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/scene_loader.h"
#include "raster/raster.h"

namespace rayster::app {

namespace {

struct BenchArgs {
  std::string scene;
  bool json = false;
  int repeats = 7;
  std::string shading = "gouraud";
  bool no_gl = false;
};

// Samples in seconds -> min and median in milliseconds.
Stats stats_ms(const std::vector<double>& seconds) {
  const Stats s = stats(seconds);
  return {s.min * 1e3, s.median * 1e3};
}

struct Result {
  std::string scene;
  std::size_t triangles = 0;
  int threads = 0;
  Stats frame, vertex, raster, raster_aovs, visibility;
  double mtris_per_s = 0.0;                // triangles / median frame time
  std::optional<LlvmpipeResult> llvmpipe;  // same scene, same thread count (LP_NUM_THREADS)
  // Our frame time over llvmpipe's, of the medians and of the minima (the machines are noisy:
  // the minima are the steadier of the two).
  double ratio() const { return llvmpipe ? frame.median / llvmpipe->frame_ms.median : 0.0; }
  double ratio_min() const { return llvmpipe ? frame.min / llvmpipe->frame_ms.min : 0.0; }
};

void bench_scene_threads(const std::string& name, const Scene& scene, const RenderOptions& base,
                         int threads, int repeats, std::vector<Result>& out) {
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                                  std::size_t(threads));
  RenderOptions options = base;
  options.threads = threads;
  // What `rayster raster -o OUT.png` runs: no visibility buffer kept, the colour only.
  raster::RasterOptions raster_options;
  raster_options.keep_hits = false;
  raster_options.aovs = false;
  raster::Rasterizer rasterizer(raster_options);
  raster_options.aovs = true;  // and with --aov
  raster::Rasterizer rasterizer_aovs(raster_options);
  std::vector<double> frame, vertex, raster, raster_aovs, visibility;
  Frame f = make_frame(scene, options);
  for (int r = 0; r <= repeats; ++r) {  // r == 0: the warm-up frame, not counted
    const Clock::time_point t0 = Clock::now();
    f.update();
    const double v = seconds_since(t0);
    const Clock::time_point t1 = Clock::now();
    rasterizer.render(f);
    const double s = seconds_since(t1);
    const Clock::time_point t2 = Clock::now();
    rasterizer.rasterize(f);
    const double vis = seconds_since(t2);
    const Clock::time_point t3 = Clock::now();
    rasterizer_aovs.render(f);
    const double all = seconds_since(t3);
    if (r == 0) continue;
    vertex.push_back(v);
    raster.push_back(s);
    raster_aovs.push_back(all);
    frame.push_back(v + s);
    visibility.push_back(vis);
  }
  Result res;
  res.scene = name;
  res.triangles = scene.triangle_count();
  res.threads = threads;
  res.frame = stats_ms(frame);
  res.vertex = stats_ms(vertex);
  res.raster = stats_ms(raster);
  res.raster_aovs = stats_ms(raster_aovs);
  res.visibility = stats_ms(visibility);
  res.mtris_per_s = double(res.triangles) / (res.frame.median * 1e-3) / 1e6;
  out.push_back(res);
}

void run_bench(const BenchArgs& args) {
  if (args.repeats < 1)
    throw InputError("", "--repeats", fmt::format("must be at least 1, got {}", args.repeats));
  RenderOptions base;
  base.shading = parse_shading(args.shading);
  std::vector<std::string> names;
  if (args.scene.empty())
    names = {"fill-1", "fill-8", "mesh-1k", "mesh-100k", "mesh-1m", "tiny-1m"};
  else
    names = {args.scene};
  std::vector<Scene> scenes;
  for (const std::string& n : names) scenes.push_back(bench_scene_or_file(n));  // all errors first

  const bool with_gl = have_gl() && !args.no_gl;
  // Keep freed memory in the process (see the top of this file).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);

  if (!args.json)
    fmt::print(
        "rayster bench raster: {}x{}, {} shading, median and min of {} frames after a "
        "warm-up; buffers reused, malloc keeps freed memory\n\n"
        "{}"
        "{:<10} {:>9} {:>7} {:>17} {:>9} {:>9} {:>9} {:>11} {:>8} {:>17} {:>14}\n",
        scenes.front().image.width, scenes.front().image.height, args.shading, args.repeats,
        with_gl ? fmt::format("llvmpipe: fixed-function gouraud, one child process per "
                              "LP_NUM_THREADS, GLIBC_TUNABLES={}\n",
                              kGlibcTunables)
                : std::string(have_gl() ? "" : "llvmpipe: not measured (built without OpenGL)\n"),
        "scene", "triangles", "threads", "frame ms med/min", "vertex", "raster", "all AOVs",
        "visibility", "Mtris/s", "llvmpipe med/min", "ratio med/min");
  std::vector<Result> results;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    for (int threads : {1, 2}) {
      bench_scene_threads(names[i], scenes[i], base, threads, args.repeats, results);
      Result& r = results.back();
      if (with_gl) r.llvmpipe = measure_llvmpipe(names[i], threads, args.repeats, "gouraud");
      const std::string gl_cols =
          r.llvmpipe
              ? fmt::format(" {:>8.2f} /{:>7.2f} {:>6.2f} /{:>5.2f}", r.llvmpipe->frame_ms.median,
                            r.llvmpipe->frame_ms.min, r.ratio(), r.ratio_min())
              : std::string();
      if (!args.json)
        fmt::print(
            "{:<10} {:>9} {:>7} {:>8.2f} /{:>7.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>11.2f} "
            "{:>8.1f}{}\n",
            r.scene, r.triangles, r.threads, r.frame.median, r.frame.min, r.vertex.median,
            r.raster.median, r.raster_aovs.median, r.visibility.median, r.mtris_per_s, gl_cols);
    }
  }
  if (args.json) {
    nlohmann::json rows = nlohmann::json::array();
    auto st = [](const Stats& s) { return nlohmann::json{{"min", s.min}, {"median", s.median}}; };
    for (const Result& r : results) {
      nlohmann::json gl = nullptr;
      if (r.llvmpipe)
        gl = {{"frame_ms", st(r.llvmpipe->frame_ms)},
              {"lp_num_threads", r.llvmpipe->threads},
              {"ratio", r.ratio()},
              {"ratio_min", r.ratio_min()}};
      rows.push_back({{"scene", r.scene},
                      {"triangles", r.triangles},
                      {"threads", r.threads},
                      {"frame_ms", st(r.frame)},
                      {"vertex_ms", st(r.vertex)},
                      {"raster_ms", st(r.raster)},
                      {"raster_all_aovs_ms", st(r.raster_aovs)},
                      {"visibility_ms", st(r.visibility)},
                      {"mtris_per_s", r.mtris_per_s},
                      {"llvmpipe", gl}});
    }
    const nlohmann::json doc = {
        {"benchmark", "raster"},
        {"width", scenes.front().image.width},
        {"height", scenes.front().image.height},
        {"shading", args.shading},
        {"repeats", args.repeats},
        {"llvmpipe", with_gl ? nlohmann::json{{"shading", "gouraud (fixed-function)"},
                                              {"glibc_tunables", kGlibcTunables},
                                              {"renderer", results.front().llvmpipe->renderer},
                                              {"how",
                                               "one child process per LP_NUM_THREADS "
                                               "(rayster bench gl --in-process)"}}
                             : nlohmann::json(nullptr)},
        {"results", rows}};
    fmt::print("{}\n", doc.dump(2));
  }
}

}  // namespace

void add_bench_raster_command(CLI::App& bench) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "raster", "Rasterizer frame time (ms) and Mtris/s at 1280x720, 1 and 2 threads");
  cmd->add_option("SCENE", args->scene,
                  "A benchmark scene (fill-1, fill-8, mesh-1k, mesh-100k, mesh-1m, tiny-1m, "
                  "default) or a scene file; default: all but default");
  cmd->add_flag("--json", args->json, "One JSON document on stdout");
  cmd->add_option("--repeats", args->repeats, "Frames per measurement (min and median are shown)")
      ->capture_default_str();
  cmd->add_option("--shading", args->shading, "flat, gouraud or phong")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
      ->capture_default_str();
  cmd->add_flag("--no-gl", args->no_gl, "Do not measure llvmpipe beside the rasterizer");
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace rayster::app
