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
  BatchShader(const Frame& frame, Framebuffer& fb)
      : frame_(frame),
        color_(fb.color.data()),
        z_(fb.z.data()),
        object_id_(fb.object_id.data()),
        prim_id_(fb.prim_id.data()),
        normal_(fb.normal.data()) {}
  BatchShader(const BatchShader&) = delete;
  BatchShader& operator=(const BatchShader&) = delete;

  void add(const Hit& hit, std::uint32_t pixel) {
    if (hit.object != object_ || batch_.full()) start_batch(hit.object);
    const int i = batch_.count++;
    const std::size_t prim = std::size_t(hit.prim);
    const uvec3& tri = triangles_[prim];
    const Varyings& a = varyings_[tri[0]];
    const Varyings& b = varyings_[tri[1]];
    const Varyings& c = varyings_[tri[2]];
    const float w0 = 1.0f - hit.b1 - hit.b2, w1 = hit.b1, w2 = hit.b2;
    batch_.pixel[i] = pixel;
    batch_.prim[i] = hit.prim;
    batch_.depth[i] = hit.depth;
    batch_.front[i] = facing_[prim].front_facing ? 1 : 0;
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
    const int n = batch_.count;
    if (n == 0) return;
    run_fragment_shader(frame_.options.shading, batch_, batch_.object->uniforms);
    const std::uint32_t* pixel = batch_.pixel;
    for (int i = 0; i < n; ++i) {
      color_[pixel[i]] = vec4(batch_.out_color[0][i], batch_.out_color[1][i],
                              batch_.out_color[2][i], batch_.out_color[3][i]);
    }
    for (int i = 0; i < n; ++i) {
      normal_[pixel[i]] = vec3(batch_.out_n[0][i], batch_.out_n[1][i], batch_.out_n[2][i]);
    }
    for (int i = 0; i < n; ++i) {
      z_[pixel[i]] = batch_.depth[i];
      object_id_[pixel[i]] = object_;
      prim_id_[pixel[i]] = batch_.prim[i];
    }
    batch_.count = 0;
  }

 private:
  void start_batch(std::int32_t id) {
    flush();
    const ShadedObject& o = frame_.objects[std::size_t(id)];
    object_ = id;
    batch_.object = &o;
    triangles_ = o.object->mesh.triangles.data();
    varyings_ = o.varyings.data();
    facing_ = o.triangles.data();
    read_ = varyings_read(frame_.options.shading, o.uniforms);
  }

  template <int N>
  static void store(float (&arrays)[N][kBatchSize], int i, glm::vec<N, float> value) {
    for (int k = 0; k < N; ++k) arrays[k][i] = value[k];
  }

  const Frame& frame_;
  // The framebuffer's arrays (the AOVs).
  vec4* color_;
  float* z_;
  std::int32_t* object_id_;
  std::int32_t* prim_id_;
  vec3* normal_;
  // The batch and what it is of.
  FragmentBatch batch_;
  std::int32_t object_ = kBackground;  // the objectID of the batch
  const uvec3* triangles_ = nullptr;
  const Varyings* varyings_ = nullptr;
  const TriangleOut* facing_ = nullptr;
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
