#include "gl/readback.h"

#include <algorithm>
#include <cmath>

#include "common/hit.h"
#include "gl/gl_api.h"

namespace rayster::gl {

namespace {

GLint viewport_size(int which) {
  GLint v[4] = {};
  glGetIntegerv(GL_VIEWPORT, v);
  return v[which];
}

template <class T>
std::vector<T> read(GLenum format, int components) {
  const int w = viewport_size(2), h = viewport_size(3);
  std::vector<float> raw(std::size_t(w) * std::size_t(h) * std::size_t(components));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, GL_FLOAT, raw.data());
  std::vector<T> out(std::size_t(w) * std::size_t(h));
  for (int r = 0; r < h; ++r) {
    const float* src = raw.data() + std::size_t(r) * std::size_t(w) * std::size_t(components);
    T* dst = out.data() + std::size_t(h - 1 - r) * std::size_t(w);
    std::copy_n(reinterpret_cast<const T*>(src), w, dst);
  }
  return out;
}

}  // namespace

std::vector<vec4> read_color() {
  return read<vec4>(GL_RGBA, 4);
}
std::vector<float> read_depth() {
  return read<float>(GL_DEPTH_COMPONENT, 1);
}

std::size_t decode_ids(const std::vector<vec4>& colors, const std::vector<std::uint32_t>& first_ids,
                       std::uint32_t end_id, Framebuffer& fb) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < colors.size(); ++i) {
    std::uint32_t g = 0;
    for (int c = 0; c < 4; ++c) g |= std::uint32_t(std::lround(colors[i][c] * 255.0f)) << (8 * c);
    if (g == 0) continue;  // background (the clear colour)
    if (g >= end_id) {
      ++bad;
      continue;
    }
    // The object whose range [first_ids[o], first_ids[o + 1]) holds g.
    const auto it = std::upper_bound(first_ids.begin(), first_ids.end(), g);
    const std::size_t o = std::size_t(it - first_ids.begin()) - 1;
    fb.object_id[i] = std::int32_t(o);
    fb.prim_id[i] = std::int32_t(g - first_ids[o]);
  }
  return bad;
}

}  // namespace rayster::gl
