// bench_raycast.cpp: `rayster bench raycast [SCENE] [--json] [--repeats N]`.
//
// At 1280x720, for 1 and 2 threads, over `repeats` runs (min and median):
//   build    the Embree BVH build (rtcCommitScene), measured on its own
//   vertex   the shared vertex stage (Frame::update, into the last frame's arrays), on its own
//   render   the full ray-cast render: rays, rtcIntersect16, the shared Phong fragment stage,
//            every AOV into a Framebuffer kept from frame to frame; no file writes, no BVH
//            build
//   bare     a bare Embree loop over the same scene and rays: the same tiles and 4x4
//            rtcIntersect16 packets, the camera's rays (Camera::pixel_ray), nothing stored
//   ratio    bare time / render time (render throughput as a fraction of Embree's)
// SCENE is a benchmark scene name (app/bench_scenes.h) or a scene file (rendered at
// 1280x720); without it: default, mesh-1k, mesh-100k, mesh-1m.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench_scenes.h"
#include "app/bench_stats.h"
#include "app/commands.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/scene_loader.h"
#include "common/tiles.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"

namespace rayster::app {

namespace {

struct BenchArgs {
  std::string scene;
  bool json = false;
  int repeats = 5;
};

// The bare loop: trace every pixel in the render's packets (raycast/packets.h), store nothing.
void bare_trace(const raycast::EmbreeScene& scene, const std::vector<Tile>& tiles, int threads) {
  const Camera& camera = scene.frame().camera;
  parallel_for_tiles(tiles, threads, [&](const Tile& tile) {
    const auto ray_of = [&](int x, int y) { return camera.pixel_ray(x, y); };
    raycast::trace_packets(scene.handle(), tile, ray_of,
                           [](int, int, const RTCRayHit16&, const int*) {});
  });
}

struct ThreadResult {
  int threads = 0;
  Stats vertex, build, render, bare;
  Stats color_only;  // the render without AOVs, as `rayster raycast -o` runs it
};

struct SceneResult {
  std::string name;
  std::size_t triangles = 0;
  int width = 0, height = 0;
  std::vector<ThreadResult> results;
};

SceneResult bench_one(const std::string& name, const BenchArgs& args) {
  Scene scene;
  const auto names = bench_scene_names();
  const bool known = std::find(names.begin(), names.end(), name) != names.end();
  std::error_code ec;
  if (known || !std::filesystem::exists(name, ec)) {
    scene = bench_scene(name);  // an unknown name is refused with the list of known ones
  } else {
    scene = load_scene(name);
    scene.image.width = 1280;
    scene.image.height = 720;
  }
  SceneResult out;
  out.name = name;
  out.triangles = scene.triangle_count();
  out.width = scene.image.width;
  out.height = scene.image.height;
  // The render's tiles (the bare loop traces the same packets in the same order).
  const std::vector<Tile> tiles =
      make_tiles(scene.image.width, scene.image.height, raycast::kRaycastTileSize);

  for (int threads : {1, 2}) {
    RenderOptions options;
    options.shading = ShadingMode::Phong;
    options.threads = threads;
    std::vector<double> vertex, build, render, bare;
    // The vertex stage is measured on its own (Frame::update into the arrays of the frame
    // before, as in the raster benchmark), then the frame is kept for the renders.
    auto frame = std::make_unique<Frame>(make_frame(scene, options));
    for (int r = 0; r < args.repeats; ++r) {
      const auto start = Clock::now();
      frame->update();
      vertex.push_back(seconds_since(start));
    }
    std::unique_ptr<raycast::EmbreeScene> embree;
    for (int r = 0; r < args.repeats; ++r) {
      embree.reset();
      embree = std::make_unique<raycast::EmbreeScene>(*frame,
                                                      raycast::render_scene_options(*frame, false));
      build.push_back(embree->build_seconds());
    }
    raycast::RaycastOptions ropt;
    ropt.progress = false;
    ropt.keep_hits = false;  // what `rayster raycast` does unless --terms asks for the hits

    // One warm-up of each, then render and bare alternately (so drift hits both alike). The
    // render keeps its buffers from frame to frame, as an interactive renderer (and the
    // rasterizer's benchmark, and OpenGL) does.
    // The colour-only render (ropt_color: no AOVs, what `rayster raycast -o` does) is the third
    // of each round, with a Raycaster of its own so that neither reallocates its buffers.
    raycast::RaycastOptions ropt_color = ropt;
    ropt_color.aovs = false;
    raycast::Raycaster raycaster, raycaster_color;
    std::vector<double> color_only;
    (void)raycaster.render(*embree, ropt);
    (void)raycaster_color.render(*embree, ropt_color);
    bare_trace(*embree, tiles, threads);
    for (int r = 0; r < args.repeats; ++r) {
      auto start = Clock::now();
      (void)raycaster.render(*embree, ropt);
      render.push_back(seconds_since(start));
      start = Clock::now();
      bare_trace(*embree, tiles, threads);
      bare.push_back(seconds_since(start));
      start = Clock::now();
      (void)raycaster_color.render(*embree, ropt_color);
      color_only.push_back(seconds_since(start));
    }
    out.results.push_back(
        {threads, stats(vertex), stats(build), stats(render), stats(bare), stats(color_only)});
  }
  return out;
}

double mrays(const SceneResult& s, double seconds) {
  return double(s.width) * s.height / seconds * 1e-6;
}

void print_text(const SceneResult& s, const BenchArgs& args) {
  fmt::print("{}: {} triangles, {}x{} = {} rays, Phong, {} repeats (min / median)\n", s.name,
             s.triangles, s.width, s.height, s.width * s.height, args.repeats);
  fmt::print("  {:>7}  {:>17}  {:>17}  {:>17}  {:>15}  {:>17}  {:>15}  {:>11}  {:>17}  {:>11}\n",
             "threads", "vertex stage ms", "BVH build ms", "render ms", "render Mrays/s",
             "bare trace ms", "bare Mrays/s", "ratio", "colour-only ms", "ratio");
  for (const ThreadResult& r : s.results) {
    fmt::print(
        "  {:>7}  {:>8.2f}/{:<8.2f}  {:>8.2f}/{:<8.2f}  {:>8.2f}/{:<8.2f}  {:>7.1f}/{:<7.1f}  "
        "{:>8.2f}/{:<8.2f}  {:>7.1f}/{:<7.1f}  {:>5.2f}/{:<5.2f}  {:>8.2f}/{:<8.2f}  "
        "{:>5.2f}/{:<5.2f}\n",
        r.threads, r.vertex.min * 1e3, r.vertex.median * 1e3, r.build.min * 1e3,
        r.build.median * 1e3, r.render.min * 1e3, r.render.median * 1e3, mrays(s, r.render.min),
        mrays(s, r.render.median), r.bare.min * 1e3, r.bare.median * 1e3, mrays(s, r.bare.min),
        mrays(s, r.bare.median), r.bare.min / r.render.min, r.bare.median / r.render.median,
        r.color_only.min * 1e3, r.color_only.median * 1e3, r.bare.min / r.color_only.min,
        r.bare.median / r.color_only.median);
  }
}

nlohmann::json to_json(const SceneResult& s) {
  using nlohmann::json;
  auto ms = [](const Stats& st) {
    return json{{"min", st.min * 1e3}, {"median", st.median * 1e3}};
  };
  json results = json::array();
  for (const ThreadResult& r : s.results) {
    results.push_back(
        {{"threads", r.threads},
         {"vertex_stage_ms", ms(r.vertex)},
         {"bvh_build_ms", ms(r.build)},
         {"render_ms", ms(r.render)},
         {"render_mrays_per_s",
          {{"best", mrays(s, r.render.min)}, {"median", mrays(s, r.render.median)}}},
         {"bare_trace_ms", ms(r.bare)},
         {"bare_mrays_per_s",
          {{"best", mrays(s, r.bare.min)}, {"median", mrays(s, r.bare.median)}}},
         {"ratio",
          {{"min", r.bare.min / r.render.min}, {"median", r.bare.median / r.render.median}}},
         {"color_only_render_ms", ms(r.color_only)},
         {"color_only_ratio",
          {{"min", r.bare.min / r.color_only.min},
           {"median", r.bare.median / r.color_only.median}}}});
  }
  return {{"scene", s.name},    {"triangles", s.triangles},   {"width", s.width},
          {"height", s.height}, {"rays", s.width * s.height}, {"results", results}};
}

void run_bench(const BenchArgs& args) {
  if (args.repeats < 1) throw InputError("", "--repeats", "must be at least 1");
  std::vector<std::string> scenes;
  if (args.scene.empty()) {
    scenes = {"default", "mesh-1k", "mesh-100k", "mesh-1m"};
  } else {
    scenes = {args.scene};
  }
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& name : scenes) {
    const SceneResult s = bench_one(name, args);
    if (args.json) {
      all.push_back(to_json(s));
    } else {
      print_text(s, args);
      std::fflush(stdout);
    }
  }
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"benchmark", "raycast"},
                                      {"embree", RTC_VERSION_STRING},
                                      {"repeats", args.repeats},
                                      {"scenes", all}}
                           .dump(2));
  } else {
    fmt::print(
        "ratio = bare trace time / render time (1 = shading and AOVs cost nothing); render: "
        "with every AOV, as `rayster raycast --aov`; colour-only: as `rayster raycast -o`\n");
  }
}

}  // namespace

void add_bench_raycast_command(CLI::App& bench) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "raycast",
      "Ray caster throughput at 1280x720 beside a bare Embree loop (docs/performance.md)");
  cmd->add_option("SCENE", args->scene,
                  "A benchmark scene (default, mesh-1k, mesh-100k, mesh-1m, fill-1, fill-8, "
                  "tiny-1m) or a scene file; without it: default, mesh-1k, mesh-100k, mesh-1m");
  cmd->add_flag("--json", args->json, "One JSON document on stdout");
  cmd->add_option("--repeats", args->repeats, "Runs per measurement (min and median are shown)")
      ->capture_default_str();
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace rayster::app
