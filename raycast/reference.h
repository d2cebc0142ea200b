// reference.h: the ray caster as the seed's ray casting slide reads, one ray at a time
// (reference.cpp). The render's packet loop (raycaster.h) must find the same hits;
// tests/test_raycast_reference.cpp proves it on every scene.
#pragma once

#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/render_counters.h"
#include "raycast/embree_scene.h"

namespace rayster::raycast {

// The visibility buffer of the whole image, one rtcIntersect1 per pixel on `scene` (the
// render's own Embree scene). With `counters`, also counts the rays cast and covered pixels.
HitBuffer raycast_reference(const EmbreeScene& scene, RenderCounters* counters = nullptr);

// raycast_reference, then every pixel shaded one at a time (shade_pixels).
Framebuffer render_reference(const EmbreeScene& scene, bool aovs = true, HitBuffer* hits = nullptr,
                             RenderCounters* counters = nullptr);

}  // namespace rayster::raycast
