// scene_loader.cpp: JSON scene files (docs/scene-format.md is the reference for every field).
//
// Reading happens in two passes. The first (check_syntax) runs nlohmann's SAX parser only to
// place a syntax error at a line and column and to refuse duplicate keys, which the DOM parser
// would silently merge. The second walks the document with Node, a JSON value that knows its
// JSON path and offers typed, checked getters; every problem becomes one InputError naming the
// file, the JSON path and what is wrong. The scene is built in a local value and returned
// only when all of it was read.
#include "common/scene_loader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "common/error.h"
#include "common/input_file.h"
#include "common/obj_loader.h"
#include "common/ray_loader.h"
#include "common/scene_numbers.h"
#include "common/texture.h"

namespace rayster {

namespace {

namespace fs = std::filesystem;
// ordered_json keeps objects in file order, so materials keep the order they were written in.
using json = nlohmann::ordered_json;

// ---------------------------------------------------------------------------------------------
// Small helpers for messages.

// "a, b, c" from a list of names.
std::string join(const std::vector<std::string>& names, std::string_view separator = ", ") {
  std::string s;
  for (const auto& name : names) s += (s.empty() ? "" : std::string(separator)) + name;
  return s;
}

// One line: nested messages (tinyobjloader's warnings, say) must not break the one-line rule.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::string s;
  for (char c : text) {
    if (c == '\n')
      s += "; ";
    else if (c != '\r')
      s += c;
  }
  return s;
}

// A value as a message shows it: "-3", "the string \"640\"", "an array", "an object".
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string: {
      std::string text = v.dump();
      if (text.size() > 40) text = text.substr(0, 36) + "...\"";
      return "the string " + text;
    }
    default:
      return v.dump();  // numbers, true, false, null
  }
}

// ---------------------------------------------------------------------------------------------
// Pass 1: syntax errors with line and column, and duplicate keys with their JSON path.

// 1-based line and column (in bytes) of the byte at `index` in `text`.
std::string line_and_column(const std::string& text, std::size_t index) {
  index = std::min(index, text.size());
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + long(index), '\n');
  const std::size_t line_start = text.rfind('\n', index == 0 ? 0 : index - 1);
  const std::size_t column =
      (line_start == std::string::npos || index == 0) ? index + 1 : index - line_start;
  return fmt::format("line {}, column {}", line, column);
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at line 3,
// column 5: " prefix (we compute the place ourselves, from the byte offset).
std::string parse_problem(const std::string& what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0 && s.find("] ") != std::string::npos)
    s = s.substr(s.find("] ") + 2);
  if (s.rfind("parse error", 0) == 0 && s.find(": ") != std::string::npos)
    s = s.substr(s.find(": ") + 2);
  return s;
}

// Whether nlohmann's `last_token` is exactly one string or number token (it also reports runs
// of several tokens, and writes control characters as "<U+000A>").
bool whole_token(const std::string& t) {
  if (t.find("<U+") != std::string::npos) return false;
  const bool string = t.size() >= 2 && t.front() == '"' && t.find('"', 1) == t.size() - 1;
  const bool number = !t.empty() && t.find_first_not_of("0123456789+-.eE") == std::string::npos;
  return string || number;
}

class SyntaxCheck : public nlohmann::json_sax<json> {
 public:
  explicit SyntaxCheck(const std::string& file) : file_(file) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    Level& level = levels_.back();
    level.key = name;
    if (!level.keys.insert(name).second)
      throw InputError(file_, path(), fmt::format("duplicate field \"{}\"", name));
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& e) override {
    // `position` counts the bytes read, so the last byte read is at position - 1. When the
    // last token is a whole string or number (a key after a missing comma, a number too large),
    // the place is its first byte instead.
    std::size_t index = position == 0 ? 0 : position - 1;
    if (whole_token(last_token) && position >= last_token.size())
      index = position - last_token.size();
    throw InputError(file_, line_and_column(text_, index), parse_problem(e.what()));
  }

  void run(const std::string& text) {
    text_ = text;
    json::sax_parse(text, this, nlohmann::detail::input_format_t::json, /*strict*/ true,
                    /*ignore_comments*/ true);
  }

 private:
  struct Level {
    bool array = false;
    std::size_t count = 0;  // arrays: elements seen so far
    std::string key;        // objects: the current key
    std::set<std::string> keys;
  };

  bool value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().count;
    return true;
  }
  bool open(bool array) {
    value();
    levels_.push_back(Level{array, 0, "", {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }
  std::string path() const {
    std::string s;
    for (const Level& level : levels_)
      s += (level.array ? "/" + std::to_string(level.count - 1) : pointer_step(level.key));
    return s;
  }

  const std::string& file_;
  std::string text_;
  std::vector<Level> levels_;
};

json parse_json(const std::string& text, const std::string& file) {
  SyntaxCheck(file).run(text);
  try {
    return json::parse(text, nullptr, /*allow_exceptions*/ true, /*ignore_comments*/ true);
  } catch (const json::exception& e) {  // not reached: the syntax check refused it already
    throw InputError(file, "", parse_problem(e.what()));
  }
}

// ---------------------------------------------------------------------------------------------
// Pass 2: Node, a JSON value with its JSON path and typed getters that refuse bad values.

class Node {
 public:
  Node(const json& value, std::string path, const std::string& file)
      : value_(&value), path_(std::move(path)), file_(&file) {}

  const std::string& path() const { return path_; }
  const json& value() const { return *value_; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(*file_, path_, problem);
  }

  // --- objects
  // Refuses anything but an object whose fields are all in `known`.
  void expect_fields(std::initializer_list<std::string_view> known) const {
    expect_object();
    for (const auto& item : value_->items()) {
      bool found = false;
      for (std::string_view k : known) found = found || item.key() == k;
      if (!found) {
        std::vector<std::string> names(known.begin(), known.end());
        child(item.key())
            .fail(fmt::format("unknown field \"{}\" (known: {})", item.key(), join(names)));
      }
    }
  }
  std::optional<Node> field(std::string_view key) const {
    expect_object();
    const auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return child(key);
  }
  Node required(std::string_view key) const {
    if (auto node = field(key)) return *node;
    fail(fmt::format("missing field \"{}\"", key));
  }
  // The first of these fields that is present, else this node: where to report a problem
  // that involves fields which may have been left to their defaults.
  Node place_of(std::initializer_list<std::string_view> keys) const {
    for (std::string_view key : keys)
      if (auto node = field(key)) return *node;
    return *this;
  }
  std::vector<std::pair<std::string, Node>> members() const {
    expect_object();
    std::vector<std::pair<std::string, Node>> result;
    for (const auto& item : value_->items()) result.emplace_back(item.key(), child(item.key()));
    return result;
  }

  // --- arrays
  std::vector<Node> elements() const {
    if (!value_->is_array()) fail("expected an array, got " + describe(*value_));
    std::vector<Node> result;
    for (std::size_t i = 0; i < value_->size(); ++i)
      result.emplace_back((*value_)[i], path_ + "/" + std::to_string(i), *file_);
    return result;
  }

  // --- scalars
  // Any finite number that a float holds.
  float real() const {
    if (!value_->is_number()) fail("expected a number, got " + describe(*value_));
    const double d = value_->get<double>();
    if (!std::isfinite(d) || std::abs(d) > double(std::numeric_limits<float>::max()))
      fail(fmt::format("number {} is too large (a float holds at most {:g})", value_->dump(),
                       std::numeric_limits<float>::max()));
    // A denormal float loses precision and turns into infinity when divided by.
    if (d != 0.0 && std::abs(d) < double(std::numeric_limits<float>::min()))
      fail(
          fmt::format("number {} is too small for a float (use 0, or a magnitude of at least {:g})",
                      value_->dump(), std::numeric_limits<float>::min()));
    return float(d);
  }
  float positive() const {
    const float x = real();
    if (!(x > 0.0f)) fail("expected a positive number, got " + value_->dump());
    return x;
  }
  float non_negative() const {
    const float x = real();
    if (x < 0.0f) fail("expected a number >= 0, got " + value_->dump());
    return x;
  }
  float real_between(float lo, float hi) const {
    const float x = real();
    if (x < lo || x > hi)
      fail(fmt::format("expected a number from {} to {}, got {}", lo, hi, value_->dump()));
    return x;
  }
  int integer(int lo, int hi) const {
    if (!value_->is_number()) fail("expected an integer, got " + describe(*value_));
    const double d = value_->get<double>();
    if (d != std::floor(d)) fail("expected an integer, got " + value_->dump());
    if (d < lo && lo == 1) fail("expected a positive integer, got " + value_->dump());
    if (d < lo || d > hi)
      fail(fmt::format("expected an integer from {} to {}, got {}", lo, hi, value_->dump()));
    return int(d);
  }
  bool boolean() const {
    if (!value_->is_boolean()) fail("expected true or false, got " + describe(*value_));
    return value_->get<bool>();
  }
  std::string string() const {
    if (!value_->is_string()) fail("expected a string, got " + describe(*value_));
    return value_->get<std::string>();
  }
  std::string non_empty_string() const {
    std::string s = string();
    if (s.empty()) fail("expected a non-empty string");
    return s;
  }
  // One of a few words, as the index into `choices`.
  std::size_t choice(std::initializer_list<std::string_view> choices) const {
    const std::string s = string();
    std::vector<std::string> quoted;
    for (std::string_view c : choices) {
      if (s == c) return quoted.size();
      quoted.push_back(fmt::format("\"{}\"", c));
    }
    fail(fmt::format("expected one of {}, got \"{}\"", join(quoted), s));
  }

  // --- vectors (`what` names the components for messages: "x, y, z")
  std::vector<float> numbers(std::size_t min, std::size_t max, std::string_view what) const {
    const std::string count = min == max ? std::to_string(min) : fmt::format("{} or {}", min, max);
    if (!value_->is_array())
      fail(fmt::format("expected an array of {} numbers ({}), got {}", count, what,
                       describe(*value_)));
    if (value_->size() < min || value_->size() > max)
      fail(fmt::format("expected {} numbers ({}), got {}", count, what, value_->size()));
    std::vector<float> result;
    for (const Node& element : elements()) result.push_back(element.real());
    return result;
  }
  vec3 vector3() const {
    const auto v = numbers(3, 3, "x, y, z");
    return vec3(v[0], v[1], v[2]);
  }
  vec3 non_zero_vector3() const {
    const vec3 v = vector3();
    if (v == vec3(0.0f)) fail("expected a non-zero vector, got (0, 0, 0)");
    return v;
  }
  vec4 vector4() const {
    const auto v = numbers(4, 4, "x, y, z, w");
    return vec4(v[0], v[1], v[2], v[3]);
  }
  vec4 color() const {  // alpha 1 when only r, g, b are given
    const auto v = numbers(3, 4, "r, g, b or r, g, b, a");
    return vec4(v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f);
  }
  vec3 color3() const {
    const auto v = numbers(3, 3, "r, g, b");
    return vec3(v[0], v[1], v[2]);
  }

 private:
  void expect_object() const {
    if (!value_->is_object()) fail("expected an object, got " + describe(*value_));
  }
  Node child(std::string_view key) const {
    return Node(*value_->find(key), path_ + pointer_step(key), *file_);
  }

  const json* value_;
  std::string path_;
  const std::string* file_;
};

// ---------------------------------------------------------------------------------------------
// The sections of a scene file, one function each, in the order of docs/scene-format.md.

ImageSettings read_image(const Node& n) {
  n.expect_fields({"width", "height", "background"});
  ImageSettings image;
  if (auto v = n.field("width")) image.width = v->integer(1, kMaxImageSide);
  if (auto v = n.field("height")) image.height = v->integer(1, kMaxImageSide);
  if (auto v = n.field("background")) image.background = v->color3();
  const long long pixels = (long long)image.width * image.height;
  if (pixels > kMaxImagePixels)
    n.fail(fmt::format("{} x {} = {} pixels is over the limit of {} pixels", image.width,
                       image.height, pixels, kMaxImagePixels));
  return image;
}

CameraSettings read_camera(const Node& n) {
  n.expect_fields({"eye", "center", "up", "fovy", "near", "far"});
  CameraSettings c;
  if (auto v = n.field("eye")) c.eye = v->vector3();
  if (auto v = n.field("center")) c.center = v->vector3();
  if (auto v = n.field("up")) c.up = v->vector3();
  if (auto v = n.field("fovy")) {
    c.fovy = v->real();
    if (!(c.fovy > 0.0f && c.fovy < 180.0f))
      v->fail(fmt::format("expected an angle between 0 and 180 degrees (both excluded), got {}",
                          c.fovy));
  }
  if (auto v = n.field("near")) c.near = v->positive();
  if (auto v = n.field("far")) c.far = v->positive();
  if (c.near >= c.far)
    n.place_of({"far", "near"})
        .fail(fmt::format("near ({}) must be less than far ({})", c.near, c.far));
  const vec3 view = c.center - c.eye;
  if (view == vec3(0.0f))
    n.place_of({"center", "eye"})
        .fail(fmt::format("center equals eye {}: the camera has no view "
                          "direction",
                          to_string(c.eye)));
  if (c.up == vec3(0.0f)) n.place_of({"up"}).fail("up must not be the zero vector");
  // In double, so that tiny vectors do not underflow: |up x view| small against |up| |view|.
  const glm::dvec3 up(c.up), dir(view);
  if (glm::length(glm::cross(up, dir)) <= 1e-6 * glm::length(up) * glm::length(dir))
    n.place_of({"up"}).fail(
        fmt::format("up {} is parallel to the view direction {} (eye to "
                    "center)",
                    to_string(c.up), to_string(view)));
  return c;
}

LightModel read_light_model(const Node& n) {
  n.expect_fields({"ambient", "local_viewer", "two_side"});
  LightModel m;
  if (auto v = n.field("ambient")) m.ambient = v->color();
  if (auto v = n.field("local_viewer")) m.local_viewer = v->boolean();
  if (auto v = n.field("two_side")) m.two_side = v->boolean();
  return m;
}

void read_attenuation(const Node& n, Light& l) {
  if (auto v = n.field("constant_attenuation")) l.constant_attenuation = v->non_negative();
  if (auto v = n.field("linear_attenuation")) l.linear_attenuation = v->non_negative();
  if (auto v = n.field("quadratic_attenuation")) l.quadratic_attenuation = v->non_negative();
  if (l.constant_attenuation == 0.0f && l.linear_attenuation == 0.0f &&
      l.quadratic_attenuation == 0.0f)
    n.fail(
        "constant_attenuation, linear_attenuation and quadratic_attenuation are all 0 "
        "(attenuation would divide by zero)");
}

void read_spot(const Node& n, Light& l) {
  if (auto v = n.field("spot_direction")) l.spot_direction = v->non_zero_vector3();
  if (auto v = n.field("spot_cutoff")) {
    l.spot_cutoff = v->real();
    if (l.spot_cutoff != 180.0f && !(l.spot_cutoff >= 0.0f && l.spot_cutoff <= 90.0f))
      v->fail(fmt::format("expected 180 (no spot) or an angle from 0 to 90 degrees, got {}",
                          l.spot_cutoff));
  }
  if (auto v = n.field("spot_exponent")) l.spot_exponent = v->real_between(0.0f, 128.0f);
}

// lecture 10: a glLightfv block, field by field
Light read_light(const Node& n) {
  n.expect_fields({"name", "position", "ambient", "diffuse", "specular", "constant_attenuation",
                   "linear_attenuation", "quadratic_attenuation", "spot_direction", "spot_cutoff",
                   "spot_exponent", "frame"});
  Light l;
  if (auto v = n.field("name")) l.name = v->string();
  if (auto v = n.field("position")) {
    l.position = v->vector4();
    if (l.position.w == 0.0f && vec3(l.position) == vec3(0.0f))
      v->fail("a directional light (w = 0) needs a non-zero direction x, y, z");
  }
  if (auto v = n.field("ambient")) l.ambient = v->color();
  if (auto v = n.field("diffuse")) l.diffuse = v->color();
  if (auto v = n.field("specular")) l.specular = v->color();
  read_attenuation(n, l);
  read_spot(n, l);
  if (auto v = n.field("frame"))
    l.frame = v->choice({"world", "eye"}) == 0 ? LightFrame::World : LightFrame::Eye;
  return l;
}

// Shapes: one reader per type, with the parameters of the matching struct in shapes.h.
void read_size(const Node& n, std::string_view key, float& out) {
  if (auto v = n.field(key)) out = v->positive();
}
void read_count(const Node& n, std::string_view key, int& out, int min,
                int max = kMaxShapeSegments) {
  if (auto v = n.field(key)) out = v->integer(min, max);
}
void read_flag(const Node& n, std::string_view key, bool& out) {
  if (auto v = n.field(key)) out = v->boolean();
}

ShapeSpec read_sphere(const Node& n) {
  n.expect_fields({"type", "radius", "slices", "stacks"});
  SphereShape s;
  read_size(n, "radius", s.radius);
  read_count(n, "slices", s.slices, 3);
  read_count(n, "stacks", s.stacks, 2);
  return s;
}
ShapeSpec read_cube(const Node& n) {
  n.expect_fields({"type", "size", "divisions"});
  CubeShape s;
  read_size(n, "size", s.size);
  read_count(n, "divisions", s.divisions, 1);
  return s;
}
ShapeSpec read_plane(const Node& n) {
  n.expect_fields({"type", "size", "divisions"});
  PlaneShape s;
  read_size(n, "size", s.size);
  read_count(n, "divisions", s.divisions, 1);
  return s;
}
ShapeSpec read_cylinder(const Node& n) {
  n.expect_fields({"type", "radius", "height", "slices", "stacks", "caps"});
  CylinderShape s;
  read_size(n, "radius", s.radius);
  read_size(n, "height", s.height);
  read_count(n, "slices", s.slices, 3);
  read_count(n, "stacks", s.stacks, 1);
  read_flag(n, "caps", s.caps);
  return s;
}
ShapeSpec read_cone(const Node& n) {
  n.expect_fields({"type", "radius", "height", "slices", "stacks", "cap"});
  ConeShape s;
  read_size(n, "radius", s.radius);
  read_size(n, "height", s.height);
  read_count(n, "slices", s.slices, 3);
  read_count(n, "stacks", s.stacks, 1);
  read_flag(n, "cap", s.cap);
  return s;
}
ShapeSpec read_torus(const Node& n) {
  n.expect_fields({"type", "major_radius", "minor_radius", "rings", "sides"});
  TorusShape s;
  read_size(n, "major_radius", s.major_radius);
  read_size(n, "minor_radius", s.minor_radius);
  read_count(n, "rings", s.rings, 3);
  read_count(n, "sides", s.sides, 3);
  if (s.minor_radius >= s.major_radius)  // a horn or spindle torus passes through itself
    n.place_of({"minor_radius", "major_radius"})
        .fail(fmt::format("minor_radius ({}) must be less than major_radius ({})", s.minor_radius,
                          s.major_radius));
  return s;
}
ShapeSpec read_teapot(const Node& n) {
  n.expect_fields({"type", "size", "subdivisions"});
  TeapotShape s;
  read_size(n, "size", s.size);
  read_count(n, "subdivisions", s.subdivisions, 1, kMaxTeapotSubdivisions);
  return s;
}

ShapeSpec read_shape(const Node& n) {
  using Reader = ShapeSpec (*)(const Node&);
  static const std::vector<std::pair<std::string, Reader>> readers = {
      {"sphere", read_sphere},     {"cube", read_cube}, {"plane", read_plane},
      {"cylinder", read_cylinder}, {"cone", read_cone}, {"torus", read_torus},
      {"teapot", read_teapot}};
  std::vector<std::string> known;
  for (const auto& [type, reader] : readers) known.push_back(type);
  const auto type = n.field("type");
  if (!type) n.fail(fmt::format("missing field \"type\" (one of {})", join(known)));
  const std::string name = type->string();
  for (const auto& [type_name, reader] : readers)
    if (type_name == name) return reader(n);
  type->fail(fmt::format("unknown shape type \"{}\" (known: {})", name, join(known)));
}

// Transforms: each entry is one OpenGL matrix call; the list is multiplied left to right, so
// the last entry acts on the vertices first (model = M0 * M1 * ... * Mn).
mat4 read_rotate(const Node& n) {
  n.expect_fields({"angle", "axis"});
  const float angle = n.required("angle").real();
  const Node axis_node = n.required("axis");
  const vec3 axis = axis_node.vector3();
  if (axis == vec3(0.0f)) axis_node.fail("the rotation axis must not be the zero vector");
  return glm::rotate(mat4(1.0f), glm::radians(angle), glm::normalize(axis));  // glRotatef
}

mat4 read_scale(const Node& n) {
  const vec3 s = n.vector3();
  if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
    n.fail(fmt::format("scale factors must be non-zero (a flat object has no normals), got {}",
                       to_string(s)));
  return glm::scale(mat4(1.0f), s);  // glScalef
}

mat4 read_matrix(const Node& n) {
  const auto v = n.numbers(16, 16, "column-major, as glMultMatrixf");
  const mat4 m = glm::make_mat4(v.data());
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
    n.fail(
        fmt::format("the matrix must be affine: elements 3, 7, 11, 15 (its last row) must be "
                    "0, 0, 0, 1, got {}, {}, {}, {} (the list is column-major: a "
                    "translation goes in elements 12, 13, 14)",
                    v[3], v[7], v[11], v[15]));
  if (glm::determinant(mat3(m)) == 0.0f) n.fail("the matrix is singular (determinant 0)");
  return m;
}

mat4 read_transform_entry(const Node& n) {
  n.expect_fields({"translate", "rotate", "scale", "matrix"});
  if (n.value().size() != 1) {
    std::vector<std::string> keys;
    for (const auto& [key, node] : n.members()) keys.push_back(key);
    n.fail(
        fmt::format("a transform entry has exactly one of translate, rotate, scale, matrix; "
                    "this one has {}",
                    keys.empty() ? "none" : join(keys, " and ")));
  }
  if (auto v = n.field("translate")) return glm::translate(mat4(1.0f), v->vector3());
  if (auto v = n.field("rotate")) return read_rotate(*v);
  if (auto v = n.field("scale")) return read_scale(*v);
  return read_matrix(n.required("matrix"));
}

mat4 read_transform(const Node& n) {
  mat4 model(1.0f);
  for (const Node& entry : n.elements()) model = model * read_transform_entry(entry);
  return model;
}

// The reading of one scene: the file, its folder (for relative paths) and what was read so far.
class SceneReader {
 public:
  explicit SceneReader(const std::string& file)
      : file_(file), folder_(fs::path(file).parent_path()) {}

  Scene read(const Node& root) {
    root.expect_fields({"image", "camera", "light_model", "lights", "materials", "objects"});
    Scene scene;
    scene.path = file_;
    if (auto v = root.field("image")) scene.image = read_image(*v);
    const auto camera_node = root.field("camera");
    if (camera_node) scene.camera = read_camera(*camera_node);
    // Numbers that are each in range can still overflow in the matrices and rays built from
    // them (common/scene_numbers.h).
    if (auto problem = camera_problem(scene.camera, scene.image.width, scene.image.height))
      (camera_node ? *camera_node : root).fail(*problem);
    const Camera camera(scene.camera, scene.image.width, scene.image.height);
    if (auto v = root.field("light_model")) {
      scene.light_model = read_light_model(*v);
      if (auto problem = color_problem(scene.light_model.ambient))
        v->place_of({"ambient"}).fail(*problem);
    }
    if (auto v = root.field("lights"))
      for (const Node& light : v->elements()) {
        scene.lights.push_back(read_light(light));
        if (auto problem = light_problem(scene.lights.back(), camera)) light.fail(*problem);
      }
    scene.materials = read_materials(root.field("materials"));
    read_objects(root, scene);
    return scene;
  }

 private:
  // A path from the scene file, resolved against the scene's folder; refused when no file is
  // there. `what` is "mesh" or "texture".
  std::string resolve(const Node& n, std::string_view what) const {
    const std::string written = n.non_empty_string();
    const fs::path resolved = (folder_ / written).lexically_normal();
    std::error_code ec;
    if (!fs::exists(resolved, ec))
      n.fail(fmt::format("{} file not found: \"{}\" (looked for {})", what, written,
                         resolved.string()));
    if (fs::is_directory(resolved, ec))
      n.fail(fmt::format("{} \"{}\" is a folder, not a file", what, written));
    if (fs::status(resolved, ec).type() != fs::file_type::regular)
      n.fail(fmt::format("{} \"{}\" is not a regular file (a device, a FIFO or a socket)", what,
                         written));
    return resolved.string();
  }

  std::shared_ptr<const Texture> texture(const Node& n) {
    const std::string path = resolve(n, "texture");
    auto& cached = textures_[path];  // materials that name the same file share one texture
    if (!cached) {
      try {
        cached = Texture::load(path);
      } catch (const InputError& e) {
        n.fail(fmt::format("cannot read texture \"{}\": {}", n.string(), one_line(e.what())));
      }
    }
    return cached;
  }

  Material read_material(const std::string& name, const Node& n) {
    n.expect_fields(
        {"emission", "ambient", "diffuse", "specular", "shininess", "texture", "texture_filter"});
    Material m;
    m.name = name;
    for (auto [field, color] :
         {std::pair{"emission", &m.emission}, std::pair{"ambient", &m.ambient},
          std::pair{"diffuse", &m.diffuse}, std::pair{"specular", &m.specular}})
      if (auto v = n.field(field)) {
        *color = v->color();
        if (auto problem = color_problem(*color)) v->fail(*problem);
      }
    if (auto v = n.field("shininess")) m.shininess = v->real_between(0.0f, 128.0f);
    if (auto v = n.field("texture")) m.texture = texture(*v);
    if (auto v = n.field("texture_filter"))
      m.texture_filter = v->choice({"nearest", "bilinear"}) == 0 ? TextureFilter::Nearest
                                                                 : TextureFilter::Bilinear;
    return m;
  }

  // Index 0 is the default material (OpenGL's defaults), unless the file defines "default",
  // which then takes its place; the others follow in file order.
  std::vector<Material> read_materials(const std::optional<Node>& n) {
    std::vector<Material> materials(1);
    materials[0].name = "default";
    if (!n) return materials;
    if (!n->value().is_object())
      n->fail("expected an object mapping names to materials, got " + describe(n->value()));
    for (const auto& [name, node] : n->members()) {
      if (name.empty()) node.fail("a material needs a non-empty name");
      Material m = read_material(name, node);
      if (name == "default")
        materials[0] = std::move(m);
      else
        materials.push_back(std::move(m));
    }
    return materials;
  }

  // Only the scene's own materials have names an object can use; those read from an OBJ's .mtl
  // follow them in Scene::materials.
  int material_index(const Node& n, const std::vector<Material>& materials) const {
    const std::string name = n.string();
    std::vector<std::string> defined;
    for (std::size_t i = 0; i < materials.size() && materials[i].source.empty(); ++i) {
      if (materials[i].name == name) return int(i);
      defined.push_back(fmt::format("\"{}\"", materials[i].name));
    }
    n.fail(fmt::format("undefined material \"{}\" (defined: {})", name, join(defined)));
  }

  // A shape object: the built-in shape, tessellated once here for both renderers.
  static void read_shape_object(const Node& n, Object& object) {
    const ShapeSpec spec = read_shape(n);
    try {
      object.mesh = tessellate(spec);
    } catch (const InputError& e) {  // not reached within the limits checked by read_shape
      n.fail(one_line(e.what()));
    }
    object.source = to_string(spec);
    object.name = shape_type_name(spec);
  }

  // An OBJ material into Scene::materials (once per .mtl and name, however many objects use it),
  // its texture read through the scene's cache; its warnings into the scene's. Returns its index.
  int add_obj_material(const ObjMaterial& om, const std::string& place, Scene& scene) {
    const auto key = std::make_pair(om.mtl_path, om.material.name);
    if (const auto it = obj_materials_.find(key); it != obj_materials_.end()) return it->second;
    Material m = om.material;
    m.source = om.mtl_path;
    if (!om.used.empty()) m.notes.push_back("used: " + join(om.used));
    if (!om.ignored.empty()) m.notes.push_back("ignored: " + join(om.ignored));
    std::vector<std::string> warnings = om.warnings;
    if (!om.texture_path.empty()) {
      auto& cached = textures_[om.texture_path];
      if (!cached) {
        try {
          cached = Texture::load(om.texture_path);
        } catch (const InputError& e) {
          warnings.push_back(fmt::format("map_Kd {} cannot be read ({}); drawn without it",
                                         om.texture_path, one_line(e.what())));
        }
      }
      m.texture = cached;
    }
    for (const std::string& w : warnings) {
      m.notes.push_back("warning: " + w);
      scene.warnings.push_back(
          fmt::format("{}: material \"{}\" of {}: {}", place, m.name, om.mtl_path, w));
    }
    scene.materials.push_back(std::move(m));
    const int index = int(scene.materials.size() - 1);
    obj_materials_.emplace(key, index);
    return index;
  }

  // A mesh object: the OBJ file, with load_obj_model's own message re-wrapped to add the JSON
  // place. A file of several usemtl materials becomes one object per material, "NAME[material]",
  // in the order the materials are first used (docs/scene-format.md, "OBJ meshes").
  std::vector<Object> read_mesh_objects(const Node& n, Scene& scene) {
    const Node mesh = *n.field("mesh");
    const std::string path = resolve(mesh, "mesh");
    ObjModel model;
    try {
      model = load_obj_model(path);
    } catch (const InputError& e) {
      mesh.fail(fmt::format("cannot load mesh \"{}\": {}", mesh.string(), one_line(e.what())));
    }
    const auto name = n.field("name");
    const auto material = n.field("material");
    const std::string base = name ? name->string() : fs::path(mesh.string()).stem().string();
    const int scene_material = material ? material_index(*material, scene.materials) : -1;
    for (const std::string& w : model.warnings)
      scene.warnings.push_back(fmt::format("{}: {}: {}", mesh.path(), mesh.string(), w));
    if (scene_material >= 0 && !model.materials.empty())
      scene.warnings.push_back(fmt::format(
          "{}: the scene's material \"{}\" wins over the {} material{} of {}'s mtllib",
          material->path(), scene.materials[std::size_t(scene_material)].name,
          model.materials.size(), model.materials.size() == 1 ? "" : "s", mesh.string()));
    if (scene_material < 0)
      for (std::size_t m = 0; m < model.materials.size(); ++m) {
        const auto uses = [&](const ObjGroup& g) { return g.material == int(m); };
        if (std::none_of(model.groups.begin(), model.groups.end(), uses))
          scene.warnings.push_back(fmt::format(
              "{}: {}: material \"{}\" of {} is used by no face", mesh.path(), mesh.string(),
              model.materials[m].material.name, model.materials[m].mtl_path));
      }
    std::vector<Object> objects;
    const bool split = model.groups.size() > 1;
    for (ObjGroup& group : model.groups) {
      if (group.mesh.triangle_count() == 0)  // never: every face has at least one triangle
        mesh.fail(fmt::format("mesh \"{}\" has no triangles", mesh.string()));
      Object object;
      object.mesh = std::move(group.mesh);
      object.name = split ? fmt::format("{}[{}]", base, group.material_name) : base;
      object.source = split ? fmt::format("{}, {}", mesh.string(), group.summary) : mesh.string();
      if (scene_material >= 0)
        object.material = scene_material;
      else if (group.material >= 0)
        object.material =
            add_obj_material(model.materials[std::size_t(group.material)], mesh.path(), scene);
      objects.push_back(std::move(object));
    }
    return objects;
  }

  std::vector<Object> read_object(const Node& n, Scene& scene) {
    n.expect_fields({"name", "material", "shape", "mesh", "transform"});
    const auto shape = n.field("shape");
    const auto mesh = n.field("mesh");
    if (bool(shape) == bool(mesh))
      n.fail(fmt::format("an object needs exactly one of \"shape\" and \"mesh\"; this one has {}",
                         shape ? "both" : "neither"));
    std::vector<Object> objects;
    if (shape) {
      objects.emplace_back();
      read_shape_object(*shape, objects[0]);
      if (auto v = n.field("name")) objects[0].name = v->string();
      if (auto v = n.field("material")) objects[0].material = material_index(*v, scene.materials);
    } else {
      objects = read_mesh_objects(n, scene);
    }
    if (auto v = n.field("transform")) {
      const mat4 model = read_transform(*v);
      for (Object& object : objects) object.model = model;
    }
    return objects;
  }

  void read_objects(const Node& root, Scene& scene) {
    const auto n = root.field("objects");
    if (!n) root.fail("a scene needs at least one object: there is no \"objects\" array");
    for (const Node& entry : n->elements())
      for (Object& object : read_object(entry, scene)) {
        if (auto problem = transform_problem(object.model, object.mesh))
          entry.place_of({"transform"}).fail(*problem);
        scene.objects.push_back(std::move(object));
      }
    if (scene.objects.empty()) n->fail("a scene needs at least one object: \"objects\" is empty");
  }

  const std::string& file_;
  fs::path folder_;
  std::map<std::string, std::shared_ptr<const Texture>> textures_;
  std::map<std::pair<std::string, std::string>, int> obj_materials_;  // (.mtl, name) -> index
};

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& path) {
  if (is_ray_scene(path, json_text))  // a Trace-project .ray file (docs/ray-format.md)
    return parse_ray_scene(json_text, path, ray_import_defaults());
  const json document = parse_json(json_text, path);
  return SceneReader(path).read(Node(document, "", path));
}

Scene load_scene(const std::string& path) {
  Scene scene = parse_scene(read_regular_file(path, "file", kMaxSceneFileBytes), path);
  if (scene.ray_import) fmt::print(stderr, "{}", scene.ray_import->warning_lines(path));
  return scene;
}

Scene default_scene() {
  Scene scene = parse_scene(default_scene_json(), "<default scene>");
  scene.path = "";  // scene.h: "" names the built-in default scene
  return scene;
}

std::string pointer_step(std::string_view key) {
  return (nlohmann::json::json_pointer() / std::string(key)).to_string();
}

}  // namespace rayster
