#include "app/render_cli.h"

#include <fmt/core.h>

#include <charconv>
#include <filesystem>

#include "app/options.h"
#include "app/terms_export.h"
#include "common/error.h"
#include "common/image_io.h"
#include "common/input_file.h"
#include "common/memory_budget.h"
#include "common/scene_loader.h"
#include "common/scene_overrides.h"

namespace rayster::app {

std::uint64_t render_bytes_per_pixel(bool aovs) {
  // docs/hardening.md, "Memory budget": the colour buffer and the 8-bit image written from it
  // (at most 4 channels); the hit buffer (depth, object, prim, two barycentrics); with AOVs their
  // arrays (Z, objectID, primID, N) and the float EXR image made of them.
  std::uint64_t bytes = sizeof(vec4) + 4 + 3 * sizeof(float) + 2 * sizeof(std::int32_t);
  if (aovs) bytes += sizeof(float) + 2 * sizeof(std::int32_t) + sizeof(vec3) + 10 * sizeof(float);
  return bytes;
}

namespace fs = std::filesystem;

void add_render_options(CLI::App& cmd, RenderArgs& args) {
  no_empty_path(
      cmd.add_option("scene", args.scene_path,
                     "Scene file (JSON, docs/scene-format.md); default: the built-in scene"));
  no_empty_path(cmd.add_option("-o,--output", args.output, "Output image (.png, 8-bit colour)"));
  no_empty_path(
      cmd.add_option("--aov", args.aov,
                     "Also write every AOV (R G B A Z objectID primID N) as float OpenEXR (.exr)"));
  cmd.add_option("--shading", args.shading, "Interpolation mode: flat, gouraud or phong")
      ->check(CLI::IsMember({"flat", "gouraud", "phong"}))
      ->capture_default_str();
  cmd.add_option("--size", args.size, "Image size WxH, overriding the scene's (e.g. 320x240)");
  add_threads_option(cmd, args.threads);
  add_memory_budget_option(cmd, args.memory_budget);
  cmd.add_option("--cull", args.cull, "Back-face culling: none (OpenGL's default) or back")
      ->check(CLI::IsMember({"none", "back"}))
      ->capture_default_str();
  cmd.add_option("--explain", args.explain,
                 "Explain pixel X,Y (image coordinates: column, row from the top) step by step");
  cmd.add_flag("--json", args.json, "With --explain: print the explanation as JSON");
  cmd.add_flag("-q,--quiet", args.quiet, "Print nothing but errors");
  cmd.add_option("--profile", args.profile,
                 "Print image row ROW (0 at the top) as CSV on standard output: a header, then "
                 "one line per pixel with its colour, eye depth Z, objectID, primID and normal");
  add_set_option(cmd, args.set);
}

void add_set_option(CLI::App& cmd, std::vector<std::string>& set) {
  cmd.add_option("--set", set,
                 "Edit the scene before it is loaded: POINTER=VALUE, a JSON Pointer into the "
                 "scene file and a JSON value (repeatable), e.g. --set /camera/near=0.5")
      ->take_all()
      ->allow_extra_args(false);
}

void add_path_options(CLI::App& cmd, RenderArgs& args) {
  cmd.add_option("--path", args.path,
                 "Which code renders: fast (the default) or reference (the loop as the lecture "
                 "writes it, one pixel at a time; the same hits, slower)")
      ->capture_default_str();  // checked by parse_path: one message, exit 2
  cmd.add_flag("--counters", args.counters,
               "Count what the render did (rays, triangles set up, fragments tested and written, "
               "depth-test failures, overdraw) and print it (JSON with --json); renders through "
               "the reference path");
}

void add_terms_option(CLI::App& cmd, RenderArgs& args) {
  no_empty_path(cmd.add_option(
      "--terms", args.terms,
      "Also write the lighting equation's terms (emission, global ambient, per light "
      "ambient, diffuse, specular; unclamped) as float OpenEXR layers (.exr)"));
}

namespace {

int parse_int(const std::string& text, const std::string& option, const std::string& what) {
  int value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end)
    throw InputError("", option, fmt::format("expected {}, got \"{}\"", what, text));
  return value;
}

// Both -o and --aov: the right extension, a writable place, not one of the inputs.
void check_output(const std::string& path, const std::string& option, const std::string& extension,
                  const std::string& scene_path) {
  if (fs::path(path).extension() != extension)
    throw InputError(path, option, fmt::format("expected a {} file name", extension));
  check_output_path(path);
  if (!scene_path.empty()) check_not_an_input(path, option);  // the scene, by identity
}

}  // namespace

ivec2 parse_size(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    throw InputError("", option, fmt::format("expected WxH, got \"{}\"", text));
  const ivec2 size{parse_int(text.substr(0, x), option, "WxH with whole numbers"),
                   parse_int(text.substr(x + 1), option, "WxH with whole numbers")};
  if (size.x <= 0 || size.y <= 0)
    throw InputError("", option, fmt::format("width and height must be positive, got {}", text));
  if (size.x > kMaxImageSide || size.y > kMaxImageSide ||
      (long long)size.x * size.y > kMaxImagePixels)
    throw InputError("", option,
                     fmt::format("{} is larger than the limit ({} per side, {} pixels)", text,
                                 kMaxImageSide, kMaxImagePixels));
  return size;
}

ivec2 parse_pixel(const std::string& text, const std::string& option) {
  const auto comma = text.find(',');
  if (comma == std::string::npos)
    throw InputError("", option, fmt::format("expected X,Y, got \"{}\"", text));
  return {parse_int(text.substr(0, comma), option, "X,Y with whole numbers"),
          parse_int(text.substr(comma + 1), option, "X,Y with whole numbers")};
}

ShadingMode parse_shading(const std::string& text) {
  if (text == "flat") return ShadingMode::Flat;
  if (text == "gouraud") return ShadingMode::Gouraud;
  if (text == "phong") return ShadingMode::Phong;
  throw InputError("", "--shading",
                   fmt::format("expected flat, gouraud or phong, got \"{}\"", text));
}

CullMode parse_cull(const std::string& text) {
  if (text == "none") return CullMode::None;
  if (text == "back") return CullMode::Back;
  throw InputError("", "--cull", fmt::format("expected none or back, got \"{}\"", text));
}

Interpolation parse_interp(const std::string& text) {
  if (text == "perspective") return Interpolation::Perspective;
  if (text == "affine") return Interpolation::Affine;
  throw InputError("", "--interp", fmt::format("expected perspective or affine, got \"{}\"", text));
}

RenderPath parse_path(const std::string& text) {
  if (text == "fast") return RenderPath::Fast;
  if (text == "reference") return RenderPath::Reference;
  throw InputError("", "--path", fmt::format("expected fast or reference, got \"{}\"", text));
}

void note_scene_warnings(const Scene& scene) {
  if (scene.warnings.empty()) return;
  fmt::print(stderr,
             "rayster: {}: {} warning{} about its OBJ and MTL files (rayster info {} lists {})\n",
             scene.path, scene.warnings.size(), scene.warnings.size() == 1 ? "" : "s", scene.path,
             scene.warnings.size() == 1 ? "it" : "them");
}

Scene prepare(RenderArgs& args) {
  args.options.shading = parse_shading(args.shading);
  args.options.path = parse_path(args.path);
  if (args.counters) args.options.path = RenderPath::Reference;  // only it counts
  args.options.cull = parse_cull(args.cull);
  args.options.threads = args.threads;
  std::optional<ivec2> size;
  if (!args.size.empty()) size = parse_size(args.size, "--size");
  if (!args.explain.empty()) args.explain_pixel = parse_pixel(args.explain, "--explain");
  const std::vector<SceneOverride> overrides = parse_overrides(args.set);
  if (args.json && !args.explain_pixel && !args.counters)
    throw InputError("", "--json", "goes with --explain X,Y or --counters");
  if (!args.profile.empty()) {
    if (args.explain_pixel)
      throw InputError("", "--profile", "cannot be combined with --explain (both print to stdout)");
    args.profile_row = parse_int(args.profile, "--profile", "a row number");
    args.quiet = true;  // standard output is the CSV alone
  }
  if (args.output_required && args.output.empty() && !args.explain_pixel && !args.counters &&
      !args.profile_row)
    throw InputError("", "-o",
                     "an output image is required (-o OUT.png), unless --explain X,Y, "
                     "--counters or --profile ROW is given");

  // Check every output before the (possibly long) render, so a bad path fails at once.
  if (!args.output.empty()) check_output(args.output, "-o", ".png", args.scene_path);
  if (!args.aov.empty()) check_output(args.aov, "--aov", ".exr", args.scene_path);

  Scene scene = load_scene_with_overrides(args.scene_path, overrides);
  // Now that every file the scene reads is known: no output may be one of them.
  if (!args.output.empty()) check_not_an_input(args.output, "-o");
  if (!args.aov.empty()) check_not_an_input(args.aov, "--aov");
  if (!args.terms.empty()) check_terms_output(args.terms, args.scene_path);
  note_scene_warnings(scene);
  if (size) {
    scene.image.width = size->x;
    scene.image.height = size->y;
  }
  const std::uint64_t pixels = std::uint64_t(scene.image.width) * std::uint64_t(scene.image.height);
  std::uint64_t per_pixel =
      args.bytes_per_pixel != 0 ? args.bytes_per_pixel : render_bytes_per_pixel(args.needs_aovs());
  // --terms: one float RGB layer a term (emission, global ambient, three per light, the texel).
  if (!args.terms.empty()) per_pixel += (3 + 3 * scene.lights.size()) * 3 * sizeof(float);
  check_memory_budget(
      pixels * per_pixel, memory_budget(),
      fmt::format("a {}x{} {}{}{}", scene.image.width, scene.image.height, args.budget_what,
                  args.needs_aovs() ? " with AOVs" : "", args.terms.empty() ? "" : " and --terms"),
      size ? "--size" : "--memory-budget");
  if (args.explain_pixel) {
    const ivec2 p = *args.explain_pixel;
    if (p.x < 0 || p.y < 0 || p.x >= scene.image.width || p.y >= scene.image.height)
      throw InputError(
          "", "--explain",
          fmt::format("pixel {},{} is outside the {}x{} image (x in [0, {}], y in [0, {}])", p.x,
                      p.y, scene.image.width, scene.image.height, scene.image.width - 1,
                      scene.image.height - 1));
  }
  if (args.profile_row && (*args.profile_row < 0 || *args.profile_row >= scene.image.height))
    throw InputError(
        "", "--profile",
        fmt::format("row {} is outside the {}x{} image (rows 0 to {})", *args.profile_row,
                    scene.image.width, scene.image.height, scene.image.height - 1));
  return scene;
}

void print_profile(const Framebuffer& fb, int row) {
  std::string out = "x,y,R,G,B,A,Z,objectID,primID,N.x,N.y,N.z\n";
  for (int x = 0; x < fb.width; ++x) {
    const std::size_t i = fb.index(x, row);
    const vec4& c = fb.color[i];
    const vec3& n = fb.normal[i];
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", x, row, c.x, c.y, c.z, c.w, fb.z[i],
                       fb.object_id[i], fb.prim_id[i], n.x, n.y, n.z);
  }
  fmt::print("{}", out);
}

void write_outputs(const RenderArgs& args, const Framebuffer& fb) {
  if (!args.output.empty()) write_png(fb, args.output);
  if (!args.aov.empty()) write_exr(fb, args.aov);
  if (!args.quiet) {
    if (!args.output.empty()) fmt::print("wrote {}\n", args.output);
    if (!args.aov.empty()) fmt::print("wrote {}\n", args.aov);
  }
  if (args.profile_row) print_profile(fb, *args.profile_row);
}

void write_terms(const RenderArgs& args, const Frame& frame, const HitBuffer& hits) {
  if (args.terms.empty()) return;
  write_terms_exr(frame, hits, args.terms);
  if (!args.quiet) fmt::print("wrote {}\n", args.terms);
}

}  // namespace rayster::app
