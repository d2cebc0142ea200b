#include "common/fragment_stage.h"

namespace rayster {

// The seed's "color <- shader(A, i, j)": blend the three vertices' varyings with the hit's
// weights (vertex 0 gets 1 - b1 - b2), then hand them to the fragment shader.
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

void shade_tile(const Frame& frame, const HitBuffer& hits, const Tile& tile, Framebuffer& fb) {
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const Hit& hit = hits.at(x, y);
      if (hit.background()) continue;  // keeps the clear values
      const FragmentOut out = shade_hit(frame, hit);
      const std::size_t i = fb.index(x, y);
      fb.color[i] = out.color;
      fb.z[i] = hit.depth;
      fb.object_id[i] = hit.object;
      fb.prim_id[i] = hit.prim;
      fb.normal[i] = out.n_eye;
    }
  }
}

Framebuffer shade_image(const Frame& frame, const HitBuffer& hits) {
  Framebuffer fb(hits.width, hits.height, frame.scene->image.background);
  parallel_for_tiles(make_tiles(hits.width, hits.height), frame.options.threads,
                     [&](const Tile& tile) { shade_tile(frame, hits, tile, fb); });
  return fb;
}

}  // namespace rayster
