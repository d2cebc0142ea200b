// serve_request.h: the viewer's request bodies (`rayster serve`, app/cmd_serve.h), parsed.
//
// Pure parsing: a body's text and the scenes served give a RenderRequest, or an HttpError
// with a 4xx status and the one-line message the page shows. No rendering, no server: the
// fuzz build (fuzz/fuzz_request.cpp) compiles this file without httplib or the renderers.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/math.h"
#include "common/scene.h"

namespace rayster::app {

// A request the server refuses: the status and the command line's one-line message.
struct HttpError {
  int status;
  std::string message;
};

// One scene the server offers: its id (what a request names), where it comes from, and its
// document as the loader reads it (parsed once; every request edits a copy).
struct SceneEntry {
  std::string id;
  std::string label;    // the file's name, or "built-in default scene"
  std::string path;     // "" = the built-in default scene
  std::string command;  // the SCENE argument of the equivalent command line ("" = built in)
  nlohmann::json document;
  Scene scene;  // as loaded without edits, for the page's controls
};

// What a request asks for: both renders, one pixel explained, or one step of an algorithm.
enum class Api { Render, Explain, Step, Counters, Gl, Side };

struct RenderRequest {
  const SceneEntry* scene = nullptr;
  std::string shading = "phong", interp = "perspective", cull = "none", size, mutation;
  std::vector<std::string> set;
  std::optional<ivec2> pixel;  // /api/explain; /api/side (default: the image's centre)
  std::string renderer;        // /api/step: "raster" or "raycast"
  std::string unit = "tile";   // /api/step, the ray caster: "tile" or "pixel"
  int step = 0, every = 1;     // /api/step: after step * every triangles (tiles, pixels)
};

// The body of a POST to the API `api`, against the scenes served. Throws HttpError: 400 for a
// body that is not a JSON object, an unknown field or a field of the wrong kind; 404 for a
// scene id not served; 413 for more edits than kServeMaxEdits. The edits, the shading names
// and the size are checked later, by the command line's own functions (cmd_serve.cpp).
RenderRequest parse_request(const std::string& text, const std::vector<SceneEntry>& scenes,
                            Api api);

}  // namespace rayster::app
