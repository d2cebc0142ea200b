// obj_loader.cpp: Wavefront OBJ files into one Mesh, through tinyobjloader.
//
// tinyobjloader parses; before it does, a short pass over the text checks what tinyobjloader
// would let through silently (it reads "nan" or "abc" as 0, and reports an out-of-range index
// only as a warning pointing at the last line) and remembers the line of every face, so that
// every error can name the line at fault.
//
// What the mesh holds:
// - every shape (o/g groups) merged, faces in file order; a face of n vertices becomes the
//   fan (0, 1, 2), (0, 2, 3), ... (0, n-2, n-1), so face k's triangles are consecutive primIDs
//   and a file of triangles keeps primID = face index. (A fan is right for convex polygons,
//   which is what OBJ exporters write; triangulate concave ones in the modeller.)
// - one vertex per distinct (position, normal, texcoord) index triple, in order of first use,
//   so corners that share all three indices share the vertex (smooth shading, watertightness).
// - normals as in the file, normalized, when every face corner has one; otherwise smooth
//   normals for all vertices, area-weighted over the faces that share each position index (so
//   a texture seam does not become a shading seam, and v lines duplicated on purpose stay
//   sharp). A normal of zero length in the file is replaced by the smooth one.
// - texture coordinates (u, v) as in the file (t = 0 at the bottom, as OpenGL); (0, 0) where a
//   corner has none. Materials, smoothing groups, lines and points are ignored: the scene file
//   gives the material.
#include "common/obj_loader.h"

#include <fmt/core.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/error.h"

namespace rayster {

namespace {

// --- Reading the file ----------------------------------------------------------------------------

std::string read_text(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path, "", "file not found");
  if (fs::is_directory(status)) throw InputError(path, "", "is a directory, not an OBJ file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot be opened for reading");
  std::string result;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec) {
    result.resize(std::size_t(size));
    in.read(result.data(), std::streamsize(size));
    if (std::uintmax_t(in.gcount()) != size) throw InputError(path, "", "cannot be read");
  } else {  // not a regular file (a pipe, say): read to the end
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "cannot be read");
    result = std::move(text).str();
  }
  // A UTF-8 byte order mark would hide the first line from tinyobjloader.
  if (result.rfind("\xEF\xBB\xBF", 0) == 0) result.erase(0, 3);
  return result;
}

// --- Checking the text ---------------------------------------------------------------------------

struct ObjScan {
  std::vector<int> face_lines;      // line of each face tinyobjloader will keep (>= 3 vertices)
  std::vector<int> position_lines;  // line of each v, in order
  std::vector<int> normal_lines;    // line of each vn
  std::vector<int> texcoord_lines;  // line of each vt
  bool has_content = false;         // anything but blank lines and comments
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
      if (arguments > 255) {
        // tinyobjloader counts a face's vertices in one byte.
        throw InputError(
            path, line_place(line),
            fmt::format("a face has {} vertices; at most 255 are supported", arguments));
      }
      const int so_far[3] = {int(result.position_lines.size()), int(result.texcoord_lines.size()),
                             int(result.normal_lines.size())};
      for (std::size_t i = 1; i < words.size(); ++i) check_corner(words[i], line, path, so_far);
      result.face_lines.push_back(line);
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

}  // namespace

Mesh load_obj(const std::string& path) {
  const std::string text = read_text(path);
  const ObjScan checked = scan(text, path);
  if (!checked.has_content) throw InputError(path, "", "the file is empty");
  if (checked.face_lines.empty()) {
    throw InputError(path, "", "the file has no faces ('f' lines), so there is nothing to render");
  }

  // Triangulation is ours (a fan), so that tinyobjloader's faces are the file's faces.
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, "", config)) {
    const std::string error = reader.Error();
    const std::string first_line = error.substr(0, error.find('\n'));
    throw InputError(path, place_from_tinyobj(error),
                     "tinyobjloader cannot parse the file: " + first_line);
  }
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  check_finite(attrib, checked, path);
  const int position_count = int(attrib.vertices.size() / 3);
  const int normal_count = int(attrib.normals.size() / 3);
  const int texcoord_count = int(attrib.texcoords.size() / 2);

  // Check every corner's indices, and see whether every corner has a normal.
  bool all_have_normals = true;
  std::size_t face = 0, corners = 0;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t listed = 0;
    for (const unsigned char count : shape.mesh.num_face_vertices) listed += count;
    if (listed != shape.mesh.indices.size()) {
      throw InputError(path, "", "tinyobjloader returned inconsistent faces");  // never seen
    }
    std::size_t offset = 0;
    for (const unsigned char count : shape.mesh.num_face_vertices) {
      const std::string place =
          face < checked.face_lines.size() ? line_place(checked.face_lines[face]) : "";
      for (std::size_t c = 0; c < count; ++c) {
        const tinyobj::index_t& index = shape.mesh.indices[offset + c];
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
        all_have_normals = all_have_normals && index.normal_index >= 0;
      }
      offset += count;
      corners += count;
      ++face;
    }
  }

  // One vertex per distinct index triple, in order of first use; fan triangles in file order.
  // The normal index is left out of the key when file normals are not used.
  Mesh mesh;
  std::vector<int> position_of;                // OBJ position index of each mesh vertex
  std::vector<glm::uvec3> position_triangles;  // the same triangles in position indices
  std::unordered_map<CornerKey, unsigned, CornerKeyHash> vertex_of;
  vertex_of.reserve(corners);
  std::vector<bool> needs_smooth_normal;
  const auto vertex = [&](const tinyobj::index_t& index) {
    const CornerKey key{index.vertex_index, all_have_normals ? index.normal_index : -1,
                        index.texcoord_index};
    const auto [it, added] = vertex_of.try_emplace(key, unsigned(mesh.positions.size()));
    if (!added) return it->second;
    const int p = index.vertex_index;
    mesh.positions.emplace_back(attrib.vertices[3 * p], attrib.vertices[3 * p + 1],
                                attrib.vertices[3 * p + 2]);
    position_of.push_back(p);
    vec3 normal(0.0f, 0.0f, 1.0f);
    bool smooth = true;
    if (all_have_normals) {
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
    needs_smooth_normal.push_back(smooth);
    const int t = index.texcoord_index;
    mesh.texcoords.push_back(t >= 0 ? vec2(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1])
                                    : vec2(0.0f));
    return it->second;
  };
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const unsigned char count : shape.mesh.num_face_vertices) {
      if (count < 3) {  // tinyobjloader drops these, and scan() refuses them; never here
        offset += count;
        continue;
      }
      const tinyobj::index_t* corner = &shape.mesh.indices[offset];
      const unsigned first = vertex(corner[0]);
      unsigned previous = vertex(corner[1]);
      for (std::size_t c = 2; c < count; ++c) {
        const unsigned current = vertex(corner[c]);
        mesh.triangles.emplace_back(first, previous, current);
        position_triangles.emplace_back(corner[0].vertex_index, corner[c - 1].vertex_index,
                                        corner[c].vertex_index);
        previous = current;
      }
      offset += count;
    }
  }

  if (mesh.positions.size() > kMaxVertices) {
    throw InputError(path, "",
                     fmt::format("the mesh has {} distinct vertices; at most {} are supported",
                                 mesh.positions.size(), kMaxVertices));
  }

  // Smooth normals over the OBJ's own positions, then handed to the vertices that need one.
  bool any_smooth = false;
  for (const bool smooth : needs_smooth_normal) any_smooth = any_smooth || smooth;
  if (any_smooth) {
    Mesh by_position;
    by_position.positions.resize(position_count);
    for (int p = 0; p < position_count; ++p) {
      by_position.positions[p] =
          vec3(attrib.vertices[3 * p], attrib.vertices[3 * p + 1], attrib.vertices[3 * p + 2]);
    }
    by_position.triangles = std::move(position_triangles);
    compute_smooth_normals(by_position);
    for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
      if (needs_smooth_normal[v]) mesh.normals[v] = by_position.normals[position_of[v]];
    }
  }
  return mesh;
}

}  // namespace rayster
