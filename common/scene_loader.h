// scene_loader.h: JSON scene files (docs/scene-format.md), and the built-in default scene.
//
// A scene that is wrong in any way is refused with one InputError naming the file, the place
// (JSON path, or line and column for a syntax error) and what is wrong; nothing is returned
// from a half-read scene.
#pragma once

#include <string>
#include <string_view>

#include "common/scene.h"

namespace rayster {

// Largest tessellation counts a scene may ask for (slices, stacks, rings, sides, divisions;
// the teapot's subdivisions), so that a typo cannot ask for billions of triangles.
inline constexpr int kMaxShapeSegments = 1024;
inline constexpr int kMaxTeapotSubdivisions = 64;

// Reads a scene file; relative paths inside it (meshes, textures) are relative to its folder.
Scene load_scene(const std::string& path);
// Parses scene text; `path` names it in messages and anchors relative paths.
Scene parse_scene(const std::string& json_text, const std::string& path);
// The default scene (scenes/default.json, compiled into the program): a teapot, a sphere and
// a floor with the seed's material values and a spotlight.
Scene default_scene();
// The default scene's JSON text.
const std::string& default_scene_json();

// One step of a JSON Pointer (RFC 6901) into an object: "/" + key, with "~" and "/" inside the
// key written "~0" and "~1". Messages name places in a scene with these pointers.
std::string pointer_step(std::string_view key);

}  // namespace rayster
