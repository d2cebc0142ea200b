// test_scene_loader.cpp: the JSON scene loader (docs/scene-format.md): OpenGL's defaults, the
// seed's glMaterial and glLight blocks, transform order, relative paths, and the refusals.
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/scene_loader.h"

namespace {

using namespace rayster;
namespace fs = std::filesystem;

const std::string kTestDir = RAYSTER_TEST_DIR;

// `fields` (a JSON fragment, may be empty) plus one sphere: the smallest complete scene.
std::string with_sphere(const std::string& fields) {
  return "{" + fields + (fields.empty() ? "" : ", ") +
         R"("objects": [ { "shape": { "type": "sphere" } } ] })";
}

// The InputError that parse_scene throws for `text`.
InputError refusal(const std::string& text) {
  try {
    parse_scene(text, "test.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the scene was accepted: " << text);
  return InputError("", "", "");
}

// A fresh folder under the system's temporary folder, removed at the end of the test.
struct TempFolder {
  fs::path path = fs::temp_directory_path() / ("rayster_scene_test_" + std::to_string(::getpid()));
  TempFolder() { fs::create_directories(path); }
  ~TempFolder() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
  }
};

vec3 apply(const mat4& m, vec3 p) {
  return vec3(m * vec4(p, 1.0f));
}

}  // namespace

TEST_CASE("omitted fields take OpenGL's defaults", "[scene]") {
  const Scene s = parse_scene(with_sphere(R"("lights": [ {} ])"), "defaults.json");
  CHECK(s.path == "defaults.json");
  CHECK(s.image.width == 640);
  CHECK(s.image.height == 480);
  CHECK(s.image.background == vec3(0.0f));
  CHECK(s.camera.eye == vec3(0, 0, 5));
  CHECK(s.camera.center == vec3(0, 0, 0));
  CHECK(s.camera.up == vec3(0, 1, 0));
  CHECK(s.camera.fovy == 45.0f);
  CHECK(s.camera.near == 0.1f);
  CHECK(s.camera.far == 100.0f);

  CHECK(s.light_model.ambient == vec4(0.2f, 0.2f, 0.2f, 1.0f));
  CHECK_FALSE(s.light_model.local_viewer);
  CHECK_FALSE(s.light_model.two_side);

  REQUIRE(s.lights.size() == 1);
  const Light& l = s.lights[0];
  CHECK(l.ambient == vec4(0, 0, 0, 1));
  CHECK(l.diffuse == vec4(1, 1, 1, 1));
  CHECK(l.specular == vec4(1, 1, 1, 1));
  CHECK(l.position == vec4(0, 0, 1, 0));
  CHECK(l.constant_attenuation == 1.0f);
  CHECK(l.linear_attenuation == 0.0f);
  CHECK(l.quadratic_attenuation == 0.0f);
  CHECK(l.spot_direction == vec3(0, 0, -1));
  CHECK(l.spot_cutoff == 180.0f);
  CHECK(l.spot_exponent == 0.0f);
  CHECK(l.frame == LightFrame::World);

  REQUIRE(s.materials.size() == 1);
  const Material& m = s.materials[0];
  CHECK(m.name == "default");
  CHECK(m.emission == vec4(0, 0, 0, 1));
  CHECK(m.ambient == vec4(0.2f, 0.2f, 0.2f, 1.0f));
  CHECK(m.diffuse == vec4(0.8f, 0.8f, 0.8f, 1.0f));
  CHECK(m.specular == vec4(0, 0, 0, 1));
  CHECK(m.shininess == 0.0f);
  CHECK(m.texture == nullptr);
  CHECK(m.texture_filter == TextureFilter::Bilinear);

  REQUIRE(s.objects.size() == 1);
  const Object& o = s.objects[0];
  CHECK(o.name == "sphere");
  CHECK(o.material == 0);
  CHECK(o.model == mat4(1.0f));
  CHECK(o.source == to_string(ShapeSpec(SphereShape{})));
  CHECK(o.mesh.triangle_count() > 0);
}

TEST_CASE("a scene without lights has none, as OpenGL enables none", "[scene]") {
  CHECK(parse_scene(with_sphere(""), "x.json").lights.empty());
}

TEST_CASE("the seed's glMaterial and glLight blocks parse to exactly their values", "[scene]") {
  const Scene s = load_scene(kTestDir + "/data/scenes/seed.json");
  CHECK(s.light_model.ambient == vec4(0.2f, 0.2f, 0.2f, 1.0f));  // La

  REQUIRE(s.lights.size() == 1);
  const Light& l = s.lights[0];
  CHECK(l.name == "GL_LIGHT0");
  CHECK(l.ambient == vec4(0.1f, 0.1f, 0.1f, 1.0f));   // La0
  CHECK(l.diffuse == vec4(1.0f, 1.0f, 1.0f, 1.0f));   // Ld0
  CHECK(l.specular == vec4(1.0f, 1.0f, 1.0f, 1.0f));  // Ls0
  CHECK(l.position == vec4(1.0f, 1.0f, 1.0f, 0.0f));  // pos0
  CHECK(l.directional());
  CHECK(l.constant_attenuation == 1.0f);                // a0
  CHECK(l.linear_attenuation == 0.5f);                  // b0
  CHECK(l.quadratic_attenuation == 0.25f);              // c0
  CHECK(l.spot_direction == vec3(-1.0f, -1.0f, 0.0f));  // S0
  CHECK(l.spot_cutoff == 45.0f);                        // beta0
  CHECK(l.spot_exponent == 2.0f);                       // e0

  REQUIRE(s.materials.size() == 2);
  const Material& m = s.materials[1];
  CHECK(m.name == "seed");
  CHECK(m.emission == vec4(0.1f, 0.15f, 0.05f, 1.0f));  // ke
  CHECK(m.ambient == vec4(0.1f, 0.15f, 0.1f, 1.0f));    // ka
  CHECK(m.diffuse == vec4(0.3f, 0.3f, 0.2f, 1.0f));     // kd
  CHECK(m.specular == vec4(0.2f, 0.2f, 0.2f, 1.0f));    // ks
  CHECK(m.shininess == 50.0f);                          // ns
  CHECK(s.objects.at(0).material == 1);
}

TEST_CASE("colours take 3 numbers (alpha 1) or 4", "[scene]") {
  const Scene s = parse_scene(
      R"({ "materials": { "a": { "diffuse": [0.5, 0.25, 1] }, "b": { "diffuse": [0, 0, 0, 0.5] } },
           "objects": [ { "shape": { "type": "cube" } } ] })",
      "x.json");
  CHECK(s.materials[1].diffuse == vec4(0.5f, 0.25f, 1.0f, 1.0f));
  CHECK(s.materials[2].diffuse == vec4(0.0f, 0.0f, 0.0f, 0.5f));
}

TEST_CASE("translate then rotate in the list gives model = T * R: the rotation acts first",
          "[scene]") {
  const Scene s = parse_scene(R"({ "objects": [ { "shape": { "type": "cube" }, "transform": [
      { "translate": [1, 0, 0] }, { "rotate": { "angle": 90, "axis": [0, 0, 2] } } ] } ] })",
                              "x.json");
  const mat4& model = s.objects[0].model;
  // R turns (1, 0, 0) into (0, 1, 0), then T moves it to (1, 1, 0); R * T would give (0, 2, 0).
  const vec3 p = apply(model, vec3(1, 0, 0));
  CHECK(p.x == Approx(1.0f).margin(1e-6));
  CHECK(p.y == Approx(1.0f).margin(1e-6));
  CHECK(p.z == Approx(0.0f).margin(1e-6));
}

TEST_CASE("scale and matrix entries follow glScalef and column-major glMultMatrixf", "[scene]") {
  const Scene s = parse_scene(R"({ "objects": [ { "shape": { "type": "cube" }, "transform": [
      { "matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  5, 6, 7, 1] },
      { "scale": [2, 3, 4] } ] } ] })",
                              "x.json");
  CHECK(apply(s.objects[0].model, vec3(1, 1, 1)) == vec3(7, 9, 11));
}

TEST_CASE("each shape type reads the parameters of its struct in shapes.h", "[scene]") {
  const Scene s = parse_scene(R"({ "objects": [
      { "shape": { "type": "sphere", "radius": 2, "slices": 5, "stacks": 3 } },
      { "shape": { "type": "cube", "size": 2, "divisions": 3 } },
      { "shape": { "type": "plane", "size": 4, "divisions": 2 } },
      { "shape": { "type": "cylinder", "radius": 2, "height": 3, "slices": 5, "stacks": 2,
                   "caps": false } },
      { "shape": { "type": "cone", "radius": 2, "height": 3, "slices": 6, "stacks": 2,
                   "cap": false } },
      { "shape": { "type": "torus", "major_radius": 2, "minor_radius": 0.5, "rings": 5,
                   "sides": 4 } },
      { "shape": { "type": "teapot", "size": 2, "subdivisions": 2 } } ] })",
                              "x.json");
  const std::vector<ShapeSpec> expected = {SphereShape{2, 5, 3},
                                           CubeShape{2, 3},
                                           PlaneShape{4, 2},
                                           CylinderShape{2, 3, 5, 2, false},
                                           ConeShape{2, 3, 6, 2, false},
                                           TorusShape{2, 0.5f, 5, 4},
                                           TeapotShape{2, 2}};
  REQUIRE(s.objects.size() == expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK(s.objects[i].source == to_string(expected[i]));
    CHECK(s.objects[i].name == shape_type_name(expected[i]));
  }
}

TEST_CASE("relative mesh paths resolve against the scene file's folder", "[scene]") {
  // ctest runs this in the build folder, not in tests/data/scenes/.
  const Scene s = load_scene(kTestDir + "/data/scenes/with_mesh.json");
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].source == "../meshes/triangle.obj");
  CHECK(s.objects[0].name == "triangle");
  CHECK(s.objects[0].mesh.triangle_count() == 1);
}

TEST_CASE("a texture is read relative to the scene file and shared between materials", "[scene]") {
  const TempFolder folder;
  fs::create_directories(folder.path / "textures");
  const float texels[2 * 2 * 4] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  auto out = OIIO::ImageOutput::create("png");
  REQUIRE(out);
  const std::string png = (folder.path / "textures" / "tiny.png").string();
  REQUIRE(out->open(png, OIIO::ImageSpec(2, 2, 4, OIIO::TypeDesc::UINT8)));
  REQUIRE(out->write_image(OIIO::TypeDesc::FLOAT, texels));
  out->close();
  folder.write("scene.json", R"({
    "materials": { "a": { "texture": "textures/tiny.png", "texture_filter": "nearest" },
                   "b": { "texture": "textures/../textures/tiny.png" } },
    "objects": [ { "material": "b", "shape": { "type": "plane" } } ] })");

  const Scene s = load_scene((folder.path / "scene.json").string());
  REQUIRE(s.materials.size() == 3);
  const Material& a = s.materials[1];
  const Material& b = s.materials[2];
  REQUIRE(a.texture);
  CHECK(a.texture->width() == 2);
  CHECK(a.texture->height() == 2);
  CHECK(a.texture_filter == TextureFilter::Nearest);
  CHECK(b.texture_filter == TextureFilter::Bilinear);
  CHECK(a.texture == b.texture);
}

TEST_CASE("materials follow the default material in file order; \"default\" replaces it",
          "[scene]") {
  const Scene s = parse_scene(R"({ "materials": {
      "zinc": { "shininess": 10 }, "default": { "diffuse": [1, 0, 0] }, "amber": {} },
      "objects": [ { "shape": { "type": "cube" } }, { "material": "amber", "shape": { "type": "cube" } } ] })",
                              "x.json");
  REQUIRE(s.materials.size() == 3);
  CHECK(s.materials[0].name == "default");
  CHECK(s.materials[0].diffuse == vec4(1, 0, 0, 1));
  CHECK(s.materials[1].name == "zinc");
  CHECK(s.materials[2].name == "amber");
  CHECK(s.objects[0].material == 0);
  CHECK(s.objects[1].material == 2);
}

TEST_CASE("a light fixed to the camera says frame eye; w != 0 makes it positional", "[scene]") {
  const Scene s = parse_scene(
      with_sphere(R"("lights": [ { "position": [0, 0, 0, 1], "frame": "eye", "name": "head" } ])"),
      "x.json");
  REQUIRE(s.lights.size() == 1);
  CHECK(s.lights[0].frame == LightFrame::Eye);
  CHECK(s.lights[0].name == "head");
  CHECK_FALSE(s.lights[0].directional());
}

TEST_CASE("bad input is refused with the file, the JSON path and the problem", "[scene]") {
  SECTION("an unknown field lists the known ones") {
    const InputError e = refusal(with_sphere(R"("image": { "colour": [1, 0, 0] })"));
    CHECK(e.file() == "test.json");
    CHECK(e.place() == "/image/colour");
    CHECK(e.problem() == "unknown field \"colour\" (known: width, height, background)");
  }
  SECTION("a count below its minimum") {
    const InputError e =
        refusal(R"({ "objects": [ { "shape": { "type": "sphere", "slices": -3 } } ] })");
    CHECK(e.place() == "/objects/0/shape/slices");
    CHECK(e.problem() == "expected an integer from 3 to 1024, got -3");
  }
  SECTION("a negative image size") {
    const InputError e = refusal(with_sphere(R"("image": { "width": -3 })"));
    CHECK(e.place() == "/image/width");
    CHECK(e.problem() == "expected a positive integer, got -3");
  }
  SECTION("a wrong type") {
    const InputError e = refusal(with_sphere(R"("light_model": { "two_side": 1 })"));
    CHECK(e.place() == "/light_model/two_side");
    CHECK(e.problem() == "expected true or false, got 1");
  }
  SECTION("an undefined material") {
    const InputError e =
        refusal(R"({ "objects": [ { "material": "gren", "shape": { "type": "cube" } } ] })");
    CHECK(e.place() == "/objects/0/material");
    CHECK(e.problem() == "undefined material \"gren\" (defined: \"default\")");
  }
  SECTION("near at or beyond far") {
    const InputError e = refusal(with_sphere(R"("camera": { "near": 200 })"));
    CHECK(e.place() == "/camera/near");
    CHECK(e.problem() == "near (200) must be less than far (100)");
  }
  SECTION("a key with a slash is escaped in the JSON path") {
    const InputError e = refusal(with_sphere(R"("materials": { "a/b": { "shininess": -1 } })"));
    CHECK(e.place() == "/materials/a~1b/shininess");
  }
  SECTION("a duplicate field is refused, not silently merged") {
    const InputError e =
        refusal(with_sphere(R"("lights": [ {}, { "diffuse": [1, 1, 1], "diffuse": [0, 0, 0] } ])"));
    CHECK(e.place() == "/lights/1/diffuse");
    CHECK(e.problem() == "duplicate field \"diffuse\"");
  }
  SECTION("no objects") {
    const InputError e = refusal(R"({ "objects": [] })");
    CHECK(e.place() == "/objects");
    CHECK_THAT(e.problem(), Catch::Contains("a scene needs at least one object"));
  }
}

TEST_CASE("syntax errors are placed at a line and column", "[scene]") {
  SECTION("a missing comma: the place is the next key") {
    const InputError e = refusal("{\n  \"image\": {}\n  \"objects\": []\n}");
    CHECK(e.place() == "line 3, column 3");
    CHECK_THAT(e.problem(), Catch::StartsWith("syntax error"));
  }
  SECTION("a number that overflows a double: the place is the number") {
    const InputError e = refusal("// comment\n{ \"camera\": { \"far\": 1e999 } }");
    CHECK(e.place() == "line 2, column 22");
    CHECK_THAT(e.problem(), Catch::Contains("overflow"));
  }
  SECTION("empty text") {
    CHECK(refusal("").place() == "line 1, column 1");
  }
}

TEST_CASE("a scene file that cannot be read is refused with the reason", "[scene]") {
  try {
    load_scene(kTestDir + "/data/scenes/no_such_scene.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.place() == "");
    CHECK(e.problem() == "cannot read file: No such file or directory");
  }
  try {
    load_scene(kTestDir + "/data/scenes");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.problem() == "cannot read file: it is a folder, not a file");
  }
}

TEST_CASE("every scene in tests/bad_scenes is refused with the phrases on its first line",
          "[scene]") {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kTestDir + "/bad_scenes")) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    std::ifstream in(entry.path());
    std::string first_line;
    std::getline(in, first_line);
    const std::string prefix = "// expect: ";
    INFO(entry.path().filename().string() << ": " << first_line);
    REQUIRE(first_line.rfind(prefix, 0) == 0);
    try {
      load_scene(entry.path().string());
      FAIL("the scene was accepted");
    } catch (const InputError& e) {
      const std::string message = e.what();
      INFO(message);
      CHECK(message.find(entry.path().filename().string()) != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
      std::string phrases = first_line.substr(prefix.size()) + " | ";
      for (std::size_t at; (at = phrases.find(" | ")) != std::string::npos;
           phrases.erase(0, at + 3))
        CHECK_THAT(message, Catch::Contains(phrases.substr(0, at)));
    }
  }
  CHECK(count >= 20);
}

TEST_CASE("the default scene loads: a floor, the seed's teapot and a ball", "[scene]") {
  const Scene s = default_scene();
  CHECK(s.path == "");
  REQUIRE(s.objects.size() == 3);
  CHECK(s.objects[0].name == "floor");
  CHECK(s.objects[1].name == "teapot");
  CHECK(s.objects[2].name == "ball");
  CHECK(s.materials[s.objects[1].material].name == "seed green");
  REQUIRE(s.lights.size() == 2);
  CHECK(s.lights[0].directional());
  CHECK(s.lights[1].spot());
  std::size_t triangles = 0;
  for (const Object& o : s.objects) triangles += o.mesh.triangle_count();
  CHECK(s.triangle_count() == triangles);
}

TEST_CASE("the scene printout names every light, material and object with its counts", "[scene]") {
  const Scene s = default_scene();
  const std::string text = to_string(s);
  CHECK_THAT(text, Catch::Contains("(built-in default scene)"));
  CHECK_THAT(text, Catch::Contains("light 0 \"seed light 0\": directional light, world frame"));
  CHECK_THAT(text, Catch::Contains("light 1 \"spotlight\": spot light, world frame"));
  CHECK_THAT(text, Catch::Contains("(ignored: directional)"));
  CHECK_THAT(text, Catch::Contains("material 1 \"seed green\""));
  CHECK_THAT(text, Catch::Contains("object 1 \"teapot\": " + s.objects[1].source));
  CHECK_THAT(text,
             Catch::Contains(fmt::format("{} triangles", s.objects[1].mesh.triangle_count())));
  CHECK_THAT(text, Catch::Contains(fmt::format(
                       "3 objects, {} vertices, {} triangles",
                       [&] {
                         std::size_t n = 0;
                         for (const Object& o : s.objects) n += o.mesh.vertex_count();
                         return n;
                       }(),
                       s.triangle_count())));
}
