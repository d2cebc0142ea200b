// Must equal raycast/reference.cpp (tests/test_raycast_reference.cpp); speed: docs/performance.md
//
// raycaster.cpp: per pixel, the visible triangle, its barycentrics and its eye depth, found by
// casting a ray (see raycaster.h), 16 rays at a time. Everything after the Hit is
// common/fragment_stage.
#include "raycast/raycaster.h"

#include <algorithm>

namespace rayster::raycast {

namespace {

// A traced packet's 16 hits, field by field in lane order (lane i is pixel (i % 4, i / 4) of
// its block): the hit buffer's layout, so that each row of the block is copied in one go.
struct PacketHits {
  alignas(64) float depth[kPacketSize];
  alignas(64) std::int32_t object[kPacketSize];
  alignas(64) std::int32_t prim[kPacketSize];
  alignas(64) float b1[kPacketSize];
  alignas(64) float b2[kPacketSize];
};

// Every lane of `packet` as a Hit, as reference.cpp makes one of an rtcIntersect1 hit.
// Branch-free (a miss selects the background's values), into a local the packet cannot overlap.
inline void packet_hits(const RTCRayHit16& packet, PacketHits& out) {
  const Hit background;
  for (int i = 0; i < kPacketSize; ++i) {
    const bool hit = !missed(packet, i);
    out.depth[i] = hit ? packet.ray.tfar[i] : background.depth;              // t is the eye depth
    out.object[i] = hit ? std::int32_t(packet.hit.geomID[i]) : kBackground;  // geomID = objectID
    out.prim[i] = hit ? std::int32_t(packet.hit.primID[i]) : kBackground;    // primID = triangle
    out.b1[i] = hit ? packet.hit.u[i] : background.b1;  // Embree's u: the weight of vertex 1
    out.b2[i] = hit ? packet.hit.v[i] : background.b2;  // Embree's v: the weight of vertex 2
  }
}

// Lanes [lane, lane + n) of `h` to elements [at, at + n) of `hits` (n neighbouring pixels).
inline void store_lanes(const PacketHits& h, int lane, int n, HitBuffer& hits, std::size_t at) {
  const auto copy = [&](const auto* from, auto& to) {
    std::copy_n(from + lane, n, to.begin() + std::ptrdiff_t(at));
  };
  copy(h.depth, hits.depth);
  copy(h.object, hits.object);
  copy(h.prim, hits.prim);
  copy(h.b1, hits.b1);
  copy(h.b2, hits.b2);
}

// The traced packet of the 4x4 block at (x0, y0) to `hits`: each row of the block is four
// neighbouring pixels of the hit buffer (fewer where the tile's right edge cuts the block).
// Built for AVX-512, AVX2 and baseline SSE2 (a packet's fields are 16-lane vectors).
[[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), gnu::noinline]] void
store_packet(const RTCRayHit16& packet, int x0, int y0, const Tile& tile, HitBuffer& hits) {
  PacketHits h;
  packet_hits(packet, h);
  const int columns = std::min(kPacketSide, tile.x1 - x0);
  for (int row = 0; row < kPacketSide && y0 + row < tile.y1; ++row) {
    const std::size_t at = hits.index(x0, y0 + row);
    if (columns == kPacketSide) {
      store_lanes(h, row * kPacketSide, kPacketSide, hits, at);  // 16 bytes a field
    } else {
      store_lanes(h, row * kPacketSide, columns, hits, at);  // cut by the tile's right edge
    }
  }
}

}  // namespace

void trace_tile(const EmbreeScene& scene, const Tile& tile, HitBuffer& hits) {
  const Frame& frame = scene.frame();
  // Seed: For each pixel center P_ij (16 of them, a 4x4 block, at once: packets.h)
  // Seed: Intersect ray with each object. Select nearest intersection.
  // (Embree's BVH visits only the objects the ray can reach, and keeps the nearest hit in
  // [tnear, tfar], shrinking tfar as it goes.)
  const auto record = [&](int x0, int y0, const RTCRayHit16& packet, const int* /*valid*/) {
    store_packet(packet, x0, y0, tile, hits);
  };
  // Seed: Send ray from eye point (COP), C, through P_ij into scene.
  // The camera scales the direction so that t is the eye depth, and clips t to [near, far]
  // exactly as the rasterizer's near and far planes do.
  with_cast_rays(frame,
                 [&](const auto& ray_of) { trace_packets(scene.handle(), tile, ray_of, record); });
}

HitBuffer raycast(const EmbreeScene& scene) {
  const Frame& frame = scene.frame();
  HitBuffer hits(frame.width(), frame.height());
  parallel_for_tiles(make_tiles(frame.width(), frame.height(), kRaycastTileSize),
                     frame.options.threads,
                     [&](const Tile& tile) { trace_tile(scene, tile, hits); });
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
