// embree_scene.cpp: the common scene as an Embree scene (see embree_scene.h).
#include "raycast/embree_scene.h"

#include <fmt/core.h>
#include <tbb/task_arena.h>

#include <cassert>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>

#include "common/tiles.h"

namespace rayster::raycast {

namespace {

std::mutex g_error_mutex;
std::string g_error;  // the first Embree error since the last check

void record_error(void*, RTCError code, const char* message) {
  std::lock_guard lock(g_error_mutex);
  if (g_error.empty())
    g_error = fmt::format("Embree error {}: {}", int(code), message ? message : "");
}

// Back-face culling (docs/conventions.md: "Back-face culling, when asked for, drops the back faces
// so defined"): Embree proposes a hit, we reject it when the shared vertex stage found the triangle
// back-facing. Works for any packet size N.
void cull_back_faces(const RTCFilterFunctionNArguments* args) {
  const auto* object = static_cast<const ShadedObject*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (!object->triangles[prim].front_facing) args->valid[i] = 0;
  }
}

}  // namespace

RTCDevice embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("cannot create the Embree device");
    rtcSetDeviceErrorFunction(d, record_error, nullptr);
    return d;
  }();
  return device;
}

void check_embree_error(const char* what) {
  std::lock_guard lock(g_error_mutex);
  if (g_error.empty()) return;
  std::string message = fmt::format("{}: {}", what, g_error);
  g_error.clear();
  throw std::runtime_error(message);
}

EmbreeSceneOptions render_scene_options(const Frame& frame, bool robust) {
  EmbreeSceneOptions options;
  options.robust = robust;
  options.cull_back = frame.options.cull == CullMode::Back;
  options.threads = frame.options.threads;
  return options;
}

EmbreeScene::EmbreeScene(const Frame& frame, const EmbreeSceneOptions& options)
    : frame_(&frame), options_(options) {
  RTCDevice device = embree_device();
  scene_ = rtcNewScene(device);
  if (!scene_) check_embree_error("creating the Embree scene");
  int flags = RTC_SCENE_FLAG_NONE;
  if (options.robust) flags |= RTC_SCENE_FLAG_ROBUST;
  if (options.context_filter) flags |= RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION;
  rtcSetSceneFlags(scene_, RTCSceneFlags(flags));
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
  try {
    build();
  } catch (...) {
    rtcReleaseScene(scene_);
    throw;
  }
}

void EmbreeScene::build() {
  const Frame& frame = *frame_;
  RTCDevice device = embree_device();

  for (std::size_t id = 0; id < frame.objects.size(); ++id) {
    const ShadedObject& object = frame.objects[id];
    const Mesh& mesh = object.object->mesh;
    if (mesh.triangle_count() == 0) continue;  // nothing to hit; the ID stays unused
    // Embree loads vertices 16 bytes at a time: the vertex stage pads p_world by one element.
    assert(object.p_world.size() == mesh.vertex_count() + 1);

    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               object.p_world.data(), 0, sizeof(vec3), mesh.vertex_count());
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh.triangles.data(), 0, sizeof(uvec3), mesh.triangle_count());
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_MEDIUM);
    if (options_.cull_back) {
      rtcSetGeometryUserData(geometry, const_cast<ShadedObject*>(&object));
      rtcSetGeometryIntersectFilterFunction(geometry, cull_back_faces);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene_, geometry, unsigned(id));  // geomID = objectID
    rtcReleaseGeometry(geometry);
  }
  check_embree_error("building the Embree scene");

  const auto start = std::chrono::steady_clock::now();
  // The build runs on Embree's TBB tasks, inside an arena of the requested size.
  tbb::task_arena arena = render_arena(options_.threads);
  arena.execute([&] { rtcCommitScene(scene_); });
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  check_embree_error("building the Embree BVH");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

}  // namespace rayster::raycast
