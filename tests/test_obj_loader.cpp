// Tests of the OBJ loader (common/obj_loader.h) on the small files in tests/data/.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <string>

#include "common/error.h"
#include "common/memory_budget.h"
#include "common/obj_loader.h"
#include "common/scene_loader.h"
#include "tests/cli_support.h"
#include "tests/polygon_checks.h"

using namespace rayster;
using namespace rayster::test;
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
  CHECK_THAT(e.what(), Contains("no_such_file.obj") && Contains("No such file or directory"));
}

TEST_CASE("a directory given as an OBJ file is refused", "[obj]") {
  CHECK_THROWS_WITH(load_obj(std::string(RAYSTER_TEST_DIR) + "/data"), Contains("is a folder"));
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

// --- Faces as they come: concave, long, in other encodings ---------------------------------------

TEST_CASE("an OBJ concave face whose fan would overlap is tiled without overlaps", "[obj]") {
  const Mesh m = load_obj(data("obj/concave_u.obj"));
  REQUIRE(m.triangle_count() == 6);  // 8 corners, 6 triangles
  REQUIRE(m.vertex_count() == 8);    // the corners stay shared
  CHECK(largest_overlap(m.positions, m.triangles) < 1e-12);
  CHECK(total_area(m.positions, m.triangles) == Approx(7.0));
  CHECK(every_triangle_winds_with(m.positions, m.triangles, vec3(0, 0, 1)));
  for (const vec3& n : m.normals) CHECK(glm::distance(n, vec3(0, 0, 1)) < 1e-6f);
}

TEST_CASE("an OBJ face of 1000 corners loads as 998 triangles that do not overlap", "[obj]") {
  const Mesh m = load_obj(data("obj/flower_1000.obj"));
  REQUIRE(m.vertex_count() == 1000);
  REQUIRE(m.triangle_count() == 998);
  CHECK(largest_overlap(m.positions, m.triangles) < 1e-9);
  CHECK(total_area(m.positions, m.triangles) == Approx(polygon_area(m.positions)).epsilon(1e-6));
  CHECK(every_triangle_winds_with(m.positions, m.triangles, vec3(0, 0, 1)));
}

TEST_CASE("an OBJ in UTF-16 with a byte-order mark is read like its UTF-8 text", "[obj]") {
  const Mesh le = load_obj(data("obj/arrow_utf16le.obj"));
  const Mesh be = load_obj(data("obj/arrow_utf16be.obj"));
  REQUIRE(le.triangle_count() == 3);  // the arrow head's 5 corners
  CHECK(le.positions == be.positions);
  CHECK(le.triangles == be.triangles);
  CHECK(le.positions[4] == vec3(-0.2f, 0.0f, 0.0f));
  CHECK(largest_overlap(le.positions, le.triangles) < 1e-12);
  CHECK(total_area(le.positions, le.triangles) == Approx(polygon_area(le.positions)));
}

TEST_CASE("an OBJ with NUL bytes or in UTF-32 is refused saying what it looks like", "[obj]") {
  const InputError no_bom = load_error("obj/utf16_no_bom.obj");
  CHECK(no_bom.place() == "line 1");
  CHECK_THAT(no_bom.problem(),
             Contains("NUL byte") && Contains("UTF-16 without a byte-order mark"));
  const InputError nul = load_error("obj/nul_byte.obj");
  CHECK(nul.place() == "line 4");
  CHECK_THAT(nul.problem(), Contains("byte 24 is a NUL byte") && Contains("not a text file"));
  CHECK_THAT(load_error("obj/utf32.obj").problem(), Contains("UTF-32"));
}

TEST_CASE("an OBJ of points and lines only is refused naming what it has", "[obj]") {
  const InputError e = load_error("obj/points_lines.obj");
  CHECK_THAT(e.problem(), Contains("4 vertex positions, 4 points ('p') and 2 lines ('l'), no "
                                   "faces"));
}

// --- Materials
// ------------------------------------------------------------------------------------

TEST_CASE("an OBJ of two usemtl materials gives one group each, faces in file order", "[obj]") {
  const ObjModel model = load_obj_model(data("obj/two_materials.obj"));
  REQUIRE(model.face_count == 6);
  REQUIRE(model.groups.size() == 2);
  const ObjGroup& crate = model.groups[0];  // used first, by face 0
  const ObjGroup& paint = model.groups[1];
  CHECK(crate.material_name == "crate");
  CHECK(paint.material_name == "paint");
  CHECK(crate.faces == std::vector<std::uint32_t>{0, 0, 2, 2, 5, 5});
  CHECK(paint.faces == std::vector<std::uint32_t>{1, 1, 3, 3, 4, 4});
  CHECK(crate.summary == "usemtl \"crate\": faces 0, 2, 5 of 6 (lines 19, 25, 33)");
  // Each triangle is where its face is: the face's outward axis.
  const vec3 axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const ObjGroup* g : {&crate, &paint}) {
    REQUIRE(g->mesh.triangle_count() == g->faces.size());
    for (std::size_t t = 0; t < g->faces.size(); ++t) {
      const vec3 n = glm::normalize(face_normal(g->mesh, g->mesh.triangles[t]));
      CHECK(glm::distance(n, axis[g->faces[t]]) < 1e-6f);
    }
  }
  // Texture coordinates follow the corners: face 0's first corner is vt 1 = (0, 0).
  CHECK(crate.mesh.texcoords[crate.mesh.triangles[0].x] == vec2(0, 0));
}

TEST_CASE("OBJ materials map onto glMaterial, saying what was used and ignored", "[obj]") {
  const ObjModel model = load_obj_model(data("obj/two_materials.obj"));
  REQUIRE(model.materials.size() == 3);
  const ObjMaterial& crate = model.materials[0];
  const ObjMaterial& paint = model.materials[1];
  const ObjMaterial& glass = model.materials[2];
  CHECK(crate.material.name == "crate");
  CHECK(crate.mtl_path == data("obj/materials/two_materials.mtl"));
  // map_Kd is relative to the .mtl, in its own folder, not the OBJ's.
  CHECK(crate.texture_path == data("obj/materials/tex/checker8.png"));
  CHECK(crate.material.diffuse == vec4(1, 1, 1, 1));
  CHECK(crate.material.ambient == vec4(0.2f, 0.2f, 0.2f, 1));
  CHECK(crate.material.specular == vec4(0, 0, 0, 1));  // illum 1: no highlights
  CHECK(paint.material.diffuse == vec4(0.7f, 0.1f, 0.1f, 1));
  CHECK(paint.material.specular == vec4(0.5f, 0.5f, 0.5f, 1));
  CHECK(paint.material.shininess == 128.0f);  // Ns 300, clamped to GL's range
  CHECK(paint.material.emission == vec4(0, 0, 0, 1));
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + "; ";
    return s;
  };
  CHECK_THAT(joined(crate.used), Contains("map_Kd tex/checker8.png") && Contains("illum 1"));
  CHECK_THAT(joined(paint.used), Contains("Ns 300 (clamped to 128"));
  CHECK_THAT(joined(paint.ignored), Contains("Ni 1.45"));
  CHECK(paint.warnings.empty());
  CHECK(glass.material.diffuse.w == Approx(0.3f));
  CHECK_THAT(joined(glass.warnings), Contains("d 0.3: transparency is not drawn") &&
                                         Contains("illum 4") && Contains("bump map"));
}

TEST_CASE("a scene draws a two-material OBJ as one object per material", "[obj][scene]") {
  const Scene scene = load_scene(data("scenes/obj_materials.json"));
  REQUIRE(scene.objects.size() == 4);
  CHECK(scene.objects[0].name == "box[crate]");
  CHECK(scene.objects[1].name == "box[paint]");
  const Material& crate = scene.materials.at(std::size_t(scene.objects[0].material));
  const Material& paint = scene.materials.at(std::size_t(scene.objects[1].material));
  CHECK(crate.name == "crate");
  CHECK(crate.source == data("obj/materials/two_materials.mtl"));
  REQUIRE(crate.texture != nullptr);
  CHECK(crate.texture->width() == 8);
  CHECK(paint.name == "paint");
  CHECK(paint.texture == nullptr);
  // The second object names a scene material: it wins, for every group (the split stays, so
  // objectIDs do not depend on the material field).
  CHECK(scene.objects[2].name == "plain[crate]");
  CHECK(scene.objects[3].name == "plain[paint]");
  CHECK(scene.materials.at(std::size_t(scene.objects[2].material)).name == "grey");
  CHECK(scene.materials.at(std::size_t(scene.objects[3].material)).name == "grey");
  CHECK(scene.materials.size() == 4);  // default, grey, crate, paint (glass is used by no face)
  std::string warnings;
  for (const std::string& w : scene.warnings) warnings += w + "\n";
  CHECK_THAT(warnings, Contains("the scene's material \"grey\" wins"));
}

TEST_CASE("rayster info lists an OBJ's materials, what of each was used, and the warnings",
          "[obj][cli]") {
  const rayster::testing::TempDir dir("obj-info");
  const rayster::testing::Run run =
      rayster::testing::run_rayster(dir, "info \"" + data("scenes/obj_materials.json") + "\"");
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Contains("\"box[crate]\": ../obj/two_materials.obj, usemtl \"crate\": faces "
                               "0, 2, 5 of 6 (lines 19, 25, 33)"));
  CHECK_THAT(run.out, Contains("from         " + data("obj/materials/two_materials.mtl")));
  CHECK_THAT(run.out, Contains("MTL used     Ka 0.2 0.2 0.2, Kd 1 1 1, illum 1, map_Kd "
                               "tex/checker8.png"));
  CHECK_THAT(run.out, Contains("MTL ignored  Ni 1.45 (refraction)"));
  CHECK_THAT(run.out,
             Contains("warnings     2") && Contains("the scene's material \"grey\" wins") &&
                 Contains("material \"glass\" of " + data("obj/materials/two_materials.mtl") +
                          " is used by no face"));
  // A render says there are warnings, in one line, and renders.
  const rayster::testing::Run render = rayster::testing::run_rayster(
      dir, "raster \"" + data("scenes/obj_materials.json") + "\" --size 64x48 -o out.png");
  CHECK(render.exit_code == 0);
  CHECK_THAT(render.err, Contains("2 warnings about its OBJ and MTL files"));
}

// --- The mesh is the file's numbers, whatever the way tinyobjloader reports them
// --------------------------------------------------------------------------

namespace {

// Writes `text` as `name` in `dir` and returns its path.
std::string write_obj(const rayster::testing::TempDir& dir, const std::string& name,
                      const std::string& text) {
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

// The error message loading `path` gives ("" when it loads).
std::string load_message(const std::string& path) {
  try {
    load_obj_model(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Numbers that a float holds exactly, so that every value can be compared with ==.
TEST_CASE("an OBJ mesh holds the file's positions, normals, uvs and corners exactly", "[obj]") {
  const rayster::testing::TempDir dir("obj-exact");
  const std::string path = write_obj(dir, "exact.obj",
                                     "v 0.25 -1.5 3\n"
                                     "v 1.5 -2.25 0.125\n"
                                     "v -1 4 0.5\n"
                                     "v 2 2 2\n"
                                     "vt 0.25 0.75\n"
                                     "vt 1 0.5 0.875\n"  // w is not kept
                                     "vt 0.125\n"        // v defaults to 0
                                     "vn 0 0 2\n"        // normalized
                                     "vn -4 0 0\n"
                                     "o first\n"
                                     "g a b\n"
                                     "s 1\n"
                                     "f 1/1/1 2/2/1 3/3/2\n"
                                     "g\n"
                                     "s off\n"
                                     // relative: p 1, 3, 4; vt 1, 3, 2; vn 1, 2, 1
                                     "f -4/-3/-2 -2/-1/-1 -1/-2/-2\n");
  for (const bool model : {false, true}) {
    INFO("load_obj_model: " << model);
    Mesh m;
    if (model) {
      ObjModel loaded = load_obj_model(path);
      REQUIRE(loaded.groups.size() == 1);
      CHECK(loaded.groups[0].material == -1);
      CHECK(loaded.groups[0].faces == std::vector<std::uint32_t>{0, 1});
      CHECK(loaded.face_lines == std::vector<int>{13, 16});
      m = std::move(loaded.groups[0].mesh);
    } else {
      m = load_obj(path);
    }
    // One vertex per distinct (v, vn, vt) in order of first use: face 1 reuses corners 0 and 2.
    CHECK(m.positions == std::vector<vec3>{{0.25f, -1.5f, 3.0f},
                                           {1.5f, -2.25f, 0.125f},
                                           {-1.0f, 4.0f, 0.5f},
                                           {2.0f, 2.0f, 2.0f}});
    CHECK(m.normals == std::vector<vec3>{{0, 0, 1}, {0, 0, 1}, {-1, 0, 0}, {0, 0, 1}});
    CHECK(m.texcoords ==
          std::vector<vec2>{{0.25f, 0.75f}, {1.0f, 0.5f}, {0.125f, 0.0f}, {1.0f, 0.5f}});
    CHECK(m.triangles == std::vector<uvec3>{{0, 1, 2}, {0, 2, 3}});
  }
}

TEST_CASE("an OBJ whose faces come before their vertices loads as if they came after", "[obj]") {
  const rayster::testing::TempDir dir("obj-forward");
  const std::string vertices = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nvt 0.5 0.25\n";
  const std::string faces = "f 1/1 2/1 3/1 4/1\nf 1 3 4\n";
  const Mesh after = load_obj(write_obj(dir, "after.obj", vertices + faces));
  const Mesh before = load_obj(write_obj(dir, "before.obj", faces + vertices));
  CHECK(before.positions ==
        std::vector<vec3>{
            {0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 0}, {2, 2, 0}, {0, 2, 0}});
  CHECK(before.texcoords ==
        std::vector<vec2>{
            {0.5f, 0.25f}, {0.5f, 0.25f}, {0.5f, 0.25f}, {0.5f, 0.25f}, {0, 0}, {0, 0}, {0, 0}});
  CHECK(before.triangles == std::vector<uvec3>{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}});
  // No file normals: smooth ones, +z for this flat square.
  for (const vec3& n : before.normals) CHECK(n == vec3(0, 0, 1));
  CHECK(after.positions == before.positions);
  CHECK(after.normals == before.normals);
  CHECK(after.texcoords == before.texcoords);
  CHECK(after.triangles == before.triangles);
  // An index past the last vertex is still refused at its face's line.
  CHECK_THAT(load_message(write_obj(dir, "past.obj", "f 1 2 5\n" + vertices)),
             Contains("past.obj: line 1: face refers to vertex position 5, but the file defines "
                      "only 4"));
}

TEST_CASE("an OBJ's zero normal is replaced by the smooth one, the others kept", "[obj]") {
  const rayster::testing::TempDir dir("obj-zero-normal");
  const Mesh m = load_obj(write_obj(dir, "zero.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "vn 0 0 0\nvn 0 -2 0\n"
                                    "f 1//1 2//2 3//2\n"));
  CHECK(m.normals == std::vector<vec3>{{0, 0, 1}, {0, -1, 0}, {0, -1, 0}});
}

// tinyobjloader's LoadObj took the first word after "usemtl" as the name, and also "usemtl"
// alone and "usemtlNAME"; its callback interface reports neither of the last two.
TEST_CASE("OBJ usemtl lines pick the materials LoadObj picked", "[obj]") {
  const rayster::testing::TempDir dir("obj-usemtl");
  std::ofstream(dir / "m.mtl") << "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n"
                                  "newmtl blue\nKd 0 0 1\n";
  const ObjModel model = load_obj_model(write_obj(dir, "usemtl.obj",
                                                  "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                  "usemtl red\n"  // before mtllib: none
                                                  "f 1 2 3\n"
                                                  "mtllib m.mtl\n"
                                                  "usemtl green and more words\n"
                                                  "f 1 2 3\n"
                                                  "usemtlblue\n"
                                                  "f 1 2 3\n"
                                                  "usemtl\n"
                                                  "f 1 2 3\n"
                                                  "usemtl  red\n"
                                                  "f 1 2 3\n"
                                                  "usemtl blue\n"
                                                  "f 1 2 3\n"));
  REQUIRE(model.materials.size() == 3);
  REQUIRE(model.groups.size() == 4);
  const auto check_group = [&](std::size_t g, int material, const std::string& name,
                               std::vector<std::uint32_t> faces) {
    INFO("group " << g);
    CHECK(model.groups[g].material == material);
    CHECK(model.groups[g].material_name == name);
    CHECK(model.groups[g].faces == faces);
  };
  check_group(0, -1, "", {0, 3});
  check_group(1, 1, "green", {1});
  check_group(2, 2, "blue", {2, 5});
  check_group(3, 0, "red", {4});
}

TEST_CASE("OBJ 'l', 'p' and 'vw' lines that tinyobjloader cannot parse are refused at their line",
          "[obj]") {
  const rayster::testing::TempDir dir("obj-refused-lines");
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  CHECK_THAT(
      load_message(write_obj(dir, "l.obj", triangle + "l 0 1\n")),
      Contains(
          "l.obj: line 5: tinyobjloader cannot parse the file: Failed parse `l' line(e.g. zero "
          "value for vertex index. line 5.)"));
  CHECK_THAT(
      load_message(write_obj(dir, "p.obj", triangle + "p 1\np 2 x\n")),
      Contains(
          "p.obj: line 6: tinyobjloader cannot parse the file: Failed parse `p' line(e.g. zero "
          "value for vertex index. line 6.)"));
  CHECK_THAT(load_message(write_obj(dir, "vw.obj", triangle + "vw 0 1 0.5\nvw 1 -1 0.5\n")),
             Contains("vw.obj: line 6: tinyobjloader cannot parse the file: Failed parse `vw' "
                      "line. joint_id is "
                      "negative. line 6.)"));
  // Lines and points that it reads are not drawn, and the faces load.
  CHECK(load_message(write_obj(dir, "lp.obj", triangle + "l 1 2 3\np -1\nvw 0 1 0.5\n")) == "");
}

TEST_CASE("an OBJ whose vertices outgrow the first memory estimate is refused as they grow",
          "[obj][hardening]") {
  // Three positions but 100,000 texture coordinates, each face its own: 300,000 vertices where
  // the check before parsing counts on three.
  const rayster::testing::TempDir dir("obj-vertex-budget");
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 100000; ++i) text += "vt 0.5 0.5\n";
  for (int i = 1; i <= 100000; ++i) {
    const std::string t = std::to_string(i);
    text += "f 1/" + t + " 2/" + t + " 3/" + t + "\n";
  }
  const std::string path = write_obj(dir, "seams.obj", text);
  set_memory_budget(std::uint64_t(32) << 20);
  const std::string refused = load_message(path);
  set_memory_budget(std::uint64_t(64) << 20);
  const std::string loaded = load_message(path);
  set_memory_budget(default_memory_budget());
  CHECK_THAT(refused, Contains("seams.obj: its 100000 faces (300000 corners) need about"));
  CHECK_THAT(refused, Contains("over the memory budget of 32.0 MiB"));
  CHECK(loaded == "");
}
