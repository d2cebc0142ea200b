// render_cli.h: the command-line options every render subcommand shares (raycast, raster, ...):
//   [SCENE] -o OUT.png [--aov OUT.exr] [--shading flat|gouraud|phong] [--size WxH]
//   [--threads N] [--cull none|back] [--explain X,Y [--json]] [--profile ROW]
//   [--set POINTER=VALUE ...]
// and the shared work around a render: load the scene (or the built-in default), apply
// --size, check output paths before rendering, write the outputs atomically.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/math.h"
#include "common/render_options.h"
#include "common/scene.h"

namespace rayster::app {

struct RenderArgs {
  std::string scene_path;  // "" = built-in default scene
  std::string output;      // -o: PNG
  std::string aov;         // --aov: EXR ("" = none)
  std::string shading = "phong";
  std::string size;  // "WxH" ("" = the scene's)
  std::string cull = "none";
  int threads = 0;
  std::string explain;  // "X,Y" ("" = no explain)
  bool json = false;
  bool quiet = false;
  std::string path = "fast";     // --path fast|reference (raycast, raster)
  bool counters = false;         // --counters (raycast, raster): through the reference path
  std::string terms;             // --terms OUT.exr (raycast, raster; "" = none)
  bool output_required = true;   // -o (or a printing option) must be given; compare: false
  std::string profile;           // --profile ROW ("" = none)
  std::vector<std::string> set;  // --set POINTER=VALUE, in order (common/scene_overrides.h)
  std::string memory_budget;     // --memory-budget SIZE ("" = common/memory_budget.h's default)
  // What the memory budget is checked against, per pixel: 0 = one render's
  // (render_bytes_per_pixel); a command holding more sets its own (compare: both renders).
  std::uint64_t bytes_per_pixel = 0;
  std::string budget_what = "render";  // named in the refusal: "a 640x480 render"

  RenderOptions options;  // parsed from the strings above by prepare()
  std::optional<ivec2> explain_pixel;
  std::optional<int> profile_row;

  // The render must keep every AOV (--aov, --profile), not only the colour.
  bool needs_aovs() const { return !aov.empty() || profile_row.has_value(); }
  // The render must keep the image's visibility buffer (--terms reads it).
  bool needs_hits() const { return !terms.empty(); }
  // What the renderer's outer loop keeps and writes for these options.
  OutputOptions outputs() const { return {needs_hits(), needs_aovs()}; }
  // Something is to be rendered (an image, the terms, the counters or a profile row), not
  // only explained.
  bool renders() const {
    return !output.empty() || !terms.empty() || counters || profile_row.has_value();
  }
};

// Adds the shared options to a subcommand. `output_required`: -o must be given unless
// --explain is (an explain run need not write an image).
void add_render_options(CLI::App& cmd, RenderArgs& args);

// --path fast|reference and --counters (the renderers with a reference path: raycast, raster).
void add_path_options(CLI::App& cmd, RenderArgs& args);

// --terms OUT.exr (raycast, raster): checked by prepare(), written by write_terms().
void add_terms_option(CLI::App& cmd, RenderArgs& args);

// The bytes a render holds per pixel at once (the memory budget's estimate); `aovs`: with
// the AOV arrays and their EXR image.
std::uint64_t render_bytes_per_pixel(bool aovs);

// Parses the option strings (throws InputError for bad values), loads the scene, applies
// --size, checks the explain pixel against the image, that the outputs can be written and
// are none of the scene's files, and that the render's buffers fit the memory budget. Every
// command that renders a scene (raycast, raster, compare) starts here.
Scene prepare(RenderArgs& args);

// Writes the PNG (and the EXR if asked) atomically; with --profile ROW, prints that row as CSV.
void write_outputs(const RenderArgs& args, const Framebuffer& fb);

// With --terms: writes the lighting equation's terms at `hits` (app/terms_export.h).
void write_terms(const RenderArgs& args, const Frame& frame, const HitBuffer& hits);

// Adds `--set POINTER=VALUE` (repeatable) to a subcommand that reads a scene.
void add_set_option(CLI::App& cmd, std::vector<std::string>& set);

// "WxH" -> (W, H); throws InputError naming `option`.
// One line on stderr when the scene's OBJ or MTL files had something not drawn as written
// (Scene::warnings; `rayster info` lists them).
void note_scene_warnings(const Scene& scene);

ivec2 parse_size(const std::string& text, const std::string& option);
// "X,Y" -> (X, Y); throws InputError naming `option`.
// --profile ROW: one scanline of the rendered AOVs as CSV on standard output, a header line
// (x,y,R,G,B,A,Z,objectID,primID,N.x,N.y,N.z) then one line per pixel, left to right. Floats
// are printed with the fewest digits that read back to the same float; Z is inf on background.
void print_profile(const Framebuffer& fb, int row);

ivec2 parse_pixel(const std::string& text, const std::string& option);
ShadingMode parse_shading(const std::string& text);
CullMode parse_cull(const std::string& text);
Interpolation parse_interp(const std::string& text);
RenderPath parse_path(const std::string& text);

}  // namespace rayster::app
