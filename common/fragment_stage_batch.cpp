// Must equal common/fragment_stage.cpp (tests/test_fragment_batch.cpp); speed: docs/performance.md
//
// fragment_stage_batch.cpp: shade_tile, the render's fragment stage: fragments of one object
// shaded in batches, each pixel as shade_hit shades it (the blended varyings and the N AOV bit
// for bit, tests/test_render_buffers.cpp; the colour within the lighting's rounding).
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "common/fragment_batch.h"
#include "common/fragment_stage.h"
#include "common/framebuffer_tile.h"
#include "common/transpose.h"

namespace rayster {

namespace {

// Whether the 16 values from p on all equal `id`, as one vector compare (written with vector
// types: docs/performance.md says why).
[[gnu::always_inline]] inline bool all_equal_16(const std::int32_t* p, std::int32_t id) {
  using v16si = std::int32_t __attribute__((vector_size(64)));
  v16si v;
  __builtin_memcpy(&v, p, sizeof v);
  v16si differ = v ^ id;  // then its 16 lanes ORed together in four halvings
  differ |= __builtin_shuffle(differ, v16si{8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4, 5, 6, 7});
  differ |= __builtin_shuffle(differ, v16si{4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3});
  differ |= __builtin_shuffle(differ, v16si{2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1});
  differ |= __builtin_shuffle(differ, v16si{1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0, 1, 0});
  return differ[0] == 0;
}

// The batch form of the same steps: fragments of one object are collected (fragment_inputs'
// interpolation, keeping the varyings the program reads; blocks of kFragmentBlock neighbouring
// fragments at a time), shaded together, then written out.
// The members are always inlined: each instruction-set version of shade_tile needs its own.
class BatchShader {
 public:
  static constexpr int kFragmentBlock = 16;  // neighbouring fragments blended together
  static constexpr std::int32_t kVaryingFloats = sizeof(Varyings) / sizeof(float);
  // Varyings is two halves of 8 floats, p_eye n_eye uv and color color_back, each blended
  // whole (add_each), and each float k of it has its array in the batch (Slot::rows[k]).
  static constexpr int kHalf = 8;
  static_assert(offsetof(Varyings, n_eye) == 3 * sizeof(float) &&
                    offsetof(Varyings, uv) == 6 * sizeof(float) &&
                    offsetof(Varyings, color) == kHalf * sizeof(float) &&
                    offsetof(Varyings, color_back) == 12 * sizeof(float) &&
                    kVaryingFloats == 2 * kHalf,
                "Varyings is p_eye n_eye uv | color color_back, 8 floats each");

  BatchShader(const Frame& frame, FramebufferTile& out, bool aovs)
      : frame_(frame), aovs_(aovs), color_(out.color.data()), normal_(out.normal.data()) {
    for (Slot& slot : slots_) {
      FragmentBatch& b = slot.batch;
      float* const rows[kVaryingFloats] = {
          b.p_eye[0],      b.p_eye[1],      b.p_eye[2],      b.n_eye[0],     b.n_eye[1], b.n_eye[2],
          b.uv[0],         b.uv[1],         b.color[0],      b.color[1],     b.color[2], b.color[3],
          b.color_back[0], b.color_back[1], b.color_back[2], b.color_back[3]};
      std::copy_n(rows, kVaryingFloats, slot.rows);
    }
  }
  BatchShader(const BatchShader&) = delete;
  BatchShader& operator=(const BatchShader&) = delete;

  // Adds the `n` hits from element h of `hits` on, consecutive pixels from `pixel` on, all of
  // one object (none the background): fragment_inputs for each, into batches of that object.
  [[gnu::always_inline]] void add_span(const HitBuffer& hits, std::size_t h, int n,
                                       std::uint32_t pixel) {
    const std::int32_t object = hits.object[h];
    while (n > 0) {
      if (object != s_->object || s_->batch.full()) select_batch(object);
      const int m = std::min(n, kBatchSize - s_->batch.count);
      collect(hits, h, m, pixel);
      h += std::size_t(m), n -= m, pixel += std::uint32_t(m);
    }
  }

  // Shades and writes every batch's fragments collected so far.
  [[gnu::always_inline]] void flush_all() {
    for (Slot& slot : slots_) {
      s_ = &slot;
      flush();
    }
  }

 private:
  // Makes the batch of `id` current: the one being collected for it, if any (shaded first if
  // full), else the least recently used one, shaded and started anew for `id`.
  void select_batch(std::int32_t id) {
    Slot* victim = &slots_[0];
    for (Slot& slot : slots_) {
      if (slot.object == id)
        victim = &slot;
      else if (victim->object != id && slot.last_use < victim->last_use)
        victim = &slot;
    }
    s_ = victim;
    s_->last_use = ++uses_;
    if (s_->object != id) {
      start_batch(id);
    } else if (s_->batch.full()) {
      flush();
    }
  }

  // Runs the fragment shader on the current batch's fragments and writes their AOVs.
  [[gnu::always_inline]] void flush() {
    const int n = s_->batch.count;
    if (n == 0) return;
    run_fragment_shader(frame_.options.shading, s_->batch, s_->batch.object->uniforms);
    // The fragments were added in scan order, so their pixels increase; when they are a run
    // of consecutive pixels (a row or tile covered by one object) the AOVs are written with
    // plain contiguous stores.
    const std::uint32_t first = s_->batch.pixel[0];
    if (s_->batch.pixel[n - 1] - first == std::uint32_t(n - 1)) {
      write_run(n, first);
    } else {
      write_scattered(n);
    }
    s_->batch.count = 0;
  }

  void start_batch(std::int32_t id) {
    flush();
    const ShadedObject& o = frame_.objects[std::size_t(id)];
    s_->object = id;
    s_->batch.object = &o;
    s_->triangle_vertices = reinterpret_cast<const std::int32_t*>(o.object->mesh.triangles.data());
    s_->varying_floats = reinterpret_cast<const float*>(o.varyings.data());
    s_->facing = o.triangles.data();
    s_->read = varyings_read(frame_.options.shading, o.uniforms, aovs_);
    s_->reads_half[0] = s_->read.p_eye || s_->read.n_eye || s_->read.uv;
    s_->reads_half[1] = s_->read.color || s_->read.color_back;
    s_->batch.normal_aov = aovs_;
  }

  // The shader's outputs, fragment i to pixel first + i. (The other AOVs are the hits':
  // framebuffer_tile.h.)
  [[gnu::always_inline]] void write_run(int n, std::uint32_t first) {
    // (__restrict: the tile's arrays and the batch's never overlap.)
    vec4* __restrict color = color_ + first;
    vec3* __restrict normal = normal_ + first;
    const FragmentBatch& b = s_->batch;
    for (int i = 0; i < n; ++i) {
      color[i] = vec4(b.out_color[0][i], b.out_color[1][i], b.out_color[2][i], b.out_color[3][i]);
    }
    if (!aovs_) return;
    for (int i = 0; i < n; ++i) normal[i] = vec3(b.out_n[0][i], b.out_n[1][i], b.out_n[2][i]);
  }

  // The same, fragment i to pixel batch.pixel[i].
  [[gnu::always_inline]] void write_scattered(int n) {
    const FragmentBatch& b = s_->batch;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t p = b.pixel[i];
      color_[p] = vec4(b.out_color[0][i], b.out_color[1][i], b.out_color[2][i], b.out_color[3][i]);
      if (!aovs_) continue;
      normal_[p] = vec3(b.out_n[0][i], b.out_n[1][i], b.out_n[2][i]);
    }
  }

  // fragment_inputs for m fragments, hits [h, h + m) to the batch's next m places, kFragmentBlock
  // fragments at a time. A block of fragments on one triangle (a row of a big triangle) reads
  // the triangle's three vertices once and blends across the fragments. Any other block, where
  // neighbours may or may not share a triangle, blends each fragment's own three vertices
  // (finding out which pixels share a triangle would be a branch per pixel).
  [[gnu::always_inline]] void collect(const HitBuffer& hits, std::size_t h, int m,
                                      std::uint32_t pixel) {
    FragmentBatch& b = s_->batch;
    for (int j = 0; j < m; j += kFragmentBlock) {
      const int n = std::min(kFragmentBlock, m - j), i = b.count + j;
      const std::int32_t* prim = hits.prim.data() + h + std::size_t(j);
      const float* w1 = hits.b1.data() + h + std::size_t(j);
      const float* w2 = hits.b2.data() + h + std::size_t(j);
      copy_hits(prim, n, pixel + std::uint32_t(j), b.pixel + i, b.prim + i);
      if (n == kFragmentBlock && one_triangle(prim)) {
        add_block_on(prim[0], i, w1, w2);
      } else {
        add_each(prim, i, n, w1, w2);
      }
    }
    b.count += m;
  }

  // A block of kFragmentBlock fragments from i on, all on triangle `prim`.
  [[gnu::always_inline]] void add_block_on(std::int32_t prim, int i, const float* w1,
                                           const float* w2) {
    FragmentBatch& b = s_->batch;
    const std::int32_t front =
        !s_->read.facing || s_->facing[std::size_t(prim)].front_facing ? 1 : 0;
    std::fill_n(b.front + i, kFragmentBlock, front);
    const std::int32_t* t = s_->triangle_vertices + 3 * prim;
    const float* v0 = s_->varying_floats + kVaryingFloats * std::ptrdiff_t(t[0]);  // their varyings
    const float* v1 = s_->varying_floats + kVaryingFloats * std::ptrdiff_t(t[1]);
    const float* v2 = s_->varying_floats + kVaryingFloats * std::ptrdiff_t(t[2]);
    // fragment_inputs' interpolation, for the varyings the program reads.
    for_each_read([&](auto& arrays, std::size_t offset) {
      const std::size_t o = offset / sizeof(float);
      blend_one(v0 + o, v1 + o, v2 + o, w1, w2, arrays, i);
    });
  }

  // n fragments (at most kFragmentBlock) from i on, each on its own triangle. For each half of
  // Varyings that the program reads: each fragment's three vertices' 8 floats are loaded whole and
  // blended (blend_each, 8 lanes at once), then turned into the batch's arrays, 8 fragments at
  // a time (transpose_8x8). One load per vertex, where a loop across fragments would load
  // every float of every vertex on its own (a gather).
  [[gnu::always_inline]] void add_each(const std::int32_t* prim, int i, int n, const float* w1,
                                       const float* w2) {
    FragmentBatch& b = s_->batch;
    for (int j = 0; j < n; ++j) {
      b.front[i + j] = !s_->read.facing || s_->facing[std::size_t(prim[j])].front_facing ? 1 : 0;
    }
    for (int half = 0; half < 2; ++half) {
      if (!s_->reads_half[half]) continue;
      blend_each(s_->triangle_vertices, s_->varying_floats + kHalf * half, prim, w1, w2, n,
                 blended_);
      float* const* rows = s_->rows + kHalf * half;
      if (n == kFragmentBlock) {
        transpose_8x8(blended_, rows, i);
        transpose_8x8(blended_ + kHalf * 8, rows, i + 8);
      } else {  // the last fragments of a span: the transposes would write past the batch
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < kHalf; ++k) rows[k][i + j] = blended_[kHalf * j + k];
      }
    }
  }

  // f(arrays, offset) for each varying the program reads: the batch's arrays for it, and its
  // offset in Varyings in bytes.
  template <class F>
  [[gnu::always_inline]] void for_each_read(F&& f) {
    FragmentBatch& b = s_->batch;
    if (s_->read.p_eye) f(b.p_eye, offsetof(Varyings, p_eye));
    if (s_->read.n_eye) f(b.n_eye, offsetof(Varyings, n_eye));
    if (s_->read.uv) f(b.uv, offsetof(Varyings, uv));
    if (s_->read.color) f(b.color, offsetof(Varyings, color));
    if (s_->read.color_back) f(b.color_back, offsetof(Varyings, color_back));
  }

  // Where n fragments go and which triangles they are on: pixels from `pixel` on, and the
  // hits' primIDs. (Parameters, so that __restrict holds.)
  [[gnu::always_inline]] static void copy_hits(const std::int32_t* __restrict prim, int n,
                                               std::uint32_t pixel,
                                               std::uint32_t* __restrict out_pixel,
                                               std::int32_t* __restrict out_prim) {
    for (int j = 0; j < n; ++j) {
      out_pixel[j] = pixel + std::uint32_t(j);
      out_prim[j] = prim[j];
    }
  }

  // Whether the kFragmentBlock hits from prim on are all on one triangle (a few vector
  // instructions).
  [[gnu::always_inline]] static bool one_triangle(const std::int32_t* __restrict prim) {
    static_assert(kFragmentBlock == 16, "all_equal_16");
    return all_equal_16(prim, prim[0]);
  }

  // out[k][i + j] <- (1 - w1[j] - w2[j]) a[k] + w1[j] b[k] + w2[j] c[k] for the kFragmentBlock
  // fragments j of a block: a varying of N components, a, b and c its values at the triangle's
  // three vertices. (Parameters, so that __restrict holds.)
  template <int N>
  [[gnu::always_inline]] static void blend_one(const float* __restrict a, const float* __restrict b,
                                               const float* __restrict c,
                                               const float* __restrict w1,
                                               const float* __restrict w2,
                                               float (&out)[N][kBatchSize], int i) {
    for (int j = 0; j < kFragmentBlock; ++j) {
      const float u = w1[j], w = w2[j];
      for (int k = 0; k < N; ++k) out[k][i + j] = (1.0f - u - w) * a[k] + u * b[k] + w * c[k];
    }
  }

  // out[8 j + k] <- (1 - w1[j] - w2[j]) a[k] + w1[j] b[k] + w2[j] c[k] for the n fragments j
  // of a block and k in [0, 8): a, b and c are the 8 floats from v on of the three vertices of
  // fragment j's triangle (v: a half of the first vertex's Varyings). The same sums, in the
  // same order, as blend_one and fragment_inputs.
  [[gnu::always_inline]] static void blend_each(const std::int32_t* __restrict triangles,
                                                const float* __restrict v,
                                                const std::int32_t* __restrict prim,
                                                const float* __restrict w1,
                                                const float* __restrict w2, int n,
                                                float* __restrict out) {
    for (int j = 0; j < n; ++j) {
      const std::int32_t* t = triangles + 3 * std::ptrdiff_t(prim[j]);
      const float* a = v + kVaryingFloats * std::ptrdiff_t(t[0]);
      const float* b = v + kVaryingFloats * std::ptrdiff_t(t[1]);
      const float* c = v + kVaryingFloats * std::ptrdiff_t(t[2]);
      const float u = w1[j], w = w2[j];
      for (int k = 0; k < kHalf; ++k) {
        out[kHalf * j + k] = (1.0f - u - w) * a[k] + u * b[k] + w * c[k];
      }
    }
  }

  const Frame& frame_;
  const bool aovs_;  // every AOV, or the colour only (Framebuffer::has_aovs)
  // The tile's shaded AOVs (indexed by FramebufferTile::index).
  vec4* color_;
  vec3* normal_;
  // A batch and what it is of. A tile's rows cross several objects (the floor, the teapot,
  // the floor again): a batch per object, kept while other objects' fragments are collected,
  // so that each is shaded full rather than cut at every change of object.
  struct Slot {
    FragmentBatch batch;
    std::int32_t object = kBackground;  // the objectID of the batch
    // The object's triangles as a flat array of vertex indices, and its vertices' varyings as
    // a flat array of floats (Varyings is 16 floats, no padding).
    const std::int32_t* triangle_vertices = nullptr;
    const float* varying_floats = nullptr;
    bool reads_half[2] = {false, false};  // the program reads a varying of this half
    float* rows[kVaryingFloats];          // the batch's array of each float of Varyings
    const TriangleOut* facing = nullptr;
    VaryingsRead read;
    unsigned last_use = 0;  // when it was last made current (uses_)
  };
  static constexpr int kBatches = 4;
  Slot slots_[kBatches];
  Slot* s_ = slots_;  // the current batch
  unsigned uses_ = 0;
  alignas(
      64) float blended_[kFragmentBlock * kHalf];  // a block's blended half, fragment by fragment
};

// The end of the span of pixels from x on (of a row `width` long) that see object[x]: 16 pixels
// at a time (a few vector instructions each) while all 16 do, then pixel by pixel.
[[gnu::always_inline]] inline int span_end(const std::int32_t* __restrict object, int x,
                                           int width) {
  constexpr int kStep = 16;
  const std::int32_t id = object[x];
  int end = x + 1;
  for (; end + kStep <= width && all_equal_16(object + end, id); end += kStep) {
  }
  while (end < width && object[end] == id) ++end;
  return end;
}

// Seed: "Framebuffer[i, j] <- <background color>", and N's empty value, for the
// tile's pixels [begin, end).
void write_background(FramebufferTile& out, std::size_t begin, std::size_t end, vec4 background,
                      bool aovs) {
  std::fill(out.color.begin() + std::ptrdiff_t(begin), out.color.begin() + std::ptrdiff_t(end),
            background);
  if (!aovs) return;
  // N = (0, 0, 0): all bits zero (a memset; std::fill of a vec3 is left a store at a time).
  static_assert(sizeof(vec3) == 3 * sizeof(float), "vec3 is three floats");
  std::memset(out.normal.data() + begin, 0, (end - begin) * sizeof(vec3));
}

}  // namespace

// Built for AVX-512, AVX2 and baseline SSE2; the loader picks the machine's best.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void shade_tile(
    const Frame& frame, const HitBuffer& hits, const Tile& tile, Framebuffer& fb) {
  const vec4 background(frame.scene->image.background, 0.0f);
  // The tile is assembled in cache (one per thread, reused) and then stored in one go.
  static thread_local FramebufferTile out;
  out.reset(tile, background);
  const bool aovs = fb.has_aovs();
  BatchShader shader(frame, out, aovs);
  const int width = tile.width();
  for (int y = tile.y0; y < tile.y1; ++y) {
    const std::size_t row = hits.index(tile.x0, y);
    const std::int32_t* object = hits.object.data() + row;
    const std::size_t row_start = out.index(tile.x0, y);
    // The row as spans of pixels that see the same object (or the background). A row that
    // is all background is only marked: store_tile stores the background's values there.
    for (int x = 0; x < width;) {
      const int end = span_end(object, x, width);
      if (end - x == width && object[x] == kBackground) {
        out.set_background_row(y);
        break;
      }
      if (object[x] != kBackground) {
        shader.add_span(hits, row + std::size_t(x), end - x, std::uint32_t(row_start + x));
      } else {
        write_background(out, row_start + x, row_start + end, background, aovs);
      }
      x = end;
    }
  }
  shader.flush_all();
  store_tile(out, hits, fb);
}

Framebuffer shade_image(const Frame& frame, const HitBuffer& hits) {
  Framebuffer fb(hits.width, hits.height, frame.scene->image.background);
  parallel_for_tiles(make_tiles(hits.width, hits.height), frame.options.threads,
                     [&](const Tile& tile) { shade_tile(frame, hits, tile, fb); });
  return fb;
}

}  // namespace rayster
