// reference.cpp: the seed's ray casting slide, as it reads:
//
//   For each pixel center P_ij
//     - Send ray from eye point (COP), C, through P_ij into scene.
//     - Intersect ray with each object.
//     - Select nearest intersection.
//
// One ray at a time (rtcIntersect1), on the render's own Embree scene, with the render's own
// rays (Camera::pixel_ray, through the pixel centre: raycaster.h, cast_ray).
#include "raycast/reference.h"

#include "common/fragment_stage.h"
#include "raycast/raycaster.h"

namespace rayster::raycast {

HitBuffer raycast_reference(const EmbreeScene& scene, RenderCounters* counters) {
  const Frame& frame = scene.frame();
  HitBuffer hits(frame.width(), frame.height());  // every pixel the background
  RenderCounters count;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);

  // lecture 01: for each pixel center P_ij
  for (int y = 0; y < frame.height(); ++y) {
    for (int x = 0; x < frame.width(); ++x) {
      // lecture 01: send ray from eye point (COP), C, through P_ij into scene
      const Ray ray = cast_ray(frame, x, y);
      RTCRayHit rh{};
      rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
      rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y;
      rh.ray.dir_z = ray.direction.z;
      rh.ray.tnear = ray.tnear;  // t is the eye depth: [near, far], the rasterizer's planes
      rh.ray.tfar = ray.tfar;
      rh.ray.mask = ~0u;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      // lecture 01: intersect ray with each object, select nearest intersection (Embree's BVH
      // visits only the objects the ray can reach and keeps the nearest hit in [tnear, tfar])
      rtcIntersect1(scene.handle(), &context, &rh);
      ++count.rays;
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;  // the background
      Hit hit;
      hit.depth = rh.ray.tfar;                   // the nearest t: the eye depth
      hit.object = std::int32_t(rh.hit.geomID);  // geomID = objectID
      hit.prim = std::int32_t(rh.hit.primID);    // primID = the triangle
      // lecture 06: the ray caster's weights, Embree's (u, v) on the 3D triangle
      // lecture 09: perspective-correct by nature (found on the triangle in world space)
      hit.b1 = rh.hit.u;  // Embree's u: the weight of vertex 1
      hit.b2 = rh.hit.v;  // Embree's v: the weight of vertex 2
      hits.set(x, y, hit);
      ++count.pixels_shaded;
    }
  }
  if (counters) *counters = count;
  return hits;
}

Framebuffer render_reference(const EmbreeScene& scene, bool aovs, HitBuffer* hits,
                             RenderCounters* counters) {
  const HitBuffer h = raycast_reference(scene, counters);
  Framebuffer fb = shade_pixels(scene.frame(), h, aovs);
  if (hits) *hits = h;
  return fb;
}

}  // namespace rayster::raycast
