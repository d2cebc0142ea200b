// bench_gl.cpp: `rayster bench gl [SCENE] [--repeats N] [--shading MODE] [--json]
// [--plain-malloc] [--in-process]`: Mesa's llvmpipe on a benchmark scene at 1280x720, the
// reference `rayster bench raster` puts beside our rasterizer (docs/performance.md).
//
// A frame is what an OpenGL application with static geometry pays per frame: glClear, the
// state (camera, lights, material per object), every object drawn from its buffer objects
// (uploaded once), glFinish; into an ordinary RGBA8 + 24-bit depth framebuffer, no read-back.
// One warm-up frame, then `repeats` frames: min and median.
//
// By default each thread count (1, 2) runs in its own child process (llvmpipe_bench.h: the
// only way to give llvmpipe another LP_NUM_THREADS, and how it gets GLIBC_TUNABLES);
// --in-process measures once, here, with the environment as it is (what the child runs).
#include <fmt/core.h>

#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "app/bench_stats.h"
#include "app/commands.h"
#include "app/llvmpipe_bench.h"
#include "app/render_cli.h"
#include "common/error.h"
#include "common/frame.h"
#include "gl/renderer.h"

namespace rayster::app {

namespace {

struct BenchGlArgs {
  std::string scene = "mesh-100k";
  int repeats = 7;
  std::string shading = "gouraud";
  bool json = false;
  bool plain_malloc = false;
  bool in_process = false;
};

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

// One measurement in this process (the child's side).
void run_in_process(const BenchGlArgs& args) {
  const Scene scene = bench_scene_or_file(args.scene);
  RenderOptions options;
  options.shading = parse_shading(args.shading);
  const Frame frame = make_frame(scene, options);
  gl::GlRenderer renderer(frame, gl::ColorBuffer::Byte);
  std::vector<double> seconds;
  for (int r = 0; r <= args.repeats; ++r) {  // r == 0: the warm-up frame, not counted
    const Clock::time_point t0 = Clock::now();
    renderer.draw();
    if (r > 0) seconds.push_back(seconds_since(t0));
  }
  const Stats s = stats(seconds);
  const std::string threads = env_or("LP_NUM_THREADS", "");
  const nlohmann::json doc = {{"benchmark", "gl"},
                              {"scene", args.scene},
                              {"triangles", scene.triangle_count()},
                              {"width", scene.image.width},
                              {"height", scene.image.height},
                              {"shading", args.shading},
                              {"repeats", args.repeats},
                              {"lp_num_threads", threads.empty() ? 0 : std::atoi(threads.c_str())},
                              {"glibc_tunables", env_or("GLIBC_TUNABLES", "")},
                              {"gl_renderer", renderer.info().renderer},
                              {"gl_version", renderer.info().version},
                              {"frame_ms", {{"min", s.min * 1e3}, {"median", s.median * 1e3}}}};
  if (args.json)
    fmt::print("{}\n", doc.dump(2));
  else
    fmt::print(
        "{} ({}), {} triangles, LP_NUM_THREADS={}, GLIBC_TUNABLES={}: frame {:.2f} ms "
        "median, {:.2f} min\n",
        args.scene, renderer.info().renderer, scene.triangle_count(),
        threads.empty() ? "(default)" : threads, env_or("GLIBC_TUNABLES", "(none)"), s.median * 1e3,
        s.min * 1e3);
}

void run_bench_gl(const BenchGlArgs& args) {
  if (args.repeats < 1)
    throw InputError("", "--repeats", fmt::format("must be at least 1, got {}", args.repeats));
  parse_shading(args.shading);
  const Scene scene = bench_scene_or_file(args.scene);  // bad input fails here, once
  if (args.in_process) return run_in_process(args);
  nlohmann::json rows = nlohmann::json::array();
  for (int threads : {1, 2}) {
    const LlvmpipeResult r =
        measure_llvmpipe(args.scene, threads, args.repeats, args.shading, !args.plain_malloc);
    if (!args.json)
      fmt::print("{} ({} triangles), {}, LP_NUM_THREADS={}: frame {:.2f} ms median, {:.2f} min{}\n",
                 args.scene, scene.triangle_count(), r.renderer, r.threads, r.frame_ms.median,
                 r.frame_ms.min, args.plain_malloc ? " (glibc malloc defaults)" : "");
    rows.push_back({{"threads", r.threads},
                    {"frame_ms", {{"min", r.frame_ms.min}, {"median", r.frame_ms.median}}},
                    {"glibc_tunables", r.tunables},
                    {"gl_renderer", r.renderer}});
  }
  if (args.json)
    fmt::print("{}\n", nlohmann::json{{"benchmark", "gl"},
                                      {"scene", args.scene},
                                      {"shading", args.shading},
                                      {"results", rows}}
                           .dump(2));
}

}  // namespace

void add_bench_gl_command(CLI::App& bench) {
  auto args = std::make_shared<BenchGlArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "gl",
      "Mesa's llvmpipe (OSMesa) frame time at 1280x720 for LP_NUM_THREADS 1 and 2, each in "
      "a child process with GLIBC_TUNABLES set (docs/performance.md)");
  cmd->add_option("SCENE", args->scene, "A benchmark scene (app/bench_scenes.h) or a scene file")
      ->capture_default_str();
  cmd->add_option("--repeats", args->repeats, "Frames per measurement")->capture_default_str();
  cmd->add_option("--shading", args->shading, "flat, gouraud (fixed-function) or phong (GLSL)")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "One JSON document on stdout");
  cmd->add_flag("--plain-malloc", args->plain_malloc,
                "Children without GLIBC_TUNABLES (glibc's defaults: slower, for comparison)");
  cmd->add_flag("--in-process", args->in_process,
                "Measure once in this process with the environment as it is (LP_NUM_THREADS, "
                "GLIBC_TUNABLES): what each child runs");
  cmd->callback([args] { run_bench_gl(*args); });
}

}  // namespace rayster::app
