// raycaster.cpp: per pixel, the visible triangle, its barycentrics and its eye depth, found by
// casting a ray (see raycaster.h). Everything after the Hit is common/fragment_stage.
#include "raycast/raycaster.h"

namespace rayster::raycast {

void trace_tile(const EmbreeScene& scene, const Tile& tile, HitBuffer& hits) {
  const Frame& frame = scene.frame();
  // lecture 01: for each pixel center P_ij
  // Seed: For each pixel center P_ij (16 of them, a 4x4 block, at once: packets.h)
  // Seed: Send ray from eye point (COP), C, through P_ij into scene.
  // The camera scales the direction so that t is the eye depth, and clips t to [near, far]
  // exactly as the rasterizer's near and far planes do.
  const auto ray_of = [&](int x, int y) { return cast_ray(frame, x, y); };
  // Seed: Intersect ray with each object. Select nearest intersection.
  // (Embree's BVH visits only the objects the ray can reach, and keeps the nearest hit in
  // [tnear, tfar], shrinking tfar as it goes.)
  // lecture 01: select nearest intersection
  const auto record = [&](int x, int y, const RTCRayHit16& packet, int i) {
    if (missed(packet, i)) {
      hits.set(x, y, Hit{});  // background
      return;
    }
    Hit hit;
    hit.depth = packet.ray.tfar[i];                    // t is the eye depth (the direction's scale)
    hit.object = std::int32_t(packet.hit.geomID[i]);  // geomID = objectID
    hit.prim = std::int32_t(packet.hit.primID[i]);    // primID = triangle in mesh order
    // lecture 06: the ray caster's weights, Embree's (u, v) on the 3D triangle
    // lecture 09: perspective-correct by nature
    hit.b1 = packet.hit.u[i];  // Embree's u: the weight of vertex 1
    hit.b2 = packet.hit.v[i];  // Embree's v: the weight of vertex 2
    hits.set(x, y, hit);
  };
  trace_packets(scene.handle(), tile, ray_of, record);
}

HitBuffer raycast(const EmbreeScene& scene) {
  const Frame& frame = scene.frame();
  HitBuffer hits(frame.width(), frame.height());
  parallel_for_tiles(make_tiles(frame.width(), frame.height(), kRaycastTileSize),
                     frame.options.threads, [&](const Tile& tile) { trace_tile(scene, tile, hits); });
  return hits;
}

HitBuffer raycast(const Frame& frame, const RaycastOptions& options) {
  const EmbreeScene scene(frame, render_scene_options(frame, options.robust));
  return raycast(scene);
}

const Framebuffer& Raycaster::render(const EmbreeScene& scene, const RaycastOptions& options) {
  return render_tiles(scene.frame(), options, "raycast",
                      [&](const Tile& tile, HitBuffer& hits) { trace_tile(scene, tile, hits); });
}

Framebuffer render(const EmbreeScene& scene, const RaycastOptions& options, HitBuffer* hits_out) {
  RaycastOptions o = options;
  o.keep_hits = hits_out != nullptr;
  Raycaster raycaster;
  raycaster.render(scene, o);
  if (hits_out) *hits_out = raycaster.take_hits();
  return raycaster.take_framebuffer();
}

Framebuffer render(const Frame& frame, const RaycastOptions& options) {
  const EmbreeScene scene(frame, render_scene_options(frame, options.robust));
  return render(scene, options);
}

}  // namespace rayster::raycast
