// raycaster.h: the ray caster, the seed's ray casting slide as code:
//
//   For each pixel center P_ij
//     - Send ray from eye point (COP), C, through P_ij into scene.
//     - Intersect ray with each object.
//     - Select nearest intersection.
//
// The rays come from the shared camera (Camera::pixel_ray: through the pixel centre, t = eye
// depth, [tnear, tfar] = [near, far]); Embree finds the nearest hit; the hit becomes a common
// Hit (objectID, primID, barycentrics, eye depth) and the shared fragment stage shades it.
// This file is the only place the ray caster differs from the rasterizer.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "common/fragment_stage.h"
#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/framebuffer_tile.h"
#include "common/hit.h"
#include "common/progress.h"
#include "common/tiles.h"
#include "raycast/embree_scene.h"
#include "raycast/packets.h"

namespace rayster::raycast {

// The ray caster's tiles: 64x64 pixels (256 packets of 4x4), the unit of work of one task
// (fewer, larger tasks than 16x16: docs/performance.md).
inline constexpr int kRaycastTileSize = 64;
static_assert(kRaycastTileSize % kPacketSide == 0, "tiles are made of whole packets");

// The shared OutputOptions (keep_hits, aovs) and the ray caster's own settings.
struct RaycastOptions : OutputOptions {
  bool robust = false;   // --robust: RTC_SCENE_FLAG_ROBUST
  bool progress = true;  // a progress line on a terminal for renders over a second
};

// The ray the render casts for pixel (x, y): Camera::pixel_ray (through the pixel centre,
// t = eye depth, [tnear, tfar] = [near, far]), unless one of the deliberate mistakes of
// frame.options.mutations (docs/compare.md) is switched on.
inline Ray cast_ray(const Frame& frame, int x, int y) {
  const Mutations& mutations = frame.options.mutations;
  Ray ray = mutations.pixel_corner_rays ? frame.camera.ray(vec2(float(x), float(y)))
                                        : frame.camera.pixel_ray(x, y);
  if (mutations.no_near_clip) ray.tnear = 0.0f;
  return ray;
}

// Calls f(ray_of) with the render's rays as a function ray_of(x, y): cast_ray, decided once
// rather than per ray. Without a mutation (every real render) it is Camera::pixel_ray itself,
// the very rays of the benchmark's bare loop.
template <class F>
void with_cast_rays(const Frame& frame, F&& f) {
  const Mutations& mutations = frame.options.mutations;
  if (!mutations.pixel_corner_rays && !mutations.no_near_clip) {
    const Camera& camera = frame.camera;
    f([&camera](int x, int y) { return camera.pixel_ray(x, y); });
  } else {
    f([&frame](int x, int y) { return cast_ray(frame, x, y); });
  }
}

// Finds the visible surface at every pixel of `tile` and writes it into `hits` (the image's
// buffer, or one covering the tile: HitBuffer::cover): 4x4 packets through rtcIntersect16. A
// pixel's hit depends only on its packet, never on the thread that traced it.
void trace_tile(const EmbreeScene& scene, const Tile& tile, HitBuffer& hits);

// The visibility buffer of the whole image, tiles in parallel (frame.options.threads).
HitBuffer raycast(const EmbreeScene& scene);
// Builds the Embree scene for `frame` and traces it.
HitBuffer raycast(const Frame& frame, const RaycastOptions& options);

// The full render, keeping its visibility buffer and framebuffer from one frame to the next
// (as the rasterizer does), so that repeated frames of the same size allocate nothing: every
// tile traced into a tile-sized buffer, then shaded by the shared fragment stage straight away,
// while its hits are in cache. With options.keep_hits the tile's hits are also stored in the
// image's visibility buffer, hits().
class Raycaster {
 public:
  const Framebuffer& render(const EmbreeScene& scene, const RaycastOptions& options);
  // The same loop for any way of finding a tile's hits (the warped caster uses it too):
  // trace(tile, hits) fills the hits of `tile`; `label` names the progress line.
  template <class Trace>
  const Framebuffer& render_tiles(const Frame& frame, const RaycastOptions& options,
                                  const char* label, Trace&& trace);
  // The image's visibility buffer of the last render made with options.keep_hits.
  const HitBuffer& hits() const { return hits_; }
  const Framebuffer& framebuffer() const { return fb_; }
  // The buffers themselves, moved out (the next render allocates new ones).
  HitBuffer take_hits() { return std::move(hits_); }
  Framebuffer take_framebuffer() { return std::move(fb_); }

 private:
  HitBuffer hits_;
  Framebuffer fb_;
};

template <class Trace>
const Framebuffer& Raycaster::render_tiles(const Frame& frame, const RaycastOptions& options,
                                           const char* label, Trace&& trace) {
  const int width = frame.width(), height = frame.height();
  if (options.keep_hits && (hits_.width != width || hits_.height != height))
    hits_ = HitBuffer(width, height);
  if (fb_.width != width || fb_.height != height || fb_.has_aovs() != options.aovs)
    fb_ = Framebuffer(width, height, frame.scene->image.background, options.aovs);
  const std::vector<Tile> tiles = make_tiles(width, height, kRaycastTileSize);
  std::optional<Progress> progress;
  if (options.progress) progress.emplace(label, tiles.size());

  // Seed: For each pixel center P_ij -- tile by tile, tiles in parallel. Each tile is traced,
  // then shaded by the shared fragment stage (which writes every pixel of the tile, the
  // background's too) while its hits are still in cache.
  parallel_for_tiles(tiles, frame.options.threads, [&](const Tile& tile) {
    static thread_local HitBuffer tile_hits;  // one per thread, reused
    tile_hits.cover(tile.x0, tile.y0, tile.width(), tile.height());
    trace(tile, tile_hits);
    shade_tile(frame, tile_hits, tile, fb_);
    if (options.keep_hits) store_hits(tile_hits, hits_);
    if (progress) progress->add();
  });
  return fb_;
}

// One render with a fresh Raycaster. `hits` receives the visibility buffer when not null.
Framebuffer render(const EmbreeScene& scene, const RaycastOptions& options,
                   HitBuffer* hits = nullptr);
// Builds the Embree scene for `frame` and renders it.
Framebuffer render(const Frame& frame, const RaycastOptions& options);

}  // namespace rayster::raycast
