// warped.h: `rayster raycast --warped`, the seed's "Warping space" slide proved by running.
//
// The seed: "warp all of space so that all the rays are parallel, then drop z". The
// rasterizer relies on that warp without ever casting a ray. This caster makes it visible:
//
//   1. warp: every triangle goes through the projective transform into NDC (the shared vertex
//      stage's gl_Position divided by w; near-crossing triangles are clipped in homogeneous
//      clip space first: raycast/warped_geometry.h);
//   2. cast PARALLEL rays there, one per pixel centre: the orthographic ray starts at
//      (x_ndc, y_ndc, -1) on the near plane and runs along +z_ndc to the far plane z_ndc = 1
//      (t in [0, 2]). The pinhole's converging rays have become parallel lines, so Embree
//      intersects exactly what the rasterizer's "drop z" projects;
//   3. select the nearest hit: the smallest z_ndc, which (the warp keeps depth order) is the
//      smallest eye depth;
//   4. hand the shared fragment stage what the perspective caster would: the original
//      triangle's primID, perspective-correct barycentrics (the NDC ones divided by w and
//      renormalised) and the eye depth (warped_hit_point).
//
// If the warp is right, the image and the IDs agree with `rayster raycast` and `rayster raster`
// (tests/warped.cmake holds it on several scenes with `rayster compare`).
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/tiles.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"
#include "raycast/warped_geometry.h"

namespace rayster::raycast {

// Where the parallel rays start (z_ndc = -1, the near plane) and how far they run: t = 2
// reaches z_ndc = 1, the far plane. t = z_ndc + 1 is not the eye depth; the Hit's depth is
// computed from the barycentrics instead (warped_hit_point).
inline constexpr float kWarpedRayStartZ = -1.0f;
inline constexpr float kWarpedRayLength = 2.0f;

// The scene warped into NDC, as an Embree scene: one triangle geometry per object (geomID =
// objectID) over the object's WarpedMesh (Embree's primID = the piece, mapped back to the
// original triangle's primID). Options as for EmbreeScene: robust, cull_back (back faces are
// left out of the warped meshes), threads, context_filter (for --explain).
class WarpedScene {
 public:
  WarpedScene(const Frame& frame, const EmbreeSceneOptions& options);
  ~WarpedScene();
  WarpedScene(const WarpedScene&) = delete;
  WarpedScene& operator=(const WarpedScene&) = delete;

  RTCScene handle() const { return scene_; }
  const Frame& frame() const { return *frame_; }
  const WarpedMesh& mesh(std::size_t object) const { return meshes_[object]; }
  std::size_t object_count() const { return meshes_.size(); }

  // The Hit for Embree's answer (geomID, primID = piece, u, v).
  Hit hit(unsigned geom, unsigned piece, float u, float v) const;

  // Totals over all objects of what the warp did (WarpedMesh's counters).
  std::size_t triangles_kept() const;
  std::size_t triangles_clipped() const;
  std::size_t triangles_dropped() const;
  std::size_t triangles_culled() const;
  std::size_t piece_count() const;

 private:
  const Frame* frame_;
  std::vector<WarpedMesh> meshes_;  // objectID order; never resized after construction
  RTCScene scene_ = nullptr;
};

// The orthographic ray for pixel (x, y) in NDC: the pixel centre (x + 0.5, y + 0.5) through
// the inverse viewport, at z_ndc = -1, direction +z, t in [0, 2].
Ray warped_ray(const Frame& frame, int x, int y);

// Finds the visible surface at every pixel of `tile` with parallel rays (4x4 packets through
// rtcIntersect16, as trace_tile does) and writes it into the image-sized `hits`.
void trace_tile_warped(const WarpedScene& scene, const Tile& tile, HitBuffer& hits);

// The visibility buffer of the whole image, tiles in parallel (frame.options.threads).
HitBuffer raycast_warped(const WarpedScene& scene);

// The full render: every tile traced with parallel rays, then shaded by the shared fragment
// stage. `hits` receives the visibility buffer when not null.
Framebuffer render_warped(const WarpedScene& scene, const RaycastOptions& options,
                          HitBuffer* hits = nullptr);

}  // namespace rayster::raycast
