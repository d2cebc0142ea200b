#include "common/framebuffer.h"

#include <limits>

#include "common/hit.h"

namespace rayster {

Framebuffer::Framebuffer(int w, int h, vec3 background, bool aovs)
    : width(w), height(h), color(pixel_count(), vec4(background, 0.0f)) {
  if (!aovs) return;
  z.assign(pixel_count(), std::numeric_limits<float>::infinity());
  object_id.assign(pixel_count(), kBackground);
  prim_id.assign(pixel_count(), kBackground);
  normal.assign(pixel_count(), vec3(0.0f));
}

}  // namespace rayster
