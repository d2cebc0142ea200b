// frame.h: everything both renderers share for one image: the scene, the camera, the lights in
// eye space and every object after the vertex stage. A renderer only has to find, per pixel,
// which triangle is visible and where on it (hit.h); fragment_stage.h does the rest.
#pragma once

#include <vector>

#include "common/camera.h"
#include "common/lighting.h"
#include "common/render_options.h"
#include "common/scene.h"
#include "common/vertex_stage.h"

namespace rayster {

struct Frame {
  const Scene* scene = nullptr;
  RenderOptions options;
  Camera camera;
  std::vector<EyeLight> lights;        // the scene's lights, moved into eye space
  std::vector<ShadedObject> objects;   // objectID order

  int width() const { return camera.width(); }
  int height() const { return camera.height(); }
};

// Builds the camera from scene.image (width, height) and scene.camera, moves the lights into
// eye space and runs the vertex stage over every object. The scene must outlive the frame.
Frame make_frame(const Scene& scene, const RenderOptions& options);

}  // namespace rayster
