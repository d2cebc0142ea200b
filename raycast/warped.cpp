// warped.cpp: ray casting in warped space, parallel rays in NDC (see warped.h).
#include "raycast/warped.h"

#include <tbb/task_arena.h>

#include <cassert>

#include "common/tiles.h"

namespace rayster::raycast {

WarpedScene::WarpedScene(const Frame& frame, const EmbreeSceneOptions& options) : frame_(&frame) {
  // Seed, "Warping space": warp every object into NDC (in parallel; each object is independent).
  meshes_.resize(frame.objects.size());
  parallel_for_index(frame.objects.size(), options.threads, [&](std::size_t id) {
    meshes_[id] = warp_object(frame.objects[id], options.cull_back);
  });

  RTCDevice device = embree_device();
  scene_ = rtcNewScene(device);
  if (!scene_) check_embree_error("creating the Embree scene of the warped space");
  int flags = RTC_SCENE_FLAG_NONE;
  if (options.robust) flags |= RTC_SCENE_FLAG_ROBUST;
  if (options.context_filter) flags |= RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION;  // --explain
  rtcSetSceneFlags(scene_, RTCSceneFlags(flags));
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
  try {
    for (std::size_t id = 0; id < meshes_.size(); ++id) {
      const WarpedMesh& mesh = meshes_[id];
      if (mesh.piece_count() == 0) continue;  // nothing in front of the near plane
      assert(mesh.p_ndc.size() == mesh.w_clip.size() + 1);
      RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                 mesh.p_ndc.data(), 0, sizeof(glm::vec3), mesh.w_clip.size());
      rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                 mesh.pieces.data(), 0, sizeof(glm::uvec3), mesh.piece_count());
      rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_MEDIUM);
      rtcCommitGeometry(geometry);
      rtcAttachGeometryByID(scene_, geometry, unsigned(id));  // geomID = objectID
      rtcReleaseGeometry(geometry);
    }
    check_embree_error("building the Embree scene of the warped space");
    tbb::task_arena arena = render_arena(options.threads);
    arena.execute([&] { rtcCommitScene(scene_); });
    check_embree_error("building the Embree BVH of the warped space");
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

WarpedScene::~WarpedScene() {
  if (scene_) rtcReleaseScene(scene_);
}

Hit WarpedScene::hit(unsigned geom, unsigned piece, float u, float v) const {
  const WarpedHitPoint p = warped_hit_point(meshes_[geom], piece, u, v);
  Hit hit;
  hit.depth = float(p.depth);       // eye depth, from 1/w interpolated across the piece
  hit.object = std::int32_t(geom);  // geomID = objectID
  hit.prim = p.prim;                // the original triangle, not the piece
  hit.b1 = float(p.b1);             // perspective-correct weight of the triangle's vertex 1
  hit.b2 = float(p.b2);             // and of vertex 2
  return hit;
}

#define RAYSTER_WARPED_TOTAL(name)                         \
  std::size_t WarpedScene::name() const {                  \
    std::size_t n = 0;                                     \
    for (const WarpedMesh& mesh : meshes_) n += mesh.name; \
    return n;                                              \
  }
RAYSTER_WARPED_TOTAL(triangles_kept)
RAYSTER_WARPED_TOTAL(triangles_clipped)
RAYSTER_WARPED_TOTAL(triangles_dropped)
RAYSTER_WARPED_TOTAL(triangles_culled)
#undef RAYSTER_WARPED_TOTAL

std::size_t WarpedScene::piece_count() const {
  std::size_t n = 0;
  for (const WarpedMesh& mesh : meshes_) n += mesh.piece_count();
  return n;
}

Ray warped_ray(const Frame& frame, int x, int y) {
  // The inverse of the viewport transform (Camera::ndc_to_window, with its y flip), in double:
  // the pixel centre's NDC x and y. After the warp the pinhole ray through this pixel centre is
  // the line x_ndc, y_ndc = const: every pixel's ray has the same direction.
  const double x_ndc = (double(x) + 0.5) / frame.width() * 2.0 - 1.0;
  const double y_ndc = 1.0 - (double(y) + 0.5) / frame.height() * 2.0;
  return Ray{vec3(float(x_ndc), float(y_ndc), kWarpedRayStartZ), vec3(0.0f, 0.0f, 1.0f), 0.0f,
             kWarpedRayLength};
}

void trace_tile_warped(const WarpedScene& scene, const Tile& tile, HitBuffer& hits) {
  const Frame& frame = scene.frame();
  // For each pixel center P_ij (a 4x4 block at once, packets.h) ...
  // lecture 02: parallel rays in NDC
  // ... send a PARALLEL ray through it: in warped space the eye is at infinity.
  const auto ray_of = [&](int x, int y) { return warped_ray(frame, x, y); };
  // Intersect with each (warped) object; keep the nearest: the smallest z_ndc, which is the
  // smallest eye depth, because the warp keeps the order along every ray.
  const auto record = [&](int x0, int y0, const RTCRayHit16& packet, const int* valid) {
    for_each_lane(x0, y0, valid, [&](int x, int y, int i) {
      hits.set(x, y,
               missed(packet, i) ? Hit{}  // background
                                 : scene.hit(packet.hit.geomID[i], packet.hit.primID[i],
                                             packet.hit.u[i], packet.hit.v[i]));
    });
  };
  trace_packets(scene.handle(), tile, ray_of, record);
}

HitBuffer raycast_warped(const WarpedScene& scene) {
  const Frame& frame = scene.frame();
  HitBuffer hits(frame.width(), frame.height());
  parallel_for_tiles(make_tiles(frame.width(), frame.height(), kRaycastTileSize),
                     frame.options.threads,
                     [&](const Tile& tile) { trace_tile_warped(scene, tile, hits); });
  return hits;
}

Framebuffer render_warped(const WarpedScene& scene, const RaycastOptions& options,
                          HitBuffer* hits_out) {
  // The same outer loop as raycast::render: tiles in parallel, each traced and then shaded by
  // the shared fragment stage. From the Hit on, nothing knows the rays were parallel.
  RaycastOptions o = options;
  o.keep_hits = hits_out != nullptr;
  Raycaster raycaster;
  raycaster.render_tiles(
      scene.frame(), o, "raycast --warped",
      [&](const Tile& tile, HitBuffer& hits) { trace_tile_warped(scene, tile, hits); });
  if (hits_out) *hits_out = raycaster.take_hits();
  return raycaster.take_framebuffer();
}

}  // namespace rayster::raycast
