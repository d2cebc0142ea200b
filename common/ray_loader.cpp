// ray_loader.cpp: the meaning of a .ray file's tree (ray_syntax.h) as a Scene.
//
// docs/ray-format.md is the reference: how each element and field maps onto the scene model,
// the tessellation chosen for each primitive, the dialect differences and the table of what is
// approximated. Reading happens in two steps: the dialect is chosen from the syntax (unless
// --ray-dialect names it), then the top-level entries are read in file order, each primitive
// becoming one Object with the transforms above it multiplied in (parent x own).
#include "common/ray_loader.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string_view>
#include <tuple>

#include "common/error.h"
#include "common/ray_syntax.h"
#include "common/scene_numbers.h"
#include "common/shapes.h"
#include "common/texture.h"

namespace rayster {

std::string to_string(RayDialect d) {
  switch (d) {
    case RayDialect::Auto:
      return "auto";
    case RayDialect::G1:
      return "g1";
    case RayDialect::G2UW:
      return "g2-uw";
    case RayDialect::G2UT:
      return "g2-ut";
  }
  return "?";
}

RayDialect parse_ray_dialect(const std::string& text, const std::string& option) {
  for (RayDialect d : {RayDialect::Auto, RayDialect::G1, RayDialect::G2UW, RayDialect::G2UT})
    if (text == to_string(d)) return d;
  throw InputError("", option, fmt::format("expected auto, g1, g2-uw or g2-ut, got \"{}\"", text));
}

RayImportOptions& ray_import_defaults() {
  static RayImportOptions options;
  return options;
}

bool is_ray_scene(const std::string& path, const std::string& text) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".ray" || starts_with_ray_header(text);
}

namespace {

namespace fs = std::filesystem;
using Kind = RayValue::Kind;

const char* dialect_title(RayDialect d) {
  switch (d) {
    case RayDialect::G1:
      return "G1 (the older dictionary parser)";
    case RayDialect::G2UW:
      return "G2-UW (the tokenizer parser, UW CSE 457 2013)";
    case RayDialect::G2UT:
      return "G2-UT (the tokenizer parser, UT CS354/CS384G)";
    case RayDialect::Auto:
      break;
  }
  return "auto";
}

// ---------------------------------------------------------------------------------------------
// Choosing the dialect from the syntax (docs/ray-format.md, "Dialects").

struct Evidence {
  std::vector<std::string> g1, g2, uw;  // "top-level `material {` (line 3)"

  void add(std::vector<std::string>& to, const std::string& what, RayPos pos) {
    to.push_back(fmt::format("{} (line {})", what, pos.line));
  }

  void scan(const std::vector<RayField>& fields, std::string_view block, bool top) {
    for (const RayField& f : fields) {
      if (top && f.key == "material")
        add(f.equals ? g2 : g1, f.equals ? "top-level `material = {`" : "top-level `material {`",
            f.pos);
      if (f.key.empty()) add(g2, "a `{ ... }` group", f.pos);
      if (f.key == "quaternion") add(g1, "`quaternion`", f.pos);
      if (f.key == "quaternian") add(g2, "`quaternian`", f.pos);
      if (f.key == "gennormals")
        add(f.has_value ? g1 : g2, f.has_value ? "`gennormals = ...`" : "bare `gennormals;`",
            f.pos);
      if (f.key == "name" && block == "material")
        add(f.equals ? g1 : g2, f.equals ? "`name = ...` in a material" : "`name x` in a material",
            f.pos);
      if (top && f.key == "ambient_light") add(g2, "`ambient_light`", f.pos);
      if (f.key.find("attenuation_coeff") != std::string::npos)
        add(g2, fmt::format("`{}`", f.key), f.pos);
      if (f.key == "look_at" || f.key == "texture_uv") add(uw, fmt::format("`{}`", f.key), f.pos);
      if (f.key == "capped" && block == "cylinder") add(uw, "`capped` on a cylinder", f.pos);
      if (f.has_value) scan(f.value, f.key);
    }
  }
  void scan(const RayValue& v, std::string_view owner) {
    if (v.is(Kind::Block)) scan(v.fields, owner, false);
    if (v.is(Kind::Call)) scan(v.items[0], v.text);
    if (v.is(Kind::Tuple)) {
      // A large list of numbers (a mesh's points) holds no syntax worth a look.
      if (!v.items.empty() && v.items[0].is(Kind::Tuple) && !v.items[0].items.empty() &&
          v.items[0].items[0].is(Kind::Number))
        return;
      for (const RayValue& item : v.items) {
        if (item.is(Kind::Block) &&
            (owner == "translate" || owner == "scale" || owner == "rotate" || owner == "transform"))
          add(g2, "a `{ ... }` group", item.pos);
        scan(item, owner);
      }
    }
  }
};

std::string first_few(const std::vector<std::string>& items, std::size_t n = 3) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < n; ++i) s += (i ? ", " : "") + items[i];
  if (items.size() > n) s += fmt::format(", +{} more", items.size() - n);
  return s;
}

std::pair<RayDialect, std::string> choose_dialect(const RaySyntax& syntax) {
  Evidence e;
  if (!syntax.header_first) e.g2.push_back("text before the header (line 1)");
  if (std::abs(syntax.version - 1.0) > 1e-9)
    e.add(e.g2, fmt::format("version {}", syntax.version), syntax.version_pos);
  for (const RayPos& p : syntax.missing_semicolons) e.add(e.g2, "a field without `;`", p);
  e.scan(syntax.top, "", true);
  if (!e.g1.empty() && e.g1.size() >= e.g2.size() + e.uw.size()) {
    std::string why = "G1 syntax: " + first_few(e.g1);
    if (!e.g2.empty()) why += "; outweighs the G2 syntax: " + first_few(e.g2);
    return {RayDialect::G1, why};
  }
  std::string why;
  if (!e.g2.empty() || !e.uw.empty())
    why = "G2 syntax: " + first_few(e.g2.empty() ? e.uw : e.g2);
  else
    why = "no syntax particular to either generation; G2 (the later skeleton) by default";
  if (!e.g1.empty()) why += "; outweighs the G1 syntax: " + first_few(e.g1);
  if (!e.uw.empty()) return {RayDialect::G2UW, why + "; UW-only fields: " + first_few(e.uw)};
  return {RayDialect::G2UT,
          why + "; no UW-only field (look_at, texture_uv, cylinder capped), so G2-UT"};
}

// ---------------------------------------------------------------------------------------------
// A Trace material (docs/ray-format.md, "Materials"): every colour field may be a texture map.

struct TraceMaterial {
  vec3 ke{0.0f}, ka{0.0f}, ks{0.0f}, kd{0.0f}, kr{0.0f}, kt{0.0f};
  float shininess = 0.0f, index = 1.0f;
  std::string diffuse_map;                 // resolved path ("" when none or not found)
  std::shared_ptr<const Texture> texture;  // diffuse_map's image (null if unreadable)
  std::vector<std::string> ignored_maps;   // fields given as maps the model cannot use
  std::string name;                        // a named material's name
};

bool same(const Material& a, const Material& b) {
  return a.emission == b.emission && a.ambient == b.ambient && a.diffuse == b.diffuse &&
         a.specular == b.specular && a.shininess == b.shininess && a.texture == b.texture &&
         a.texture_filter == b.texture_filter;
}

std::string describe(const RayValue& v) {
  switch (v.kind) {
    case Kind::Number:
      return fmt::format("the number {}", v.number);
    case Kind::Word:
      return fmt::format("the word \"{}\"", v.text);
    case Kind::String:
      return fmt::format("the string \"{}\"", v.text);
    case Kind::Tuple:
      return fmt::format("a list of {}", v.items.size());
    case Kind::Block:
      return "a { } block";
    case Kind::Call:
      return fmt::format("\"{}\" followed by {}", v.text,
                         v.items[0].is(Kind::Block) ? "a block" : "a list");
  }
  return "?";
}

bool is_primitive(std::string_view k) {
  return k == "sphere" || k == "box" || k == "square" || k == "cylinder" || k == "cone" ||
         k == "trimesh" || k == "polymesh";
}
bool is_transform(std::string_view k) {
  return k == "translate" || k == "scale" || k == "rotate" || k == "transform";
}
bool is_top_only(std::string_view k) {
  return k == "camera" || k == "ambient_light" || k == "point_light" || k == "directional_light";
}

// The shapes' frame has its axis along +y; Trace's cylinder and cone stand on z = 0 along +z.
// Exact quarter turns about x (glm::rotate would leave 6e-17 where 0 belongs).
mat4 y_to_z() {  // +y -> +z, +z -> -y
  mat4 m(1.0f);
  m[1] = vec4(0.0f, 0.0f, 1.0f, 0.0f);
  m[2] = vec4(0.0f, -1.0f, 0.0f, 0.0f);
  return m;
}
mat4 y_to_minus_z() {  // +y -> -z, +z -> +y
  mat4 m(1.0f);
  m[1] = vec4(0.0f, 0.0f, -1.0f, 0.0f);
  m[2] = vec4(0.0f, 1.0f, 0.0f, 0.0f);
  return m;
}
mat4 lift(float dz) {
  return glm::translate(mat4(1.0f), vec3(0.0f, 0.0f, dz));
}

// ---------------------------------------------------------------------------------------------

class RayReader {
 public:
  RayReader(const std::string& file, const RayImportOptions& options)
      : file_(file), folder_(fs::path(file).parent_path()), options_(options) {}

  Scene read(const RaySyntax& syntax) {
    report_ = std::make_shared<RayImport>();
    report_->version = syntax.version;
    if (options_.dialect == RayDialect::Auto) {
      std::tie(dialect_, report_->reason) = choose_dialect(syntax);
      report_->reason = "auto: " + report_->reason;
    } else {
      dialect_ = options_.dialect;
      report_->reason = "given by --ray-dialect " + to_string(dialect_);
    }
    report_->dialect = dialect_;
    report_->shininess_scale = g1() ? 128.0f : 1.0f;

    scene_.path = file_;
    scene_.materials.clear();
    Material zero = to_material(TraceMaterial{}, "default");
    scene_.materials.push_back(zero);
    scene_.light_model.ambient = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    scene_.light_model.local_viewer = true;  // Trace's V is the true direction to the eye
    scene_.light_model.two_side = true;      // Trace shades both sides of a surface

    TraceMaterial current;
    for (const RayField& f : syntax.top) top_entry(f, current);
    if (scene_.objects.empty())
      throw InputError(file_, "",
                       "the scene has no geometry (sphere, box, square, cylinder, cone, trimesh)");
    finish_camera();
    check_numbers();
    global_notes();
    if (!g1() && shininess_seen_ && max_shininess_ <= 1.0f && max_shininess_ > 0.0f)
      report_->suggestion =
          "every shininess in the file is at most 1, as G1-era files store it (scaled by 128 by "
          "their solutions); read as raw exponents they give an almost flat highlight: "
          "--ray-dialect g1 reads them x128";
    scene_.ray_import = report_;
    return std::move(scene_);
  }

 private:
  bool g1() const { return dialect_ == RayDialect::G1; }

  [[noreturn]] void fail(RayPos pos, const std::string& problem) const {
    throw InputError(file_, to_string(pos), problem);
  }
  void warn(RayPos pos, const std::string& text) {
    report_->warnings.push_back(fmt::format("{}: {}", to_string(pos), text));
  }
  void note(const std::string& what, const std::string& affected) {
    for (RayImport::Note& n : report_->approximations) {
      if (n.what == what) {
        if (n.affected.empty() || n.affected.back() != affected) n.affected.push_back(affected);
        return;
      }
    }
    report_->approximations.push_back({what, {affected}});
  }

  // An unknown field: an error in G2 (its parser refuses it), ignored with a warning in G1.
  void unknown_field(const RayField& f, std::string_view block,
                     std::initializer_list<std::string_view> known) {
    std::string list;
    for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    if (g1()) {
      warn(f.pos, fmt::format("unknown field \"{}\" in {} ignored (as G1 does)", f.key, block));
      return;
    }
    fail(f.pos, fmt::format("unknown field \"{}\" in {} (known: {})", f.key, block, list));
  }

  // --- values
  const RayValue& value_of(const RayField& f) const {
    if (!f.has_value) fail(f.pos, fmt::format("expected '=' and a value after \"{}\"", f.key));
    return f.value;
  }
  float number(const RayValue& v, std::string_view what) const {
    if (!v.is(Kind::Number))
      fail(v.pos, fmt::format("expected a number ({}), got {}", what, describe(v)));
    return float(v.number);
  }
  std::vector<float> numbers(const RayValue& v, std::size_t n, std::string_view names) const {
    if (!v.is(Kind::Tuple) || v.items.size() != n)
      fail(v.pos, fmt::format("expected ({}): {} numbers, got {}", names, n, describe(v)));
    std::vector<float> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = number(v.items[i], names);
    return out;
  }
  vec3 vector3(const RayValue& v, std::string_view names = "x, y, z") const {
    if (v.is(Kind::Tuple) && v.items.size() == 3 && v.items[0].is(Kind::Number) &&
        v.items[1].is(Kind::Number) && v.items[2].is(Kind::Number))
      return vec3(float(v.items[0].number), float(v.items[1].number), float(v.items[2].number));
    const auto n = numbers(v, 3, names);
    return vec3(n[0], n[1], n[2]);
  }
  // A colour (r, g, b): within the range the lighting equation takes (common/scene_numbers.h).
  vec3 color3(const RayValue& v) const {
    const vec3 c = vector3(v, "r, g, b");
    if (auto problem = color_problem(vec4(c, 1.0f))) fail(v.pos, *problem);
    return c;
  }
  bool boolean(const RayValue& v) const {
    if (v.is(Kind::Word) && (v.text == "true" || v.text == "false")) return v.text == "true";
    fail(v.pos, fmt::format("expected true or false, got {}", describe(v)));
  }
  std::string name_of(const RayValue& v) const {
    if (!v.is_name()) fail(v.pos, fmt::format("expected a name, got {}", describe(v)));
    return v.text;
  }

  // --- top level
  void top_entry(const RayField& f, TraceMaterial& current) {
    if (f.key.empty()) {
      group(f.value.fields, mat4(1.0f), current);
    } else if (f.key == "material") {
      current = material_value(value_of(f), current);
    } else if (f.key == "camera") {
      camera(block_of(f));
    } else if (f.key == "ambient_light") {
      ambient_light(block_of(f));
    } else if (f.key == "point_light") {
      point_light(f, block_of(f));
    } else if (f.key == "directional_light") {
      directional_light(f, block_of(f));
    } else if (!f.equals && f.has_value && (is_primitive(f.key) || is_transform(f.key))) {
      element(f.key, f.value, f.pos, mat4(1.0f), current);
    } else {
      warn(f.pos, fmt::format("unknown block \"{}\" skipped", f.key));
    }
  }

  const RayValue& block_of(const RayField& f) const {
    if (!f.has_value || !f.value.is(Kind::Block))
      fail(f.has_value ? f.value.pos : f.pos,
           fmt::format("expected '{{' after \"{}\", got {}", f.key,
                       f.has_value ? describe(f.value) : "nothing"));
    return f.value;
  }

  // --- materials
  TraceMaterial material_value(const RayValue& v, const TraceMaterial& parent) {
    if (v.is_name()) {
      const auto it = named_.find(v.text);
      if (it != named_.end()) return it->second;
      std::string defined;
      for (const auto& [name, m] : named_) defined += (defined.empty() ? "" : ", ") + name;
      fail(v.pos, fmt::format("unknown material \"{}\" ({})", v.text,
                              defined.empty() ? "no named material is defined before it"
                                              : "defined so far: " + defined));
    }
    if (!v.is(Kind::Block))
      fail(v.pos,
           fmt::format("expected a material: {{ ... }} or the name of one, got {}", describe(v)));
    // G1: every material starts from zero; G2: from a copy of its parent.
    TraceMaterial m = g1() ? TraceMaterial{} : parent;
    m.name.clear();
    bool reflective_given = false;
    for (const RayField& f : v.fields) {
      const std::string& k = f.key;
      if (k == "emissive" || k == "ambient" || k == "specular" || k == "diffuse" ||
          k == "reflective" || k == "transmissive") {
        const RayValue& value = value_of(f);
        vec3* field = k == "emissive"     ? &m.ke
                      : k == "ambient"    ? &m.ka
                      : k == "specular"   ? &m.ks
                      : k == "diffuse"    ? &m.kd
                      : k == "reflective" ? &m.kr
                                          : &m.kt;
        if (value.is(Kind::Call) && value.text == "map") {
          const std::string path = map_path(value);
          if (k == "diffuse") {
            m.diffuse_map = path;
            m.texture = texture(path, value.pos);
          } else {
            m.ignored_maps.push_back(k);
          }
        } else {
          *field = color3(value);
          if (k == "diffuse") {
            m.diffuse_map.clear();
            m.texture = nullptr;
          }
        }
        if (k == "reflective") reflective_given = true;
        // G2-UW: k_r follows k_s while no reflective has been seen in this block.
        if (k == "specular" && dialect_ == RayDialect::G2UW && !reflective_given) m.kr = m.ks;
      } else if (k == "shininess" || k == "index") {
        const RayValue& value = value_of(f);
        if (value.is(Kind::Call) && value.text == "map") {
          map_path(value);
          m.ignored_maps.push_back(k);
        } else if (k == "shininess") {
          m.shininess = number(value, "the Phong exponent");
          if (m.shininess < 0.0f) fail(value.pos, "shininess must be >= 0");
          shininess_seen_ = true;
          max_shininess_ = std::max(max_shininess_, m.shininess);
        } else {
          m.index = number(value, "the refractive index");
        }
      } else if (k == "name") {
        m.name = name_of(value_of(f));
      } else {
        unknown_field(f, "material",
                      {"emissive", "ambient", "specular", "diffuse", "reflective", "transmissive",
                       "shininess", "index", "name"});
      }
    }
    if (g1() && !reflective_given) m.kr = m.ks;  // G1: k_r defaults to k_s
    if (!m.name.empty()) named_[m.name] = m;
    return m;
  }

  std::string map_path(const RayValue& call) const {
    const RayValue& args = call.items[0];
    if (!args.is(Kind::Tuple) || args.items.size() != 1 || !args.items[0].is_name())
      fail(args.pos, "expected map(\"file.bmp\"): one file name in parentheses");
    return args.items[0].text;
  }

  // A texture file, relative to the .ray file; a missing or unreadable one is a warning (the
  // scene sets ship the images separately) and the material goes without it.
  std::shared_ptr<const Texture> texture(const std::string& written, RayPos pos) {
    const std::string path = (folder_ / written).lexically_normal().string();
    const auto it = textures_.find(path);
    if (it != textures_.end()) return it->second;
    std::shared_ptr<const Texture> t;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      warn(pos, fmt::format("texture file not found: \"{}\" (looked for {}); used without it",
                            written, path));
    } else {
      try {
        t = Texture::load(path);
      } catch (const InputError& e) {
        warn(pos,
             fmt::format("cannot read texture \"{}\" ({}); used without it", written, e.problem()));
      }
    }
    textures_[path] = t;
    return t;
  }

  Material to_material(const TraceMaterial& t, const std::string& name) {
    Material m;
    m.name = name;
    m.emission = vec4(t.ke, 1.0f);
    m.ambient = vec4(t.ka, 1.0f);
    m.diffuse = vec4(t.texture ? vec3(1.0f) : t.kd, 1.0f);
    m.specular = vec4(t.ks, 1.0f);
    m.shininess = std::clamp(t.shininess * report_->shininess_scale, 0.0f, 128.0f);
    m.texture = t.texture;
    m.texture_filter = TextureFilter::Bilinear;
    return m;
  }

  int material_index(const TraceMaterial& t, const std::string& object_name) {
    const Material m = to_material(t, t.name.empty() ? object_name : t.name);
    for (std::size_t i = 0; i < scene_.materials.size(); ++i)
      if (same(scene_.materials[i], m)) return int(i);
    std::string name = m.name;
    for (int k = 2; std::any_of(scene_.materials.begin(), scene_.materials.end(),
                                [&](const Material& o) { return o.name == name; });
         ++k)
      name = fmt::format("{}#{}", m.name, k);
    scene_.materials.push_back(m);
    scene_.materials.back().name = name;
    return int(scene_.materials.size() - 1);
  }

  // --- lights and camera
  void ambient_light(const RayValue& b) {
    std::optional<vec3> color;
    for (const RayField& f : b.fields) {
      if (f.key == "color" || f.key == "colour")
        color = color3(value_of(f));
      else
        unknown_field(f, "ambient_light", {"color"});
    }
    if (!color) fail(b.pos, "ambient_light needs its color (missing field \"color\")");
    scene_.light_model.ambient += vec4(*color, 0.0f);
    if (auto problem = color_problem(scene_.light_model.ambient))
      fail(b.pos, "the ambient lights' sum: " + *problem);
  }

  void point_light(const RayField& at, const RayValue& b) {
    std::optional<vec3> position, color;
    float a = 0.0f, lin = 0.0f, quad = 1.0f;  // G2's defaults: pure inverse square
    bool coefficients = false;
    for (const RayField& f : b.fields) {
      if (f.key == "position") {
        position = vector3(value_of(f));
      } else if (f.key == "color" || f.key == "colour") {
        color = color3(value_of(f));
      } else if (f.key == "constant_attenuation_coeff") {
        a = number(value_of(f), "a, of a + b d + c d^2");
        coefficients = true;
      } else if (f.key == "linear_attenuation_coeff") {
        lin = number(value_of(f), "b, of a + b d + c d^2");
        coefficients = true;
      } else if (f.key == "quadratic_attenuation_coeff") {
        quad = number(value_of(f), "c, of a + b d + c d^2");
        coefficients = true;
      } else {
        unknown_field(f, "point_light",
                      {"position", "color", "constant_attenuation_coeff",
                       "linear_attenuation_coeff", "quadratic_attenuation_coeff"});
      }
    }
    if (!position) fail(b.pos, "point_light needs a position (missing field \"position\")");
    if (!color) fail(b.pos, "point_light needs a color (missing field \"color\")");
    Light l = light(at, *color);
    l.position = vec4(*position, 1.0f);
    if (a < 0.0f || lin < 0.0f || quad < 0.0f) fail(b.pos, "attenuation coefficients must be >= 0");
    if (g1()) {
      if (coefficients)
        note("attenuation coefficients: G1 ignores them (its UI sliders set them); no attenuation",
             l.name);
      a = 1.0f, lin = 0.0f, quad = 0.0f;
    } else if (a == 0.0f && lin == 0.0f && quad == 0.0f) {
      a = 1.0f;  // Trace's min(1, 1/0) is 1: no attenuation
    }
    l.constant_attenuation = a;
    l.linear_attenuation = lin;
    l.quadratic_attenuation = quad;
    if (a < 1.0f)
      note(
          "attenuation: Trace's min(1, 1/(a + b d + c d^2)) is clamped, OpenGL's is not "
          "(brighter than Trace closer to the light than 1/(a + b d + c d^2) = 1)",
          l.name);
    scene_.lights.push_back(l);
    light_pos_.push_back(at.pos);
  }

  void directional_light(const RayField& at, const RayValue& b) {
    std::optional<vec3> direction, color;
    RayPos direction_pos;
    for (const RayField& f : b.fields) {
      if (f.key == "direction") {
        direction = vector3(value_of(f));
        direction_pos = f.value.pos;
      } else if (f.key == "color" || f.key == "colour") {
        color = color3(value_of(f));
      } else {
        unknown_field(f, "directional_light", {"direction", "color"});
      }
    }
    if (!direction)
      fail(b.pos, "directional_light needs a direction (missing field \"direction\")");
    if (!color) fail(b.pos, "directional_light needs a color (missing field \"color\")");
    if (*direction == vec3(0.0f)) fail(direction_pos, "the direction must not be (0, 0, 0)");
    Light l = light(at, *color);
    l.position = vec4(-glm::normalize(*direction), 0.0f);  // GL: towards the light
    scene_.lights.push_back(l);
    light_pos_.push_back(at.pos);
  }

  Light light(const RayField& at, vec3 color) const {
    Light l;
    l.name = fmt::format("{}@{}", at.key, at.pos.line);
    l.ambient = vec4(0.0f, 0.0f, 0.0f, 1.0f);
    l.diffuse = l.specular = vec4(color, 1.0f);
    return l;
  }

  struct CameraFields {
    std::optional<vec3> position, viewdir, updir, look_at;
    std::optional<glm::quat> quaternion;
    float fov = float(2.0 * std::atan(0.5) * 180.0 / 3.14159265358979323846);
    float aspect = 1.0f;
    RayPos pos{1, 1}, viewdir_pos, updir_pos, fov_pos, look_at_pos;
    bool given = false;
  } camera_;

  void camera(const RayValue& b) {
    camera_.given = true;
    camera_.pos = b.pos;
    for (const RayField& f : b.fields) {
      const std::string& k = f.key;
      if (k == "position") {
        camera_.position = vector3(value_of(f));
      } else if (k == "viewdir") {
        camera_.viewdir = vector3(value_of(f));
        camera_.viewdir_pos = f.pos;
      } else if (k == "updir") {
        camera_.updir = vector3(value_of(f));
        camera_.updir_pos = f.pos;
      } else if (k == "look_at") {
        camera_.look_at = vector3(value_of(f));
        camera_.look_at_pos = f.pos;
      } else if (k == "fov") {
        camera_.fov = number(value_of(f), "vertical field of view, degrees");
        camera_.fov_pos = f.value.pos;
        if (!(camera_.fov > 0.0f && camera_.fov < 180.0f))
          fail(f.value.pos,
               fmt::format("fov must be between 0 and 180 degrees, got {}", camera_.fov));
      } else if (k == "aspectratio") {
        camera_.aspect = number(value_of(f), "width / height");
        if (!(camera_.aspect > 0.0f))
          fail(f.value.pos, fmt::format("aspectratio must be positive, got {}", camera_.aspect));
      } else if (k == "quaternian" || k == "quaternion") {
        const auto q = numbers(value_of(f), 4, "x, y, z, w");
        glm::quat quat(q[3], q[0], q[1], q[2]);
        if (glm::length(quat) == 0.0f) fail(f.value.pos, "the quaternion must not be zero");
        camera_.quaternion = glm::normalize(quat);
      } else {
        unknown_field(
            f, "camera",
            {"position", "viewdir", "updir", "fov", "aspectratio", "quaternian", "look_at"});
      }
    }
    if (!g1() && camera_.viewdir.has_value() != camera_.updir.has_value())
      fail(camera_.viewdir ? camera_.viewdir_pos : camera_.updir_pos,
           "viewdir and updir go together (G2 wants both)");
  }

  void finish_camera() {
    CameraSettings& c = scene_.camera;
    const vec3 eye = camera_.position.value_or(vec3(0.0f));
    vec3 dir(0.0f, 0.0f, -1.0f), up(0.0f, 1.0f, 0.0f);
    if (camera_.quaternion) {
      dir = *camera_.quaternion * dir;
      up = *camera_.quaternion * up;
    }
    if (camera_.viewdir) dir = *camera_.viewdir;
    if (camera_.updir) up = *camera_.updir;
    if (camera_.look_at) {
      if (dialect_ != RayDialect::G2UW)
        warn(camera_.look_at_pos, "look_at is a G2-UW field; used anyway");
      dir = *camera_.look_at - eye;
      if (!camera_.updir)
        up = std::abs(glm::normalize(dir).y) > 0.999f ? vec3(1.0f, 0.0f, 0.0f)
                                                      : vec3(0.0f, 1.0f, 0.0f);
    }
    if (dir == vec3(0.0f)) fail(camera_.viewdir_pos, "viewdir must not be (0, 0, 0)");
    if (up == vec3(0.0f)) fail(camera_.updir_pos, "updir must not be (0, 0, 0)");
    const glm::dvec3 d(dir), u(up);
    if (glm::length(glm::cross(d, u)) <= 1e-6 * glm::length(d) * glm::length(u))
      fail(camera_.updir_pos,
           fmt::format("updir {} is parallel to viewdir {}", to_string(up), to_string(dir)));
    float fovy = camera_.fov;
    if (dialect_ == RayDialect::G2UT && std::abs(glm::length(dir) - 1.0f) > 1e-6f) {
      // G2-UT uses viewdir as it is: its length scales the image plane's distance.
      const double t = std::tan(double(fovy) * 3.14159265358979323846 / 360.0) / glm::length(d);
      fovy = float(2.0 * std::atan(t) * 180.0 / 3.14159265358979323846);
    }
    const double skew = std::abs(glm::dot(glm::normalize(d), glm::normalize(u)));
    if (dialect_ != RayDialect::G2UW && skew > 1e-4)
      note(
          "camera: updir is not perpendicular to viewdir; Trace (G1, G2-UT) shears the image, "
          "glm::lookAt makes the basis orthonormal",
          "camera");
    c.eye = eye;
    c.center = eye + glm::normalize(dir);
    c.up = up;
    c.fovy = fovy;
    scene_.image.width = 640;
    scene_.image.height =
        std::clamp(int(std::lround(640.0 / double(camera_.aspect))), 1, kMaxImageSide);

    // Trace has no clipping planes: far just beyond the farthest vertex, near far / 1000.
    double farthest = 0.0;
    for (const Object& o : scene_.objects)
      for (const vec3& p : o.mesh.positions)
        farthest = std::max(
            farthest, glm::length(glm::dvec3(vec3(o.model * vec4(p, 1.0f))) - glm::dvec3(eye)));
    c.far = float(std::max(1.0, farthest * 1.05 + 1e-3));
    c.near = c.far / 1000.0f;
  }

  // --- geometry
  void group(const std::vector<RayField>& fields, const mat4& parent, TraceMaterial current) {
    for (const RayField& f : fields) {
      if (f.key.empty()) {
        group(f.value.fields, parent, current);
      } else if (f.key == "material") {
        current = material_value(value_of(f), current);  // group-local (docs/ray-format.md)
      } else if (is_top_only(f.key)) {
        fail(f.pos, fmt::format("{} cannot be inside a group or transform: lights and the camera "
                                "are top-level only",
                                f.key));
      } else if (!f.equals && f.has_value && (is_primitive(f.key) || is_transform(f.key))) {
        element(f.key, f.value, f.pos, parent, current);
      } else {
        warn(f.pos, fmt::format("unknown block \"{}\" skipped", f.key));
      }
    }
  }

  void element(const std::string& name, const RayValue& body, RayPos pos, const mat4& parent,
               const TraceMaterial& current) {
    if (is_top_only(name))
      fail(pos, fmt::format("{} cannot be inside a transform: lights and the camera are "
                            "top-level only",
                            name));
    if (is_transform(name)) return transform(name, body, pos, parent, current);
    if (!is_primitive(name)) return warn(pos, fmt::format("unknown block \"{}\" skipped", name));
    if (!body.is(Kind::Block))
      fail(body.pos, fmt::format("expected '{{' after \"{}\", got {}", name, describe(body)));
    primitive(name, body, pos, parent, current);
  }

  void transform(const std::string& name, const RayValue& body, RayPos pos, const mat4& parent,
                 const TraceMaterial& current) {
    const char* usage = name == "translate" ? "translate(x, y, z, element)"
                        : name == "scale"   ? "scale(s, element) or scale(x, y, z, element)"
                        : name == "rotate"
                            ? "rotate(x, y, z, angle, element)"
                            : "transform((row 0), (row 1), (row 2), (row 3), element)";
    if (!body.is(Kind::Tuple) || body.items.empty())
      fail(body.pos, fmt::format("expected {}, got {}", usage, describe(body)));
    const RayValue& child = body.items.back();
    if (!(child.is(Kind::Call) || child.is(Kind::Block)))
      fail(child.pos, fmt::format("expected an element (sphere {{ ... }}, a transform or a "
                                  "{{ ... }} group) as the last argument of {}, got {}",
                                  usage, describe(child)));
    const std::size_t n = body.items.size() - 1;
    const auto args = [&](std::size_t i) -> const RayValue& { return body.items[i]; };
    const auto wrong = [&](std::string_view expected) {
      fail(pos, fmt::format("wrong number of arguments: {} takes {} before the element, "
                            "got {}",
                            name, expected, n));
    };
    mat4 own(1.0f);
    if (name == "translate") {
      if (n != 3) wrong("3 numbers (x, y, z)");
      own = glm::translate(mat4(1.0f),
                           vec3(number(args(0), "x"), number(args(1), "y"), number(args(2), "z")));
    } else if (name == "scale") {
      vec3 s;
      if (n == 1)
        s = vec3(number(args(0), "the factor"));
      else if (n == 3)
        s = vec3(number(args(0), "x"), number(args(1), "y"), number(args(2), "z"));
      else
        wrong("1 or 3 numbers");
      if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f)
        fail(body.pos, "scale factors must be non-zero (a flat object has no normals)");
      own = glm::scale(mat4(1.0f), s);
    } else if (name == "rotate") {
      if (n != 4) wrong("4 numbers (axis x, y, z and the angle in radians)");
      const vec3 axis(number(args(0), "axis x"), number(args(1), "axis y"),
                      number(args(2), "axis z"));
      if (axis == vec3(0.0f)) fail(body.pos, "the rotation axis must not be (0, 0, 0)");
      own = glm::rotate(mat4(1.0f), number(args(3), "the angle, radians"), glm::normalize(axis));
    } else {
      if (n != 4) wrong("4 rows of 4 numbers");
      for (int r = 0; r < 4; ++r) {
        const auto row = numbers(args(std::size_t(r)), 4, "a row of 4 numbers");
        for (int c = 0; c < 4; ++c) own[c][r] = row[std::size_t(c)];
      }
      if (own[0][3] != 0.0f || own[1][3] != 0.0f || own[2][3] != 0.0f || own[3][3] != 1.0f)
        fail(args(3).pos, "the last row must be (0, 0, 0, 1): only affine transforms");
      if (glm::determinant(mat3(own)) == 0.0f)
        fail(body.pos, "the matrix is singular (determinant 0)");
    }
    const mat4 model = parent * own;
    if (child.is(Kind::Block))
      group(child.fields, model, current);
    else
      element(child.text, child.items[0], child.pos, model, current);
  }

  void primitive(const std::string& kind, const RayValue& b, RayPos pos, const mat4& parent,
                 const TraceMaterial& current) {
    const bool mesh = kind == "trimesh" || kind == "polymesh";
    std::optional<TraceMaterial> own;
    std::string name;
    bool capped = true;
    float height = 1.0f, bottom = 1.0f, top = 0.0f;
    const RayField* points = nullptr;
    const RayField* faces = nullptr;
    const RayField* normals = nullptr;
    const RayField* materials = nullptr;
    const RayField* uvs = nullptr;
    bool gennormals = false;
    for (const RayField& f : b.fields) {
      const std::string& k = f.key;
      if (k == "material") {
        own = material_value(value_of(f), current);
      } else if (k == "name") {
        name = name_of(value_of(f));
      } else if (k == "capped" && (kind == "cylinder" || kind == "cone")) {
        if (kind == "cylinder" && dialect_ == RayDialect::G2UT)
          fail(f.pos,
               "unknown field \"capped\" in cylinder (G2-UT cannot uncap a cylinder; "
               "G2-UW can: --ray-dialect g2-uw)");
        if (kind == "cylinder" && g1()) {
          warn(f.pos, "capped on a cylinder is ignored by G1");
        } else {
          capped = boolean(value_of(f));
        }
      } else if (kind == "cone" && (k == "height" || k == "bottom_radius" || k == "top_radius")) {
        const float v = number(value_of(f), k);
        (k == "height" ? height : k == "bottom_radius" ? bottom : top) = v;
      } else if (mesh && k == "points") {
        points = &f;
      } else if (mesh && k == "faces") {
        faces = &f;
      } else if (mesh && k == "normals") {
        normals = &f;
      } else if (mesh && k == "materials") {
        materials = &f;
      } else if (mesh && (k == "texture_uv" || k == "uv")) {
        uvs = &f;
      } else if (mesh && k == "gennormals") {
        gennormals = f.has_value ? boolean(f.value) : true;
      } else if (mesh) {
        unknown_field(f, kind,
                      {"material", "name", "points", "faces", "normals", "materials", "gennormals",
                       "texture_uv"});
      } else if (kind == "cone") {
        unknown_field(f, kind,
                      {"material", "name", "capped", "height", "bottom_radius", "top_radius"});
      } else if (kind == "cylinder") {
        unknown_field(f, kind, {"material", "name", "capped"});
      } else {
        unknown_field(f, kind, {"material", "name"});
      }
    }
    if (!own && g1() && !mesh)
      fail(b.pos, fmt::format("{} needs a material (missing field \"material\"; G1 requires one "
                              "on every sphere, box, square, cylinder and cone)",
                              kind));
    TraceMaterial m = own ? *own : (g1() ? TraceMaterial{} : current);

    Object object;
    object.name = name.empty() ? fmt::format("{}@{}", kind, pos.line) : name;
    object.model = parent;
    nlohmann::json shape;
    if (kind == "sphere") {
      shape_object(object, SphereShape{}, shape);
    } else if (kind == "box") {
      shape_object(object, CubeShape{}, shape);
    } else if (kind == "square") {  // the plane (normal +y) turned to z = 0, normal +z
      shape_object(object, PlaneShape{}, shape);
      object.model = parent * y_to_z();
    } else if (kind == "cylinder") {  // radius 1 about z, z in [0, 1]
      CylinderShape s;
      s.height = 1.0f;
      s.caps = capped;
      shape_object(object, s, shape);
      object.model = parent * lift(0.5f) * y_to_z();
    } else if (kind == "cone") {
      object.model =
          parent * lift(0.5f * height) * cone(object, b, height, bottom, top, capped, shape);
    } else {
      trimesh(object, b, points, faces, normals, materials, uvs, gennormals, m);
    }
    object.material = material_index(m, object.name);
    object_notes(object.name, kind, m);
    // The transforms above it can overflow although each number is in range.
    if (auto problem = transform_problem(object.model, object.mesh)) fail(pos, *problem);
    report_->shape_json.push_back(shape.is_null() ? "" : shape.dump());
    scene_.objects.push_back(std::move(object));
  }

  template <class S>
  static void shape_object(Object& o, const S& spec, nlohmann::json& shape) {
    o.mesh = tessellate(spec);
    o.source = to_string(ShapeSpec(spec));
    shape = {{"type", shape_type_name(spec)}};
    if constexpr (std::is_same_v<S, CylinderShape>) {
      shape["height"] = spec.height;
      shape["caps"] = spec.caps;
    }
    if constexpr (std::is_same_v<S, ConeShape>) {
      shape["radius"] = spec.radius;
      shape["height"] = spec.height;
      shape["cap"] = spec.cap;
    }
  }

  // A cone with a point at one end is the cone shape; any other frustum is the cylinder shape
  // with each ring's radius made the frustum's and the side normals tilted to match.
  // Returns the turn from the shapes' frame (axis +y, centred) to Trace's (axis +z).
  mat4 cone(Object& o, const RayValue& b, float height, float bottom, float top, bool capped,
            nlohmann::json& shape) {
    if (!(height > 0.0f)) fail(b.pos, fmt::format("cone height must be positive, got {}", height));
    constexpr float kTip = 0.0001f;  // Trace clamps the radii to at least this
    bottom = std::max(std::abs(bottom), kTip);
    top = std::max(std::abs(top), kTip);
    if (top == kTip || bottom == kTip) {
      ConeShape s;
      s.radius = std::max(bottom, top);
      s.height = height;
      s.cap = capped;
      shape_object(o, s, shape);
      return top == kTip ? y_to_z() : y_to_minus_z();  // the apex at the top or the bottom
    }
    CylinderShape s;
    s.radius = 1.0f;
    s.height = height;
    s.caps = capped;
    o.mesh = tessellate(s);
    for (std::size_t i = 0; i < o.mesh.positions.size(); ++i) {
      vec3& p = o.mesh.positions[i];
      vec3& n = o.mesh.normals[i];
      const float r = bottom + (top - bottom) * (p.y / height + 0.5f);
      p.x *= r;
      p.z *= r;
      if (n.y == 0.0f) n = glm::normalize(vec3(n.x * height, bottom - top, n.z * height));
    }
    o.source = fmt::format(
        "cone frustum height={} bottom_radius={} top_radius={} (the "
        "cylinder slices=32 stacks=1 caps={}, rings scaled)",
        height, bottom, top, capped);
    return y_to_z();
  }

  void trimesh(Object& o, const RayValue& b, const RayField* points_f, const RayField* faces_f,
               const RayField* normals_f, const RayField* materials_f, const RayField* uvs_f,
               bool gennormals, TraceMaterial& m) {
    if (!points_f) fail(b.pos, "a trimesh needs its points (missing field \"points\")");
    if (!faces_f) fail(b.pos, "a trimesh needs its faces (missing field \"faces\")");
    const RayValue& pts = value_of(*points_f);
    if (!pts.is(Kind::Tuple)) fail(pts.pos, "expected points = ( (x, y, z), ... )");
    std::vector<vec3> positions;
    positions.reserve(pts.items.size());
    for (const RayValue& p : pts.items) positions.push_back(vector3(p));
    const std::size_t count = positions.size();
    if (count > kMaxVertices) fail(pts.pos, "too many points");

    const auto per_point = [&](const RayField* f, std::string_view what) -> const RayValue& {
      const RayValue& v = value_of(*f);
      if (!v.is(Kind::Tuple)) fail(v.pos, fmt::format("expected {} = ( ... )", f->key));
      if (v.items.size() != count)
        fail(v.pos, fmt::format("wrong number of {}: {} for {} points (one per point)", what,
                                v.items.size(), count));
      return v;
    };
    std::vector<vec3> normals;
    if (normals_f && !gennormals) {
      const RayValue& v = per_point(normals_f, "normals");
      for (const RayValue& n : v.items) {
        const vec3 normal = vector3(n);
        if (normal == vec3(0.0f)) fail(n.pos, "a normal must not be (0, 0, 0)");
        normals.push_back(glm::normalize(normal));
      }
    }
    std::vector<vec2> uv(count, vec2(0.0f));
    if (uvs_f) {
      const RayValue& v = per_point(uvs_f, "texture coordinates");
      for (std::size_t i = 0; i < count; ++i) {
        const auto st = numbers(v.items[i], 2, "u, v");
        uv[i] = vec2(st[0], st[1]);
      }
      if (dialect_ != RayDialect::G2UW)
        warn(uvs_f->pos, fmt::format("{} is not a field of {}; used anyway", uvs_f->key,
                                     dialect_title(dialect_)));
    }
    if (materials_f) {
      // Trace blends per-vertex materials across each triangle; the model has one material
      // per object, so they are averaged.
      const RayValue& v = per_point(materials_f, "materials");
      TraceMaterial sum;
      sum.shininess = 0.0f;
      sum.index = 0.0f;
      for (const RayValue& mv : v.items) {
        const TraceMaterial vm = material_value(mv, m);
        sum.ke += vm.ke, sum.ka += vm.ka, sum.ks += vm.ks, sum.kd += vm.kd, sum.kr += vm.kr,
            sum.kt += vm.kt;
        sum.shininess += vm.shininess, sum.index += vm.index;
      }
      if (count > 0) {
        const float w = 1.0f / float(count);
        m.ke = sum.ke * w, m.ka = sum.ka * w, m.ks = sum.ks * w, m.kd = sum.kd * w;
        m.kr = sum.kr * w, m.kt = sum.kt * w, m.shininess = sum.shininess * w;
        m.index = sum.index * w;
        m.name.clear();
      }
      note(
          "per-vertex materials: Trace blends them across each triangle; averaged into one "
          "material per object",
          o.name);
    }

    const RayValue& fv = value_of(*faces_f);
    if (!fv.is(Kind::Tuple)) fail(fv.pos, "expected faces = ( (i, j, k), ... )");
    std::vector<uvec3> triangles;
    triangles.reserve(fv.items.size());
    std::size_t dropped = 0;
    for (const RayValue& face : fv.items) {
      if (!face.is(Kind::Tuple) || face.items.size() < 3)
        fail(face.pos, fmt::format("expected a face (i, j, k, ...) of at least 3 point indices, "
                                   "got {}",
                                   describe(face)));
      unsigned index[3] = {0, 0, 0};
      for (std::size_t k = 0; k < face.items.size(); ++k) {
        const RayValue& iv = face.items[k];
        const double x = number(iv, "a point index, counted from 0");
        if (!(x >= 0.0 && x < double(count)))
          fail(iv.pos, fmt::format("point index {} is out of range: the mesh has {} points "
                                   "(indices 0 to {})",
                                   x, count, count == 0 ? 0 : count - 1));
        const unsigned i = unsigned(x);  // Trace truncates
        if (k == 0) index[0] = i;
        if (k >= 2) {  // fan: (v0, v1, v2), (v0, v2, v3), ...
          index[1] = index[2];
          index[2] = i;
          const vec3 e = glm::cross(positions[index[1]] - positions[index[0]],
                                    positions[index[2]] - positions[index[0]]);
          if (e == vec3(0.0f))
            ++dropped;
          else
            triangles.push_back(uvec3(index[0], index[1], index[2]));
        } else if (k == 1) {
          index[2] = i;
        }
      }
    }
    if (triangles.empty())
      fail(fv.pos, "the trimesh has no triangles (every face is degenerate, or there are none)");

    Mesh& mesh = o.mesh;
    const auto face_normal = [&](const uvec3& t) {
      return glm::normalize(
          glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]));
    };
    std::string normal_source;
    if (gennormals || !normals.empty()) {
      if (gennormals) {  // the average of the unit face normals around each point
        normals.assign(count, vec3(0.0f));
        for (const uvec3& t : triangles) {
          const vec3 n = face_normal(t);
          normals[t.x] += n, normals[t.y] += n, normals[t.z] += n;
        }
        for (vec3& n : normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : vec3(0, 0, 1);
        normal_source = "gennormals";
      } else {
        normal_source = "its normals";
      }
      mesh.positions = std::move(positions);
      mesh.normals = std::move(normals);
      mesh.texcoords = std::move(uv);
      mesh.triangles = std::move(triangles);
    } else {  // no normals: Trace shades with the face normal, so each triangle its own vertices
      mesh.positions.reserve(3 * triangles.size());
      mesh.normals.reserve(3 * triangles.size());
      mesh.texcoords.reserve(3 * triangles.size());
      mesh.triangles.reserve(triangles.size());
      for (const uvec3& t : triangles) {
        const vec3 n = face_normal(t);
        const unsigned first = unsigned(mesh.positions.size());
        for (unsigned corner : {t.x, t.y, t.z}) {
          mesh.positions.push_back(positions[corner]);
          mesh.normals.push_back(n);
          mesh.texcoords.push_back(uv[corner]);
        }
        mesh.triangles.push_back(uvec3(first, first + 1, first + 2));
      }
      normal_source = "face normals (no normals given: each triangle has its own 3 vertices)";
    }
    o.source =
        fmt::format("{} points, {} faces, {}{}", count, fv.items.size(), normal_source,
                    dropped ? fmt::format(", {} degenerate triangles dropped", dropped) : "");
  }

  void object_notes(const std::string& object, const std::string& kind, const TraceMaterial& m) {
    if (m.kr != vec3(0.0f)) note("reflective (k_r): no mirror rays in either renderer", object);
    if (m.kt != vec3(0.0f))
      note("transmissive (k_t): no refraction or transparency in either renderer", object);
    if (m.index != 1.0f) note("index: no refraction in either renderer", object);
    if (m.ks != vec3(0.0f))
      note("specular highlight: Trace's Phong (R.V)^n, here OpenGL's Blinn-Phong (N.H)^n", object);
    if (m.texture)
      note("diffuse map: the texture modulates the whole lit colour (GL_MODULATE), not k_d alone",
           object);
    if (m.texture && kind == "box")
      note("box texture coordinates: the cube shape's own, not Trace's per-face ones", object);
    if (m.texture && (kind == "sphere" || kind == "cylinder" || kind == "cone"))
      note("sphere, cylinder and cone texture coordinates: the shapes' own (Trace defines none)",
           object);
    for (const std::string& field : m.ignored_maps)
      note(fmt::format("{} map: only a diffuse map is represented; the {} value stays as "
                       "inherited",
                       field, field),
           object);
    if (m.shininess * report_->shininess_scale > 128.0f)
      note("shininess above 128: clamped to OpenGL's limit 128", object);
  }

  // The camera and the lights as the renderers will use them: the same checks as a JSON
  // scene's (common/scene_numbers.h), once the camera is known.
  void check_numbers() const {
    const CameraSettings& c = scene_.camera;
    if (auto problem = camera_problem(c, scene_.image.width, scene_.image.height))
      fail(camera_.pos, "camera: " + *problem);
    const Camera camera(c, scene_.image.width, scene_.image.height);
    for (std::size_t i = 0; i < scene_.lights.size(); ++i)
      if (auto problem = light_problem(scene_.lights[i], camera)) fail(light_pos_[i], *problem);
  }

  void global_notes() {
    if (!scene_.lights.empty() && scene_.objects.size() > 1) {
      std::vector<std::string> all;
      for (const Object& o : scene_.objects) all.push_back(o.name);
      report_->approximations.push_back(
          {"shadows: Trace casts a shadow ray to every light; no shadows here", all});
    }
  }

  const std::string& file_;
  fs::path folder_;
  RayImportOptions options_;
  RayDialect dialect_ = RayDialect::G2UT;
  std::shared_ptr<RayImport> report_;
  Scene scene_;
  std::map<std::string, TraceMaterial> named_;
  std::map<std::string, std::shared_ptr<const Texture>> textures_;
  std::vector<RayPos> light_pos_;  // where each of scene_.lights is in the file
  bool shininess_seen_ = false;
  float max_shininess_ = 0.0f;
};

}  // namespace

std::string RayImport::to_string() const {
  std::string s = fmt::format(".ray import (SBT-raytracer {})\n", version);
  s += fmt::format("  dialect      {}\n", dialect_title(dialect));
  s += fmt::format("  chosen       {}\n", reason);
  s += fmt::format("  shininess    {}\n", shininess_scale == 1.0f
                                              ? "the raw Phong exponent (G2)"
                                              : "x128 (G1-era files store it in [0, 1])");
  if (!suggestion.empty()) s += fmt::format("  suggestion   {}\n", suggestion);
  if (approximations.empty()) {
    s += "  approximated nothing: the scene model represents every field used\n";
  } else {
    s += "  approximated (what the scene model cannot represent, and what it affects):\n";
    for (const Note& n : approximations) {
      s += fmt::format("    - {}\n", n.what);
      std::string line = "        ";
      for (std::size_t i = 0; i < n.affected.size(); ++i) {
        const std::string item = n.affected[i] + (i + 1 < n.affected.size() ? ", " : "");
        if (line.size() + item.size() > 98) {
          s += line + "\n";
          line = "        ";
        }
        line += item;
      }
      s += line + "\n";
    }
  }
  for (const std::string& w : warnings) s += fmt::format("  warning      {}\n", w);
  return s;
}

std::string RayImport::warning_line(const std::string& file) const {
  if (approximations.empty()) return "";
  std::string s = fmt::format("warning: {}: approximated:", file);
  for (std::size_t i = 0; i < approximations.size(); ++i) {
    const Note& n = approximations[i];
    const std::string what = n.what.substr(0, n.what.find(':'));
    s += fmt::format("{} {} ({})", i ? ";" : "", what, first_few(n.affected, 2));
  }
  return s + fmt::format(" (`rayster info {}` lists them)", file);
}

std::string RayImport::warning_lines(const std::string& file) const {
  constexpr std::size_t kShown = 5;
  std::string s;
  for (std::size_t i = 0; i < warnings.size() && i < kShown; ++i)
    s += fmt::format("rayster: warning: {}: {}\n", file, warnings[i]);
  if (warnings.size() > kShown)
    s += fmt::format("rayster: warning: {}: {} more warnings (`rayster info {}` lists them)\n",
                     file, warnings.size() - kShown, file);
  const std::string line = warning_line(file);
  if (!line.empty()) s += "rayster: " + line + "\n";
  return s;
}

Scene parse_ray_scene(const std::string& text, const std::string& path,
                      const RayImportOptions& options) {
  const RaySyntax syntax = parse_ray_syntax(text, path);
  return RayReader(path, options).read(syntax);
}

}  // namespace rayster
