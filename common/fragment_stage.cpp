#include "common/fragment_stage.h"

#include <limits>

#include "common/fragment_batch.h"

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

namespace {

// The batch form of the same steps: fragments of one object are collected (fragment_inputs'
// interpolation, keeping the varyings the program reads), shaded together, then written out.
class BatchShader {
 public:
  BatchShader(const Frame& frame, Framebuffer& fb) : frame_(frame), fb_(fb) {}
  BatchShader(const BatchShader&) = delete;
  BatchShader& operator=(const BatchShader&) = delete;

  void add(const Hit& hit, std::uint32_t pixel) {
    const ShadedObject& object = frame_.objects[std::size_t(hit.object)];
    if (batch_.object != &object || batch_.full()) {
      flush();
      batch_.object = &object;
      object_id_ = hit.object;
      read_ = varyings_read(frame_.options.shading, object.uniforms);
    }
    const int i = batch_.count++;
    const std::size_t prim = std::size_t(hit.prim);
    const uvec3& tri = object.indices(prim);
    const Varyings& a = object.varyings[tri[0]];
    const Varyings& b = object.varyings[tri[1]];
    const Varyings& c = object.varyings[tri[2]];
    const float w0 = 1.0f - hit.b1 - hit.b2, w1 = hit.b1, w2 = hit.b2;
    batch_.pixel[i] = pixel;
    batch_.prim[i] = hit.prim;
    batch_.depth[i] = hit.depth;
    batch_.front[i] = object.triangles[prim].front_facing ? 1 : 0;
    // fragment_inputs' interpolation, for the varyings the program reads.
    if (read_.p_eye) store(batch_.p_eye, i, blend(a.p_eye, b.p_eye, c.p_eye, w0, w1, w2));
    if (read_.n_eye) store(batch_.n_eye, i, blend(a.n_eye, b.n_eye, c.n_eye, w0, w1, w2));
    if (read_.uv) store(batch_.uv, i, blend(a.uv, b.uv, c.uv, w0, w1, w2));
    if (read_.color) store(batch_.color, i, blend(a.color, b.color, c.color, w0, w1, w2));
    if (read_.color_back)
      store(batch_.color_back, i, blend(a.color_back, b.color_back, c.color_back, w0, w1, w2));
  }

  // Runs the fragment shader on the fragments collected so far and writes their AOVs.
  void flush() {
    if (batch_.count == 0) return;
    run_fragment_shader(frame_.options.shading, batch_, batch_.object->uniforms);
    for (int i = 0; i < batch_.count; ++i) {
      const std::size_t p = batch_.pixel[i];
      fb_.color[p] = vec4(batch_.out_color[0][i], batch_.out_color[1][i],
                          batch_.out_color[2][i], batch_.out_color[3][i]);
      fb_.z[p] = batch_.depth[i];
      fb_.object_id[p] = object_id_;
      fb_.prim_id[p] = batch_.prim[i];
      fb_.normal[p] = vec3(batch_.out_n[0][i], batch_.out_n[1][i], batch_.out_n[2][i]);
    }
    batch_.count = 0;
  }

 private:
  template <int N>
  static void store(float (&arrays)[N][kBatchSize], int i, glm::vec<N, float> value) {
    for (int k = 0; k < N; ++k) arrays[k][i] = value[k];
  }

  const Frame& frame_;
  Framebuffer& fb_;
  FragmentBatch batch_;
  std::int32_t object_id_ = kBackground;
  VaryingsRead read_;
};

}  // namespace

// lecture 04: color <- shader(A, i, j), once per pixel
void shade_tile(const Frame& frame, const HitBuffer& hits, const Tile& tile, Framebuffer& fb) {
  const vec4 background(frame.scene->image.background, 0.0f);
  BatchShader shader(frame, fb);
  for (int y = tile.y0; y < tile.y1; ++y) {
    for (int x = tile.x0; x < tile.x1; ++x) {
      const Hit& hit = hits.at(x, y);
      const std::size_t i = fb.index(x, y);
      if (!hit.background()) {
        shader.add(hit, std::uint32_t(i));
        continue;
      }
      // Seed: "Framebuffer[i, j] <- <background color>", and every AOV's empty value.
      fb.color[i] = background;
      fb.z[i] = std::numeric_limits<float>::infinity();
      fb.object_id[i] = kBackground;
      fb.prim_id[i] = kBackground;
      fb.normal[i] = vec3(0.0f);
    }
  }
  shader.flush();
}

Framebuffer shade_image(const Frame& frame, const HitBuffer& hits) {
  Framebuffer fb(hits.width, hits.height, frame.scene->image.background);
  parallel_for_tiles(make_tiles(hits.width, hits.height), frame.options.threads,
                     [&](const Tile& tile) { shade_tile(frame, hits, tile, fb); });
  return fb;
}

}  // namespace rayster
