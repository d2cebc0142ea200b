// raycaster.cpp: per pixel, the visible triangle, its barycentrics and its eye depth, found by
// casting a ray (see raycaster.h). Everything after the Hit is common/fragment_stage.
#include "raycast/raycaster.h"

namespace rayster::raycast {

namespace {

// Lane i of a traced packet as the Hit of element `at` of `hits`. Branch-free (a miss selects
// the background's values), so that a row of four lanes compiles to a few vector instructions.
// lecture 01: select nearest intersection
[[gnu::always_inline]] inline void store_lane(const RTCRayHit16& packet, int i, HitBuffer& hits,
                                              std::size_t at) {
  const bool hit = !missed(packet, i);
  const Hit background;
  hits.depth[at] = hit ? packet.ray.tfar[i] : background.depth;  // t is the eye depth
  hits.object[at] = hit ? std::int32_t(packet.hit.geomID[i]) : kBackground;  // geomID = objectID
  hits.prim[at] = hit ? std::int32_t(packet.hit.primID[i]) : kBackground;  // primID = triangle
  // lecture 06: the ray caster's weights, Embree's (u, v) on the 3D triangle
  // lecture 09: perspective-correct by nature
  hits.b1[at] = hit ? packet.hit.u[i] : background.b1;  // Embree's u: the weight of vertex 1
  hits.b2[at] = hit ? packet.hit.v[i] : background.b2;  // Embree's v: the weight of vertex 2
}

}  // namespace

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
  // [tnear, tfar], shrinking tfar as it goes.) Each row of the block is four neighbouring
  // pixels of the hit buffer; a block cut by the tile's right edge goes lane by lane.
  const auto record = [&](int x0, int y0, const RTCRayHit16& packet, const int* valid) {
    if (x0 + kPacketSide > tile.x1) {
      for_each_lane(x0, y0, valid, [&](int x, int y, int i) {
        store_lane(packet, i, hits, hits.index(x, y));
      });
      return;
    }
    for (int row = 0; row < kPacketSide && y0 + row < tile.y1; ++row) {
      const std::size_t at = hits.index(x0, y0 + row);
      for (int column = 0; column < kPacketSide; ++column)
        store_lane(packet, row * kPacketSide + column, hits, at + std::size_t(column));
    }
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
