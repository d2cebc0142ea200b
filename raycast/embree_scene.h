// embree_scene.h: the common scene handed to Embree, so that "intersect ray with each object"
// (seed: ray casting slide, bullet 2) is one call.
//
// One Embree triangle geometry per object, geomID = objectID, primID = the triangle's index
// in the object's mesh. Nothing is copied: the geometries read the frame's world-space
// vertices (ShadedObject::p_world, padded by one element for Embree's 16-byte loads) and the
// mesh's index triples in place, so the frame must outlive the EmbreeScene and must not move.
//
// Build quality: RTC_BUILD_QUALITY_MEDIUM (Embree's default, binned SAH without spatial
// splits). A render casts one ray per pixel, so the build is a large part of a frame (1M
// triangles: about as long as tracing 1280x720 many times over); HIGH would trace a little
// faster and build several times slower, and it may report a triangle twice to a filter.
#pragma once

#include <embree3/rtcore.h>

#include "common/frame.h"

namespace rayster::raycast {

// The process's one Embree device (created on first use; errors become exceptions).
RTCDevice embree_device();
// Throws std::runtime_error with Embree's message if the device has an error pending.
void check_embree_error(const char* what);

struct EmbreeSceneOptions {
  bool robust = false;  // --robust: RTC_SCENE_FLAG_ROBUST (watertight, slower traversal)
  // Back-face culling (frame.options.cull == Back) through an intersection filter that reads
  // the shared per-triangle facing, ShadedObject::triangles[prim].front_facing. Embree's own
  // culling is a compile-time switch of the library, so it cannot be asked for per render.
  bool cull_back = false;
  // RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION: the explainer's "record every crossing" filter.
  bool context_filter = false;
  // Workers for the BVH build (0: one per core). Hits came out bit-identical for 1 and 2
  // build threads on every benchmark scene; tests/test_raycast*.cpp hold it.
  int threads = 0;
};

class EmbreeScene {
 public:
  // Attaches every object of `frame` and builds the BVH (rtcCommitScene).
  EmbreeScene(const Frame& frame, const EmbreeSceneOptions& options);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  const Frame& frame() const { return *frame_; }
  const EmbreeSceneOptions& options() const { return options_; }
  double build_seconds() const { return build_seconds_; }  // rtcCommitScene alone

 private:
  void build();  // attach the geometries, commit

  const Frame* frame_;
  EmbreeSceneOptions options_;
  RTCScene scene_ = nullptr;
  double build_seconds_ = 0.0;
};

// The options a render uses: --robust, and culling from frame.options.cull.
EmbreeSceneOptions render_scene_options(const Frame& frame, bool robust);

}  // namespace rayster::raycast
