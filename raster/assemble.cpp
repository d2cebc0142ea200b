#include "raster/assemble.h"

namespace rayster::raster {

ClipTriangle assemble(const Frame& frame, TriangleRef ref) {
  const ShadedObject& object = frame.objects[std::size_t(ref.object)];
  const uvec3& index = object.indices(std::size_t(ref.prim));
  ClipTriangle t;
  t.ref = ref;
  for (int k = 0; k < 3; ++k) {
    t.v[k].p_clip = glm::dvec4(object.p_clip[index[k]]);
    t.v[k].weights = glm::dvec3(0.0);
    t.v[k].weights[k] = 1.0;
  }
  t.front_facing = object.triangles[std::size_t(ref.prim)].front_facing;
  return t;
}

bool is_culled(const Frame& frame, TriangleRef ref) {
  return frame.options.cull == CullMode::Back &&
         !frame.objects[std::size_t(ref.object)].triangles[std::size_t(ref.prim)].front_facing;
}

}  // namespace rayster::raster
