// bench_scenes.cpp: the generated benchmark scenes (bench_scenes.h, docs/performance.md).
//
// Meshes are built directly as Mesh objects (no tessellation library, no files), so that even
// the 1M-triangle scenes take well under a second to make. Triangles wind counter-clockwise
// seen from outside (or from the camera, for the quads), as every Rayster mesh does.
#include "app/bench_scenes.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/error.h"
#include "common/scene_loader.h"

namespace rayster::app {

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr float kPi = std::numbers::pi_v<float>;

// A closed "rippled sphere": radius 1 with bumps, `slices` around the y axis and `stacks` from
// the north pole (+y) to the south pole; 2 * slices * (stacks - 1) triangles. Vertices: the
// north pole, then stacks - 1 rings of `slices` vertices from north to south, then the south
// pole. Triangle order (primID): the north fan, then ring by ring two triangles per quad, then
// the south fan.
Mesh rippled_sphere(int slices, int stacks) {
  // The surface: r(theta, phi) * (sin theta cos phi, cos theta, -sin theta sin phi); the
  // ripple fades out at the poles (sin^2 theta) so the surface stays smooth there.
  auto surface = [](float theta, float phi) {
    const float st = std::sin(theta);
    const float r = 1.0f + 0.035f * std::sin(9.0f * theta) * std::sin(12.0f * phi) * st * st;
    return r * vec3(st * std::cos(phi), std::cos(theta), -st * std::sin(phi));
  };
  Mesh mesh;
  const std::size_t vertices = std::size_t(slices) * (stacks - 1) + 2;
  mesh.positions.reserve(vertices);
  mesh.normals.reserve(vertices);
  mesh.texcoords.reserve(vertices);
  mesh.positions.push_back(vec3(0.0f, 1.0f, 0.0f));
  mesh.normals.push_back(vec3(0.0f, 1.0f, 0.0f));
  mesh.texcoords.push_back(vec2(0.5f, 1.0f));
  const float h = 1e-3f;  // step for the tangents (central differences)
  for (int i = 1; i < stacks; ++i) {
    const float theta = kPi * float(i) / float(stacks);
    for (int j = 0; j < slices; ++j) {
      const float phi = 2.0f * kPi * float(j) / float(slices);
      const vec3 p = surface(theta, phi);
      const vec3 d_theta = surface(theta + h, phi) - surface(theta - h, phi);
      const vec3 d_phi = surface(theta, phi + h) - surface(theta, phi - h);
      mesh.positions.push_back(p);
      mesh.normals.push_back(glm::normalize(glm::cross(d_theta, d_phi)));  // outward
      mesh.texcoords.push_back(vec2(float(j) / float(slices), 1.0f - float(i) / float(stacks)));
    }
  }
  mesh.positions.push_back(vec3(0.0f, -1.0f, 0.0f));
  mesh.normals.push_back(vec3(0.0f, -1.0f, 0.0f));
  mesh.texcoords.push_back(vec2(0.5f, 0.0f));

  const unsigned north = 0, south = unsigned(vertices - 1);
  auto ring = [&](int i, int j) { return unsigned(1 + (i - 1) * slices + (j % slices)); };
  mesh.triangles.reserve(std::size_t(2) * slices * (stacks - 1));
  for (int j = 0; j < slices; ++j)
    mesh.triangles.push_back(uvec3(north, ring(1, j), ring(1, j + 1)));
  for (int i = 1; i + 1 < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const unsigned a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      mesh.triangles.push_back(uvec3(a, b, c));
      mesh.triangles.push_back(uvec3(a, c, d));
    }
  }
  for (int j = 0; j < slices; ++j) {
    mesh.triangles.push_back(uvec3(ring(stacks - 1, j), south, ring(stacks - 1, j + 1)));
  }
  return mesh;
}

// A grid of nx * ny quads in the z = 0 plane (facing +z) spanning [-half.x, half.x] x
// [-half.y, half.y], optionally rippled in z; 2 * nx * ny triangles, row by row from the bottom
// (y = -half.y), two per quad: (lower left, lower right, upper right), (lower left, upper
// right, upper left).
Mesh quad_grid(int nx, int ny, vec2 half, float ripple) {
  Mesh mesh;
  const std::size_t vertices = std::size_t(nx + 1) * (ny + 1);
  mesh.positions.reserve(vertices);
  mesh.normals.reserve(vertices);
  mesh.texcoords.reserve(vertices);
  const float kx = 2.0f * kPi * 6.0f / (2.0f * half.x), ky = 2.0f * kPi * 4.0f / (2.0f * half.y);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const vec2 st(float(i) / float(nx), float(j) / float(ny));
      const float x = (2.0f * st.x - 1.0f) * half.x, y = (2.0f * st.y - 1.0f) * half.y;
      // z = ripple * sin(kx x) sin(ky y); normal = (-dz/dx, -dz/dy, 1), normalized.
      const float z = ripple * std::sin(kx * x) * std::sin(ky * y);
      const float dzdx = ripple * kx * std::cos(kx * x) * std::sin(ky * y);
      const float dzdy = ripple * ky * std::sin(kx * x) * std::cos(ky * y);
      mesh.positions.push_back(vec3(x, y, z));
      mesh.normals.push_back(glm::normalize(vec3(-dzdx, -dzdy, 1.0f)));
      mesh.texcoords.push_back(st);
    }
  }
  mesh.triangles.reserve(std::size_t(2) * nx * ny);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const unsigned a = unsigned(j * (nx + 1) + i), b = a + 1;
      const unsigned d = unsigned((j + 1) * (nx + 1) + i), c = d + 1;
      mesh.triangles.push_back(uvec3(a, b, c));
      mesh.triangles.push_back(uvec3(a, c, d));
    }
  }
  return mesh;
}

Material phong_material() {
  Material m;
  m.name = "bench plastic";
  m.ambient = vec4(0.25f, 0.12f, 0.05f, 1.0f);
  m.diffuse = vec4(0.8f, 0.4f, 0.15f, 1.0f);
  m.specular = vec4(0.6f, 0.6f, 0.6f, 1.0f);
  m.shininess = 40.0f;
  return m;
}

// The common frame of every generated scene: 1280x720, the Phong material, two lights (a
// directional key light and an attenuated positional fill light), a local viewer.
Scene base_scene(const std::string& name) {
  Scene scene;
  scene.path = "bench:" + name;
  scene.image.width = kWidth;
  scene.image.height = kHeight;
  scene.image.background = vec3(0.05f, 0.05f, 0.1f);
  scene.light_model.local_viewer = true;
  Light key;
  key.name = "key";
  key.position = vec4(-1.0f, 1.0f, 1.0f, 0.0f);
  key.ambient = vec4(0.1f, 0.1f, 0.1f, 1.0f);
  Light fill;
  fill.name = "fill";
  fill.position = vec4(3.0f, -1.0f, 3.0f, 1.0f);
  fill.diffuse = vec4(0.3f, 0.35f, 0.5f, 1.0f);
  fill.specular = vec4(0.3f, 0.3f, 0.4f, 1.0f);
  fill.linear_attenuation = 0.1f;
  scene.lights = {key, fill};
  Material fallback;
  fallback.name = "default";
  scene.materials = {fallback, phong_material()};
  return scene;
}

void add_object(Scene& scene, std::string name, Mesh mesh, std::string source,
                mat4 model = mat4(1.0f)) {
  Object object;
  object.name = std::move(name);
  object.material = 1;
  object.mesh = std::move(mesh);
  object.model = model;
  object.source = std::move(source);
  scene.objects.push_back(std::move(object));
}

// A rippled sphere seen from a little above, its disc about 80% of the image width wide
// (about three quarters of the pixels covered).
Scene mesh_scene(const std::string& name, int slices, int stacks) {
  Scene scene = base_scene(name);
  scene.camera.eye = vec3(0.0f, 0.7f, 2.06f);  // distance 2.18: angular radius 27 degrees
  scene.camera.center = vec3(0.0f);
  scene.camera.fovy = 40.0f;
  scene.camera.near = 0.5f;
  scene.camera.far = 10.0f;
  add_object(scene, "rippled sphere", rippled_sphere(slices, stacks),
             fmt::format("generated rippled sphere slices={} stacks={}", slices, stacks));
  return scene;
}

// Half the size of the view at eye depth `depth` (camera fovy 45, 16:9), plus 2%.
vec2 view_half_extent(float depth) {
  const float half_h = depth * std::tan(glm::radians(45.0f) / 2.0f) * 1.02f;
  return vec2(half_h * float(kWidth) / float(kHeight), half_h);
}

Scene screen_scene(const std::string& name) {
  Scene scene = base_scene(name);
  scene.camera.eye = vec3(0.0f, 0.0f, 5.0f);
  scene.camera.center = vec3(0.0f);
  scene.camera.fovy = 45.0f;
  scene.camera.near = 0.1f;
  scene.camera.far = 100.0f;
  return scene;
}

}  // namespace

std::vector<std::string> bench_scene_names() {
  return {"default", "mesh-1k", "mesh-100k", "mesh-1m", "fill-1", "fill-8", "tiny-1m"};
}

Scene bench_scene(const std::string& name) {
  if (name == "default") {
    Scene scene = default_scene();
    scene.image.width = kWidth;
    scene.image.height = kHeight;
    return scene;
  }
  if (name == "mesh-1k") return mesh_scene(name, 32, 16);      // 960 triangles
  if (name == "mesh-100k") return mesh_scene(name, 320, 160);  // 101,760
  if (name == "mesh-1m") return mesh_scene(name, 1000, 500);   // 998,000
  if (name == "fill-1") {
    Scene scene = screen_scene(name);
    add_object(scene, "screen quad", quad_grid(1, 1, view_half_extent(5.0f), 0.0f),
               "generated screen-covering quad");
    return scene;
  }
  if (name == "fill-8") {
    // Layer k at eye depth 5 + 0.1 (7 - k): object 0 is the farthest, so drawn in order every
    // layer passes the depth test (8 layers of overdraw).
    Scene scene = screen_scene(name);
    for (int k = 0; k < 8; ++k) {
      const float depth = 5.0f + 0.1f * float(7 - k);
      add_object(scene, fmt::format("layer {}", k), quad_grid(1, 1, view_half_extent(depth), 0.0f),
                 fmt::format("generated screen-covering quad at eye depth {}", depth),
                 glm::translate(mat4(1.0f), vec3(0.0f, 0.0f, 5.0f - depth)));
    }
    return scene;
  }
  if (name == "tiny-1m") {
    // 960 x 540 quads over 1280 x 720 pixels: 1,036,800 triangles of about 0.9 pixel each.
    Scene scene = screen_scene(name);
    add_object(scene, "tiny triangles", quad_grid(960, 540, view_half_extent(5.0f), 0.02f),
               "generated 960x540 quad grid");
    return scene;
  }
  std::string known;
  for (const std::string& n : bench_scene_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("", "SCENE",
                   fmt::format("unknown benchmark scene \"{}\" (known: {})", name, known));
}

Scene bench_scene_or_file(const std::string& name) {
  const std::vector<std::string> names = bench_scene_names();
  if (std::find(names.begin(), names.end(), name) != names.end() || !std::filesystem::exists(name))
    return bench_scene(name);  // throws InputError for an unknown name that is not a file
  Scene scene = load_scene(name);
  scene.image.width = kWidth;
  scene.image.height = kHeight;
  return scene;
}

}  // namespace rayster::app
