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
  // Builds the camera from scene.image (width, height) and scene.camera, moves the lights into
  // eye space and runs the vertex stage over every object. The scene must outlive the frame.
  Frame(const Scene& scene, const RenderOptions& options);
  // The shaded objects' uniforms point at `lights`: moving keeps that storage, copying would not.
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;
  Frame(Frame&&) = default;

  const Scene* scene = nullptr;
  RenderOptions options;
  Camera camera;
  std::vector<EyeLight> lights;       // the scene's lights, moved into eye space
  std::vector<ShadedObject> objects;  // objectID order

  // Runs everything above again from the scene as it is now (its camera, lights or objects
  // may have moved: the next frame), reusing the vertex stage's arrays.
  void update();

  int width() const { return camera.width(); }
  int height() const { return camera.height(); }
};

// Frame(scene, options), for call sites that read better with a verb.
Frame make_frame(const Scene& scene, const RenderOptions& options);

}  // namespace rayster
