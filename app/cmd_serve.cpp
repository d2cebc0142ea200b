// cmd_serve.cpp: `rayster serve [SCENE|DIR ...] [--port 8080] [--host 127.0.0.1]`, the
// classroom viewer (app/cmd_serve.h says what it serves; docs/viewer.md how to use it).
#include "app/cmd_serve.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>
#include <fmt/core.h>
#include <httplib.h>
#include <malloc.h>
#include <pthread.h>
#include <sys/socket.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <thread>

#include "app/commands.h"
#include "app/gl_render.h"
#include "app/options.h"
#include "app/render_cli.h"
#include "app/serve_request.h"
#include "app/web_assets.h"
#include "common/error.h"
#include "common/frame.h"
#include "common/image_io.h"
#include "common/render_counters.h"
#include "common/scene_loader.h"
#include "common/scene_overrides.h"
#include "common/shading_explain.h"
#include "common/steps_io.h"
#include "compare/compare.h"
#include "compare/maps.h"
#include "compare/mutations.h"
#include "compare/render_both.h"
#include "raster/explain.h"
#include "raster/raster.h"
#include "raster/reference.h"
#include "raster/steps.h"
#include "raycast/embree_scene.h"
#include "raycast/explain.h"
#include "raycast/raycaster.h"
#include "raycast/reference.h"
#include "raycast/steps.h"
#include "raycast/warped.h"

namespace rayster::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ServeArgs {
  std::vector<std::string> inputs;
  int port = 8080;
  std::string host = "127.0.0.1";
  int threads = 0;
  std::string memory_budget;  // --memory-budget (app/options.h): set for the process as parsed
  int jobs = 2;
  bool quiet = false;
};

std::string shell_word(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789/._-+") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string make_id(const fs::path& file, const std::map<std::string, std::size_t>& taken) {
  std::string base;
  for (char c : file.stem().string())
    base += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  if (base.empty()) base = "scene";
  std::string id = base;
  for (int n = 2; taken.count(id) != 0; ++n) id = fmt::format("{}-{}", base, n);
  return id;
}

// The scenes named on the command line: files as given, folders' *.json files in name order;
// none: the built-in scene and, from the repository, scenes/. A file named explicitly that
// the loader refuses stops the server (exit 2); a refused file in a folder is skipped with a
// note (a folder may hold scenes of a newer format).
std::vector<SceneEntry> collect_scenes(const std::vector<std::string>& inputs, bool quiet) {
  std::vector<SceneEntry> scenes;
  std::map<std::string, std::size_t> ids;
  const auto add = [&](const std::string& path, bool explicit_file) {
    SceneEntry e;
    e.path = path;
    try {
      e.document = read_scene_document(path);
      e.scene = scene_from_document(e.document, {}, path);
    } catch (const InputError& error) {
      if (explicit_file) throw;
      if (!quiet) fmt::print("rayster serve: skipping {}\n", error.what());
      return;
    }
    e.id = path.empty() ? "default" : make_id(path, ids);
    e.label = path.empty() ? "built-in default scene" : fs::path(path).filename().string();
    e.command = path.empty() ? "" : shell_word(path);
    ids[e.id] = scenes.size();
    scenes.push_back(std::move(e));
  };
  std::vector<std::string> sources = inputs;
  if (sources.empty()) {
    add("", true);
    std::error_code ec;
    if (fs::is_directory("scenes", ec)) sources.push_back("scenes");
  }
  for (const std::string& source : sources) {
    std::error_code ec;
    if (fs::is_directory(source, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : fs::directory_iterator(source, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".json")
          files.push_back(entry.path().string());
      std::sort(files.begin(), files.end());
      for (const std::string& f : files) add(f, false);
    } else {
      add(source, true);
    }
  }
  if (scenes.empty())
    throw InputError("", "scenes", "no scene to serve (give scene files or folders)");
  return scenes;
}

// ---- requests (their bodies are parsed in app/serve_request.cpp) ---------------------

// What a request renders: the edited scene and both renderers' options, every input checked
// with the command line's own functions (so the same messages).
struct Job {
  Scene scene;
  RenderOptions base;
  const compare::Mutation* mutation = nullptr;
  compare::MutatedOptions options;
  std::string sets;  // " --set '...'" for the command lines
};

Job prepare_job(const RenderRequest& r) {
  Job job;
  try {
    job.base.shading = parse_shading(r.shading);
    job.base.interp = parse_interp(r.interp);
    job.base.cull = parse_cull(r.cull);
    job.mutation = r.mutation.empty() ? nullptr : &compare::find_mutation(r.mutation);
    const std::vector<SceneOverride> overrides = parse_overrides(r.set);
    std::optional<ivec2> size;
    if (!r.size.empty()) size = parse_size(r.size, "--size");
    job.scene = scene_from_document(r.scene->document, overrides, r.scene->path);
    if (size) {
      job.scene.image.width = size->x;
      job.scene.image.height = size->y;
    }
    job.sets = override_arguments(overrides);
  } catch (const InputError& e) {
    throw HttpError{400, e.what()};
  }
  const int w = job.scene.image.width, h = job.scene.image.height;
  if (w > kServeMaxSide || h > kServeMaxSide || (long long)w * h > kServeMaxPixels)
    throw HttpError{413, fmt::format("--size: {}x{} is larger than the viewer's limit ({} per "
                                     "side, {} pixels)",
                                     w, h, kServeMaxSide, kServeMaxPixels)};
  if (job.scene.triangle_count() > kServeMaxTriangles)
    throw HttpError{413, fmt::format("the scene has {} triangles, more than the viewer's limit "
                                     "({})",
                                     job.scene.triangle_count(), kServeMaxTriangles)};
  if (r.pixel) {
    const ivec2 p = *r.pixel;
    if (p.x < 0 || p.y < 0 || p.x >= w || p.y >= h)
      throw HttpError{400, fmt::format("--explain: pixel {},{} is outside the {}x{} image (x in "
                                       "[0, {}], y in [0, {}])",
                                       p.x, p.y, w, h, w - 1, h - 1)};
  }
  job.options = compare::apply(job.mutation, job.base, raster::RasterOptions{});
  return job;
}

// The command lines that make the same images (shown on the page, pasteable into a note).
json command_lines(const RenderRequest& r, const Job& job) {
  const std::string scene = r.scene->command.empty() ? "" : " " + r.scene->command;
  std::string common = fmt::format(" --shading {} --size {}x{}", to_string(job.base.shading),
                                   job.scene.image.width, job.scene.image.height);
  if (job.base.cull == CullMode::Back) common += " --cull back";
  std::string raster_extra;
  if (job.options.raster.interp == Interpolation::Affine) raster_extra += " --interp affine";
  if (!job.options.raster_only.depth_test) raster_extra += " --no-depth-test";
  std::string compare_extra = job.base.interp == Interpolation::Affine ? " --interp affine" : "";
  if (job.mutation) compare_extra += fmt::format(" --mutate {}", job.mutation->name);
  return {{"raycast", "rayster raycast" + scene + common + " --robust" + job.sets},
          {"raster", "rayster raster" + scene + common + raster_extra + job.sets},
          {"compare",
           "rayster compare" + scene + common + compare_extra + job.sets + " --out compare-out"},
          {"mutated", job.mutation ? std::string(job.mutation->renderer) : std::string()}};
}

// ---- images -----------------------------------------------------------------------------

// An image as an 8-bit PNG in a data: URL (OpenImageIO writes it into memory; nothing on disk).
std::string png_data_url(const OIIO::ImageBuf& image) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput io(bytes);
  auto out = OIIO::ImageOutput::create("png");
  if (!out) throw std::runtime_error("OpenImageIO has no PNG writer");
  OIIO::ImageSpec spec = image.spec();
  spec.set_format(OIIO::TypeDesc::UINT8);
  set_fast_png(spec);  // speed over size: the page is on the machine or the LAN
  if (!out->set_ioproxy(&io) || !out->open("image.png", spec) || !image.write(out.get()) ||
      !out->close())
    throw std::runtime_error("PNG encoding failed: " + out->geterror());
  return "data:image/png;base64," + OIIO::Strutil::base64_encode(OIIO::string_view(
                                        reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

std::string hex_color(vec3 c) {
  return fmt::format("#{:02x}{:02x}{:02x}", to_8bit(c.x), to_8bit(c.y), to_8bit(c.z));
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

json render_answer(const RenderRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);
  const compare::RenderedPair pair = compare::render_both(job.scene, job.options);
  const double render_ms = ms_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  compare::CompareInput in;
  in.mode = "scene";
  in.scene = r.scene->label;
  in.shading = to_string(job.base.shading);
  in.interp = to_string(job.options.raster.interp);
  in.mutation = job.mutation;
  in.a = {"ray caster", "", &pair.raycast, pair.raycast_frame.get(), nullptr, ""};
  in.b = {"rasterizer", "", &pair.raster, pair.raster_frame.get(), nullptr, ""};
  in.geometry = pair.raycast_frame.get();
  // Without the visibility buffers compare skips the per-term re-shading (terms.h), which the
  // page does not show. The buffers matter to the verdict only when a colour is over the
  // bound (they tell shading ties apart): then compare runs again with them.
  compare::CompareResult c = compare::run_compare(in);
  if (c.color.stats.over_bound > 0) {
    in.a.hits = &pair.raycast_hits;
    in.b.hits = &pair.raster_hits;
    c = compare::run_compare(in);
  }
  const double compare_ms = ms_since(t1);

  const auto t2 = std::chrono::steady_clock::now();
  // The five maps are made and encoded at once (OpenImageIO encodes one PNG on one thread).
  std::string raycast_png, raster_png, classes_png, color_png, depth_png;
  tbb::task_group maps;
  maps.run([&] { raycast_png = png_data_url(compare::render_image(pair.raycast)); });
  maps.run([&] { raster_png = png_data_url(compare::render_image(pair.raster)); });
  maps.run([&] { classes_png = png_data_url(compare::class_layer(pair.raycast, c.classes)); });
  maps.run([&] {
    color_png =
        png_data_url(compare::heat_layer(c.color.per_pixel, 0, compare::HeatScale{}, c.classes));
  });
  maps.run([&] { depth_png = png_data_url(compare::depth_layer(c.classes)); });
  maps.wait();
  json images = {{"raycast", raycast_png},
                 {"raster", raster_png},
                 {"classes", classes_png},
                 {"color_diff", color_png},
                 {"depth_diff", depth_png}};
  const double maps_ms = ms_since(t2);

  json legend = json::array();
  for (int d = 0; d < compare::kDetailCount; ++d) {
    const auto detail = compare::Detail(d);
    const std::size_t n = c.classes.count(detail);
    if (n == 0) continue;
    legend.push_back({{"key", compare::key(detail)},
                      {"name", compare::name(detail)},
                      {"class", compare::name(compare::class_of(detail))},
                      {"color", detail == compare::Detail::SameTriangle ||
                                        detail == compare::Detail::BothBackground
                                    ? std::string()
                                    : hex_color(compare::detail_color(detail))},
                      {"pixels", n}});
  }
  json counts = json::object();
  for (int k = 0; k < compare::kClassCount; ++k)
    counts[std::string(compare::key(compare::PixelClass(k)))] =
        c.classes.count(compare::PixelClass(k));
  json checks = json::array();
  for (const compare::Check& check : c.checks)
    checks.push_back(
        {{"name", check.name}, {"rule", check.rule}, {"value", check.value}, {"pass", check.pass}});
  json answer = {{"scene", r.scene->id},
                 {"width", job.scene.image.width},
                 {"height", job.scene.image.height},
                 {"triangles", job.scene.triangle_count()},
                 {"verdict", c.agree ? "agree" : "disagree"},
                 {"counts", counts},
                 {"legend", legend},
                 {"checks", checks},
                 {"color_max", c.color.stats.max},
                 {"color_scale", compare::HeatScale{}.describe()},
                 {"commands", command_lines(r, job)},
                 {"images", images}};
  if (c.mutation)
    answer["mutation"] = {{"name", job.mutation->name},
                          {"renderer", job.mutation->renderer},
                          {"change", job.mutation->change},
                          {"lesson", job.mutation->lesson},
                          {"expected", compare::to_string(job.mutation->expected)},
                          {"detected", c.mutation->detected},
                          {"observed", c.mutation->observed}};
  answer["server_ms"] = {
      {"render", render_ms}, {"compare", compare_ms}, {"maps", maps_ms}, {"total", ms_since(t0)}};
  return answer;
}

json explain_answer(const RenderRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);
  // As `rayster raycast --robust --explain X,Y --json` and `rayster raster --explain X,Y
  // --json` (the command lines the page shows): the same frames compare renders.
  const Frame raycast_frame(job.scene, job.options.raycast);
  const raycast::EmbreeScene embree(raycast_frame,
                                    raycast::render_scene_options(raycast_frame, true));
  const raycast::RayExplanation a = raycast::explain_pixel(embree, *r.pixel);
  // The same pixel in warped space (`rayster raycast --warped`): the parallel ray in NDC.
  const raycast::WarpedScene warped(raycast_frame,
                                    raycast::render_scene_options(raycast_frame, true));
  const raycast::RayExplanation w = raycast::explain_pixel(warped, *r.pixel, true);
  const Frame raster_frame(job.scene, job.options.raster);
  const raster::RasterExplanation b =
      raster::explain_pixel(raster_frame, job.options.raster_only, *r.pixel);
  const json commands = command_lines(r, job);
  const std::string at = fmt::format(" --explain {},{} --json", r.pixel->x, r.pixel->y);
  return {{"pixel", {r.pixel->x, r.pixel->y}},
          {"raycast", raycast::to_json(a, raycast_frame)},
          {"raycast_warped", raycast::to_json(w, raycast_frame)},
          {"raster", raster::to_json(b, raster_frame)},
          {"commands",
           {{"raycast", commands["raycast"].get<std::string>() + at},
            {"raycast_warped", commands["raycast"].get<std::string>() + " --warped" + at},
            {"raster", commands["raster"].get<std::string>() + at}}},
          {"server_ms", ms_since(t0)}};
}

// The camera's settings as the page shows and edits them (eye, center, up, fovy, near, far).
json camera_json(const CameraSettings& c) {
  return {{"eye", to_json(c.eye)}, {"center", to_json(c.center)},
          {"up", to_json(c.up)},   {"fovy", c.fovy},
          {"near", c.near},        {"far", c.far}};
}

// The side view, lecture 01's picture live: the plane through the eye and the pixel's column
// of the image plane (it holds every ray of that column, the pixel's among them), drawn with
// eye depth d (along the view axis: the ray parameter t) across and eye-space y up. In it: the
// eye at (0, 0); the frustum's top and bottom edges, the rays through the column's first and
// last rows; the near plane (where the image plane is drawn) and the far plane; each
// triangle's section with the plane (a segment: where the scene's real geometry meets it);
// the pixel's ray from near to far and, from the ray caster's own explanation
// (raycast::explain_pixel), where it crosses each triangle, the nearest marked. At most
// kSideMaxSegments sections are sent, and the crossed triangles' (the answer says how many
// each object has and how many were sent).
inline constexpr std::size_t kSideMaxSegments = 8000;

json side_view(const Frame& frame, const raycast::EmbreeScene& embree, ivec2 pixel) {
  const Camera& camera = frame.camera;
  const auto eye_of = [&](vec3 p_world) {  // (d, y) of a point in the plane
    const vec3 e = camera.world_to_eye(p_world);
    return json::array({-e.z, e.y});
  };
  const auto slope = [&](vec2 p_image) {  // a ray's eye-space direction, scaled to d = 1
    const vec3 d = vec3(camera.view() * vec4(camera.ray(p_image).direction, 0.0f));
    return vec3(d.x / -d.z, d.y / -d.z, 1.0f);
  };
  const float cx = float(pixel.x) + 0.5f;
  const vec3 ray_slope = slope({cx, float(pixel.y) + 0.5f});
  const double top = slope({cx, 0.0f}).y, bottom = slope({cx, float(camera.height())}).y;
  // The plane: x_eye = s d, i.e. g(p) = x + s z = 0 in eye space (d = -z).
  const double s = ray_slope.x;

  const raycast::RayExplanation e = raycast::explain_pixel(embree, pixel);
  json crossings = json::array();
  std::set<std::pair<int, int>> crossed;  // (object, prim) of every crossing: always sent
  for (std::size_t i = 0; i < e.crossings.size(); ++i) {
    const raycast::Crossing& c = e.crossings[i];
    crossings.push_back({{"at", eye_of(e.ray.at(c.t))},
                         {"t", c.t},
                         {"object", c.object},
                         {"prim", c.prim},
                         {"culled", c.culled},
                         {"nearest", e.nearest && *e.nearest == i}});
    crossed.insert({c.object, c.prim});
  }

  // Each triangle's section: where its edges change side of the plane. Over the cap, a share
  // of each object's sections is sent, spread evenly, and those of the crossed triangles.
  const auto for_each_section = [&](auto&& f) {
    for (std::size_t o = 0; o < frame.objects.size(); ++o) {
      const ShadedObject& object = frame.objects[o];
      std::vector<glm::dvec3> eye(object.vertex_count());
      std::vector<double> g(object.vertex_count());
      for (std::size_t v = 0; v < eye.size(); ++v) {
        eye[v] = glm::dvec3(camera.world_to_eye(object.p_world[v]));
        g[v] = eye[v].x + s * eye[v].z;
      }
      for (std::size_t t = 0; t < object.triangle_count(); ++t) {
        const uvec3& idx = object.indices(t);
        std::array<glm::dvec2, 2> points{};
        int n = 0;
        for (int k = 0; k < 3 && n < 2; ++k) {
          const unsigned a = idx[k], b = idx[(k + 1) % 3];
          if ((g[a] > 0.0) == (g[b] > 0.0)) continue;
          const glm::dvec3 p = eye[a] + (eye[b] - eye[a]) * (g[a] / (g[a] - g[b]));
          points[std::size_t(n++)] = {-p.z, p.y};
        }
        if (n == 2) f(o, t, points);
      }
    }
  };
  std::vector<std::size_t> cut(frame.objects.size(), 0);
  for_each_section([&](std::size_t o, std::size_t, const auto&) { ++cut[o]; });
  std::size_t total = 0;
  for (const std::size_t n : cut) total += n;
  // The budget shared out: objects with few sections keep them all, the rest share what is
  // left equally, each spread evenly over its own sections.
  std::vector<std::size_t> keep(cut.size(), 0), order(cut.size());
  for (std::size_t o = 0; o < order.size(); ++o) order[o] = o;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return cut[a] < cut[b]; });
  std::size_t budget = kSideMaxSegments;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t o = order[i];
    keep[o] = std::min(cut[o], budget / (order.size() - i));
    budget -= keep[o];
  }
  json segments = json::array();
  std::vector<std::size_t> seen(cut.size(), 0), sent(cut.size(), 0);
  for_each_section([&](std::size_t o, std::size_t t, const std::array<glm::dvec2, 2>& p) {
    const std::size_t i = seen[o]++;
    const bool spread = (i + 1) * keep[o] / cut[o] > i * keep[o] / cut[o];
    if (!spread && !crossed.count({int(o), int(t)})) return;
    ++sent[o];
    segments.push_back({float(p[0].x), float(p[0].y), float(p[1].x), float(p[1].y), int(o), int(t),
                        frame.objects[o].triangles[t].front_facing ? 1 : 0});
  });
  json objects = json::array();
  for (std::size_t o = 0; o < frame.objects.size(); ++o)
    objects.push_back({{"object", int(o)},
                       {"name", frame.objects[o].object->name},
                       {"triangles", frame.objects[o].triangle_count()},
                       {"cut", cut[o]},
                       {"sent", sent[o]}});

  const CameraSettings& c = camera.settings();
  return {{"pixel", {pixel.x, pixel.y}},
          {"plane", fmt::format("the plane through the eye and pixel column {} (x_eye = {:.4g} "
                                "d): every ray of the column lies in it",
                                pixel.x, s)},
          {"camera", camera_json(c)},
          {"frustum", {{"top", top}, {"bottom", bottom}, {"near", c.near}, {"far", c.far}}},
          {"ray",
           {{"from", eye_of(e.ray.at(e.ray.tnear))},
            {"to", eye_of(e.ray.at(e.ray.tfar))},
            {"slope", ray_slope.y},
            {"tnear", e.ray.tnear},
            {"tfar", e.ray.tfar}}},
          {"crossings", crossings},
          {"nearest", e.nearest ? json(*e.nearest) : json(nullptr)},
          {"objects", objects},
          {"segments", segments},
          {"segments_total", total},
          {"segments_max", kSideMaxSegments}};
}

json side_answer(const RenderRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);  // checks the pixel, when one is given
  const ivec2 pixel =
      r.pixel ? *r.pixel : ivec2{job.scene.image.width / 2, job.scene.image.height / 2};
  const Frame frame(job.scene, job.options.raycast);
  const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, true));
  json answer = side_view(frame, embree, pixel);
  answer["server_ms"] = ms_since(t0);
  return answer;
}

// Pixels whose colour differs between two framebuffers of the same size (every bit compared).
std::size_t differing_pixels(const Framebuffer& a, const Framebuffer& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    if (a.color[i] != b.color[i]) ++n;
  return n;
}

// One step of an algorithm, as `raster --steps` / `raycast --steps` compute it (the same
// Stepper and TileStepper): the buffers after step * every triangles (tiles) and, at the last
// step, whether the image is the one-shot render's (the render /api/render shows).
json step_answer(const RenderRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);
  // Steps of whole triangles or tiles are capped as --steps caps its frames; pixel steps are
  // not (an image has at most kServeMaxPixels, and no step is written to a file).
  const auto check_step = [&](std::size_t items, const char* what) {
    const std::size_t frames = step_frame_count(items, r.every);
    if (frames > kMaxStepFrames && std::string_view(what) != "pixels")
      throw HttpError{400, fmt::format("--every: {} {} at --every {} make {} steps, more than "
                                       "the limit of {}; use --every {} or more",
                                       items, what, r.every, frames, kMaxStepFrames,
                                       (items + kMaxStepFrames - 1) / kMaxStepFrames)};
    if (r.step < 0 || std::size_t(r.step) > frames)
      throw HttpError{400, fmt::format("request: /step: {} is outside 0 .. {} (the steps of {} "
                                       "{} at --every {})",
                                       r.step, frames, items, what, r.every)};
    return frames;
  };
  // Step k shows items [first, done): first = (k - 1) every, done = min(k every, items).
  const auto first_of = [&](std::size_t items) {
    return r.step > 0 ? std::min(items, std::size_t(r.step - 1) * std::size_t(r.every)) : 0;
  };
  json answer = {{"renderer", r.renderer}, {"step", r.step}, {"every", r.every}};
  Framebuffer stepped, one_shot;
  if (r.renderer == "raster") {
    const Frame frame(job.scene, job.options.raster);
    raster::Stepper stepper(frame, job.options.raster_only);
    const std::size_t triangles = stepper.triangle_count();
    const std::size_t frames = check_step(triangles, "triangles");
    const std::size_t end = std::min(triangles, std::size_t(r.step) * std::size_t(r.every));
    stepper.draw_until(first_of(triangles));
    stepper.draw_until(end);
    stepped = stepper.shade();
    const OIIO::ImageBuf color = color_image(stepped);
    OIIO::ImageBuf outlined = color.copy(OIIO::TypeDesc::UINT8);
    stepper.outline(outlined);
    Labeller labels;
    json drawn = json::array();
    for (const auto& [object, prim] : stepper.step_triangles())
      drawn.push_back(
          {{"object", object}, {"object_name", frame.scene->objects[object].name}, {"prim", prim}});
    const auto [lo, hi] = stepper.depth_range();
    answer.update({{"steps", frames},
                   {"items", triangles},
                   {"done", end},
                   {"first", first_of(triangles)},
                   {"drawn", drawn},
                   {"passed", stepper.step_passed()},
                   {"failed", stepper.step_failed()},
                   {"depth_range", {lo, hi}},
                   {"images",
                    {{"color", png_data_url(color)},
                     {"outlined", png_data_url(outlined)},
                     {"mask", png_data_url(stepper.mask_image(color))},
                     {"depth", png_data_url(stepper.depth_image(&labels))}}}});
    if (std::size_t(r.step) == frames) one_shot = raster::render(frame, job.options.raster_only);
  } else {
    const Frame frame(job.scene, job.options.raycast);
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, true));
    raycast::TileStepper stepper(embree);
    const bool by_pixel = r.unit == "pixel";
    const std::size_t tiles = stepper.tile_count();
    const std::size_t items = by_pixel ? stepper.pixel_count() : stepper.tile_count();
    const std::size_t frames = check_step(items, by_pixel ? "pixels" : "tiles");
    const std::size_t end = std::min(items, std::size_t(r.step) * std::size_t(r.every));
    if (by_pixel) {
      stepper.trace_pixels_until(first_of(items));
      stepper.trace_pixels_until(end);
    } else {
      stepper.trace_until(first_of(items));
      stepper.trace_until(end);
    }
    stepped = stepper.shade();
    const OIIO::ImageBuf image = stepper.image();
    OIIO::ImageBuf outlined = image.copy(OIIO::TypeDesc::UINT8);
    stepper.outline(outlined);
    json current = json::array();  // the tiles the step worked in
    if (stepper.pixels_traced() > stepper.first_pixel()) {
      for (std::size_t t = stepper.tile_of(stepper.first_pixel());
           t <= stepper.tile_of(stepper.pixels_traced() - 1); ++t) {
        const Tile& tile = stepper.tiles()[t];
        current.push_back({tile.x0, tile.y0, tile.x1, tile.y1});
      }
      // The step's last ray: marked on the images and drawn in the side view.
      const ivec2 last = stepper.pixel_at(stepper.pixels_traced() - 1);
      answer["current"] = {last.x, last.y};
      answer["side"] = side_view(frame, embree, last);
    }
    answer.update(
        {{"steps", frames},
         {"unit", r.unit},
         {"items", items},
         {"done", end},
         {"first", first_of(items)},
         {"tiles", current},
         {"tile_count", tiles},
         {"pixels", stepper.pixel_count()},
         {"tile_size", raycast::kRaycastTileSize},
         {"rays", stepper.rays()},
         {"images", {{"color", png_data_url(image)}, {"outlined", png_data_url(outlined)}}}});
    if (std::size_t(r.step) == frames) {
      raycast::RaycastOptions ro;  // as compare::render_both: robust, the fast path
      ro.robust = true;
      ro.progress = false;
      one_shot = raycast::render(embree, ro);
    }
  }
  if (one_shot.pixel_count() > 0) {
    const std::size_t differ = differing_pixels(stepped, one_shot);
    answer["final"] = {
        {"pixels", one_shot.pixel_count()}, {"differ", differ}, {"same_as_render", differ == 0}};
  }
  answer["server_ms"] = ms_since(t0);
  return answer;
}

// What each renderer did for this view, counted by the reference loops (as `--path reference
// --counters --json` prints): the loop inversion in numbers.
json counters_answer(const RenderRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);
  RenderCounters a, b;
  {
    const Frame frame(job.scene, job.options.raycast);
    const raycast::EmbreeScene embree(frame, raycast::render_scene_options(frame, true));
    raycast::render_reference(embree, false, nullptr, &a);
  }
  {
    const Frame frame(job.scene, job.options.raster);
    raster::render_reference(frame, job.options.raster_only, nullptr, &b);
  }
  const json commands = command_lines(r, job);
  const std::string with = " --path reference --counters --json";
  return {{"objects", job.scene.objects.size()},
          {"triangles", job.scene.triangle_count()},
          {"pixels", (long long)job.scene.image.width * job.scene.image.height},
          {"raycast", to_json(a, "raycast")},
          {"raster", to_json(b, "raster")},
          {"commands",
           {{"raycast", commands["raycast"].get<std::string>() + with},
            {"raster", commands["raster"].get<std::string>() + with}}},
          {"server_ms", ms_since(t0)}};
}

// Real OpenGL's image of the view (as `rayster gl` renders it, app/gl_render.h): the scene
// and the shared options, never a mutation (those are the toolkit's deliberate mistakes).
// One GL render at a time: each makes its own OSMesa context, and the driver is not asked to
// run two at once.
json gl_answer(const RenderRequest& r) {
  if (!have_gl())
    throw HttpError{404, "request: this build has no OpenGL (OSMesa); see docs/gl.md"};
  const auto t0 = std::chrono::steady_clock::now();
  const Job job = prepare_job(r);
  const Frame frame(job.scene, job.base);
  static std::mutex one_at_a_time;
  GlRender gl;
  try {
    const std::lock_guard<std::mutex> lock(one_at_a_time);
    gl = render_with_gl(frame, "gl");
  } catch (const InputError& e) {
    throw HttpError{400, e.what()};
  }
  const std::string scene = r.scene->command.empty() ? "" : " " + r.scene->command;
  std::string command =
      fmt::format("rayster gl{} --shading {} --size {}x{}", scene, to_string(job.base.shading),
                  job.scene.image.width, job.scene.image.height);
  if (job.base.cull == CullMode::Back) command += " --cull back";
  return {{"renderer", gl.renderer},
          {"version", gl.version},
          {"image", png_data_url(compare::render_image(gl.fb))},
          {"command", command + job.sets + " -o gl.png"},
          {"server_ms", ms_since(t0)}};
}

// The page's controls need each scene's editable values, as loaded (defaults filled in).
json scene_list(const std::vector<SceneEntry>& scenes) {
  json list = json::array();
  for (const SceneEntry& s : scenes) {
    const CameraSettings& c = s.scene.camera;
    json lights = json::array();
    for (const Light& l : s.scene.lights)
      lights.push_back({{"name", l.name},
                        {"position", to_json(l.position)},
                        {"ambient", to_json(l.ambient)},
                        {"diffuse", to_json(l.diffuse)},
                        {"specular", to_json(l.specular)},
                        {"constant_attenuation", l.constant_attenuation},
                        {"linear_attenuation", l.linear_attenuation},
                        {"quadratic_attenuation", l.quadratic_attenuation},
                        {"spot_cutoff", l.spot_cutoff},
                        {"spot_exponent", l.spot_exponent}});
    json materials = json::array();
    const auto doc_materials = s.document.find("materials");
    for (const Material& m : s.scene.materials)
      if (doc_materials != s.document.end() && doc_materials->is_object() &&
          doc_materials->contains(m.name))
        materials.push_back({{"name", m.name}, {"shininess", m.shininess}});
    list.push_back({{"id", s.id},
                    {"label", s.label},
                    {"width", s.scene.image.width},
                    {"height", s.scene.image.height},
                    {"triangles", s.scene.triangle_count()},
                    {"camera", camera_json(c)},
                    {"lights", lights},
                    {"materials", materials}});
  }
  json mutations = json::array();
  for (const compare::Mutation& m : compare::mutation_catalogue())
    mutations.push_back({{"name", m.name},
                         {"renderer", m.renderer},
                         {"change", m.change},
                         {"lesson", m.lesson},
                         {"expected", compare::to_string(m.expected)}});
  return {{"scenes", list},
          {"mutations", mutations},
          {"gl", have_gl()},
          {"limits",
           {{"max_side", kServeMaxSide},
            {"max_pixels", kServeMaxPixels},
            {"max_body_bytes", kServeMaxBody},
            {"max_edits", kServeMaxEdits},
            {"max_triangles", kServeMaxTriangles},
            {"max_steps", kMaxStepFrames},
            {"raycast_tile_size", raycast::kRaycastTileSize}}}};
}

// ---- the server -------------------------------------------------------------------------

// At most `size` renders at once; a request that finds the pool full is answered 503 at
// once (Retry-After), never queued.
class RenderPool {
 public:
  explicit RenderPool(int size) : free_(size) {}
  bool try_acquire() {
    int n = free_.load();
    while (n > 0)
      if (free_.compare_exchange_weak(n, n - 1)) return true;
    return false;
  }
  void release() { free_.fetch_add(1); }

 private:
  std::atomic<int> free_;
};

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

bool is_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

void run_serve(const ServeArgs& args) {
  if (args.port < 0 || args.port > 65535)
    throw InputError("", "--port", fmt::format("expected 0 .. 65535, got {}", args.port));
  if (args.jobs < 1 || args.jobs > 64)
    throw InputError("", "--jobs", fmt::format("expected 1 .. 64, got {}", args.jobs));
  const std::vector<SceneEntry> scenes = collect_scenes(args.inputs, args.quiet);
  const json listing = scene_list(scenes);

  // Request after request needs buffers of the same sizes: malloc keeps what was freed for the
  // next one (one arena for all the connection threads, image-sized blocks from the heap, no
  // trimming) instead of returning it and taking fresh, zeroed pages from the system again.
  // Figures: docs/performance.md, "Viewer".
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);

  // SIGINT and SIGTERM are taken by one thread (sigwait), which stops the server; every
  // other thread, the server's included, has them blocked.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server server;
  // Connections are handled by a fixed set of threads; idle keep-alive connections are
  // closed after a second so that a few clients cannot hold every thread.
  const std::size_t connection_threads = std::size_t(std::max(8, 4 * args.jobs));
  server.new_task_queue = [connection_threads] {
    return new httplib::ThreadPool(connection_threads);
  };
  server.set_keep_alive_timeout(1);
  server.set_read_timeout(5, 0);
  server.set_write_timeout(10, 0);
  server.set_payload_max_length(kServeMaxBody);
  server.set_default_headers(
      {{"X-Content-Type-Options", "nosniff"},
       {"Content-Security-Policy", "default-src 'self'; img-src 'self' data:; style-src 'self'"}});
  server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;  // a handler's own answer
    std::string message =
        fmt::format("{} {}: {}", req.method, req.path.substr(0, 200),
                    res.status == 404 ? "no such page or API call (GET /, GET /api/scenes, "
                                        "POST /api/render, POST /api/explain, POST /api/side, POST "
                                        "/api/step, POST /api/counters, POST /api/gl)"
                                      : fmt::format("HTTP {}", res.status));
    if (res.status == 413)
      message = fmt::format("request: the body is larger than the limit ({} bytes)", kServeMaxBody);
    send_error(res, res.status, message);
  });
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown";
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          what = e.what();
        } catch (...) {
        }
        send_error(res, 500, "internal error: " + what);
      });

  for (const WebAsset& asset : web_assets()) {
    const std::string route = asset.path == "/index.html" ? "/" : std::string(asset.path);
    server.Get(route, [asset](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-cache");
      res.set_content(std::string(asset.body), std::string(asset.type));
    });
  }
  server.Get("/api/scenes", [&listing](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, listing);
  });

  RenderPool pool(args.jobs);
  const auto work = [&](Api api) {
    return [&, api](const httplib::Request& req, httplib::Response& res) {
      if (!pool.try_acquire()) {
        res.set_header("Retry-After", "1");
        return send_error(
            res, 503, fmt::format("busy: {} render(s) running, try again in a second", args.jobs));
      }
      struct Release {
        RenderPool& p;
        ~Release() { p.release(); }
      } release{pool};
      try {
        const RenderRequest r = parse_request(req.body, scenes, api);
        send_json(res, 200,
                  api == Api::Explain    ? explain_answer(r)
                  : api == Api::Step     ? step_answer(r)
                  : api == Api::Counters ? counters_answer(r)
                  : api == Api::Gl       ? gl_answer(r)
                  : api == Api::Side     ? side_answer(r)
                                         : render_answer(r));
      } catch (const HttpError& e) {
        send_error(res, e.status, e.message);
      } catch (const InputError& e) {
        send_error(res, 400, e.what());
      }
    };
  };
  server.Post("/api/render", work(Api::Render));
  server.Post("/api/explain", work(Api::Explain));
  server.Post("/api/step", work(Api::Step));
  server.Post("/api/counters", work(Api::Counters));
  server.Post("/api/gl", work(Api::Gl));
  server.Post("/api/side", work(Api::Side));

  // Debian's libcpp-httplib is a compiled library that listens with a queue of 5 pending
  // connections (CPPHTTPLIB_LISTEN_BACKLOG, fixed when it was built). A class's burst of
  // requests overflows it: the kernel drops the connections' first packets, and a client whose
  // request is retransmitted too late finds the connection closed by the server's read
  // timeout. The socket hook sees the socket before it is bound; once it is, listen() again
  // with the system's longest queue (Linux lets listen() change a listening socket's queue).
  int listening = -1;
  server.set_socket_options([&listening](socket_t sock) {
    httplib::default_socket_options(sock);
    listening = sock;
  });
  int port = args.port == 0 ? server.bind_to_any_port(args.host)
                            : (server.bind_to_port(args.host, args.port) ? args.port : -1);
  if (port >= 0 && ::listen(listening, SOMAXCONN) != 0) port = -1;
  if (port < 0)
    throw InputError("", "--host/--port",
                     fmt::format("cannot listen on {}:{} (in use, or not an address of this "
                                 "machine)",
                                 args.host, args.port));
  const std::string url = fmt::format(
      "http://{}:{}/", args.host.find(':') != std::string::npos ? "[" + args.host + "]" : args.host,
      port);
  fmt::print("rayster serve: {} scene(s) on {}\n", scenes.size(), url);
  if (is_loopback(args.host))
    fmt::print("  only this machine can open it (--host 0.0.0.0 for a classroom network)\n");
  else
    fmt::print(
        "  listening on {}: every machine that can reach this address can open the page and "
        "render the {} scene(s) listed (no files are read or written on request); Ctrl-C "
        "stops it\n",
        args.host, scenes.size());
  if (!args.quiet)
    for (const SceneEntry& s : scenes) fmt::print("  {:24} {}\n", s.id, s.label);
  std::fflush(stdout);

  std::thread stopper([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.stop();
  });
  const bool ok = server.listen_after_bind();
  pthread_kill(stopper.native_handle(), SIGTERM);  // wakes it if the server stopped by itself
  stopper.join();
  if (!args.quiet) fmt::print("rayster serve: stopped\n");
  if (!ok) throw ExitStatus{1};
}

}  // namespace

void add_serve_command(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "serve",
      "The classroom viewer: a web page with both renderers side by side, the compare maps, "
      "click a pixel for both explanations (docs/viewer.md)");
  no_empty_path(
      cmd->add_option("scenes", args->inputs,
                      "Scene files or folders of them (default: the built-in scene and scenes/)"));
  cmd->add_option("--port", args->port, "TCP port (0: any free one)")->capture_default_str();
  cmd->add_option("--host", args->host,
                  "Address to listen on (127.0.0.1: this machine only; 0.0.0.0: every network)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "Requests rendered at once; more get 503 with Retry-After")
      ->capture_default_str();
  add_threads_option(*cmd, args->threads);
  add_memory_budget_option(*cmd, args->memory_budget);
  cmd->add_flag("-q,--quiet", args->quiet, "Print only the address");
  cmd->callback([args] { run_serve(*args); });
}

}  // namespace rayster::app
