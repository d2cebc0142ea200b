// scene.h: the scene model both renderers read: image, camera, lights, materials, objects.
// scene_loader.h fills it from a JSON file (docs/scene-format.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/light.h"
#include "common/material.h"
#include "common/math.h"
#include "common/mesh.h"
#include "common/shapes.h"

namespace rayster {

// Largest image either renderer makes (a bad-input check, documented in scene-format.md).
inline constexpr int kMaxImageSide = 16384;
inline constexpr long long kMaxImagePixels = 64LL * 1024 * 1024;

struct ImageSettings {
  int width = 640;
  int height = 480;
  vec3 background{0.0f, 0.0f, 0.0f};  // colour of pixels no surface covers (alpha 0 there)
};

struct CameraSettings {  // glm::lookAt(eye, center, up) and glm::perspective(fovy, w/h, near, far)
  vec3 eye{0.0f, 0.0f, 5.0f};
  vec3 center{0.0f, 0.0f, 0.0f};
  vec3 up{0.0f, 1.0f, 0.0f};
  float fovy = 45.0f;  // vertical field of view, degrees
  float near = 0.1f;   // eye depth of the near plane, > 0
  float far = 100.0f;  // eye depth of the far plane, > near
};

struct Object {
  std::string name;
  int material = 0;    // index into Scene::materials
  Mesh mesh;           // object space
  mat4 model{1.0f};    // object -> world: the transform list multiplied left to right
  std::string source;  // where the mesh came from: "sphere slices=32 ..." or the OBJ path
};

struct RayImport;  // ray_loader.h

struct Scene {
  std::string path;  // the scene file ("" for the built-in default scene)
  ImageSettings image;
  CameraSettings camera;
  LightModel light_model;
  std::vector<Light> lights;
  std::vector<Material> materials;    // index 0 is always present (the default material)
  std::vector<Object> objects;        // objectID = index here
  std::vector<std::string> warnings;  // what was read but is not drawn as written (OBJ, MTL)
  // Read from a .ray file: the dialect chosen and what the model approximates (else null).
  std::shared_ptr<const RayImport> ray_import;

  std::size_t triangle_count() const;
};

// What `rayster info` prints: objects with triangle counts, lights with frames, materials,
// camera matrices.
std::string to_string(const Scene& scene);

}  // namespace rayster
