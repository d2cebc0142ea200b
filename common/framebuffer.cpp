#include "common/framebuffer.h"

#include <sys/mman.h>

#include <cstdlib>
#include <limits>
#include <new>

#include "common/hit.h"

namespace rayster {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;  // 2 MB
constexpr std::size_t kCacheLine = 64;
}  // namespace

void* allocate_aov(std::size_t bytes) {
  const bool huge = bytes >= kHugePage;
  const std::size_t align = huge ? kHugePage : kCacheLine;
  const std::size_t size = (bytes + align - 1) / align * align;  // aligned_alloc wants a multiple
  void* p = std::aligned_alloc(align, size == 0 ? align : size);
  if (!p) throw std::bad_alloc();
  if (huge) ::madvise(p, size, MADV_HUGEPAGE);  // a hint: without it, 4 KB pages
  return p;
}

void free_aov(void* p) {
  std::free(p);
}

Framebuffer::Framebuffer(int w, int h, vec3 background, bool aovs)
    : width(w), height(h), color(pixel_count(), vec4(background, 0.0f)) {
  if (!aovs) return;
  z.assign(pixel_count(), std::numeric_limits<float>::infinity());
  object_id.assign(pixel_count(), kBackground);
  prim_id.assign(pixel_count(), kBackground);
  normal.assign(pixel_count(), vec3(0.0f));
}

}  // namespace rayster
