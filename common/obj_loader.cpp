// obj_loader.cpp: Wavefront OBJ files and their MTL materials, through tinyobjloader.
//
// tinyobjloader parses the OBJ and, through the MaterialReader below, its mtllib files (its own
// LoadMtl). Before it does, a short pass over the text checks what tinyobjloader would let
// through silently (it reads "nan" or "abc" as 0, and reports an out-of-range index only as a
// warning pointing at the last line), and remembers the line and corner count of every face,
// so that every error can name the line at fault and faces of any length work (tinyobjloader
// counts a face's corners in one byte; the indices themselves it keeps in full).
//
// What comes out (docs/shapes.md, "OBJ meshes", is the reference):
// - faces in file order, grouped by usemtl material (groups in order of first use); each face
//   of n corners triangulated by ear clipping (polygon.h) into n - 2 consecutive triangles, the
//   fan (0, 1, 2), (0, 2, 3), ... for a convex one;
// - per group, one vertex per distinct (position, normal, texcoord) index triple, in order of
//   first use, so corners that share all three indices share the vertex;
// - normals as in the file, normalized, when every face corner has one; otherwise smooth
//   normals, area-weighted over all the file's faces that share each position index (so neither
//   a texture seam nor a material seam becomes a shading seam). A zero file normal is replaced
//   by the smooth one;
// - texture coordinates (u, v) as in the file (t = 0 at the bottom, as OpenGL); (0, 0) where a
//   corner has none;
// - every MTL material mapped onto the OpenGL material, with what was used and ignored.
// Smoothing groups, lines and points are not drawn (points and lines are named in a warning).
#include "common/obj_loader.h"

#include <fmt/core.h>
#include <iconv.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/error.h"
#include "common/input_file.h"
#include "common/memory_budget.h"
#include "common/polygon.h"

namespace rayster {

namespace {

namespace fs = std::filesystem;

// --- Reading the file ----------------------------------------------------------------------------

// The 1-based line of byte `offset` (lines end at \n, a lone \r, or \r\n).
int line_of_byte(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
      ++line;
    }
  }
  return line;
}

// UTF-16 text (after its byte-order mark) as UTF-8, with glibc's iconv.
std::string utf16_to_utf8(const std::string& path, const std::string& bytes, const char* encoding,
                          const char* mark) {
  iconv_t converter = iconv_open("UTF-8", encoding);
  if (converter == iconv_t(-1)) {
    throw InputError(path, "",
                     fmt::format("is {} text (byte-order mark {}), which cannot be "
                                 "converted here; save it as UTF-8",
                                 encoding, mark));
  }
  std::string out(bytes.size() * 2 + 16, '\0');
  char* in_ptr = const_cast<char*>(bytes.data());
  std::size_t in_left = bytes.size();
  char* out_ptr = out.data();
  std::size_t out_left = out.size();
  const std::size_t result = iconv(converter, &in_ptr, &in_left, &out_ptr, &out_left);
  iconv_close(converter);
  if (result == std::size_t(-1) || in_left != 0) {
    throw InputError(
        path, "",
        fmt::format("is {} text (byte-order mark {}), but byte {} is not valid {}; save it as "
                    "UTF-8",
                    encoding, mark, bytes.size() - in_left + 2, encoding));
  }
  out.resize(out.size() - out_left);
  return out;
}

// The file as UTF-8 text. `kind` ("OBJ", "MTL") names it in messages. A UTF-8 byte-order mark is
// dropped, UTF-16 with one is converted; UTF-32 and NUL bytes (binary files, UTF-16 without a
// byte-order mark) are refused by name, rather than parsed into "no faces".
std::string read_text(const std::string& path, const char* kind) {
  std::string result = read_regular_file(path, fmt::format("the {} file", kind), kMaxMeshFileBytes);
  const auto starts = [&](std::string_view mark) { return result.rfind(mark, 0) == 0; };
  using namespace std::string_view_literals;
  if (starts("\x00\x00\xFE\xFF"sv) || starts("\xFF\xFE\x00\x00"sv)) {
    throw InputError(path, "",
                     "is UTF-32 text (it starts with a UTF-32 byte-order mark); save it "
                     "as UTF-8 or ASCII");
  }
  if (starts("\xFE\xFF"sv)) return utf16_to_utf8(path, result.substr(2), "UTF-16BE", "FE FF");
  if (starts("\xFF\xFE"sv)) return utf16_to_utf8(path, result.substr(2), "UTF-16LE", "FF FE");
  // A UTF-8 byte order mark would hide the first line from tinyobjloader.
  if (starts("\xEF\xBB\xBF"sv)) result.erase(0, 3);
  const std::size_t nul = result.find('\0');
  if (nul != std::string::npos) {
    // ASCII text in UTF-16 has every other byte 0.
    std::size_t zeros = 0, sample = std::min<std::size_t>(result.size(), 200);
    for (std::size_t i = 0; i < sample; ++i) zeros += result[i] == '\0';
    const bool utf16 = zeros * 3 >= sample;
    throw InputError(
        path, fmt::format("line {}", line_of_byte(result, nul)),
        fmt::format(
            "byte {} is a NUL byte, which no {} text has: {}; save it as UTF-8 or ASCII", nul, kind,
            utf16 ? "it looks like UTF-16 without a byte-order mark" : "it is not a text file"));
  }
  return result;
}

// --- Checking the text ---------------------------------------------------------------------------

struct ObjScan {
  std::vector<int> face_lines;            // line of each face (all have >= 3 corners)
  std::vector<std::uint32_t> face_sizes;  // corners of each face
  std::vector<int> position_lines;        // line of each v, in order
  std::vector<int> normal_lines;          // line of each vn
  std::vector<int> texcoord_lines;        // line of each vt
  std::size_t points = 0, lines = 0;      // vertices of 'p' statements; 'l' statements
  int first_point_line = 0, first_line_line = 0;
  std::map<std::string, int> usemtl_lines;  // each usemtl name, with its first line
  std::map<std::string, int> mtllib_lines;  // each mtllib file name, with its first line
  bool has_content = false;                 // anything but blank lines and comments
};

std::string line_place(int line) {
  return fmt::format("line {}", line);
}

// Splits on spaces and tabs, as tinyobjloader does, into `words` (reused: no allocation a line).
void split_words(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && blank(line[pos])) ++pos;
    const std::size_t start = pos;
    while (pos < line.size() && !blank(line[pos])) ++pos;
    if (pos > start) words.push_back(line.substr(start, pos - start));
  }
}

// A coordinate must be a number (from_chars: no locale, the whole token) and finite. tinyobjloader
// would read "nan", "inf" or "abc" as 0 without a word.
void check_number(std::string_view token, int line, const std::string& path, const char* what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value,
                                         std::chars_format::general);
  const bool whole = !digits.empty() && end == digits.data() + digits.size();
  // "out of range" is both 1e999 (too large: not finite) and 1e-999 (too small: it is 0, as
  // tinyobjloader reads it).
  const bool overflow = ec == std::errc::result_out_of_range &&
                        digits.find("e-") == std::string_view::npos &&
                        digits.find("E-") == std::string_view::npos;
  if (whole && (overflow || (ec == std::errc() && !std::isfinite(value)))) {
    throw InputError(path, line_place(line),
                     fmt::format("{} '{}' is not a finite number", what, token));
  }
  if (!whole || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    throw InputError(path, line_place(line), fmt::format("{} '{}' is not a number", what, token));
  }
}

// One face corner: "v", "v/vt", "v//vn" or "v/vt/vn", each a non-zero integer; a negative one
// counts back from the last one defined so far and must not reach before the first.
void check_corner(std::string_view corner, int line, const std::string& path,
                  const int (&so_far)[3]) {
  static constexpr const char* kWhat[3] = {"vertex position", "texture coordinate", "normal"};
  const auto bad = [&](const std::string& why) {
    throw InputError(path, line_place(line), fmt::format("face vertex '{}' {}", corner, why));
  };
  int part = 0;
  std::size_t pos = 0;
  while (true) {
    const std::size_t slash = corner.find('/', pos);
    std::string_view text =
        corner.substr(pos, slash == std::string_view::npos ? std::string_view::npos : slash - pos);
    if (part > 2) bad("has more than three parts (expected v, v/vt, v//vn or v/vt/vn)");
    const bool may_be_empty = part == 1 && slash != std::string_view::npos;  // the "v//vn" form
    if (!(text.empty() && may_be_empty)) {
      if (!text.empty() && text.front() == '+') text.remove_prefix(1);
      long long index = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
      if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
        bad("is not an index (expected v, v/vt, v//vn or v/vt/vn with whole numbers)");
      }
      if (index == 0) bad("has index 0 (OBJ indices start at 1)");
      if (index > (1 << 30) || index < -(1 << 30)) bad("has an index too large to be real");
      if (index < 0 && -index > so_far[part]) {
        bad(fmt::format("counts back {} {}s, but only {} are defined before this line", -index,
                        kWhat[part], so_far[part]));
      }
    }
    if (slash == std::string_view::npos) break;
    pos = slash + 1;
    ++part;
  }
}

// Lines end at \n, \r\n or a lone \r, as tinyobjloader counts them.
ObjScan scan(const std::string& text, const std::string& path) {
  ObjScan result;
  std::vector<std::string_view> words;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view content(text.data() + pos, end - pos);
    pos = end + 1;
    if (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') pos = end + 2;
    ++line;

    split_words(content, words);
    if (words.empty() || words[0].front() == '#') continue;
    result.has_content = true;
    const std::string_view keyword = words[0];
    const std::size_t arguments = words.size() - 1;

    if (keyword == "v" || keyword == "vn") {
      const bool position = keyword == "v";
      const char* what = position ? "vertex coordinate" : "normal coordinate";
      if (arguments < 3) {
        throw InputError(
            path, line_place(line),
            fmt::format("'{}' needs three numbers (x y z), found {}", keyword, arguments));
      }
      for (std::size_t i = 1; i <= 3; ++i) check_number(words[i], line, path, what);
      (position ? result.position_lines : result.normal_lines).push_back(line);
    } else if (keyword == "vt") {
      if (arguments < 1) {
        throw InputError(path, line_place(line), "'vt' needs at least one number (u [v [w]])");
      }
      for (std::size_t i = 1; i <= std::min<std::size_t>(arguments, 3); ++i) {
        check_number(words[i], line, path, "texture coordinate");
      }
      result.texcoord_lines.push_back(line);
    } else if (keyword == "f") {
      if (arguments < 3) {
        throw InputError(path, line_place(line),
                         fmt::format("a face needs at least 3 vertices, found {}", arguments));
      }
      const int so_far[3] = {int(result.position_lines.size()), int(result.texcoord_lines.size()),
                             int(result.normal_lines.size())};
      for (std::size_t i = 1; i < words.size(); ++i) check_corner(words[i], line, path, so_far);
      result.face_lines.push_back(line);
      result.face_sizes.push_back(std::uint32_t(arguments));
    } else if (keyword == "p") {
      if (result.points == 0) result.first_point_line = line;
      result.points += arguments;
    } else if (keyword == "l") {
      if (result.lines == 0) result.first_line_line = line;
      ++result.lines;
    } else if (keyword == "usemtl" || keyword == "mtllib") {
      // The rest of the line, as tinyobjloader reads it (a usemtl name may contain spaces).
      std::string_view rest = content.substr(content.find(keyword) + keyword.size());
      rest.remove_prefix(std::min(rest.find_first_not_of(" \t"), rest.size()));
      rest = rest.substr(0, rest.find_last_not_of(" \t") + 1);
      if (keyword == "usemtl") {
        result.usemtl_lines.try_emplace(std::string(rest), line);
      } else {
        for (std::size_t w = 1; w < words.size(); ++w) {
          result.mtllib_lines.try_emplace(std::string(words[w]), line);
        }
      }
    }
  }
  return result;
}

// "... line 12 ..." in tinyobjloader's error text, as our "line 12"; "" when there is none.
std::string place_from_tinyobj(const std::string& error) {
  static const std::regex kLine(R"(line[: ]*([0-9]+))");
  std::smatch match;
  if (std::regex_search(error, match, kLine)) return "line " + match[1].str();
  return "";
}

// --- Building the mesh --------------------------------------------------------------------------

struct CornerKey {
  int position, normal, texcoord;
  bool operator==(const CornerKey&) const = default;
};
struct CornerKeyHash {
  std::size_t operator()(const CornerKey& k) const {
    std::size_t h = std::size_t(k.position) * 0x9E3779B97F4A7C15ull;
    h ^= std::size_t(k.normal) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= std::size_t(k.texcoord) + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return h;
  }
};

bool finite3(const std::vector<tinyobj::real_t>& values, std::size_t i) {
  return std::isfinite(values[3 * i]) && std::isfinite(values[3 * i + 1]) &&
         std::isfinite(values[3 * i + 2]);
}

// Coordinates that overflow a float (1e39) pass the text check and come out infinite.
void check_finite(const tinyobj::attrib_t& attrib, const ObjScan& scan, const std::string& path) {
  const auto report = [&](const std::vector<int>& lines, std::size_t i, const char* what) {
    const std::string place = i < lines.size() ? line_place(lines[i]) : "";
    throw InputError(path, place, fmt::format("{} is too large for a float", what));
  };
  for (std::size_t i = 0; i < attrib.vertices.size() / 3; ++i) {
    if (!finite3(attrib.vertices, i)) report(scan.position_lines, i, "a vertex coordinate");
  }
  for (std::size_t i = 0; i < attrib.normals.size() / 3; ++i) {
    if (!finite3(attrib.normals, i)) report(scan.normal_lines, i, "a normal coordinate");
  }
  for (std::size_t i = 0; i < attrib.texcoords.size(); ++i) {
    if (!std::isfinite(attrib.texcoords[i])) {
      report(scan.texcoord_lines, i / 2, "a texture coordinate");
    }
  }
}

// --- Materials -----------------------------------------------------------------------------------

// A file named in an MTL or OBJ, relative to `folder`: as written; then, when that is missing and
// it has backslashes (Windows exporters), with them read as '/'. "" when neither exists.
std::string find_file(const fs::path& folder, const std::string& written) {
  std::error_code ec;
  const auto existing = [&](const std::string& name) -> std::string {
    const fs::path candidate = (folder / name).lexically_normal();
    return fs::is_regular_file(candidate, ec) ? candidate.string() : std::string();
  };
  std::string found = existing(written);
  if (found.empty() && written.find('\\') != std::string::npos) {
    std::string slashed = written;
    std::replace(slashed.begin(), slashed.end(), '\\', '/');
    found = existing(slashed);
  }
  return found;
}

// tinyobjloader's MaterialReader for mtllib: finds the file beside the OBJ, reads it as
// read_text does (so encodings get the same messages), and hands it to tinyobjloader's LoadMtl.
// It remembers which file each material came from and what went wrong, for the messages.
class MtlLibrary : public tinyobj::MaterialReader {
 public:
  explicit MtlLibrary(fs::path folder) : folder_(std::move(folder)) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* map, std::string* /*warn*/,
                  std::string* err) override {
    const std::string path = find_file(folder_, name);
    if (path.empty()) {
      missing.push_back(name);
      return false;
    }
    std::string text;
    try {
      text = read_text(path, "MTL");
    } catch (const InputError& e) {
      if (!error) error = e;
      return false;
    }
    std::istringstream in(text);
    std::string mtl_warnings;
    const std::size_t first = materials->size();
    tinyobj::LoadMtl(map, materials, &in, &mtl_warnings, err);
    sources.resize(materials->size(), path);
    for (std::size_t i = first; i < materials->size(); ++i) sources[i] = path;
    std::istringstream lines(mtl_warnings);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) warnings.push_back(fmt::format("{}: {}", path, line));
    }
    return true;
  }

  std::vector<std::string> sources;   // the .mtl of each material, by index
  std::vector<std::string> missing;   // mtllib names not found
  std::vector<std::string> warnings;  // LoadMtl's own
  std::optional<InputError> error;    // the first .mtl that could not be read

 private:
  fs::path folder_;
};

vec4 color(const tinyobj::real_t (&c)[3], float alpha = 1.0f) {
  return vec4(c[0], c[1], c[2], alpha);
}
bool nonzero(const tinyobj::real_t (&c)[3]) {
  return c[0] != 0.0f || c[1] != 0.0f || c[2] != 0.0f;
}
std::string rgb(const tinyobj::real_t (&c)[3]) {
  return fmt::format("{} {} {}", c[0], c[1], c[2]);
}

// One MTL material onto glMaterial (docs/scene-format.md, "MTL materials"): Ka -> ambient,
// Kd -> diffuse (alpha d), Ks -> specular, Ns -> shininess (clamped to GL's 0 .. 128),
// Ke -> emission, map_Kd -> the texture (GL_MODULATE). What has no place in the OpenGL model is
// listed as ignored, or as a warning when it changes how the model looks.
ObjMaterial map_material(const tinyobj::material_t& t, const std::string& mtl_path) {
  ObjMaterial o;
  o.mtl_path = mtl_path;
  Material& m = o.material;
  m.name = t.name;
  m.ambient = color(t.ambient);
  m.diffuse = color(t.diffuse, std::clamp(float(t.dissolve), 0.0f, 1.0f));
  m.specular = color(t.specular);
  m.emission = color(t.emission);
  m.shininess = std::clamp(float(t.shininess), 0.0f, 128.0f);
  const auto used = [&](std::string s) { o.used.push_back(std::move(s)); };
  const auto ignored = [&](std::string s) { o.ignored.push_back(std::move(s)); };
  const auto warn = [&](std::string s) { o.warnings.push_back(std::move(s)); };

  if (nonzero(t.ambient)) used(fmt::format("Ka {}", rgb(t.ambient)));
  used(fmt::format("Kd {}", rgb(t.diffuse)));
  if (nonzero(t.emission)) used(fmt::format("Ke {}", rgb(t.emission)));
  if (t.illum == 1) {  // "color on, ambient on": no highlights
    if (nonzero(t.specular))
      ignored(fmt::format("Ks {} (illum 1 has no highlights)", rgb(t.specular)));
    m.specular = vec4(0.0f, 0.0f, 0.0f, 1.0f);
  } else if (nonzero(t.specular)) {
    used(fmt::format("Ks {}", rgb(t.specular)));
    if (t.shininess > 128.0f) {
      used(fmt::format("Ns {} (clamped to 128, GL_SHININESS's largest)", t.shininess));
    } else {
      used(fmt::format("Ns {}", t.shininess));
    }
  }
  if (t.illum >= 3) {
    warn(
        fmt::format("illum {}: reflection, refraction and ray-traced effects are beyond the "
                    "OpenGL model; lit as illum 2 (Ka, Kd, Ks)",
                    t.illum));
  } else if (t.illum == 1 || t.illum == 2) {
    used(fmt::format("illum {}", t.illum));
  }
  if (t.dissolve < 1.0f) {
    warn(
        fmt::format("d {}: transparency is not drawn (surfaces are opaque); kept as the "
                    "diffuse alpha, which the EXR's alpha shows",
                    t.dissolve));
  }

  if (!t.diffuse_texname.empty()) {
    o.texture_path = find_file(fs::path(mtl_path).parent_path(), t.diffuse_texname);
    if (o.texture_path.empty()) {
      warn(fmt::format("map_Kd \"{}\": not found beside {}; drawn without it", t.diffuse_texname,
                       mtl_path));
    } else {
      used(fmt::format("map_Kd {}", t.diffuse_texname));
      const tinyobj::texture_option_t& opt = t.diffuse_texopt;
      if (opt.scale[0] != 1.0f || opt.scale[1] != 1.0f || opt.origin_offset[0] != 0.0f ||
          opt.origin_offset[1] != 0.0f) {
        warn("map_Kd's -s / -o (texture scale and offset) are not applied");
      }
      if (opt.clamp) warn("map_Kd -clamp on is not applied (textures repeat, GL_REPEAT)");
    }
  }
  const std::pair<const std::string*, const char*> other_maps[] = {
      {&t.ambient_texname, "map_Ka (ambient texture)"},
      {&t.specular_texname, "map_Ks (specular texture)"},
      {&t.specular_highlight_texname, "map_Ns (shininess texture)"},
      {&t.bump_texname, "bump map (no normal perturbation in the OpenGL model)"},
      {&t.displacement_texname, "disp (displacement map)"},
      {&t.alpha_texname, "map_d (transparency texture; surfaces are opaque)"},
      {&t.reflection_texname, "refl (reflection map)"},
      {&t.normal_texname, "norm (normal map)"},
      {&t.emissive_texname, "map_Ke (emission texture)"},
      {&t.roughness_texname, "map_Pr (PBR roughness texture)"},
      {&t.metallic_texname, "map_Pm (PBR metallic texture)"},
      {&t.sheen_texname, "map_Ps (PBR sheen texture)"}};
  for (const auto& [name, what] : other_maps) {
    if (!name->empty()) warn(fmt::format("{} \"{}\" is not used", what, *name));
  }
  if (t.ior != 1.0f) ignored(fmt::format("Ni {} (refraction)", t.ior));
  if (nonzero(t.transmittance)) ignored(fmt::format("Tf {} (transmission)", rgb(t.transmittance)));
  const std::pair<float, const char*> pbr[] = {{t.roughness, "Pr"},
                                               {t.metallic, "Pm"},
                                               {t.sheen, "Ps"},
                                               {t.clearcoat_thickness, "Pc"},
                                               {t.clearcoat_roughness, "Pcr"},
                                               {t.anisotropy, "aniso"},
                                               {t.anisotropy_rotation, "anisor"}};
  for (const auto& [value, name] : pbr) {
    if (value != 0.0f) ignored(fmt::format("{} {} (PBR)", name, value));
  }
  for (const auto& [key, value] : t.unknown_parameter) {
    ignored(fmt::format("{} {} (unknown to tinyobjloader)", key, value));
  }
  return o;
}

// --- Building the meshes -------------------------------------------------------------------------

// One face as tinyobjloader returned it: its corners and its material.
struct FaceRef {
  const tinyobj::index_t* corners;
  std::uint32_t count;
  int material;  // tinyobjloader's material id; -1 for none
};

struct Parsed {
  ObjScan scan;
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::vector<FaceRef> faces;  // every face, file order
  bool all_have_normals = true;
  MtlLibrary library{fs::path()};
};

// What loading holds at its peak, per face and per corner of the file's faces and per byte of
// the file (docs/hardening.md, "OBJ meshes", measured): tinyobjloader's face records and
// indices, the face list, the triangles and the mesh. Checked against the memory budget
// before tinyobjloader parses anything, so that a file of many short faces is refused, not
// loaded until the machine swaps.
constexpr std::uint64_t kLoadBytesPerFace = 40, kLoadBytesPerCorner = 56, kLoadBytesPerByte = 2;

void check_load_memory(const std::string& path, std::size_t file_bytes, const ObjScan& scan) {
  std::uint64_t corners = 0;
  for (const std::uint32_t n : scan.face_sizes) corners += n;
  const std::uint64_t faces = scan.face_sizes.size();
  const std::uint64_t needed =
      kLoadBytesPerByte * file_bytes + kLoadBytesPerFace * faces + kLoadBytesPerCorner * corners;
  const std::uint64_t budget = memory_budget();
  if (needed <= budget) return;
  throw InputError(path, "",
                   fmt::format("its {} faces ({} corners) need about {} to load, over the memory "
                               "budget of {}; use --memory-budget SIZE or a smaller mesh",
                               faces, corners, byte_size_text(needed), byte_size_text(budget)));
}

// Reads, checks and parses the file; every face checked, in file order.
void parse(const std::string& path, Parsed& out) {
  std::string text = read_text(path, "OBJ");
  out.scan = scan(text, path);
  const ObjScan& checked = out.scan;
  if (!checked.has_content) throw InputError(path, "", "the file is empty");
  if (checked.face_lines.empty()) {
    std::vector<std::string> has;
    if (!checked.position_lines.empty()) {
      has.push_back(fmt::format("{} vertex positions", checked.position_lines.size()));
    }
    if (checked.points > 0) has.push_back(fmt::format("{} points ('p')", checked.points));
    if (checked.lines > 0) has.push_back(fmt::format("{} lines ('l')", checked.lines));
    std::string list;
    for (std::size_t i = 0; i < has.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == has.size() ? " and " : ", ") + has[i];
    }
    throw InputError(path, "",
                     list.empty() ? "the file has no faces ('f' lines), so there is nothing to "
                                    "render"
                                  : fmt::format("the file has {}, no faces ('f' lines): nothing "
                                                "to render (only faces are drawn)",
                                                list));
  }

  check_load_memory(path, text.size(), checked);

  // Triangulation is ours (polygon.h), so that tinyobjloader's faces are the file's faces.
  out.library = MtlLibrary(fs::path(path).parent_path());
  std::istringstream in(std::move(text));  // the stream takes the text: one copy, not two
  std::string warnings, error;
  const bool ok = tinyobj::LoadObj(&out.attrib, &out.shapes, &out.materials, &warnings, &error, &in,
                                   &out.library, /*triangulate=*/false,
                                   /*default_vcols_fallback=*/false);
  if (out.library.error) throw *out.library.error;
  if (!ok) {
    const std::string first_line = error.substr(0, error.find('\n'));
    throw InputError(path, place_from_tinyobj(error),
                     "tinyobjloader cannot parse the file: " + first_line);
  }
  const tinyobj::attrib_t& attrib = out.attrib;
  check_finite(attrib, checked, path);
  const int position_count = int(attrib.vertices.size() / 3);
  const int normal_count = int(attrib.normals.size() / 3);
  const int texcoord_count = int(attrib.texcoords.size() / 2);

  // The file's faces, with their corner counts from the scan (tinyobjloader's byte wraps past
  // 255), and every corner's indices checked.
  const auto inconsistent = [&] {
    return InputError(path, "", "tinyobjloader returned other faces than the file has");
  };
  for (const tinyobj::shape_t& shape : out.shapes) {
    const tinyobj::mesh_t& mesh = shape.mesh;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      const std::size_t face = out.faces.size();
      if (face >= checked.face_sizes.size()) throw inconsistent();
      const std::uint32_t count = checked.face_sizes[face];
      if ((count & 0xFFu) != mesh.num_face_vertices[f] || offset + count > mesh.indices.size()) {
        throw inconsistent();
      }
      const int material = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      out.faces.push_back({&mesh.indices[offset], count, material});
      const std::string place = line_place(checked.face_lines[face]);
      for (std::size_t c = 0; c < count; ++c) {
        const tinyobj::index_t& index = mesh.indices[offset + c];
        const auto out_of_range = [&](const char* what, int value, int available) {
          throw InputError(path, place,
                           fmt::format("face refers to {} {}, but the file defines only {}", what,
                                       value + 1, available));
        };
        if (index.vertex_index < 0 || index.vertex_index >= position_count) {
          out_of_range("vertex position", index.vertex_index, position_count);
        }
        // -1 is "none"; scan() keeps relative indices from resolving below that.
        if (index.normal_index < -1 || index.normal_index >= normal_count) {
          out_of_range("normal", index.normal_index, normal_count);
        }
        if (index.texcoord_index < -1 || index.texcoord_index >= texcoord_count) {
          out_of_range("texture coordinate", index.texcoord_index, texcoord_count);
        }
        out.all_have_normals = out.all_have_normals && index.normal_index >= 0;
      }
      offset += count;
    }
    if (offset != mesh.indices.size()) throw inconsistent();
  }
  if (out.faces.size() != checked.face_sizes.size()) throw inconsistent();
}

// Builds one mesh per group; group_of[face] says which. Returns the faces that are not simple
// polygons (ear clipping found no ear), by face index.
std::vector<std::size_t> build(const Parsed& in, const std::vector<std::size_t>& group_of,
                               std::vector<ObjGroup>& groups, const std::string& path) {
  const tinyobj::attrib_t& attrib = in.attrib;
  const int position_count = int(attrib.vertices.size() / 3);
  const auto position = [&](int p) {
    return vec3(attrib.vertices[3 * p], attrib.vertices[3 * p + 1], attrib.vertices[3 * p + 2]);
  };
  struct GroupBuild {
    std::unordered_map<CornerKey, unsigned, CornerKeyHash> vertex_of;
    std::vector<int> position_of;  // OBJ position index of each mesh vertex
    std::vector<bool> needs_smooth_normal;
  };
  std::vector<GroupBuild> builds(groups.size());
  std::vector<glm::uvec3> position_triangles;  // every triangle in position indices
  std::vector<std::size_t> not_simple;
  std::vector<vec3> corner_positions;
  std::vector<unsigned> corner_vertices;

  const auto vertex = [&](std::size_t g, const tinyobj::index_t& index) {
    GroupBuild& b = builds[g];
    Mesh& mesh = groups[g].mesh;
    const CornerKey key{index.vertex_index, in.all_have_normals ? index.normal_index : -1,
                        index.texcoord_index};
    const auto [it, added] = b.vertex_of.try_emplace(key, unsigned(mesh.positions.size()));
    if (!added) return it->second;
    const int p = index.vertex_index;
    mesh.positions.push_back(position(p));
    b.position_of.push_back(p);
    vec3 normal(0.0f, 0.0f, 1.0f);
    bool smooth = true;
    if (in.all_have_normals) {
      const int n = index.normal_index;
      const vec3 file_normal(attrib.normals[3 * n], attrib.normals[3 * n + 1],
                             attrib.normals[3 * n + 2]);
      const float length = glm::length(file_normal);
      if (length > 0.0f && std::isfinite(length)) {
        normal = glm::normalize(file_normal / length);
        smooth = false;
      }
    }
    mesh.normals.push_back(normal);
    b.needs_smooth_normal.push_back(smooth);
    const int t = index.texcoord_index;
    mesh.texcoords.push_back(t >= 0 ? vec2(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1])
                                    : vec2(0.0f));
    return it->second;
  };

  for (std::size_t f = 0; f < in.faces.size(); ++f) {
    const FaceRef& face = in.faces[f];
    const std::size_t g = group_of[f];
    corner_positions.clear();
    for (std::uint32_t c = 0; c < face.count; ++c) {
      corner_positions.push_back(position(face.corners[c].vertex_index));
    }
    const PolygonTriangulation cut = triangulate_polygon(corner_positions);
    if (!cut.simple) not_simple.push_back(f);
    // The face's vertices in corner order (so vertices are numbered in the order the file's
    // corners first use them), then its triangles.
    corner_vertices.clear();
    for (std::uint32_t c = 0; c < face.count; ++c) {
      corner_vertices.push_back(vertex(g, face.corners[c]));
    }
    for (const uvec3& t : cut.triangles) {
      groups[g].mesh.triangles.emplace_back(corner_vertices[t.x], corner_vertices[t.y],
                                            corner_vertices[t.z]);
      groups[g].faces.push_back(std::uint32_t(f));
      position_triangles.emplace_back(face.corners[t.x].vertex_index,
                                      face.corners[t.y].vertex_index,
                                      face.corners[t.z].vertex_index);
    }
  }

  bool any_smooth = false;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].mesh.positions.size() > kMaxVertices) {
      throw InputError(path, "",
                       fmt::format("the mesh has {} distinct vertices; at most {} are supported",
                                   groups[g].mesh.positions.size(), kMaxVertices));
    }
    for (const bool smooth : builds[g].needs_smooth_normal) any_smooth = any_smooth || smooth;
  }
  // Smooth normals over the OBJ's own positions and all its faces, then handed to the vertices
  // that need one.
  if (any_smooth) {
    Mesh by_position;
    by_position.positions.resize(position_count);
    for (int p = 0; p < position_count; ++p) by_position.positions[p] = position(p);
    by_position.triangles = std::move(position_triangles);
    compute_smooth_normals(by_position);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      for (std::size_t v = 0; v < groups[g].mesh.normals.size(); ++v) {
        if (builds[g].needs_smooth_normal[v]) {
          groups[g].mesh.normals[v] = by_position.normals[builds[g].position_of[v]];
        }
      }
    }
  }
  return not_simple;
}

// "1-4, 9, 12-13" from sorted numbers.
std::string ranges(const std::vector<int>& numbers, std::size_t at_most = 6) {
  std::string s;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
    if (shown == at_most) return s + ", ...";
    s += (s.empty() ? "" : ", ") +
         (i == j ? std::to_string(numbers[i]) : fmt::format("{}-{}", numbers[i], numbers[j]));
    ++shown;
    i = j + 1;
  }
  return s;
}

}  // namespace

ObjModel load_obj_model(const std::string& path) {
  Parsed in;
  parse(path, in);
  const ObjScan& checked = in.scan;
  ObjModel model;
  model.face_count = in.faces.size();
  model.face_lines = checked.face_lines;

  for (std::size_t i = 0; i < in.materials.size(); ++i) {
    const std::string& source = i < in.library.sources.size() ? in.library.sources[i] : path;
    model.materials.push_back(map_material(in.materials[i], source));
  }

  // Groups: one per material id, in order of first use.
  std::map<int, std::size_t> group_of_material;
  std::vector<std::size_t> group_of(in.faces.size());
  for (std::size_t f = 0; f < in.faces.size(); ++f) {
    const int material = in.faces[f].material;
    const auto [it, added] = group_of_material.try_emplace(material, model.groups.size());
    if (added) {
      ObjGroup group;
      group.material = material;
      if (material >= 0) group.material_name = in.materials[std::size_t(material)].name;
      model.groups.push_back(std::move(group));
    }
    group_of[f] = it->second;
  }
  const std::vector<std::size_t> not_simple = build(in, group_of, model.groups, path);
  for (ObjGroup& group : model.groups) {
    std::vector<int> faces, lines;
    for (const std::uint32_t f : group.faces) {
      if (faces.empty() || faces.back() != int(f)) {
        faces.push_back(int(f));
        lines.push_back(checked.face_lines[f]);
      }
    }
    const std::string what = group.material >= 0 ? fmt::format("usemtl \"{}\"", group.material_name)
                                                 : std::string("no material");
    group.summary =
        fmt::format("{}: face{} {} of {} (line{} {})", what, faces.size() == 1 ? "" : "s",
                    ranges(faces), in.faces.size(), lines.size() == 1 ? "" : "s", ranges(lines));
  }

  // Warnings: what the file has that is not drawn, or not as written.
  std::vector<std::string>& w = model.warnings;
  for (const auto& [name, line] : checked.mtllib_lines) {
    if (std::find(in.library.missing.begin(), in.library.missing.end(), name) !=
        in.library.missing.end()) {
      w.push_back(
          fmt::format("line {}: mtllib \"{}\": file not found (looked in {}); its "
                      "materials are missing",
                      line, name, fs::path(path).parent_path().string()));
    }
  }
  for (const std::string& warning : in.library.warnings) w.push_back(warning);
  std::map<std::string, int> defined;
  for (std::size_t i = 0; i < in.materials.size(); ++i) defined.emplace(in.materials[i].name, 0);
  for (const auto& [name, line] : checked.usemtl_lines) {
    if (!defined.contains(name)) {
      w.push_back(fmt::format(
          "line {}: usemtl \"{}\": no such material in {}; its faces get the "
          "object's material",
          line, name,
          checked.mtllib_lines.empty() ? "the file (it has no mtllib)" : "the mtllib files"));
    }
  }
  if (checked.points > 0 || checked.lines > 0) {
    std::vector<std::string> parts;
    if (checked.points > 0) {
      parts.push_back(fmt::format("{} points ('p', first at line {})", checked.points,
                                  checked.first_point_line));
    }
    if (checked.lines > 0) {
      parts.push_back(
          fmt::format("{} lines ('l', first at line {})", checked.lines, checked.first_line_line));
    }
    w.push_back(fmt::format("{} not drawn: only faces are",
                            parts.size() == 2 ? parts[0] + " and " + parts[1] : parts[0]));
  }
  if (!not_simple.empty()) {
    std::vector<int> lines;
    for (const std::size_t f : not_simple) lines.push_back(checked.face_lines[f]);
    w.push_back(fmt::format(
        "{} {} not a simple polygon (crossing itself, or without area; "
        "line{} {}): triangulated anyway, {} triangles may overlap",
        not_simple.size(), not_simple.size() == 1 ? "face is" : "faces are",
        lines.size() == 1 ? "" : "s", ranges(lines), not_simple.size() == 1 ? "its" : "their"));
  }
  return model;
}

Mesh load_obj(const std::string& path) {
  Parsed in;
  parse(path, in);
  std::vector<ObjGroup> groups(1);
  build(in, std::vector<std::size_t>(in.faces.size(), 0), groups, path);
  return std::move(groups[0].mesh);
}

}  // namespace rayster
