// obj_loader.cpp: Wavefront OBJ files and their MTL materials, through tinyobjloader.
//
// tinyobjloader parses the OBJ through its callback interface (LoadObjWithCallback) and,
// through the MaterialReader below, its mtllib files (its own LoadMtl). Each face is triangulated
// and added to its mesh as tinyobjloader reports it, so that no face is kept beyond what the mesh
// needs (LoadObj's per-face index lists cost several times the file). Before it parses, a short
// pass over the text checks what tinyobjloader would let through silently (it reads "nan" or
// "abc" as 0, and reports an out-of-range index only as a warning pointing at the last line),
// and remembers the line of every face, so that every error can name the line at fault.
//
// The callback interface reports less than LoadObj did, and this file makes up for it, so that
// the meshes are what LoadObj's lists gave: indices come raw (1-based, negative ones relative,
// 0 for none) and are resolved here, against the counts defined so far, as LoadObj's fixIndex
// does; material ids are looked up here, by the first word of the usemtl name as LoadObj read
// it (the callback passes the rest of the line); a line "usemtl" alone or "usemtlNAME", which
// LoadObj took as a usemtl and the callback skips, is found by the line check and applied before
// the next face; the 'l', 'p' and 'vw' lines LoadObj refused are refused by the line check.
// Groups ('g', 'o') and smoothing groups ('s') are not used, as before: faces merge in file order.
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
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <type_traits>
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

// A usemtl line that tinyobjloader's callback interface does not report: "usemtl" alone (name
// "") or "usemtlNAME" without a space; LoadObj took both as a usemtl.
struct UnreportedUsemtl {
  int line;
  std::string name;
};

struct ObjScan {
  std::vector<int> face_lines;        // line of each face (all have >= 3 corners)
  std::uint64_t corners = 0;          // corners of all faces
  bool all_have_normals = true;       // every face corner has a normal index (v//vn, v/vt/vn)
  bool forward_reference = false;     // some face refers to a v, vt or vn defined after it
  std::vector<int> position_lines;    // line of each v, in order
  std::vector<int> normal_lines;      // line of each vn
  std::vector<int> texcoord_lines;    // line of each vt
  std::size_t points = 0, lines = 0;  // vertices of 'p' statements; 'l' statements
  int first_point_line = 0, first_line_line = 0;
  std::map<std::string, int> usemtl_lines;  // each usemtl name, with its first line
  std::map<std::string, int> mtllib_lines;  // each mtllib file name, with its first line
  bool has_content = false;                 // anything but blank lines and comments
  std::vector<int> usemtl_reported;         // line of each usemtl the callback reports, in order
  std::vector<UnreportedUsemtl> usemtl_unreported;  // in order
  std::optional<InputError> tinyobj_refusal;        // the first line LoadObj refused to parse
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
// counts back from the last one defined so far and must not reach before the first. Returns
// whether the corner has a normal index; sets `forward` when it refers to one defined later.
bool check_corner(std::string_view corner, int line, const std::string& path,
                  const int (&so_far)[3], bool& forward) {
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
      if (index > so_far[part]) forward = true;
    }
    if (slash == std::string_view::npos) break;
    pos = slash + 1;
    ++part;
  }
  return part == 2;  // a third part is never empty (checked above)
}

// Whether tinyobjloader's LoadObj refused the rest of an 'l' or 'p' line: its parseTriple, step
// by step, failing where atoi reads an index as 0.
bool loadobj_refuses_indices(const std::string& rest) {
  const char* token = rest.c_str();
  const auto index = [&] {
    const bool ok = std::atoi(token) != 0;
    token += std::strcspn(token, "/ \t\r");
    return ok;
  };
  while (*token != '\0' && *token != '\r' && *token != '\n') {
    if (!index()) return true;
    if (*token == '/') {
      ++token;
      if (*token == '/') {  // i//k
        ++token;
        if (!index()) return true;
      } else {  // i/j or i/j/k
        if (!index()) return true;
        if (*token == '/') {
          ++token;
          if (!index()) return true;
        }
      }
    }
    token += std::strspn(token, " \t\r");
  }
  return false;
}

// Whether tinyobjloader's LoadObj refused this one line (used for its 'vw' skin weights, which
// it refuses with a negative joint; the callback interface skips them).
bool loadobj_refuses_line(std::string_view content) {
  std::istringstream in{std::string(content)};
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, error;
  return !tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &error, &in, nullptr,
                           /*triangulate=*/false, /*default_vcols_fallback=*/false);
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
    // Where the keyword ends in the line: LoadObj and its callback interface test the next
    // character.
    const std::size_t after = std::size_t(keyword.data() - content.data()) + keyword.size();
    // The first line LoadObj refused, as it said it (messages of tinyobjloader 2.0).
    const auto refused = [&](const std::string& what) {
      if (result.tinyobj_refusal) return;
      result.tinyobj_refusal =
          InputError(path, line_place(line),
                     fmt::format("tinyobjloader cannot parse the file: Failed parse `{}line {}.)",
                                 what, line));
    };
    if (keyword.starts_with("usemtl")) {
      if (keyword.size() == 6 && after < content.size()) {
        result.usemtl_reported.push_back(line);
      } else {
        result.usemtl_unreported.push_back({line, std::string(keyword.substr(6))});
      }
    }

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
      for (std::size_t i = 1; i < words.size(); ++i) {
        bool forward = false;
        const bool normal = check_corner(words[i], line, path, so_far, forward);
        result.all_have_normals = result.all_have_normals && normal;
        result.forward_reference = result.forward_reference || forward;
      }
      result.face_lines.push_back(line);
      result.corners += arguments;
    } else if (keyword == "p" || keyword == "l") {
      if (keyword == "p") {
        if (result.points == 0) result.first_point_line = line;
        result.points += arguments;
      } else {
        if (result.lines == 0) result.first_line_line = line;
        ++result.lines;
      }
      if (after < content.size() &&
          loadobj_refuses_indices(std::string(content.substr(after + 1)))) {
        refused(fmt::format("{}' line(e.g. zero value for vertex index. ", keyword));
      }
    } else if (keyword == "vw") {
      if (after < content.size() && loadobj_refuses_line(content)) {
        refused("vw' line. joint_id is negative. ");
      }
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
    names = map;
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
    all_materials = *materials;
    std::istringstream lines(mtl_warnings);
    for (std::string line; std::getline(lines, line);) {
      if (!line.empty()) warnings.push_back(fmt::format("{}: {}", path, line));
    }
    return true;
  }

  std::vector<tinyobj::material_t> all_materials;  // every material read, by index
  // tinyobjloader's material name -> index, while it parses (null before the first mtllib)
  const std::map<std::string, int>* names = nullptr;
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

// What loading holds at its peak (docs/hardening.md, "OBJ meshes", measured, with a margin): per
// byte of the file, its text in tinyobjloader's stream; per face, its line number; per corner,
// the triangles and their face numbers (16 bytes a triangle); per v, vt and vn line, its line
// number, its value and, for a v, its smooth-normal sum; per mesh vertex, its position, normal
// and texture coordinate, its position index and its entry in the table of corners already
// seen. Checked against the memory budget before tinyobjloader parses anything, counting one
// vertex a position (at most one a corner), so that a file of many short faces is refused, not
// loaded until the machine swaps; and again while the meshes grow past that many vertices.
constexpr std::uint64_t kLoadBytesPerByte = 2, kLoadBytesPerFace = 8, kLoadBytesPerCorner = 32,
                        kLoadBytesPerCoordinate = 48, kLoadBytesPerVertex = 128;

// The estimate for `vertices` mesh vertices in all.
std::uint64_t load_memory(std::size_t file_bytes, const ObjScan& checked, std::uint64_t vertices) {
  const std::uint64_t coordinates =
      checked.position_lines.size() + checked.normal_lines.size() + checked.texcoord_lines.size();
  return kLoadBytesPerByte * file_bytes + kLoadBytesPerFace * checked.face_lines.size() +
         kLoadBytesPerCorner * checked.corners + kLoadBytesPerCoordinate * coordinates +
         kLoadBytesPerVertex * vertices;
}

// The vertices the first check counts on: one a position, at most one a corner.
std::uint64_t expected_vertices(const ObjScan& checked) {
  return std::min<std::uint64_t>(checked.position_lines.size(), checked.corners);
}

// Refuses the file when `needed` is over the memory budget.
void check_load_memory(const std::string& path, const ObjScan& checked, std::uint64_t needed) {
  const std::uint64_t budget = memory_budget();
  if (needed <= budget) return;
  throw InputError(path, "",
                   fmt::format("its {} faces ({} corners) need about {} to load, over the memory "
                               "budget of {}; use --memory-budget SIZE or a smaller mesh",
                               checked.face_lines.size(), checked.corners, byte_size_text(needed),
                               byte_size_text(budget)));
}

// What the line check found that stops the file before tinyobjloader parses it.
void check_scan(const std::string& path, std::size_t file_bytes, const ObjScan& checked) {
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

  check_load_memory(path, checked, load_memory(file_bytes, checked, expected_vertices(checked)));
  if (checked.tinyobj_refusal) throw *checked.tinyobj_refusal;
}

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

// One face corner as indices into the file's positions, texture coordinates and normals:
// 0-based, -1 for none.
struct Corner {
  int position, normal, texcoord;
};

// An OBJ index as tinyobjloader's callback passes it (1-based, negative = relative to the
// `count` defined so far, 0 = none) as LoadObj's fixIndex resolved it.
int resolve_index(int raw, std::size_t count) {
  if (raw > 0) return raw - 1;
  if (raw < 0) return int(count) + raw;
  return -1;
}

// The first word of a usemtl name as LoadObj read it (its parseString); the callback interface
// passes the rest of the line.
std::string first_word(const char* text) {
  text += std::strspn(text, " \t");
  return std::string(text, std::strcspn(text, " \t\r"));
}

// The meshes of an OBJ file, built face by face from tinyobjloader's callbacks: one group per
// usemtl material in order of first use, or all faces in one group (`one_group`). A face is
// triangulated and added to its group's mesh when tinyobjloader reports it, so that only the
// meshes grow with the faces. A file whose faces refer to vertices defined after them (the line
// check says so before parsing) keeps its faces' corners until the end and builds them then.
class ObjBuilder {
 public:
  ObjBuilder(const std::string& path, std::size_t file_bytes, const ObjScan& checked,
             MtlLibrary& library, bool one_group)
      : path_(path),
        file_bytes_(file_bytes),
        scan_(checked),
        library_(library),
        one_group_(one_group),
        vertices_checked_(expected_vertices(checked)) {
    positions_.reserve(checked.position_lines.size());
    normals_.reserve(checked.normal_lines.size());
    texcoords_.reserve(checked.texcoord_lines.size());
    if (one_group) add_group(-1);
    if (checked.forward_reference) {
      deferred_corners_.reserve(checked.corners);
      deferred_faces_.reserve(checked.face_lines.size());
    }
  }

  // Parses `text` (the file's) and builds the meshes; throws InputError naming the file and line.
  void parse(std::string text) {
    tinyobj::callback_t callbacks;
    callbacks.vertex_cb = [](void* self, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
                             tinyobj::real_t) {
      static_cast<ObjBuilder*>(self)->add_coordinate(positions_of, vec3(x, y, z));
    };
    callbacks.normal_cb = [](void* self, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z) {
      static_cast<ObjBuilder*>(self)->add_coordinate(normals_of, vec3(x, y, z));
    };
    callbacks.texcoord_cb = [](void* self, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t) {
      static_cast<ObjBuilder*>(self)->add_coordinate(texcoords_of, vec2(x, y));
    };
    callbacks.index_cb = [](void* self, tinyobj::index_t* indices, int count) {
      static_cast<ObjBuilder*>(self)->on_face(indices, count);
    };
    callbacks.usemtl_cb = [](void* self, const char* name, int) {
      static_cast<ObjBuilder*>(self)->on_usemtl(name);
    };
    // Not mtllib_cb: tinyobjloader calls it with the address of its first material, which an
    // mtllib of no materials does not have; the MaterialReader keeps the materials instead.
    {
      std::istringstream in(std::move(text));  // the stream takes the text: one copy, not two
      std::string warnings, error;
      const bool ok =
          tinyobj::LoadObjWithCallback(in, callbacks, this, &library_, &warnings, &error);
      library_.names = nullptr;  // tinyobjloader's map is gone
      if (library_.error) throw *library_.error;
      if (!ok) {
        const std::string first_line = error.substr(0, error.find('\n'));
        throw InputError(path_, place_from_tinyobj(error),
                         "tinyobjloader cannot parse the file: " + first_line);
      }
    }  // the text is freed here
    finish();
  }

  std::vector<ObjGroup> groups;
  std::vector<std::size_t> not_simple;  // faces that are not simple polygons, by face index

 private:
  struct GroupBuild {
    std::unordered_map<CornerKey, unsigned, CornerKeyHash> vertex_of;
    std::vector<int> position_of;  // OBJ position index of each mesh vertex
    std::vector<bool> needs_smooth_normal;
  };
  struct DeferredFace {
    std::uint32_t count;
    int material;
  };

  static constexpr int positions_of = 0, texcoords_of = 1, normals_of = 2;

  InputError inconsistent() const {
    return InputError(path_, "", "tinyobjloader returned other faces than the file has");
  }

  // A v, vt or vn; the first that is not finite (a number that overflows a float) is reported
  // after parsing, as the line check cannot see it, and no face is built after it.
  template <class V>
  void add_coordinate(int kind, const V& value) {
    std::size_t index = 0;
    if constexpr (std::is_same_v<V, vec2>) {
      texcoords_.push_back(value);
      index = texcoords_.size() - 1;
    } else {
      std::vector<vec3>& list = kind == positions_of ? positions_ : normals_;
      list.push_back(value);
      index = list.size() - 1;
    }
    bool finite = true;
    for (int i = 0; i < V::length(); ++i) finite = finite && std::isfinite(value[i]);
    if (!finite && first_not_finite_[kind] < 0) {
      first_not_finite_[kind] = std::ptrdiff_t(index);
      failed_ = true;
    }
  }

  int material_id(const std::string& name) const {
    if (!library_.names) return -1;
    const auto it = library_.names->find(name);
    return it == library_.names->end() ? -1 : it->second;
  }

  void on_usemtl(const char* name) {
    const std::size_t k = usemtl_count_++;
    const int line = k < scan_.usemtl_reported.size() ? scan_.usemtl_reported[k] : INT_MAX;
    // An unreported usemtl before this one has no face of its own.
    while (next_unreported_ < scan_.usemtl_unreported.size() &&
           scan_.usemtl_unreported[next_unreported_].line < line) {
      ++next_unreported_;
    }
    material_ = material_id(first_word(name));
  }

  void on_face(const tinyobj::index_t* indices, int count) {
    const std::size_t face = face_count_++;
    if (face >= scan_.face_lines.size() || count < 3) throw inconsistent();
    corner_count_ += std::uint64_t(count);
    const int line = scan_.face_lines[face];
    while (next_unreported_ < scan_.usemtl_unreported.size() &&
           scan_.usemtl_unreported[next_unreported_].line < line) {
      material_ = material_id(scan_.usemtl_unreported[next_unreported_].name);
      ++next_unreported_;
    }
    corners_.clear();
    for (int c = 0; c < count; ++c) {
      const tinyobj::index_t& raw = indices[c];
      corners_.push_back({resolve_index(raw.vertex_index, positions_.size()),
                          resolve_index(raw.normal_index, normals_.size()),
                          resolve_index(raw.texcoord_index, texcoords_.size())});
    }
    if (scan_.forward_reference) {
      deferred_corners_.insert(deferred_corners_.end(), corners_.begin(), corners_.end());
      deferred_faces_.push_back({std::uint32_t(count), material_});
      return;
    }
    if (failed_) return;  // a coordinate that is not finite: reported after parsing
    check_range(face, corners_.data(), corners_.size());  // never fails: no forward reference
    add_face(face, corners_.data(), corners_.size(), material_);
  }

  // Every index of the face within what the file defines.
  void check_range(std::size_t face, const Corner* corners, std::size_t count) const {
    const std::string place = line_place(scan_.face_lines[face]);
    const auto out_of_range = [&](const char* what, int value, std::size_t available) {
      throw InputError(path_, place,
                       fmt::format("face refers to {} {}, but the file defines only {}", what,
                                   value + 1, available));
    };
    for (std::size_t c = 0; c < count; ++c) {
      const Corner& corner = corners[c];
      if (corner.position < 0 || std::size_t(corner.position) >= positions_.size()) {
        out_of_range("vertex position", corner.position, positions_.size());
      }
      // -1 is "none"; the line check keeps relative indices from resolving below that.
      if (corner.normal < -1 ||
          (corner.normal >= 0 && std::size_t(corner.normal) >= normals_.size())) {
        out_of_range("normal", corner.normal, normals_.size());
      }
      if (corner.texcoord < -1 ||
          (corner.texcoord >= 0 && std::size_t(corner.texcoord) >= texcoords_.size())) {
        out_of_range("texture coordinate", corner.texcoord, texcoords_.size());
      }
    }
  }

  std::size_t add_group(int material) {
    ObjGroup group;
    group.material = material;
    if (material >= 0) group.material_name = library_.all_materials[std::size_t(material)].name;
    GroupBuild build;
    // With one group, its size is known: n - 2 triangles a face of n corners, and about one
    // vertex a position (the memory estimate's count), so that the vectors do not grow by
    // doubling, holding the old and the new storage at once.
    if (one_group_ || (scan_.usemtl_reported.empty() && scan_.usemtl_unreported.empty())) {
      const std::uint64_t triangles = scan_.corners - 2 * scan_.face_lines.size();
      group.mesh.triangles.reserve(triangles);
      group.faces.reserve(triangles);
      const std::uint64_t vertices = expected_vertices(scan_);
      group.mesh.positions.reserve(vertices);
      group.mesh.normals.reserve(vertices);
      group.mesh.texcoords.reserve(vertices);
      build.vertex_of.reserve(vertices);
      build.position_of.reserve(vertices);
      build.needs_smooth_normal.reserve(vertices);
    }
    groups.push_back(std::move(group));
    builds_.push_back(std::move(build));
    return groups.size() - 1;
  }

  std::size_t group_of(int material) {
    if (one_group_) return 0;
    const auto it = group_of_material_.find(material);
    if (it != group_of_material_.end()) return it->second;
    const std::size_t g = add_group(material);
    group_of_material_.emplace(material, g);
    return g;
  }

  unsigned vertex(std::size_t g, const Corner& corner) {
    GroupBuild& b = builds_[g];
    Mesh& mesh = groups[g].mesh;
    const bool with_normals = scan_.all_have_normals;
    const CornerKey key{corner.position, with_normals ? corner.normal : -1, corner.texcoord};
    const auto [it, added] = b.vertex_of.try_emplace(key, unsigned(mesh.positions.size()));
    if (!added) return it->second;
    // More vertices than the budget was checked for: checked again, every 64k of them.
    if (++vertices_ > vertices_checked_ + 65535) {
      vertices_checked_ = vertices_;
      check_load_memory(path_, scan_, load_memory(file_bytes_, scan_, vertices_));
    }
    mesh.positions.push_back(positions_[std::size_t(corner.position)]);
    b.position_of.push_back(corner.position);
    vec3 normal(0.0f, 0.0f, 1.0f);
    bool smooth = true;
    if (with_normals) {
      const vec3 file_normal = normals_[std::size_t(corner.normal)];
      const float length = glm::length(file_normal);
      if (length > 0.0f && std::isfinite(length)) {
        normal = glm::normalize(file_normal / length);
        smooth = false;
      }
    }
    mesh.normals.push_back(normal);
    b.needs_smooth_normal.push_back(smooth);
    any_smooth_ = any_smooth_ || smooth;
    const int t = corner.texcoord;
    mesh.texcoords.push_back(t >= 0 ? texcoords_[std::size_t(t)] : vec2(0.0f));
    return it->second;
  }

  // Triangulates face `face` and adds it to its group's mesh; adds its triangles' area-weighted
  // normals to the smooth-normal sums of their positions, in file order, as compute_smooth_normals
  // (mesh.h) does over the file's positions.
  void add_face(std::size_t face, const Corner* corners, std::size_t count, int material) {
    const std::size_t g = group_of(material);
    corner_positions_.clear();
    for (std::size_t c = 0; c < count; ++c) {
      corner_positions_.push_back(positions_[std::size_t(corners[c].position)]);
    }
    const PolygonTriangulation cut = triangulate_polygon(corner_positions_);
    if (!cut.simple) not_simple.push_back(face);
    // The face's vertices in corner order (so vertices are numbered in the order the file's
    // corners first use them), then its triangles.
    corner_vertices_.clear();
    for (std::size_t c = 0; c < count; ++c) corner_vertices_.push_back(vertex(g, corners[c]));
    if (smooth_sums_.empty()) smooth_sums_.assign(scan_.position_lines.size(), glm::dvec3(0.0));
    for (const uvec3& t : cut.triangles) {
      groups[g].mesh.triangles.emplace_back(corner_vertices_[t.x], corner_vertices_[t.y],
                                            corner_vertices_[t.z]);
      groups[g].faces.push_back(std::uint32_t(face));
      const std::size_t a = std::size_t(corners[t.x].position);
      const std::size_t b = std::size_t(corners[t.y].position);
      const std::size_t c = std::size_t(corners[t.z].position);
      if (a >= smooth_sums_.size() || b >= smooth_sums_.size() || c >= smooth_sums_.size()) {
        throw inconsistent();
      }
      const glm::dvec3 p0(positions_[a]);
      const glm::dvec3 p1(positions_[b]);
      const glm::dvec3 p2(positions_[c]);
      const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
      if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) continue;
      smooth_sums_[a] += n;
      smooth_sums_[b] += n;
      smooth_sums_[c] += n;
    }
  }

  // After parsing: the checks that need the whole file, the faces kept until now, the smooth
  // normals.
  void finish() {
    if (face_count_ != scan_.face_lines.size() || corner_count_ != scan_.corners) {
      throw inconsistent();
    }
    // Coordinates that overflow a float (1e39) pass the text check and come out infinite.
    const std::vector<int>* lines[3] = {&scan_.position_lines, &scan_.texcoord_lines,
                                        &scan_.normal_lines};
    static constexpr const char* kWhat[3] = {"a vertex coordinate", "a texture coordinate",
                                             "a normal coordinate"};
    for (const int kind : {positions_of, normals_of, texcoords_of}) {
      const std::ptrdiff_t i = first_not_finite_[kind];
      if (i < 0) continue;
      const std::string place =
          std::size_t(i) < lines[kind]->size() ? line_place((*lines[kind])[std::size_t(i)]) : "";
      throw InputError(path_, place, fmt::format("{} is too large for a float", kWhat[kind]));
    }
    if (scan_.forward_reference) {
      std::size_t offset = 0;
      for (std::size_t f = 0; f < deferred_faces_.size(); ++f) {
        check_range(f, &deferred_corners_[offset], deferred_faces_[f].count);
        offset += deferred_faces_[f].count;
      }
      offset = 0;
      for (std::size_t f = 0; f < deferred_faces_.size(); ++f) {
        add_face(f, &deferred_corners_[offset], deferred_faces_[f].count,
                 deferred_faces_[f].material);
        offset += deferred_faces_[f].count;
      }
      std::vector<Corner>().swap(deferred_corners_);
      std::vector<DeferredFace>().swap(deferred_faces_);
    }
    for (const ObjGroup& group : groups) {
      if (group.mesh.positions.size() > kMaxVertices) {
        throw InputError(path_, "",
                         fmt::format("the mesh has {} distinct vertices; at most {} are supported",
                                     group.mesh.positions.size(), kMaxVertices));
      }
    }
    // Smooth normals over the OBJ's own positions and all its faces (the sums), then handed to
    // the vertices that need one; normalized as compute_smooth_normals does.
    if (any_smooth_) {
      for (std::size_t g = 0; g < groups.size(); ++g) {
        for (std::size_t v = 0; v < groups[g].mesh.normals.size(); ++v) {
          if (!builds_[g].needs_smooth_normal[v]) continue;
          const glm::dvec3& sum = smooth_sums_[std::size_t(builds_[g].position_of[v])];
          const double length = glm::length(sum);
          groups[g].mesh.normals[v] = length > 0.0 && std::isfinite(length)
                                          ? glm::normalize(vec3(sum / length))
                                          : vec3(0.0f, 0.0f, 1.0f);
        }
      }
    }
  }

  const std::string& path_;
  const std::size_t file_bytes_;
  const ObjScan& scan_;
  MtlLibrary& library_;
  const bool one_group_;
  std::uint64_t vertices_ = 0;      // mesh vertices of all groups
  std::uint64_t vertices_checked_;  // the vertices the memory budget was last checked for

  std::vector<vec3> positions_, normals_;
  std::vector<vec2> texcoords_;
  std::ptrdiff_t first_not_finite_[3] = {-1, -1, -1};  // by kind: v, vt, vn
  bool failed_ = false;

  std::size_t face_count_ = 0;
  std::uint64_t corner_count_ = 0;
  int material_ = -1;  // tinyobjloader's material id of the faces now; -1 for none
  std::size_t usemtl_count_ = 0, next_unreported_ = 0;

  std::map<int, std::size_t> group_of_material_;
  std::vector<GroupBuild> builds_;
  std::vector<glm::dvec3> smooth_sums_;  // by OBJ position index
  bool any_smooth_ = false;

  std::vector<Corner> deferred_corners_;  // with forward references only: every face's corners
  std::vector<DeferredFace> deferred_faces_;

  std::vector<Corner> corners_;  // the face at hand (reused)
  std::vector<vec3> corner_positions_;
  std::vector<unsigned> corner_vertices_;
};

// "1-4, 9, 12-13" from increasing numbers, given one at a time: at most `at_most` ranges, then
// ", ...".
class RangeText {
 public:
  void add(int n) {
    ++count_;
    if (runs_ > 0 && n == last_ + 1) {
      last_ = n;
      return;
    }
    close();
    ++runs_;
    first_ = last_ = n;
  }
  std::size_t count() const { return count_; }
  std::string text() {
    close();
    return more_ ? text_ + ", ..." : text_;
  }

 private:
  static constexpr std::size_t at_most_ = 6;
  void close() {
    if (runs_ == 0 || closed_ == runs_) return;
    closed_ = runs_;
    if (runs_ > at_most_) {
      more_ = true;
      return;
    }
    text_ += (text_.empty() ? "" : ", ") +
             (first_ == last_ ? std::to_string(first_) : fmt::format("{}-{}", first_, last_));
  }
  std::size_t count_ = 0, runs_ = 0, closed_ = 0;
  int first_ = 0, last_ = 0;
  bool more_ = false;
  std::string text_;
};

// Reads and checks the file, then parses it into its meshes (`groups`).
void load(const std::string& path, ObjScan& checked, MtlLibrary& library,
          std::vector<ObjGroup>& groups, std::vector<std::size_t>& not_simple, bool one_group) {
  std::string text = read_text(path, "OBJ");
  checked = scan(text, path);
  check_scan(path, text.size(), checked);
  ObjBuilder builder(path, text.size(), checked, library, one_group);
  builder.parse(std::move(text));
  groups = std::move(builder.groups);
  not_simple = std::move(builder.not_simple);
}

}  // namespace

ObjModel load_obj_model(const std::string& path) {
  ObjScan checked;
  MtlLibrary library(fs::path(path).parent_path());
  ObjModel model;
  std::vector<std::size_t> not_simple;
  load(path, checked, library, model.groups, not_simple, /*one_group=*/false);
  const std::size_t face_count = checked.face_lines.size();
  model.face_count = face_count;
  const std::vector<tinyobj::material_t>& materials = library.all_materials;

  for (std::size_t i = 0; i < materials.size(); ++i) {
    const std::string& source = i < library.sources.size() ? library.sources[i] : path;
    model.materials.push_back(map_material(materials[i], source));
  }

  for (ObjGroup& group : model.groups) {
    RangeText faces, lines;
    bool first = true;
    std::uint32_t last = 0;
    for (const std::uint32_t f : group.faces) {
      if (first || f != last) {
        faces.add(int(f));
        lines.add(checked.face_lines[f]);
        first = false;
        last = f;
      }
    }
    const std::string what = group.material >= 0 ? fmt::format("usemtl \"{}\"", group.material_name)
                                                 : std::string("no material");
    group.summary =
        fmt::format("{}: face{} {} of {} (line{} {})", what, faces.count() == 1 ? "" : "s",
                    faces.text(), face_count, lines.count() == 1 ? "" : "s", lines.text());
  }

  // Warnings: what the file has that is not drawn, or not as written.
  std::vector<std::string>& w = model.warnings;
  for (const auto& [name, line] : checked.mtllib_lines) {
    if (std::find(library.missing.begin(), library.missing.end(), name) != library.missing.end()) {
      w.push_back(
          fmt::format("line {}: mtllib \"{}\": file not found (looked in {}); its "
                      "materials are missing",
                      line, name, fs::path(path).parent_path().string()));
    }
  }
  for (const std::string& warning : library.warnings) w.push_back(warning);
  std::map<std::string, int> defined;
  for (std::size_t i = 0; i < materials.size(); ++i) defined.emplace(materials[i].name, 0);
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
    RangeText line_text;
    for (const int line : lines) line_text.add(line);
    w.push_back(fmt::format(
        "{} {} not a simple polygon (crossing itself, or without area; "
        "line{} {}): triangulated anyway, {} triangles may overlap",
        not_simple.size(), not_simple.size() == 1 ? "face is" : "faces are",
        lines.size() == 1 ? "" : "s", line_text.text(), not_simple.size() == 1 ? "its" : "their"));
  }
  model.face_lines = std::move(checked.face_lines);
  return model;
}

Mesh load_obj(const std::string& path) {
  ObjScan checked;
  MtlLibrary library(fs::path(path).parent_path());
  std::vector<ObjGroup> groups;
  std::vector<std::size_t> not_simple;
  load(path, checked, library, groups, not_simple, /*one_group=*/true);
  return std::move(groups[0].mesh);
}

}  // namespace rayster
