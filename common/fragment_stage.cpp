#include "common/fragment_stage.h"

#include <algorithm>
#include <limits>

#include "common/fragment_batch.h"
#include "common/framebuffer_tile.h"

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
// The per-fragment members are always inlined into shade_tile, so that each of its versions
// (AVX-512, AVX2, SSE2) compiles them for its own instruction set.
class BatchShader {
 public:
  static constexpr int kShortRun = 4;  // runs shorter than this are added pixel by pixel

  BatchShader(const Frame& frame, FramebufferTile& out, bool aovs)
      : frame_(frame),
        aovs_(aovs),
        color_(out.color.data()),
        z_(out.z.data()),
        object_id_(out.object_id.data()),
        prim_id_(out.prim_id.data()),
        normal_(out.normal.data()) {}
  BatchShader(const BatchShader&) = delete;
  BatchShader& operator=(const BatchShader&) = delete;

  // One fragment (short runs: cheaper than add_run's loops).
  [[gnu::always_inline]] void add(const Hit& hit, std::uint32_t pixel) {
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
    batch_.front[i] = !read_.facing || facing_[prim].front_facing ? 1 : 0;
    // fragment_inputs' interpolation, for the varyings the program reads.
    if (read_.p_eye) store(batch_.p_eye, i, blend(a.p_eye, b.p_eye, c.p_eye, w0, w1, w2));
    if (read_.n_eye) store(batch_.n_eye, i, blend(a.n_eye, b.n_eye, c.n_eye, w0, w1, w2));
    if (read_.uv) store(batch_.uv, i, blend(a.uv, b.uv, c.uv, w0, w1, w2));
    if (read_.color) store(batch_.color, i, blend(a.color, b.color, c.color, w0, w1, w2));
    if (read_.color_back)
      store(batch_.color_back, i, blend(a.color_back, b.color_back, c.color_back, w0, w1, w2));
  }

  // Adds the `n` hits from element h of `hits` on, consecutive pixels from `pixel` on, all on
  // the same triangle (one row of it): the triangle's three vertices are read once, and each
  // varying the program reads is blended for the whole run, in blocks of kBlock fragments
  // (fragment_batch.h) that the compiler turns into a few vector instructions.
  [[gnu::always_inline]] void add_run(const HitBuffer& hits, std::size_t h, int n,
                                      std::uint32_t pixel) {
    if (n < kShortRun) {
      for (int j = 0; j < n; ++j) add(hits[h + std::size_t(j)], pixel + std::uint32_t(j));
      return;
    }
    const std::int32_t object = hits.object[h], prim = hits.prim[h];
    while (n > 0) {
      if (object != object_ || batch_.full()) start_batch(object);
      const int first = batch_.count, m = std::min(n, kBatchSize - first);
      const uvec3& tri = triangles_[std::size_t(prim)];
      const Varyings& a = varyings_[tri[0]];
      const Varyings& b = varyings_[tri[1]];
      const Varyings& c = varyings_[tri[2]];
      const std::int32_t front = !read_.facing || facing_[std::size_t(prim)].front_facing ? 1 : 0;
      const float* w1 = hits.b1.data() + h;
      const float* w2 = hits.b2.data() + h;
      const float* depth = hits.depth.data() + h;
      for_blocks(m, [&](int j) {
        batch_.pixel[first + j] = pixel + std::uint32_t(j);
        batch_.prim[first + j] = prim;
        batch_.front[first + j] = front;
        batch_.depth[first + j] = depth[j];
      });
      // fragment_inputs' interpolation, for the varyings the program reads.
      if (read_.p_eye) blend_run(batch_.p_eye, first, m, a.p_eye, b.p_eye, c.p_eye, w1, w2);
      if (read_.n_eye) blend_run(batch_.n_eye, first, m, a.n_eye, b.n_eye, c.n_eye, w1, w2);
      if (read_.uv) blend_run(batch_.uv, first, m, a.uv, b.uv, c.uv, w1, w2);
      if (read_.color) blend_run(batch_.color, first, m, a.color, b.color, c.color, w1, w2);
      if (read_.color_back)
        blend_run(batch_.color_back, first, m, a.color_back, b.color_back, c.color_back, w1, w2);
      batch_.count += m;
      h += std::size_t(m), n -= m, pixel += std::uint32_t(m);
    }
  }

  // Runs the fragment shader on the fragments collected so far and writes their AOVs.
  [[gnu::always_inline]] void flush() {
    const int n = batch_.count;
    if (n == 0) return;
    run_fragment_shader(frame_.options.shading, batch_, batch_.object->uniforms);
    // The fragments were added in scan order, so their pixels increase; when they are a run
    // of consecutive pixels (a row or tile covered by one object) the AOVs are written with
    // plain contiguous stores, which the compiler vectorizes.
    const std::uint32_t first = batch_.pixel[0];
    if (batch_.pixel[n - 1] - first == std::uint32_t(n - 1)) {
      write_run(n, first);
    } else {
      write_scattered(n);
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
    read_ = varyings_read(frame_.options.shading, o.uniforms, aovs_);
    batch_.normal_aov = aovs_;
  }

  // The shader's outputs and what visibility found, fragment i to pixel first + i.
  [[gnu::always_inline]] void write_run(int n, std::uint32_t first) {
    // (restrict: the tile's arrays and the batch's never overlap, so the loops vectorize.)
    vec4* __restrict color = color_ + first;
    vec3* __restrict normal = normal_ + first;
    float* __restrict z = z_ + first;
    std::int32_t* __restrict object_id = object_id_ + first;
    std::int32_t* __restrict prim_id = prim_id_ + first;
    const FragmentBatch& b = batch_;
    for (int i = 0; i < n; ++i) {
      color[i] = vec4(b.out_color[0][i], b.out_color[1][i], b.out_color[2][i], b.out_color[3][i]);
    }
    if (!aovs_) return;
    for (int i = 0; i < n; ++i) normal[i] = vec3(b.out_n[0][i], b.out_n[1][i], b.out_n[2][i]);
    std::copy_n(b.depth, n, z);
    std::fill_n(object_id, n, object_);
    std::copy_n(b.prim, n, prim_id);
  }

  // The same, fragment i to pixel batch_.pixel[i].
  [[gnu::always_inline]] void write_scattered(int n) {
    const FragmentBatch& b = batch_;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t p = b.pixel[i];
      color_[p] = vec4(b.out_color[0][i], b.out_color[1][i], b.out_color[2][i], b.out_color[3][i]);
      if (!aovs_) continue;
      normal_[p] = vec3(b.out_n[0][i], b.out_n[1][i], b.out_n[2][i]);
      z_[p] = b.depth[i];
      object_id_[p] = object_;
      prim_id_[p] = b.prim[i];
    }
  }

  template <int N>
  static void store(float (&arrays)[N][kBatchArray], int i, glm::vec<N, float> value) {
    for (int k = 0; k < N; ++k) arrays[k][i] = value[k];
  }

  // f(j) for j in [0, m) and on to the end of the last block of kBlock: the batch's arrays and
  // the hit buffer have room for it (kBatchArray, kHitBufferSlack), and what lies past m is
  // overwritten by the next run or never read.
  template <class F>
  [[gnu::always_inline]] static void for_blocks(int m, F&& f) {
    for (int j0 = 0; j0 < m; j0 += kBlock) {
      for (int j = j0; j < j0 + kBlock; ++j) f(j);
    }
  }

  // blend(a, b, c, 1 - w1 - w2, w1, w2) for fragments [first, first + m), component by
  // component (in whole blocks: for_blocks).
  template <int N>
  [[gnu::always_inline]] static void blend_run(float (&arrays)[N][kBatchArray], int first, int m,
                                               glm::vec<N, float> a, glm::vec<N, float> b,
                                               glm::vec<N, float> c, const float* __restrict w1,
                                               const float* __restrict w2) {
    for (int k = 0; k < N; ++k) {
      float* __restrict out = arrays[k] + first;
      const float ak = a[k], bk = b[k], ck = c[k];
      for_blocks(m, [&](int j) { out[j] = (1.0f - w1[j] - w2[j]) * ak + w1[j] * bk + w2[j] * ck; });
    }
  }

  const Frame& frame_;
  const bool aovs_;  // every AOV, or the colour only (Framebuffer::has_aovs)
  // The tile's AOVs (indexed by FramebufferTile::index).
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

// Seed: "Framebuffer[i, j] <- <background color>", and every AOV's empty value, for the
// tile's pixels [begin, end).
void write_background(FramebufferTile& out, std::size_t begin, std::size_t end, vec4 background,
                      bool aovs) {
  std::fill(out.color.begin() + std::ptrdiff_t(begin), out.color.begin() + std::ptrdiff_t(end),
            background);
  if (!aovs) return;
  for (std::size_t i = begin; i < end; ++i) {
    out.z[i] = std::numeric_limits<float>::infinity();
    out.object_id[i] = kBackground;
    out.prim_id[i] = kBackground;
    out.normal[i] = vec3(0.0f);
  }
}

}  // namespace

// lecture 04: color <- shader(A, i, j), once per pixel
// (Built, like the lighting, for AVX-512, AVX2 and baseline SSE2: the blending and writing
// loops inlined here vectorize with the machine's widest registers.)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void shade_tile(const Frame& frame, const HitBuffer& hits, const Tile& tile, Framebuffer& fb) {
  const vec4 background(frame.scene->image.background, 0.0f);
  // The tile is assembled in cache (one per thread, reused) and then stored in one go.
  static thread_local FramebufferTile out;
  out.reset(tile);
  const bool aovs = fb.has_aovs();
  BatchShader shader(frame, out, aovs);
  const int width = tile.width();
  for (int y = tile.y0; y < tile.y1; ++y) {
    const std::size_t row = hits.index(tile.x0, y);
    const std::int32_t* object = hits.object.data() + row;
    const std::int32_t* prim = hits.prim.data() + row;
    const std::size_t row_start = out.index(tile.x0, y);
    // The row as runs of pixels that see the same triangle (or the background).
    for (int x = 0; x < width;) {
      int end = x + 1;
      while (end < width && prim[end] == prim[x] && object[end] == object[x]) ++end;
      if (object[x] != kBackground) {
        shader.add_run(hits, row + std::size_t(x), end - x, std::uint32_t(row_start + x));
      } else {
        write_background(out, row_start + x, row_start + end, background, aovs);
      }
      x = end;
    }
  }
  shader.flush();
  store_tile(out, fb);
}

Framebuffer shade_image(const Frame& frame, const HitBuffer& hits) {
  Framebuffer fb(hits.width, hits.height, frame.scene->image.background);
  parallel_for_tiles(make_tiles(hits.width, hits.height), frame.options.threads,
                     [&](const Tile& tile) { shade_tile(frame, hits, tile, fb); });
  return fb;
}

}  // namespace rayster
