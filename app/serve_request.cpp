#include "app/serve_request.h"

#include <fmt/core.h>

#include <algorithm>

#include "app/cmd_serve.h"
#include "common/error.h"
#include "common/scene_overrides.h"

namespace rayster::app {

using nlohmann::json;

namespace {

std::string string_field(const json& body, const char* key, const std::string& fallback) {
  const auto it = body.find(key);
  if (it == body.end()) return fallback;
  if (!it->is_string())
    throw HttpError{400,
                    fmt::format("request: /{}: expected a string, got {}", key, json_kind(*it))};
  return it->get<std::string>();
}

int int_field(const json& body, const char* key) {
  const auto it = body.find(key);
  if (it == body.end()) throw HttpError{400, fmt::format("request: missing field \"{}\"", key)};
  if (!it->is_number_integer())
    throw HttpError{400, fmt::format("request: /{}: expected an integer, got {}", key,
                                     printable(it->dump(), 32))};
  const auto v = it->get<long long>();
  if (v < -100'000'000 || v > 100'000'000)
    throw HttpError{400, fmt::format("request: /{}: {} is out of range", key, v)};
  return int(v);
}

}  // namespace

RenderRequest parse_request(const std::string& text, const std::vector<SceneEntry>& scenes,
                            Api api) {
  json body;
  try {
    body = json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    const auto colon = what.find("] ");
    throw HttpError{400,
                    "request: the body is not JSON: " +
                        printable(colon == std::string::npos ? what : what.substr(colon + 2), 160)};
  }
  if (!body.is_object())
    throw HttpError{400, "request: expected a JSON object, got " + json_kind(body)};
  static const std::vector<std::string> known{"scene", "shading",  "interp", "cull",
                                              "size",  "mutation", "set"};
  static const std::vector<std::string> explain_fields{"x", "y"};
  static const std::vector<std::string> step_fields{"renderer", "step", "every", "unit"};
  const auto in = [](const std::vector<std::string>& v, const std::string& key) {
    return std::find(v.begin(), v.end(), key) != v.end();
  };
  for (const auto& item : body.items())
    if (!in(known, item.key()) &&
        !((api == Api::Explain || api == Api::Side) && in(explain_fields, item.key())) &&
        !(api == Api::Step && in(step_fields, item.key())))
      throw HttpError{400, fmt::format("request: unknown field \"{}\"", printable(item.key(), 64))};

  RenderRequest r;
  const std::string id = string_field(body, "scene", "default");
  for (const SceneEntry& s : scenes)
    if (s.id == id) r.scene = &s;
  if (r.scene == nullptr) {
    // Never a path: only a listed id names a scene (the id is not echoed raw).
    throw HttpError{404, fmt::format("request: /scene: unknown scene \"{}\" (GET /api/scenes "
                                     "lists the scenes served)",
                                     printable(id, 64))};
  }
  r.shading = string_field(body, "shading", r.shading);
  r.interp = string_field(body, "interp", r.interp);
  r.cull = string_field(body, "cull", r.cull);
  r.size = string_field(body, "size", "");
  r.mutation = string_field(body, "mutation", "");
  if (const auto it = body.find("set"); it != body.end()) {
    if (!it->is_array())
      throw HttpError{400, "request: /set: expected an array of \"POINTER=VALUE\" strings"};
    if (it->size() > kServeMaxEdits)
      throw HttpError{
          413, fmt::format("request: /set: at most {} edits, got {}", kServeMaxEdits, it->size())};
    for (const json& s : *it) {
      if (!s.is_string())
        throw HttpError{400, "request: /set: expected an array of \"POINTER=VALUE\" strings"};
      r.set.push_back(s.get<std::string>());
    }
  }
  if (api == Api::Explain || (api == Api::Side && (body.contains("x") || body.contains("y"))))
    r.pixel = ivec2{int_field(body, "x"), int_field(body, "y")};
  if (api == Api::Step) {
    r.renderer = string_field(body, "renderer", "raster");
    if (r.renderer != "raster" && r.renderer != "raycast")
      throw HttpError{400, fmt::format("request: /renderer: expected \"raster\" or \"raycast\", "
                                       "got \"{}\"",
                                       printable(r.renderer, 32))};
    r.unit = string_field(body, "unit", r.unit);
    if (r.unit != "tile" && r.unit != "pixel")
      throw HttpError{400, fmt::format("request: /unit: expected \"tile\" or \"pixel\", got "
                                       "\"{}\"",
                                       printable(r.unit, 32))};
    if (r.renderer == "raster" && body.contains("unit"))
      throw HttpError{400,
                      "request: /unit: the rasterizer steps by triangles (a unit is the "
                      "ray caster's: \"tile\" or \"pixel\")"};
    r.step = int_field(body, "step");
    r.every = body.contains("every") ? int_field(body, "every") : 1;
    if (r.every < 1)
      throw HttpError{400, fmt::format("--every: must be at least 1, got {}", r.every)};
  }
  return r;
}

}  // namespace rayster::app
