#include "common/framebuffer_tile.h"

#include <algorithm>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace rayster {

namespace {

// memcpy, except that the 16-byte-aligned middle of `dst` is written with streaming stores
// (MOVNTPS: no read-for-ownership, the line goes to memory through a write-combining buffer).
void stream_copy(void* dst, const void* src, std::size_t bytes) {
#if defined(__SSE2__)
  auto* d = static_cast<char*>(dst);
  const auto* s = static_cast<const char*>(src);
  const std::size_t misalign = reinterpret_cast<std::uintptr_t>(d) & 15u;
  const std::size_t head = std::min(bytes, misalign ? 16 - misalign : 0);
  std::memcpy(d, s, head);
  d += head, s += head, bytes -= head;
  for (; bytes >= 16; bytes -= 16, d += 16, s += 16) {
    _mm_stream_ps(reinterpret_cast<float*>(d), _mm_loadu_ps(reinterpret_cast<const float*>(s)));
  }
  std::memcpy(d, s, bytes);
#else
  std::memcpy(dst, src, bytes);
#endif
}

// The rows of tile `t` from `from` (`pitch` elements from one row to the next) to their places
// in the image-wide array `to` (`width` elements a row); a row that `background_row` marks
// comes from `background` (one row of the background's values) instead.
template <class T>
void store_rows(const T* from, std::size_t pitch, const Tile& t, T* to, int width,
                const std::uint8_t* background_row = nullptr, const T* background = nullptr) {
  const std::size_t w = std::size_t(t.width());
  for (int y = t.y0; y < t.y1; ++y) {
    const std::size_t row = std::size_t(y - t.y0);
    stream_copy(to + std::size_t(y) * std::size_t(width) + std::size_t(t.x0),
                background_row && background_row[row] ? background : from + row * pitch,
                w * sizeof(T));
  }
}

#if defined(__SSE2__)
void fence_streaming_stores() {
  _mm_sfence();
}  // they are weakly ordered: publish them
#else
void fence_streaming_stores() {}
#endif

}  // namespace

void FramebufferTile::reset(const Tile& t, vec4 background) {
  tile = t;
  const std::size_t n = std::size_t(t.width()) * std::size_t(t.height());
  if (color.size() < n) {
    color.resize(n);
    normal.resize(n);
  }
  background_row.assign(std::size_t(t.height()), 0);
  const std::size_t w = std::size_t(t.width());
  if (background_color.size() < w || background_color[0] != background) {
    background_color.assign(std::max(w, background_color.size()), background);
    background_normal.assign(background_color.size(), vec3(0.0f));
  }
}

void store_tile(const FramebufferTile& t, const HitBuffer& hits, Framebuffer& fb) {
  const Tile& tile = t.tile;
  const std::size_t w = std::size_t(tile.width());
  const std::uint8_t* marked = t.background_row.data();
  store_rows(t.color.data(), w, tile, fb.color.data(), fb.width, marked, t.background_color.data());
  if (!fb.has_aovs()) return fence_streaming_stores();
  store_rows(t.normal.data(), w, tile, fb.normal.data(), fb.width, marked,
             t.background_normal.data());
  // Z, objectID and primID: the hits' depth, object and prim.
  const std::size_t first = hits.index(tile.x0, tile.y0), pitch = std::size_t(hits.width);
  store_rows(hits.depth.data() + first, pitch, tile, fb.z.data(), fb.width);
  store_rows(hits.object.data() + first, pitch, tile, fb.object_id.data(), fb.width);
  store_rows(hits.prim.data() + first, pitch, tile, fb.prim_id.data(), fb.width);
  fence_streaming_stores();
}

void store_hits(const HitBuffer& from, HitBuffer& to) {
  const Tile t{from.x0, from.y0, from.x0 + from.width, from.y0 + from.height};
  const std::size_t pitch = std::size_t(from.width);
  store_rows(from.depth.data(), pitch, t, to.depth.data(), to.width);
  store_rows(from.object.data(), pitch, t, to.object.data(), to.width);
  store_rows(from.prim.data(), pitch, t, to.prim.data(), to.width);
  store_rows(from.b1.data(), pitch, t, to.b1.data(), to.width);
  store_rows(from.b2.data(), pitch, t, to.b2.data(), to.width);
  fence_streaming_stores();
}

}  // namespace rayster
