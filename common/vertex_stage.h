// vertex_stage.h: the 3D geometry pipeline's first stage, shared by both renderers
// (seed: "3D Geometry Pipeline"): every vertex of every object goes object -> world -> eye ->
// clip through the vertex shader, once per frame; every triangle gets its facing (and, for flat
// shading, its colour) once.
#pragma once

#include <vector>

#include "common/render_options.h"
#include "common/scene.h"
#include "common/shader_program.h"

namespace rayster {

struct ShadedObject {
  const Object* object = nullptr;
  const Material* material = nullptr;
  Uniforms uniforms;
  std::vector<vec4> p_clip;        // gl_Position, one per vertex
  std::vector<Varyings> varyings;  // one per vertex
  // One per vertex, world space, plus one padding element at the end: Embree reads vertex
  // buffers 16 bytes at a time, so the last vec3 must be followed by readable memory.
  std::vector<vec3> p_world;
  std::vector<TriangleOut> triangles;  // one per triangle, in mesh order (primID)

  std::size_t vertex_count() const { return p_clip.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  const uvec3& indices(std::size_t prim) const { return object->mesh.triangles[prim]; }
};

// Runs the vertex shader over the object's vertices and the triangle stage over its triangles
// (in parallel with `threads` TBB workers, 0 = one per core; the result does not depend on
// the thread count).
ShadedObject run_vertex_stage(const Object& object, const Material& material,
                              const Uniforms& uniforms, ShadingMode mode, int threads = 0);
// The same into `out`, reusing its arrays (no allocation when the sizes are unchanged: the
// next frame of an animation or a benchmark).
void run_vertex_stage(const Object& object, const Material& material, const Uniforms& uniforms,
                      ShadingMode mode, int threads, ShadedObject& out);

}  // namespace rayster
