// test_ray_loader.cpp: Trace-project .ray scenes (docs/ray-format.md): every element, the
// transforms applied to known vertices, the material each object ends up with in each dialect,
// the camera basis, the approximations listed, and the refusals.
#include <fmt/core.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"
#include "common/ray_loader.h"
#include "common/scene_loader.h"
#include "tests/check_near.h"

namespace {

using namespace rayster;
namespace fs = std::filesystem;

const std::string kRayDir = std::string(RAYSTER_TEST_DIR) + "/ray/";

Scene load(const std::string& name, RayDialect dialect = RayDialect::Auto) {
  std::ifstream in(kRayDir + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  REQUIRE(!text.str().empty());
  return parse_ray_scene(text.str(), kRayDir + name, RayImportOptions{dialect});
}

InputError refusal(const std::string& text, RayDialect dialect = RayDialect::Auto) {
  try {
    parse_ray_scene(text, "bad.ray", RayImportOptions{dialect});
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the scene was accepted: " << text);
  return InputError("", "", "");
}

const Object& object(const Scene& s, const std::string& name) {
  for (const Object& o : s.objects)
    if (o.name == name) return o;
  FAIL("no object named " << name);
  return s.objects.front();
}
const Material& material_of(const Scene& s, const std::string& name) {
  return s.materials.at(std::size_t(object(s, name).material));
}

vec3 world(const Object& o, vec3 p) {
  return vec3(o.model * vec4(p, 1.0f));
}
vec3 world_normal(const Object& o, vec3 n) {
  return glm::normalize(glm::transpose(glm::inverse(mat3(o.model))) * n);
}

// The objects a note of the import names ("" when there is no note starting with `what`).
std::vector<std::string> affected(const Scene& s, const std::string& what) {
  for (const RayImport::Note& n : s.ray_import->approximations)
    if (n.what.rfind(what, 0) == 0) return n.affected;
  return {};
}
bool lists(const Scene& s, const std::string& what, const std::string& name) {
  const auto a = affected(s, what);
  return std::find(a.begin(), a.end(), name) != a.end();
}

void check_vec(vec3 got, vec3 want, float tolerance = 1e-5f) {
  INFO("got " << to_string(got) << ", want " << to_string(want));
  CHECK(glm::length(got - want) <= tolerance);
}

}  // namespace

TEST_CASE("ray: G2 primitives become the shapes' meshes with Trace's frames") {
  const Scene s = load("g2_primitives.ray");
  REQUIRE(s.ray_import);
  CHECK(s.ray_import->dialect == RayDialect::G2UT);
  CHECK(s.ray_import->reason.find("G2 syntax") != std::string::npos);
  REQUIRE(s.objects.size() == 7);
  CHECK(object(s, "ball").mesh.triangle_count() == 2 * 32 * 15);  // sphere 32 x 16
  CHECK(object(s, "box@31").mesh.triangle_count() == 12);
  CHECK(object(s, "tile").mesh.triangle_count() == 2);
  CHECK(object(s, "post").mesh.triangle_count() == 2 * 32 + 2 * 32);     // side and two caps
  CHECK(object(s, "cone").mesh.triangle_count() == 32);                  // uncapped cone
  CHECK(object(s, "frustum").mesh.triangle_count() == 2 * 32 + 2 * 32);  // the cylinder's

  // translate(0,0,0, rotate(y, 0.5, scale(0.5, 1, 1.5, box))): T R S p, innermost first.
  const Object& box = object(s, "box@31");
  const float c = std::cos(0.5f), sn = std::sin(0.5f);
  const vec3 scaled(0.25f, 0.5f, 0.75f);  // the corner (0.5, 0.5, 0.5) scaled
  check_vec(world(box, vec3(0.5f)),
            vec3(c * scaled.x + sn * scaled.z, scaled.y, -sn * scaled.x + c * scaled.z));

  // square: z = 0, x, y in [-0.5, 0.5], normal +z; here scaled 1.5 and moved to x = 2.
  const Object& tile = object(s, "tile");
  for (std::size_t i = 0; i < tile.mesh.vertex_count(); ++i) {
    const vec3 p = world(tile, tile.mesh.positions[i]);
    CHECK(p.z == 0.0f);
    CHECK(std::abs(std::abs(p.x - 2.0f) - 0.75f) < 1e-6f);
    CHECK(std::abs(std::abs(p.y) - 0.75f) < 1e-6f);
    check_vec(world_normal(tile, tile.mesh.normals[i]), vec3(0, 0, 1));
  }

  // cylinder: radius 1 about z, z in [0, 1]; in a group moved down by 2.
  const Object& post = object(s, "post");
  float zmin = 1e9f, zmax = -1e9f;
  for (const vec3& q : post.mesh.positions) {
    const vec3 p = world(post, q);
    zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
    CHECK(glm::length(vec2(p.x, p.y + 2.0f)) <= 1.0f + 1e-5f);
  }
  CHECK(zmin == Approx(0.0f).margin(1e-6));
  CHECK(zmax == Approx(1.0f));

  // cone: base radius 0.5 on z = 0, apex at z = height = 2.
  const Object& cone = object(s, "cone");
  float apex = -1e9f;
  for (const vec3& q : cone.mesh.positions) {
    const vec3 p = world(cone, q) - vec3(2.0f, -2.0f, 0.0f);
    apex = std::max(apex, p.z);
    if (std::abs(p.z) < 1e-6f) CHECK(glm::length(vec2(p)) == Approx(0.5f));
  }
  CHECK(apex == Approx(2.0f));

  // frustum: radius 1 at z = 0, 0.5 at z = 1; side normals lean up (+z) as it narrows.
  const Object& fr = object(s, "frustum");
  for (std::size_t i = 0; i < fr.mesh.vertex_count(); ++i) {
    const vec3 p = world(fr, fr.mesh.positions[i]) - vec3(-2.0f, -2.0f, 0.0f);
    const vec3 n = world_normal(fr, fr.mesh.normals[i]);
    if (std::abs(n.z) > 0.999f) continue;  // caps
    const float r = glm::length(vec2(p));
    CHECK(r == Approx(1.0f - 0.5f * p.z).margin(1e-5));
    CHECK(n.z == Approx(0.5f / std::sqrt(1.25f)).margin(1e-5));
  }

  // transform(rows): the 4th column of the first three rows is the translation.
  check_vec(world(object(s, "moved"), vec3(0.0f)), vec3(0.0f, 2.0f, -1.0f));
}

TEST_CASE("ray: G2 materials inherit from the current material") {
  const Scene s = load("g2_primitives.ray");
  const Material& ball = material_of(s, "ball");
  CHECK(vec3(ball.diffuse) == vec3(1, 0, 0));
  CHECK(vec3(ball.ambient) == vec3(0.2f));  // from the current material
  CHECK(vec3(ball.specular) == vec3(0.0f));
  const Material& tile = material_of(s, "tile");  // the second current material, derived
  CHECK(vec3(tile.diffuse) == vec3(0.6f));
  CHECK(vec3(tile.ambient) == vec3(0.2f));
  CHECK(vec3(tile.specular) == vec3(0.8f));
  CHECK(tile.shininess == 64.0f);
  CHECK(vec3(material_of(s, "box@31").specular) == vec3(0.0f));
}

TEST_CASE("ray: lights, ambient light and camera") {
  const Scene s = load("g2_primitives.ray");
  REQUIRE(s.lights.size() == 2);
  const Light& point = s.lights[0];
  CHECK(point.position == vec4(4, 5, 6, 1));
  CHECK(point.diffuse == vec4(1, 1, 1, 1));
  CHECK(point.specular == vec4(1, 1, 1, 1));
  CHECK(point.ambient == vec4(0, 0, 0, 1));
  CHECK(point.constant_attenuation == 0.25f);
  CHECK(point.linear_attenuation == 0.003372407f);
  CHECK(point.quadratic_attenuation == 0.000045492f);
  const Light& sun = s.lights[1];
  CHECK(sun.directional());
  check_vec(vec3(sun.position), glm::normalize(vec3(1, 1, 1)));  // towards the light
  CHECK(vec3(sun.diffuse) == vec3(0.3f, 0.3f, 0.4f));
  CHECK(vec3(s.light_model.ambient) == vec3(0.2f));
  CHECK(s.light_model.local_viewer);

  const CameraSettings& c = s.camera;
  check_vec(c.eye, vec3(0, 1, 8));
  check_vec(c.center - c.eye, glm::normalize(vec3(0, -0.1f, -1)));
  // G2-UT uses viewdir as it is: its length (here 1.005) narrows the field of view.
  const double tan_half = std::tan(22.5 * M_PI / 180.0) / std::sqrt(1.01);
  CHECK(c.fovy == Approx(2.0 * std::atan(tan_half) * 180.0 / M_PI));
  CHECK(s.image.width == 640);
  CHECK(s.image.height == 480);
  CHECK(c.near > 0.0f);
  CHECK(c.far > glm::length(vec3(0, 2, -1) - c.eye) + 1.0f);  // beyond the farthest sphere
}

TEST_CASE("ray: approximations name the objects and lights they affect") {
  const Scene s = load("g2_primitives.ray");
  CHECK(lists(s, "specular highlight", "tile"));
  CHECK(lists(s, "specular highlight", "moved"));
  CHECK(!lists(s, "specular highlight", "ball"));
  CHECK(affected(s, "shadows").size() == 7);
  CHECK(lists(s, "attenuation", "point_light@15"));
  CHECK(affected(s, "reflective").empty());  // G2-UT: no k_r default
  const std::string line = s.ray_import->warning_line("g2_primitives.ray");
  CHECK(line.find("specular highlight (tile, post, +3 more)") != std::string::npos);
  CHECK(std::count(line.begin(), line.end(), '\n') == 0);
  const std::string info = s.ray_import->to_string();
  CHECK(info.find("G2-UT") != std::string::npos);
  CHECK(info.find("frustum") != std::string::npos);
}

TEST_CASE("ray: G1 named materials, quaternion camera, gennormals, shininess x128") {
  const Scene s = load("g1_named.ray");
  CHECK(s.ray_import->dialect == RayDialect::G1);
  CHECK(s.ray_import->reason.find("top-level `material {`") != std::string::npos);
  REQUIRE(s.objects.size() == 3);
  const Material& red = material_of(s, "sphere@16");
  CHECK(red.name == "red");
  CHECK(vec3(red.diffuse) == vec3(0.8f, 0.1f, 0.1f));
  CHECK(red.shininess == 64.0f);  // 0.5 x 128
  CHECK(material_of(s, "box@17").name == "shiny");
  CHECK(material_of(s, "box@17").shininess == 32.0f);
  // G1: k_r defaults to k_s when reflective is absent (red), not when it is given (shiny).
  CHECK(lists(s, "reflective", "sphere@16"));
  CHECK(!lists(s, "reflective", "box@17"));
  // The mesh's inline material starts from zero in G1: no ambient.
  const Object& mesh = object(s, "polymesh@20");
  CHECK(vec3(s.materials.at(std::size_t(mesh.material)).ambient) == vec3(0.0f));
  CHECK(vec3(s.materials.at(std::size_t(mesh.material)).diffuse) == vec3(0.5f));
  CHECK(mesh.mesh.triangle_count() == 2);
  for (const vec3& n : mesh.mesh.normals) check_vec(n, vec3(0, 1, 0));
  // quaternion (0, sin 22.5, 0, cos 22.5): 45 degrees about y, looking along (-1, 0, -1).
  check_vec(glm::normalize(s.camera.center - s.camera.eye), glm::normalize(vec3(-1, 0, -1)));
  check_vec(s.camera.up, vec3(0, 1, 0));
  CHECK(s.camera.fovy == 40.0f);
  CHECK(s.ray_import->suggestion.empty());
}

TEST_CASE("ray: the dialect decides inheritance, k_r, the camera and the shininess scale") {
  const Scene ut = load("dialects.ray");
  const Scene uw = load("dialects.ray", RayDialect::G2UW);
  const Scene g1 = load("dialects.ray", RayDialect::G1);
  CHECK(ut.ray_import->dialect == RayDialect::G2UT);
  CHECK(uw.ray_import->reason.find("--ray-dialect g2-uw") != std::string::npos);

  // Inheritance: G2 copies the current material (ambient 0.3), G1 starts from zero.
  CHECK(vec3(material_of(ut, "inherits").ambient) == vec3(0.3f));
  CHECK(vec3(material_of(uw, "inherits").ambient) == vec3(0.3f));
  CHECK(vec3(material_of(g1, "inherits").ambient) == vec3(0.0f));
  CHECK(vec3(material_of(g1, "inherits").diffuse) == vec3(1, 0, 0));

  // k_r: G2-UT none, G2-UW and G1 take k_s when no reflective is given.
  CHECK(affected(ut, "reflective") == std::vector<std::string>{"reflects"});
  CHECK(affected(uw, "reflective") == (std::vector<std::string>{"inherits", "reflects"}));
  CHECK(affected(g1, "reflective") == (std::vector<std::string>{"inherits", "reflects"}));

  // Camera: G2-UT uses viewdir (length 2) as it is: tan(fov/2) halves.
  const float expected = float(2.0 * std::atan(std::tan(30.0 * M_PI / 180.0) / 2.0) * 180.0 / M_PI);
  CHECK(ut.camera.fovy == Approx(expected));
  CHECK(uw.camera.fovy == 60.0f);
  CHECK(g1.camera.fovy == 60.0f);

  // Shininess: raw in G2 (with the x128 suggestion, every value is <= 1), x128 in G1.
  CHECK(material_of(ut, "inherits").shininess == 0.5f);
  CHECK(!ut.ray_import->suggestion.empty());
  CHECK(material_of(g1, "inherits").shininess == 64.0f);
  CHECK(g1.ray_import->suggestion.empty());

  // Attenuation: G2 defaults to 0, 0, 1; G1 ignores the coefficients (none).
  CHECK(ut.lights[0].quadratic_attenuation == 1.0f);
  CHECK(ut.lights[0].constant_attenuation == 0.0f);
  CHECK(g1.lights[0].constant_attenuation == 1.0f);
  CHECK(g1.lights[0].quadratic_attenuation == 0.0f);
}

TEST_CASE("ray: polymesh faces fanned, degenerate ones dropped, per-vertex data") {
  const Scene s = load("trimesh.ray");
  CHECK(s.ray_import->dialect == RayDialect::G2UW);  // texture_uv
  const Object& p = object(s, "pentagon");
  REQUIRE(p.mesh.triangle_count() == 3);  // the pentagon's fan; (0, 4, 5) repeats point 0
  CHECK(p.mesh.triangles[0] == uvec3(0, 1, 2));
  CHECK(p.mesh.triangles[1] == uvec3(0, 2, 3));
  CHECK(p.mesh.triangles[2] == uvec3(0, 3, 4));
  REQUIRE(p.mesh.vertex_count() == 6);
  for (const vec3& n : p.mesh.normals) CHECK(n == vec3(0, 0, 1));  // normalised
  CHECK(p.mesh.texcoords[1] == vec2(0.0f, 0.65f));
  const Material& m = s.materials.at(std::size_t(p.material));
  check_vec(vec3(m.diffuse), vec3(1.0f / 3.0f));  // the per-vertex materials averaged
  check_vec(vec3(m.ambient), vec3(0.1f));         // each inherits the mesh's material
  CHECK(lists(s, "per-vertex materials", "pentagon"));

  const Object& flat = object(s, "flat");  // no normals: face normals, unshared vertices
  CHECK(flat.mesh.triangle_count() == 1);
  CHECK(flat.mesh.vertex_count() == 3);
  check_vec(world(flat, flat.mesh.positions[2]), vec3(0, 8, -1));
  for (const vec3& n : flat.mesh.normals) CHECK(n == vec3(0, 0, 1));
}

TEST_CASE("ray: a .ray file is recognised by its first token, whatever its name") {
  CHECK(is_ray_scene("x.txt", "// a comment\n/* and another */ SBT-raytracer 1.0\n"));
  CHECK(!is_ray_scene("x.json", "{ \"objects\": [] }"));
  CHECK(!is_ray_scene("x.json", "SBT-raytracerX 1.0"));
  const Scene s = parse_scene("SBT-raytracer 1.0 sphere {}", "inline.txt");
  REQUIRE(s.ray_import);
  CHECK(s.objects.size() == 1);
}

TEST_CASE("ray: unknown blocks are skipped with a warning; unknown fields depend on the dialect") {
  const Scene s = parse_ray_scene(
      "SBT-raytracer 1.0\nspot_light { position = (0, 0, 0); }\n"
      "translate(0, 0, 0, torus { })\nsphere { }\n",
      "warn.ray", {});
  CHECK(s.objects.size() == 1);
  REQUIRE(s.ray_import->warnings.size() == 2);
  CHECK(s.ray_import->warnings[0] == "line 2, column 1: unknown block \"spot_light\" skipped");
  CHECK(s.ray_import->warnings[1].find("line 3, column 20: unknown block \"torus\"") == 0);

  const std::string text =
      "SBT-raytracer 1.0\nsphere { material = { diffuse = (1, 0, 0); }; "
      "colour = (1, 1, 1); }\n";
  const InputError e = refusal(text, RayDialect::G2UT);
  CHECK(e.place() == "line 2, column 47");
  CHECK(e.problem() == "unknown field \"colour\" in sphere (known: material, name)");
  const Scene g1 = parse_ray_scene(text, "g1.ray", {RayDialect::G1});
  CHECK(g1.ray_import->warnings.size() == 1);
}

TEST_CASE("ray: textures are read relative to the file; a missing one is a warning") {
  const std::string scenes = std::string(RAYSTER_SOURCE_DIR) + "/scenes/";
  const Scene s = parse_ray_scene(
      "SBT-raytracer 1.0\nsquare { material = { diffuse = map(\"textures/checker.png\"); }; }\n"
      "box { material = { diffuse = map(\"textures/no_such.bmp\"); }; }\n",
      scenes + "inline.ray", {});
  const Material& tex = material_of(s, "square@2");
  REQUIRE(tex.texture);
  CHECK(vec3(tex.diffuse) == vec3(1.0f));
  CHECK(!material_of(s, "box@3").texture);
  REQUIRE(s.ray_import->warnings.size() == 1);
  CHECK(s.ray_import->warnings[0].find("line 3, column 30: texture file not found") == 0);
  CHECK(lists(s, "diffuse map", "square@2"));
  // The square's texture coordinates are Trace's (x + 0.5, y + 0.5).
  const Object& sq = object(s, "square@2");
  for (std::size_t i = 0; i < sq.mesh.vertex_count(); ++i) {
    const vec3 p = world(sq, sq.mesh.positions[i]);
    CHECK(sq.mesh.texcoords[i] == vec2(p.x + 0.5f, p.y + 0.5f));
  }
}

TEST_CASE("ray: bad input is one message with the line and column") {
  struct Case {
    const char* text;
    const char* place;
    const char* problem;
  };
  const Case cases[] = {
      {"SBT-raytracer 1.0\n/* open", "line 2, column 1", "unterminated comment"},
      {"SBT-raytracer 1.0\nsphere { }\ntranslate(1.2.3, 0, 0, sphere {})", "line 3, column 11",
       "bad number \"1.2.3\""},
      {"SBT-raytracer 1.0\ntranslate(1, 0, sphere {})", "line 2, column 1",
       "wrong number of arguments: translate takes 3 numbers"},
      {"SBT-raytracer 1.0\nsphere { material = { diffuse = (1, 0); } }", "line 2, column 33",
       "expected (r, g, b): 3 numbers, got a list of 2"},
      {"SBT-raytracer 1.0\npoint_light { color = (1, 1, 1); }\nsphere {}", "line 2, column 13",
       "missing field \"position\""},
      {"SBT-raytracer 1.0\ntrimesh { points = ((0,0,0),(1,0,0),(0,1,0)); faces = ((0,1,3)); }",
       "line 2, column 61", "point index 3 is out of range"},
      {"SBT-raytracer 1.0\ntrimesh { points = ((0,0,0),(1,0,0),(0,1,0)); faces = ((0,1,2));\n"
       "normals = ((0,0,1)); }",
       "line 3, column 11", "wrong number of normals: 1 for 3 points"},
      {"SBT-raytracer 1.0\nsphere { material = gold; }", "line 2, column 21",
       "unknown material \"gold\""},
      {"SBT-raytracer 1.0\nsphere { ", "line 2, column 10", "expected '}' to close the block"},
      {"sphere {}", "line 1, column 1", "expected the header"},
      {"SBT-raytracer 2.0\nsphere {}", "line 1, column 15", "version 2.0 is not supported"},
      {"SBT-raytracer 1.0\n", "", "no geometry"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    const InputError e = refusal(c.text);
    CHECK(e.file() == "bad.ray");
    CHECK(e.place() == c.place);
    CHECK(e.problem().find(c.problem) != std::string::npos);
    CHECK(std::string(e.what()).find('\n') == std::string::npos);
  }
}

TEST_CASE("ray: a polymesh of 100k faces loads (docs/performance.md has the time)") {
  std::string text = "SBT-raytracer 1.0\npolymesh { gennormals; points = (";
  const int n = 224;  // 224 x 224 grid of points: 2 x 223^2 = 99,458 triangles
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      text += fmt::format("{}({}, {}, {})", i || j ? "," : "", i * 0.01, j * 0.01,
                          0.1 * std::sin(i * 0.1) * std::cos(j * 0.1));
  text += "); faces = (";
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
      text += fmt::format("{}({}, {}, {}, {})", i || j ? "," : "", j * n + i, j * n + i + 1,
                          (j + 1) * n + i + 1, (j + 1) * n + i);
  text += "); }\n";
  const Scene s = parse_ray_scene(text, "big.ray", {});
  CHECK(s.objects.at(0).mesh.triangle_count() == std::size_t(2 * (n - 1) * (n - 1)));
  CHECK(s.objects.at(0).mesh.vertex_count() == std::size_t(n * n));
}
