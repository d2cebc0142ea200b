// Must equal raycast/reference.cpp (tests/test_raycast_reference.cpp); speed: docs/performance.md
//
// packets.h: the ray caster's inner loop, shared by the pinhole ray caster (raycaster.cpp), the
// warped-space one (warped.cpp) and the benchmark's bare loop: a tile cut into 4x4 blocks of
// pixels, the 16 rays of a block traced at once by rtcIntersect16 (reference.cpp traces the
// same rays one at a time with rtcIntersect1).
#pragma once

#include <embree3/rtcore.h>

#include "common/camera.h"
#include "common/tiles.h"

namespace rayster::raycast {

// Pixels per Embree packet: 4x4 pixels traced together by rtcIntersect16.
inline constexpr int kPacketSide = 4;
inline constexpr int kPacketSize = kPacketSide * kPacketSide;
static_assert(kPacketSize == 16, "one rtcIntersect16 packet");
static_assert(kTileSize % kPacketSide == 0, "tiles are made of whole packets");

// Lane i of `packet` set to `ray`, with no hit yet.
inline void set_lane(RTCRayHit16& packet, int i, const Ray& ray) {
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

// For each 4x4 block of `tile`: the ray ray_of(x, y) of every pixel of the block inside the
// tile, one rtcIntersect16 (Embree keeps each ray's nearest hit in [tnear, tfar]), then
// record(x0, y0, packet, valid) with the block's top-left pixel: lane i is pixel
// (x0 + i % 4, y0 + i / 4), traced where valid[i] != 0 (lanes outside the tile are not).
template <class RayOf, class Record>
void trace_packets(RTCScene scene, const Tile& tile, RayOf&& ray_of, Record&& record) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring primary rays

  // Zeroed once per tile: a lane that misses keeps Embree's hit fields as they were, and a
  // record that reads all 16 lanes (then ignores the misses) reads set values.
  alignas(64) RTCRayHit16 packet{};
  alignas(64) int valid[kPacketSize];
  const Ray unused{vec3(0.0f), vec3(0.0f, 0.0f, -1.0f), 0.0f, 0.0f};
  for (int y0 = tile.y0; y0 < tile.y1; y0 += kPacketSide) {
    for (int x0 = tile.x0; x0 < tile.x1; x0 += kPacketSide) {
      for (int i = 0; i < kPacketSize; ++i) {
        const int x = x0 + i % kPacketSide, y = y0 + i / kPacketSide;
        const bool inside = x < tile.x1 && y < tile.y1;
        valid[i] = inside ? -1 : 0;
        set_lane(packet, i, inside ? ray_of(x, y) : unused);
      }
      rtcIntersect16(valid, scene, &context, &packet);
      record(x0, y0, packet, valid);
    }
  }
}

// f(x, y, lane) for each traced lane of the block at (x0, y0) (trace_packets' record).
template <class F>
void for_each_lane(int x0, int y0, const int* valid, F&& f) {
  for (int i = 0; i < kPacketSize; ++i) {
    if (valid[i]) f(x0 + i % kPacketSide, y0 + i / kPacketSide, i);
  }
}

// Whether lane i of a traced packet found nothing between tnear and tfar.
inline bool missed(const RTCRayHit16& packet, int i) {
  return packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID;
}

}  // namespace rayster::raycast
