// ray_loader.h: "SBT-raytracer" .ray scenes (the Trace ray-tracing project's format, both
// generations; docs/ray-format.md) read into the same Scene the JSON loader builds.
//
// What the scene model cannot represent (mirror and refracted rays, shadows, Trace's own
// highlight and attenuation) is never dropped silently: the RayImport kept in the Scene lists
// each with the objects or lights it affects (`rayster info` prints it, the render commands one
// line of it).
#pragma once

#include <string>
#include <vector>

#include "common/scene.h"

namespace rayster {

// Which parser generation's meaning a file is read with (docs/ray-format.md, "Dialects").
enum class RayDialect { Auto, G1, G2UW, G2UT };

std::string to_string(RayDialect d);  // "auto", "g1", "g2-uw", "g2-ut"
// "auto", "g1", "g2-uw" or "g2-ut"; InputError naming `option` otherwise.
RayDialect parse_ray_dialect(const std::string& text, const std::string& option);

struct RayImportOptions {
  RayDialect dialect = RayDialect::Auto;
};
// The options load_scene reads .ray files with: the command line's --ray-dialect.
RayImportOptions& ray_import_defaults();

// What one import chose and what it could not represent.
struct RayImport {
  RayDialect dialect = RayDialect::G2UT;  // the one used (never Auto)
  std::string reason;                     // why: the syntax seen, or "given by --ray-dialect"
  double version = 1.0;
  float shininess_scale = 1.0f;  // G1: 128 (G1-era files store shininess in [0, 1])
  std::string suggestion;        // e.g. the x128 scale when every shininess is at most 1
  struct Note {
    std::string what;                   // "reflective (k_r): no mirror rays"
    std::vector<std::string> affected;  // objects, lights or "camera"
  };
  std::vector<Note> approximations;   // in the order first met
  std::vector<std::string> warnings;  // "line 12, column 1: unknown block \"spot_light\" skipped"
  // Per object (objectID): the built-in shape whose tessellation its mesh is, with the
  // orientation folded into Object::model; empty for meshes (trimesh, cone frustum).
  std::vector<std::string> shape_json;

  // What `rayster info` prints: the dialect, why, every approximation with what it affects.
  std::string to_string() const;
  // One line for the render commands: the first few of each approximation; "" if none.
  std::string warning_line(const std::string& file) const;
  // What load_scene prints on stderr: the first few warnings and the warning line, each line
  // starting "rayster: warning: FILE: ".
  std::string warning_lines(const std::string& file) const;
};

// Whether `path` names a .ray scene: its first token is `SBT-raytracer` (after white space and
// comments), or it ends in ".ray".
bool is_ray_scene(const std::string& path, const std::string& text);

// Parses .ray text; `path` names it in messages and anchors texture paths. The Scene's
// `ray_import` says what was chosen and approximated. Bad input: one InputError with the line
// and column.
Scene parse_ray_scene(const std::string& text, const std::string& path,
                      const RayImportOptions& options);

}  // namespace rayster
