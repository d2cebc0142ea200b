// explain.h: `rayster raycast --explain X,Y`, the ray casting slide's three bullets made
// visible for one pixel:
//
//   1. Send ray from eye through pixel centre   the ray: origin, direction, tnear, tfar
//   2. Intersect ray with each object           EVERY surface the ray crosses in [near, far],
//                                               in increasing t, gathered by an Embree filter
//                                               that records each candidate and rejects it;
//                                               then every object of the scene, with the
//                                               crossings it has or "missed"
//   3. Select nearest intersection              which crossing the render keeps (checked
//                                               against the render's own hit for the pixel)
//   Shading                                     the shared explanation (shading_explain.h)
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/camera.h"
#include "common/frame.h"
#include "common/hit.h"
#include "common/shading_explain.h"
#include "raycast/embree_scene.h"
#include "raycast/warped.h"

namespace rayster::raycast {

// One place where the ray crosses a triangle.
struct Crossing {
  std::int32_t object = kBackground;  // objectID
  std::int32_t prim = kBackground;    // primID
  float t = 0.0f;                     // ray parameter = eye depth
  float b1 = 0.0f, b2 = 0.0f;         // barycentric weights of vertices 1 and 2
  bool front_facing = true;           // the shared facing of the triangle (vertex stage)
  bool culled = false;                // dropped by --cull back
  float t_ndc = 0.0f;                 // --warped: the parallel ray's own parameter, z_ndc + 1
};

// "Intersect ray with each object": one object of the scene and what the ray does with it.
struct ObjectOnRay {
  std::int32_t object = kBackground;   // objectID
  std::size_t triangles = 0;           // the object's triangle count
  std::vector<std::size_t> crossings;  // indices into RayExplanation::crossings; empty: missed
};

struct RayExplanation {
  ivec2 pixel{0};
  bool warped = false;               // --warped: the parallel ray in NDC (raycast/warped.h)
  Ray ray;                           // 1. from Camera::pixel_ray (warped: warped_ray, in NDC)
  std::vector<Crossing> crossings;   // 2. increasing t; ties by (objectID, primID)
  std::vector<ObjectOnRay> objects;  // 2. every object of the scene, in objectID order
  // 3. index into `crossings` of the one the render keeps; empty when the ray hits nothing.
  std::optional<std::size_t> nearest;
  Hit render_hit;              // the hit the render found for this pixel (same packet)
  bool matches_render = true;  // render_hit is crossings[nearest] (same object, triangle, t)
  bool tie = false;            // another crossing has the nearest one's t (a shared edge)
  std::optional<ShadingExplanation> shading;  // the shared explanation of render_hit
};

// Explains pixel (image coordinates) of `scene`'s frame. `scene` is the render's own Embree
// scene: the render's hit is traced with it, exactly as the render traces it; the crossings
// are gathered with a second scene built with the context-filter flag and no culling.
// Throws InputError if the pixel is outside the image.
RayExplanation explain_pixel(const EmbreeScene& scene, ivec2 pixel);

// The same for `rayster raycast --warped`: the parallel ray in NDC through the pixel centre,
// every warped triangle it crosses (t = eye depth from the warped hit; t_ndc its own
// parameter), the nearest, checked against the warped render's hit (`scene`'s packets).
RayExplanation explain_pixel(const WarpedScene& scene, ivec2 pixel, bool robust);

// Text for a student, under the three headings of the slide and "Shading".
std::string to_string(const RayExplanation& e, const Frame& frame);
// The same as one JSON document.
nlohmann::json to_json(const RayExplanation& e, const Frame& frame);

}  // namespace rayster::raycast
