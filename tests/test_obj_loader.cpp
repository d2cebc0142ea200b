// Tests of the OBJ loader (common/obj_loader.h) on the small files in tests/data/.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "common/error.h"
#include "common/obj_loader.h"

using namespace rayster;
using Catch::Matchers::Contains;

namespace {

std::string data(const std::string& name) {
  return std::string(RAYSTER_TEST_DIR) + "/data/" + name;
}

// The InputError that loading `name` throws ("" what() when it loads).
InputError load_error(const std::string& name) {
  try {
    load_obj(data(name));
  } catch (const InputError& e) {
    return e;
  }
  return InputError("", "", "");
}

vec3 face_normal(const Mesh& m, const uvec3& tri) {
  return glm::cross(m.positions[tri.y] - m.positions[tri.x],
                    m.positions[tri.z] - m.positions[tri.x]);
}

// Each edge, identified by its two vertex indices, used once in each direction.
bool closed_by_index(const Mesh& m) {
  std::map<std::pair<unsigned, unsigned>, int> directed;
  for (const uvec3& t : m.triangles) {
    for (int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
  }
  return true;
}

}  // namespace

// --- Files that load
// ------------------------------------------------------------------------------

TEST_CASE("an OBJ quad becomes a fan of two triangles sharing their vertices", "[obj]") {
  const Mesh m = load_obj(data("quad.obj"));
  REQUIRE(m.vertex_count() == 4);
  REQUIRE(m.triangle_count() == 2);
  CHECK(m.triangles[0] == uvec3(0, 1, 2));  // fan (0, 1, 2), (0, 2, 3), in file order
  CHECK(m.triangles[1] == uvec3(0, 2, 3));
  CHECK(m.positions[2] == vec3(1, 1, 0));
  for (const vec3& n : m.normals) CHECK(n == vec3(0, 0, 1));   // computed: the file has none
  for (const vec2& st : m.texcoords) CHECK(st == vec2(0, 0));  // missing texcoords are (0, 0)
}

TEST_CASE("an OBJ cube without normals stays shared, closed, with outward smooth normals",
          "[obj]") {
  const Mesh m = load_obj(data("cube.obj"));
  REQUIRE(m.vertex_count() == 8);
  REQUIRE(m.triangle_count() == 12);
  CHECK(closed_by_index(m));
  REQUIRE(m.normals.size() == 8);
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    CHECK(std::abs(glm::length(m.normals[v]) - 1.0f) < 1e-6f);
    CHECK(glm::dot(m.normals[v], m.positions[v]) > 0.0f);  // a corner's normal points away
  }
  for (const uvec3& t : m.triangles) {
    CHECK(glm::dot(face_normal(m, t), m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) >
          0.0f);
  }
}

TEST_CASE("an OBJ cube keeps its own normals and texture coordinates", "[obj]") {
  const Mesh m = load_obj(data("cube_normals_uv.obj"));
  // Corners differ in normal or texcoord index, so each face has its own four vertices.
  REQUIRE(m.vertex_count() == 24);
  REQUIRE(m.triangle_count() == 12);
  REQUIRE(m.normals.size() == 24);
  REQUIRE(m.texcoords.size() == 24);
  CHECK(m.normals[0] == vec3(0, 0, 1));  // face 1's normal, vn 1
  CHECK(m.texcoords[0] == vec2(0, 0));
  CHECK(m.texcoords[2] == vec2(1, 1));
  for (const uvec3& t : m.triangles) {
    // Faceted: every corner has the face's normal.
    const vec3 n = glm::normalize(face_normal(m, t));
    for (int i = 0; i < 3; ++i) CHECK(glm::distance(m.normals[t[i]], n) < 1e-6f);
  }
}

TEST_CASE("OBJ objects and groups merge in file order, with relative indices resolved", "[obj]") {
  const Mesh m = load_obj(data("two_objects.obj"));
  REQUIRE(m.triangle_count() == 1 + 1 + 3);  // primID 0, 1, then the pentagon's fan
  CHECK(m.positions[m.triangles[0].x] == vec3(0, 0, 0));
  CHECK(m.positions[m.triangles[1].x] == vec3(0, 0, 1));  // f -3 -2 -1 after six v lines
  CHECK(m.positions[m.triangles[1].z] == vec3(0, 1, 1));
  for (std::size_t t = 2; t < 5; ++t) {
    CHECK(m.positions[m.triangles[t].x] == vec3(0, 0, 2));  // the fan's hub is the first corner
    CHECK(face_normal(m, m.triangles[t]).z > 0.0f);
  }
}

TEST_CASE("an OBJ where only some faces have normals gets smooth normals everywhere", "[obj]") {
  const Mesh m = load_obj(data("partial_normals.obj"));
  REQUIRE(m.triangle_count() == 2);
  // File normals ignored: vertices are shared by position and the normals are the faces' +z.
  CHECK(m.vertex_count() == 4);
  for (const vec3& n : m.normals) CHECK(glm::distance(n, vec3(0, 0, 1)) < 1e-6f);
}

// --- Files that are refused
// -----------------------------------------------------------------------

TEST_CASE("a missing OBJ file is refused naming the file", "[obj]") {
  const InputError e = load_error("no_such_file.obj");
  CHECK(e.file() == data("no_such_file.obj"));
  CHECK_THAT(e.what(), Contains("no_such_file.obj") && Contains("not found"));
}

TEST_CASE("a directory given as an OBJ file is refused", "[obj]") {
  CHECK_THROWS_WITH(load_obj(std::string(RAYSTER_TEST_DIR) + "/data"), Contains("is a directory"));
}

TEST_CASE("an empty OBJ file is refused as empty", "[obj]") {
  const InputError e = load_error("empty.obj");
  CHECK(e.file() == data("empty.obj"));
  CHECK(e.place() == "");
  CHECK_THAT(e.what(), Contains("empty.obj") && Contains("empty"));
}

TEST_CASE("an OBJ file with vertices but no faces is refused", "[obj]") {
  CHECK_THAT(load_error("no_faces.obj").what(), Contains("no_faces.obj") && Contains("no faces"));
}

TEST_CASE("an OBJ face index past the last vertex is refused at its line", "[obj]") {
  const InputError e = load_error("bad_index.obj");
  CHECK(e.file() == data("bad_index.obj"));
  CHECK(e.place() == "line 7");
  CHECK_THAT(e.problem(), Contains("vertex position 5") && Contains("only 4"));
  CHECK_THAT(e.what(), Contains("bad_index.obj: line 7:"));
}

TEST_CASE("an OBJ normal index past the last normal is refused at its line", "[obj]") {
  const InputError e = load_error("bad_normal_index.obj");
  CHECK(e.place() == "line 5");
  CHECK_THAT(e.problem(), Contains("normal 2") && Contains("only 1"));
}

TEST_CASE("OBJ line numbers count Windows line endings as one", "[obj]") {
  const InputError e = load_error("crlf_bad_index.obj");
  CHECK(e.place() == "line 6");
  CHECK_THAT(e.problem(), Contains("vertex position 4"));
}

TEST_CASE("an OBJ coordinate that is NaN or overflows a float is refused at its line", "[obj]") {
  const InputError nan = load_error("nan_coordinate.obj");
  CHECK(nan.place() == "line 2");
  CHECK_THAT(nan.problem(), Contains("'nan'") && Contains("not a finite number"));
  const InputError huge = load_error("huge_coordinate.obj");
  CHECK(huge.place() == "line 3");
  CHECK_THAT(huge.problem(), Contains("too large"));
}

TEST_CASE("an OBJ face with a word or a zero for an index is refused at its line", "[obj]") {
  const InputError word = load_error("bad_face.obj");
  CHECK(word.place() == "line 5");
  CHECK_THAT(word.problem(), Contains("'x'") && Contains("not an index"));
  const InputError zero = load_error("zero_index.obj");
  CHECK(zero.place() == "line 4");
  CHECK_THAT(zero.problem(), Contains("index 0"));
}
