// bench_compare.cpp: `rayster bench compare [SCENE | --generated NAME] [--size WxH]
// [--repeat N] [--threads N]`:
// how long comparing two AOV sets takes, without the renders and without writing files
// (docs/performance.md, "Compare"). Renders the scene both ways once (default: the built-in
// scene at 1280x720), then times each part of a compare, best and median of N runs:
//
//   classify          the classes of every pixel, ties checked against the scene's triangles
//   classify, no scene  the image-based rules (file mode without --scene)
//   colour stats      masking, then one ImageBufAlgo::compare
//   core              classify + colour stats: the gate's numbers, what the < 50 ms
//                     budget is about
//   per-pixel + worst the per-pixel colour map (absdiff, maxchan) and the worst pixels
//   per-term          re-shading both hit buffers term by term (scene mode only)
//   maps              building every map image in memory (no PNG encoding, no files)
//   read              reading the two AOV sets back from EXR files (file mode's first step)
//   write             write_report: every map made and encoded as PNG, both reports
//
// `--json` prints one document with the stages a `rayster compare` goes through in order
// (read, classify, statistics, maps, write) and every part above.
#include <fmt/core.h>
#include <tbb/parallel_invoke.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/bench_scenes.h"
#include "app/commands.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "compare/compare.h"
#include "compare/geometry.h"
#include "compare/maps.h"
#include "compare/render_both.h"
#include "compare/report.h"

namespace rayster::app {

namespace {

struct BenchCompareArgs {
  std::string scene_path;
  std::string generated;  // a generated benchmark scene (app/bench_scenes.h) instead
  std::string size = "1280x720";
  std::string shading = "phong";
  int repeat = 20;
  int threads = 0;
  bool json = false;
};

struct Timing {
  double best = 0.0, median = 0.0;  // wall-clock milliseconds
  double cpu = 0.0;                 // CPU milliseconds of the best run, all threads together
};

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Wall-clock time is what the budget is about; CPU time says what a part would take on an
// idle machine when other work shares the cores (wall ~ CPU / cores for parallel parts).
Timing measure(int repeat, const std::function<void()>& f) {
  std::vector<std::pair<double, double>> runs;  // (wall, cpu)
  for (int i = 0; i < repeat; ++i) {
    const double c0 = cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    runs.emplace_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
        cpu_ms() - c0);
  }
  std::sort(runs.begin(), runs.end());
  return {runs.front().first, runs[runs.size() / 2].first, runs.front().second};
}

void run_bench_compare(const BenchCompareArgs& args) {
  Scene scene = !args.generated.empty()   ? bench_scene(args.generated)
                : args.scene_path.empty() ? default_scene()
                                          : load_scene(args.scene_path);
  const ivec2 size = parse_size(args.size, "--size");
  scene.image.width = size.x;
  scene.image.height = size.y;
  RenderOptions base;
  base.shading = parse_shading(args.shading);
  base.threads = args.threads;
  const compare::MutatedOptions options = compare::apply(nullptr, base, raster::RasterOptions{});
  const compare::RenderedPair pair = compare::render_both(scene, options);
  const compare::Tolerances& tol = compare::kTolerances;
  const compare::SceneGeometry geometry(*pair.raycast_frame, tol.position_rel);
  const int n = std::max(1, args.repeat);
  const int t = args.threads;

  compare::Classification classes;
  compare::ColorDifference color;
  const Timing classify = measure(
      n, [&] { classes = compare::classify(pair.raycast, pair.raster, &geometry, tol, t); });
  const Timing classify_plain =
      measure(n, [&] { (void)compare::classify(pair.raycast, pair.raster, nullptr, tol, t); });
  const Timing stats = measure(
      n, [&] { color = compare::color_difference(pair.raycast, pair.raster, classes, tol, t); });
  const Timing core = measure(n, [&] {
    compare::Classification c = compare::classify(pair.raycast, pair.raster, &geometry, tol, t);
    (void)compare::color_difference(pair.raycast, pair.raster, c, tol, t);
  });
  const Timing worst = measure(n, [&] {
    compare::add_per_pixel(color, pair.raycast, t);
    (void)compare::worst_pixels(classes, color);
  });
  const int slow = std::max(1, n / 5);  // the per-term pass and the maps are much slower
  const Timing terms = measure(slow, [&] {
    (void)compare::term_differences(*pair.raycast_frame, pair.raycast_hits, *pair.raster_frame,
                                    pair.raster_hits, classes, t);
  });
  const compare::TermDifference td = compare::term_differences(
      *pair.raycast_frame, pair.raycast_hits, *pair.raster_frame, pair.raster_hits, classes, t);
  const int f = compare::font_size_for(size.y);
  const OIIO::ImageBuf ra = compare::render_image(pair.raycast),
                       rb = compare::render_image(pair.raster);
  const Timing map_renders = measure(slow, [&] {
    (void)compare::side_by_side({ra, rb}, {"a", "b"}, f);
  });
  const Timing map_classes = measure(slow, [&] {
    (void)compare::with_class_legend(compare::class_layer(pair.raycast, classes), classes, f);
  });
  const Timing map_depth =
      measure(slow, [&] { (void)compare::depth_difference_map(classes, tol, f); });
  const Timing map_eye_depth = measure(slow, [&] {
    (void)compare::eye_depth_map({&pair.raycast, &pair.raster}, {"a", "b"}, f);
  });
  const Timing map_color = measure(slow, [&] {
    (void)compare::color_difference_map(color, classes, compare::HeatScale{}, tol, f);
  });
  const Timing map_terms =
      measure(slow, [&] { (void)compare::terms_grid(td, classes, compare::HeatScale{}, tol, f); });

  // The files' part: the AOV sets read back from EXR (both at once, as file mode does), and
  // the whole report written into a scratch folder.
  namespace fs = std::filesystem;
  const fs::path scratch =
      fs::temp_directory_path() / fmt::format("rayster-bench-compare-{}", getpid());
  fs::create_directories(scratch);
  const std::string exr_a = (scratch / "a.exr").string(), exr_b = (scratch / "b.exr").string();
  write_exr(pair.raycast, exr_a);
  write_exr(pair.raster, exr_b);
  const Timing read = measure(slow, [&] {
    tbb::parallel_invoke([&] { (void)read_exr(exr_a); }, [&] { (void)read_exr(exr_b); });
  });
  compare::CompareInput in;
  in.mode = "scene";
  in.a = {"ray caster", "", &pair.raycast, pair.raycast_frame.get(), &pair.raycast_hits, ""};
  in.b = {"rasterizer", "", &pair.raster, pair.raster_frame.get(), &pair.raster_hits, ""};
  in.geometry = pair.raycast_frame.get();
  in.threads = t;
  const compare::CompareResult result = compare::run_compare(in);
  const Timing write =
      measure(slow, [&] { (void)compare::write_report(in, result, scratch.string()); });
  std::error_code ec;
  fs::remove_all(scratch, ec);

  auto timing_json = [](const Timing& tm) {
    return nlohmann::json{{"best_ms", tm.best}, {"median_ms", tm.median}, {"cpu_ms", tm.cpu}};
  };
  auto sum = [](std::initializer_list<Timing> parts) {
    Timing s;
    for (const Timing& p : parts) {
      s.best += p.best;
      s.median += p.median;
      s.cpu += p.cpu;
    }
    return s;
  };
  if (args.json) {
    const Timing statistics = sum({stats, worst, terms});
    const Timing maps =
        sum({map_renders, map_classes, map_depth, map_eye_depth, map_color, map_terms});
    const nlohmann::json doc = {
        {"benchmark", "compare"},
        {"scene", !args.generated.empty()   ? args.generated
                  : args.scene_path.empty() ? "default"
                                            : args.scene_path},
        {"width", size.x},
        {"height", size.y},
        {"shading", args.shading},
        {"threads", t},
        {"repeat", n},
        {"repeat_slow", slow},
        {"stages",
         {{"read", timing_json(read)},
          {"classify", timing_json(classify)},
          {"statistics", timing_json(statistics)},
          {"maps", timing_json(maps)},
          {"write", timing_json(write)}}},
        {"parts",
         {{"classify_scene", timing_json(classify)},
          {"classify_no_scene", timing_json(classify_plain)},
          {"color_stats", timing_json(stats)},
          {"core", timing_json(core)},
          {"per_pixel_and_worst", timing_json(worst)},
          {"terms", timing_json(terms)},
          {"map_renders", timing_json(map_renders)},
          {"map_classes", timing_json(map_classes)},
          {"map_depth", timing_json(map_depth)},
          {"map_eye_depth", timing_json(map_eye_depth)},
          {"map_color", timing_json(map_color)},
          {"map_terms", timing_json(map_terms)},
          {"read", timing_json(read)},
          {"write", timing_json(write)}}},
        {"note",
         "statistics = colour stats + per-pixel map and worst pixels + per-term re-shading; maps "
         "= the six maps built in memory; write = write_report (maps, PNG encoding, reports)"}};
    fmt::print("{}\n", doc.dump(2));
    return;
  }
  fmt::print(
      "rayster bench compare: {} at {}x{}, {} shading, {} runs (slow parts {}), threads {}\n",
      !args.generated.empty()   ? args.generated
      : args.scene_path.empty() ? "built-in default scene"
                                : args.scene_path,
      size.x, size.y, args.shading, n, slow, t == 0 ? std::string("all cores") : std::to_string(t));
  fmt::print("  (renders: ray caster {:.1f} ms, rasterizer {:.1f} ms, not counted)\n",
             pair.raycast_seconds * 1e3, pair.raster_seconds * 1e3);
  fmt::print(
      "  classes: {} agree, {} edge tie, {} crossing tie, {} coplanar tie, {} silhouette tie, {} "
      "shading tie, {} mismatch\n",
      classes.count(compare::PixelClass::Agree), classes.count(compare::PixelClass::EdgeTie),
      classes.count(compare::PixelClass::CrossingTie),
      classes.count(compare::PixelClass::CoplanarTie),
      classes.count(compare::PixelClass::SilhouetteTie),
      classes.count(compare::PixelClass::ShadingTie), classes.count(compare::PixelClass::Mismatch));
  fmt::print("  {:<38} {:>9} {:>10} {:>12}\n", "part", "best ms", "median ms", "cpu ms (best)");
  auto row = [](const char* what, const Timing& tm) {
    fmt::print("  {:<38} {:>9.2f} {:>10.2f} {:>12.2f}\n", what, tm.best, tm.median, tm.cpu);
  };
  row("classify (scene geometry)", classify);
  row("classify (no scene, image rules)", classify_plain);
  row("colour stats (ImageBufAlgo::compare)", stats);
  row("core = classify + colour stats", core);
  row("per-pixel colour map + worst pixels", worst);
  row("per-term re-shading (scene mode)", terms);
  row("map: renders side by side", map_renders);
  row("map: classes with legend", map_classes);
  row("map: depth difference", map_depth);
  row("map: eye depth (a | b)", map_eye_depth);
  row("map: colour difference", map_color);
  row("map: per-term grid", map_terms);
  row("read: both EXR files", read);
  row("write: write_report (maps, PNGs, reports)", write);
  fmt::print("  budget: core under 50 ms at 1280x720: {}\n",
             core.median < 50.0 ? "met" : "NOT MET");
}

}  // namespace

void add_bench_compare_command(CLI::App& bench) {
  auto args = std::make_shared<BenchCompareArgs>();
  CLI::App* cmd = bench.add_subcommand(
      "compare",
      "Time comparing two AOV sets (classes, colour statistics, maps), renders excluded");
  no_empty_path(
      cmd->add_option("scene", args->scene_path, "Scene file; default: the built-in scene"));
  cmd->add_option("--generated", args->generated,
                  "A generated benchmark scene instead (default, mesh-1k, mesh-100k, mesh-1m, "
                  "fill-1, fill-8, tiny-1m)");
  cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
  cmd->add_option("--shading", args->shading, "flat, gouraud or phong")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
      ->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Timed runs of each part")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_threads_option(*cmd, args->threads);
  cmd->add_flag("--json", args->json, "One JSON document on stdout (the stages and every part)");
  cmd->callback([args] { run_bench_compare(*args); });
}

}  // namespace rayster::app
