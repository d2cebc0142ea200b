#include "common/vertex_stage.h"

#include "common/tiles.h"

namespace rayster {

// Seed, "3D Geometry Pipeline": before being turned into pixels, a piece of geometry goes
// through a number of transformations. The vertex shader does object -> eye -> clip; the
// world-space copy is what the ray caster intersects (barycentrics are the same in every
// affine space, so a hit found in world space addresses the same varyings).
// lecture 03: the vertex stage
ShadedObject run_vertex_stage(const Object& object, const Material& material,
                              const Uniforms& uniforms, ShadingMode mode, int threads) {
  ShadedObject out;
  run_vertex_stage(object, material, uniforms, mode, threads, out);
  return out;
}

void run_vertex_stage(const Object& object, const Material& material, const Uniforms& uniforms,
                      ShadingMode mode, int threads, ShadedObject& out) {
  const Mesh& mesh = object.mesh;
  const std::size_t n = mesh.vertex_count();
  out.object = &object;
  out.material = &material;
  out.uniforms = uniforms;
  // (Arrays that already have the right size are kept as they are: every element is
  // overwritten below, and the padding vertex stays zero.)
  out.p_clip.resize(n);
  out.varyings.resize(n);
  out.p_world.resize(n + 1, vec3(0.0f));  // + 1: Embree's padding (vertex_stage.h)
  out.triangles.resize(mesh.triangle_count());

  constexpr std::size_t kChunk = 4096;  // vertices per task
  parallel_for_index((n + kChunk - 1) / kChunk, threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(n, (chunk + 1) * kChunk);
    VertexIn in[kVertexRun];
    VertexOut v[kVertexRun];
    for (std::size_t run = chunk * kChunk; run < end; run += kVertexRun) {
      const std::size_t count = std::min(kVertexRun, end - run);
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = run + k;
        in[k] = {mesh.positions[i], mesh.normals[i], mesh.texcoords[i]};
      }
      run_vertex_shader(mode, std::span(in, count), std::span(v, count), uniforms);
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = run + k;
        out.p_clip[i] = v[k].p_clip;
        out.varyings[i] = v[k].varyings;
        out.p_world[i] = vec3(object.model * vec4(mesh.positions[i], 1.0f));
      }
    }
  });

  // Per triangle: facing (and for flat shading the one colour), from the shaded vertices.
  const std::size_t t = mesh.triangle_count();
  parallel_for_index((t + kChunk - 1) / kChunk, threads, [&](std::size_t chunk) {
    const std::size_t end = std::min(t, (chunk + 1) * kChunk);
    for (std::size_t i = chunk * kChunk; i < end; ++i) {
      const uvec3& tri = mesh.triangles[i];
      out.triangles[i] = run_triangle_stage(mode, out.varyings[tri[0]], out.varyings[tri[1]],
                                            out.varyings[tri[2]], uniforms);
    }
  });
}

}  // namespace rayster
