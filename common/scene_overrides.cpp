#include "common/scene_overrides.h"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/error.h"
#include "common/scene_loader.h"

namespace rayster {

using nlohmann::json;

namespace {

// The pointer's reference tokens, unescaped (RFC 6901: "~1" -> "/", "~0" -> "~").
std::vector<std::string> tokens_of(const json::json_pointer& p) {
  std::vector<std::string> tokens;
  for (json::json_pointer q = p; !q.empty(); q.pop_back()) tokens.insert(tokens.begin(), q.back());
  return tokens;
}

// An array index token: digits only, no leading zero (RFC 6901, section 4).
bool parse_index(const std::string& token, std::size_t& index) {
  if (token.empty() || token.size() > 9) return false;
  if (token.size() > 1 && token[0] == '0') return false;
  index = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
    index = index * 10 + std::size_t(c - '0');
  }
  return true;
}

void apply_one(json& document, const SceneOverride& o, const std::string& file) {
  const std::vector<std::string> tokens = tokens_of(json::json_pointer(o.pointer));
  const std::string from = fmt::format(" (--set {})", o.text);
  json* node = &document;
  std::string place;  // the part of the pointer walked so far
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& token = tokens[i];
    const bool last = i + 1 == tokens.size();
    const std::string here = place + pointer_step(token);
    if (node->is_object()) {
      if (last) {
        (*node)[token] = o.value;
        return;
      }
      const auto it = node->find(token);
      if (it == node->end())
        throw InputError(
            file, o.pointer,
            fmt::format("no field \"{}\" at {}{}", token, place.empty() ? "the top" : place, from));
      node = &*it;
    } else if (node->is_array()) {
      std::size_t index = 0;
      const bool append =
          last && (token == "-" || (parse_index(token, index) && index == node->size()));
      if (append) {
        node->push_back(o.value);
        return;
      }
      if (!parse_index(token, index))
        throw InputError(
            file, o.pointer,
            fmt::format("\"{}\" is not an array index ({} is an array){}", token, place, from));
      if (index >= node->size())
        throw InputError(file, o.pointer,
                         fmt::format("index {} is out of range: {} has {} element(s){}", index,
                                     place, node->size(), from));
      if (last) {
        (*node)[index] = o.value;
        return;
      }
      node = &(*node)[index];
    } else {
      throw InputError(
          file, o.pointer,
          fmt::format("{} is {}, not an object or array{}", place, json_kind(*node), from));
    }
    place = here;
  }
}

// Reads the scene document as the loader would. The loader is strict (it refuses duplicate
// keys and places a syntax error at a line and column); whatever nlohmann's DOM parser would
// accept silently or report less well goes to parse_scene, which throws its own message.
json read_document(const std::string& text, const std::string& path) {
  std::vector<std::set<std::string>> keys;  // one set per open object (arrays: an empty one)
  bool duplicate = false;
  const json::parser_callback_t check = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
          duplicate = true;
        break;
      default:
        break;
    }
    return true;
  };
  json document;
  try {
    document = json::parse(text, check, /*allow_exceptions*/ true, /*ignore_comments*/ true);
  } catch (const json::exception&) {
    duplicate = true;
  }
  if (duplicate) {
    (void)parse_scene(text, path);                              // throws the loader's message
    throw InputError(path, "", "the scene could not be read");  // not reached
  }
  return document;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

}  // namespace

std::string json_kind(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "true/false";
    case json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}

SceneOverride parse_override(const std::string& text) {
  if (text.size() > kMaxOverrideLength)
    throw InputError("", "--set", fmt::format("longer than {} characters", kMaxOverrideLength));
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(
        "", "--set",
        fmt::format("expected POINTER=VALUE (e.g. /camera/near=0.5), got \"{}\"", text));
  SceneOverride o;
  o.pointer = text.substr(0, eq);
  o.text = text;
  const std::string value = text.substr(eq + 1);
  if (o.pointer.empty() || o.pointer[0] != '/')
    throw InputError("", "--set " + text,
                     "the pointer must start with '/' (a JSON Pointer such as /camera/near)");
  try {
    (void)json::json_pointer(o.pointer);
  } catch (const json::exception&) {
    throw InputError(
        "", "--set " + text,
        fmt::format("\"{}\" is not a JSON Pointer ('~' must be followed by 0 or 1)", o.pointer));
  }
  try {
    (void)json(o.pointer).dump();  // a field name, as in the scene file, is UTF-8 text
  } catch (const json::exception&) {
    throw InputError("", "--set " + text, "the pointer is not UTF-8 text");
  }
  try {
    o.value = json::parse(value);
  } catch (const json::exception&) {
    throw InputError("", "--set " + text,
                     fmt::format("the value \"{}\" is not JSON (a string needs double quotes: "
                                 "{}='\"{}\"')",
                                 value, o.pointer, value));
  }
  return o;
}

std::vector<SceneOverride> parse_overrides(const std::vector<std::string>& texts) {
  if (texts.size() > kMaxOverrides)
    throw InputError("", "--set",
                     fmt::format("at most {} edits, got {}", kMaxOverrides, texts.size()));
  std::vector<SceneOverride> overrides;
  for (const std::string& t : texts) overrides.push_back(parse_override(t));
  return overrides;
}

void apply_overrides(json& document, const std::vector<SceneOverride>& overrides,
                     const std::string& file) {
  for (const SceneOverride& o : overrides) apply_one(document, o, file);
}

json read_scene_document(const std::string& path) {
  if (path.empty()) return read_document(default_scene_json(), "<default scene>");
  // The file's own problems (missing, a folder, unreadable): load_scene's message.
  std::error_code ec;
  std::ifstream probe(path, std::ios::binary);
  if (!probe || std::filesystem::is_directory(path, ec)) (void)load_scene(path);
  return read_document(read_file(path), path);
}

Scene scene_from_document(json document, const std::vector<SceneOverride>& overrides,
                          const std::string& path) {
  const std::string name = path.empty() ? "<default scene>" : path;
  apply_overrides(document, overrides, name);
  try {
    Scene scene = parse_scene(document.dump(), name);
    if (path.empty()) scene.path = "";  // scene.h: "" names the built-in default scene
    return scene;
  } catch (const InputError& e) {
    // Name the edit that made the scene wrong, when the loader's place is inside it or it
    // is inside the loader's place (a missing field is reported at its object).
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o) {
      const std::string& p = o->pointer;
      const std::string& q = e.place();
      const bool inside = q.rfind(p, 0) == 0 && (q.size() == p.size() || q[p.size()] == '/');
      const bool contains = !q.empty() && p.rfind(q, 0) == 0 && p[q.size()] == '/';
      if (inside || contains)
        throw InputError(e.file(), e.place(), fmt::format("{} (--set {})", e.problem(), o->text));
    }
    throw;
  }
}

Scene load_scene_with_overrides(const std::string& path,
                                const std::vector<SceneOverride>& overrides) {
  if (overrides.empty()) return path.empty() ? default_scene() : load_scene(path);
  return scene_from_document(read_scene_document(path), overrides, path);
}

std::string override_arguments(const std::vector<SceneOverride>& overrides) {
  std::string s;
  for (const SceneOverride& o : overrides) s += " --set " + shell_quote(o.text);
  return s;
}

}  // namespace rayster
