// fragment_stage.cpp: the fragment stage as it reads, one pixel at a time: the reference.
// The render's batched version is fragment_stage_batch.cpp.
#include "common/fragment_stage.h"

#include <cstddef>

namespace rayster {

// The seed's "color <- shader(A, i, j)": blend the three vertices' varyings with the hit's
// weights (vertex 0 gets 1 - b1 - b2), then hand them to the fragment shader.
// lecture 06: Gouraud step 3, the varyings (colour) blended with the hit's weights
FragmentIn fragment_inputs(const Frame& frame, const Hit& hit) {
  const ShadedObject& object = frame.objects[std::size_t(hit.object)];
  const uvec3& tri = object.indices(std::size_t(hit.prim));
  const float w0 = 1.0f - hit.b1 - hit.b2;
  FragmentIn in;
  in.varyings = interpolate(object.varyings[tri[0]], object.varyings[tri[1]],
                            object.varyings[tri[2]], w0, hit.b1, hit.b2);
  in.triangle = object.triangles[std::size_t(hit.prim)];
  return in;
}

FragmentOut shade_hit(const Frame& frame, const Hit& hit) {
  const ShadedObject& object = frame.objects[std::size_t(hit.object)];
  return run_fragment_shader(frame.options.shading, fragment_inputs(frame, hit), object.uniforms);
}

// lecture 04: color <- shader(A, i, j), once per pixel
Framebuffer shade_pixels(const Frame& frame, const HitBuffer& hits, bool aovs) {
  Framebuffer fb(hits.width, hits.height, frame.scene->image.background, aovs);
  for (int y = 0; y < hits.height; ++y) {
    for (int x = 0; x < hits.width; ++x) {
      const Hit hit = hits.at(x, y);
      if (hit.background()) continue;  // the clear values stay
      const FragmentOut out = shade_hit(frame, hit);
      const std::size_t i = fb.index(x, y);
      fb.color[i] = out.color;
      if (!aovs) continue;
      fb.z[i] = hit.depth;
      fb.object_id[i] = hit.object;
      fb.prim_id[i] = hit.prim;
      fb.normal[i] = out.n_eye;
    }
  }
  return fb;
}

}  // namespace rayster
