// raycaster.cpp: per pixel, the visible triangle, its barycentrics and its eye depth, found by
// casting a ray (see raycaster.h). Everything after the Hit is common/fragment_stage.
#include "raycast/raycaster.h"

#include <optional>

#include "common/fragment_stage.h"
#include "common/progress.h"

namespace rayster::raycast {

namespace {

constexpr int kPacketSize = kPacketSide * kPacketSide;
static_assert(kPacketSize == 16, "one rtcIntersect16 packet");
static_assert(kTileSize % kPacketSide == 0, "tiles are made of whole packets");

}  // namespace

Ray cast_ray(const Frame& frame, int x, int y) {
  const Mutations& mutations = frame.options.mutations;
  Ray ray = mutations.pixel_corner_rays ? frame.camera.ray(vec2(float(x), float(y)))
                                        : frame.camera.pixel_ray(x, y);
  if (mutations.no_near_clip) ray.tnear = 0.0f;
  return ray;
}

void trace_tile(const EmbreeScene& scene, const Tile& tile, HitBuffer& hits) {
  const Frame& frame = scene.frame();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring primary rays

  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacketSize];
  for (int y0 = tile.y0; y0 < tile.y1; y0 += kPacketSide) {
    for (int x0 = tile.x0; x0 < tile.x1; x0 += kPacketSide) {
      // lecture 01: for each pixel center P_ij
      // Seed: For each pixel center P_ij (16 of them, a 4x4 block, at once)
      for (int i = 0; i < kPacketSize; ++i) {
        const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
        const bool inside = x < tile.x1 && y < tile.y1;
        valid[i] = inside ? -1 : 0;
        // Seed: Send ray from eye point (COP), C, through P_ij into scene.
        // The camera scales the direction so that t is the eye depth, and clips t to
        // [near, far] exactly as the rasterizer's near and far planes do.
        const Ray ray =
            inside ? cast_ray(frame, x, y) : Ray{vec3(0.0f), vec3(0.0f, 0.0f, -1.0f), 0.0f, 0.0f};
        packet.ray.org_x[i] = ray.origin.x;
        packet.ray.org_y[i] = ray.origin.y;
        packet.ray.org_z[i] = ray.origin.z;
        packet.ray.dir_x[i] = ray.direction.x;
        packet.ray.dir_y[i] = ray.direction.y;
        packet.ray.dir_z[i] = ray.direction.z;
        packet.ray.tnear[i] = ray.tnear;
        packet.ray.tfar[i] = ray.tfar;
        packet.ray.time[i] = 0.0f;
        packet.ray.mask[i] = ~0u;
        packet.ray.id[i] = unsigned(i);
        packet.ray.flags[i] = 0;
        packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
      }
      // Seed: Intersect ray with each object. Select nearest intersection.
      // (Embree's BVH visits only the objects the ray can reach, and keeps the nearest hit
      // in [tnear, tfar], shrinking tfar as it goes.)
      // lecture 01: select nearest intersection
      rtcIntersect16(valid, scene.handle(), &context, &packet);

      for (int i = 0; i < kPacketSize; ++i) {
        if (!valid[i]) continue;
        Hit& hit = hits.at(x0 + i % kPacketSide, y0 + i / kPacketSide);
        if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
          hit = Hit{};  // background
          continue;
        }
        hit.depth = packet.ray.tfar[i];  // t is the eye depth (the direction's scale)
        hit.object = std::int32_t(packet.hit.geomID[i]);  // geomID = objectID
        hit.prim = std::int32_t(packet.hit.primID[i]);    // primID = triangle in mesh order
        // lecture 06: the ray caster's weights, Embree's (u, v) on the 3D triangle
        // lecture 09: perspective-correct by nature
        hit.b1 = packet.hit.u[i];                         // Embree's u: the weight of vertex 1
        hit.b2 = packet.hit.v[i];                         // Embree's v: the weight of vertex 2
      }
    }
  }
}

HitBuffer raycast(const EmbreeScene& scene) {
  const Frame& frame = scene.frame();
  HitBuffer hits(frame.width(), frame.height());
  parallel_for_tiles(make_tiles(frame.width(), frame.height()), frame.options.threads,
                     [&](const Tile& tile) { trace_tile(scene, tile, hits); });
  return hits;
}

HitBuffer raycast(const Frame& frame, const RaycastOptions& options) {
  const EmbreeScene scene(frame, render_scene_options(frame, options.robust));
  return raycast(scene);
}

const Framebuffer& Raycaster::render(const EmbreeScene& scene, const RaycastOptions& options) {
  const Frame& frame = scene.frame();
  const int width = frame.width(), height = frame.height();
  if (hits_.width != width || hits_.height != height) hits_ = HitBuffer(width, height);
  if (fb_.width != width || fb_.height != height)
    fb_ = Framebuffer(width, height, frame.scene->image.background);
  const std::vector<Tile> tiles = make_tiles(width, height);
  std::optional<Progress> progress;
  if (options.progress) progress.emplace("raycast", tiles.size());

  // Seed: For each pixel center P_ij -- tile by tile, tiles in parallel. Each tile is traced,
  // then shaded by the shared fragment stage (which writes every pixel of the tile, the
  // background's too) while its hits are still in cache.
  parallel_for_tiles(tiles, frame.options.threads, [&](const Tile& tile) {
    trace_tile(scene, tile, hits_);
    shade_tile(frame, hits_, tile, fb_);
    if (progress) progress->add();
  });
  return fb_;
}

Framebuffer render(const EmbreeScene& scene, const RaycastOptions& options, HitBuffer* hits_out) {
  Raycaster raycaster;
  raycaster.render(scene, options);
  if (hits_out) *hits_out = raycaster.take_hits();
  return raycaster.take_framebuffer();
}

Framebuffer render(const Frame& frame, const RaycastOptions& options) {
  const EmbreeScene scene(frame, render_scene_options(frame, options.robust));
  return render(scene, options);
}

}  // namespace rayster::raycast
