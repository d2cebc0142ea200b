// scene_overrides.h: `--set POINTER=VALUE`, edits of a scene's JSON before the loader reads it.
//
// POINTER is a JSON Pointer (RFC 6901) into the scene file as docs/scene-format.md describes
// it ("/camera/near", "/lights/1/spot_cutoff", "/materials/0/shininess"); VALUE is JSON (a
// number, true/false, [1, 2, 3], or a string in double quotes). The edited document goes
// through the same loader and the same checks as a file, so a bad value gets the loader's own
// message, naming the pointer and the --set that put it there. The viewer (`rayster serve`)
// makes its edits with the same mechanism, so each one can be shown as a command line.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/scene.h"

namespace rayster {

// A JSON value's kind as messages name it: "an object", "an array", "a string", "true/false",
// "null", "a number" (the --set edits and the viewer's requests).
std::string json_kind(const nlohmann::json& v);

struct SceneOverride {
  std::string pointer;   // "/camera/near", unescaped as written ("~1" stays "~1")
  nlohmann::json value;  // the parsed VALUE
  std::string text;      // "POINTER=VALUE" as given (for messages and command lines)
};

// Longest "POINTER=VALUE" accepted, and most edits in one load: a typo cannot ask for much.
inline constexpr std::size_t kMaxOverrideLength = 4096;
inline constexpr std::size_t kMaxOverrides = 256;

// "POINTER=VALUE" -> an override; throws InputError("", "--set", ...) when the text has no
// '=', the pointer is not a JSON Pointer, or the value is not JSON.
SceneOverride parse_override(const std::string& text);
std::vector<SceneOverride> parse_overrides(const std::vector<std::string>& texts);

// Applies the edits in order: an object member is replaced or added, an array element
// replaced ("-" or the array's size appends one). Throws InputError(file, pointer, ...) when
// the place does not exist (its parent is missing, not an object or array, or the index is
// out of range).
void apply_overrides(nlohmann::json& document, const std::vector<SceneOverride>& overrides,
                     const std::string& file);

// The scene file's JSON document as the loader reads it ("" = the built-in default scene);
// a file the loader would refuse to read gets the loader's message.
nlohmann::json read_scene_document(const std::string& path);
// The document with the edits, through the loader; `path` (as above) names it in messages and
// anchors the relative paths inside it. A loader message about an edited place names the edit.
Scene scene_from_document(nlohmann::json document, const std::vector<SceneOverride>& overrides,
                          const std::string& path);

// The scene file (or, for "", the built-in default scene) with the edits, through the loader.
// Without edits: exactly load_scene / default_scene.
Scene load_scene_with_overrides(const std::string& path,
                                const std::vector<SceneOverride>& overrides);

// " --set '/camera/near=0.5' ..." (shell-quoted, one per edit; "" for none).
std::string override_arguments(const std::vector<SceneOverride>& overrides);

}  // namespace rayster
