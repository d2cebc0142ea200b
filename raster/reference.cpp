// reference.cpp: the seed's Z-buffer algorithm, as the slide writes it:
//
//   for each pixel (i, j): Z-buffer[i, j] <- FAR; Framebuffer[i, j] <- <background color>
//   for each triangle A, for each pixel (i, j) in A:
//     compute depth z of A at (i, j); color <- shader(A, i, j)
//     if z > Z-buffer[i, j] then Z-buffer[i, j] <- z; Framebuffer[i, j] <- color
//
// with OpenGL's depth (smaller is nearer: raster/zbuffer.h), and "Framebuffer[i, j] <- color"
// kept as the pixel's Hit, shaded once afterwards (raster/pipeline.h says why). The stages it
// calls are the fast path's own (raster/pipeline.h numbers them).
#include "raster/reference.h"

#include <array>
#include <vector>

#include "common/fragment_stage.h"
#include "raster/assemble.h"
#include "raster/bin.h"
#include "raster/clip.h"
#include "raster/setup.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

// lecture 05: the three edge functions at the pixel centre, with the fill rule
// lecture 05: z computed from the plane (one pixel right adds dz/dx, one row down dz/dy)
PixelFragment fragment_at(const PixelPlanes& p, int x, int y) {
  PixelFragment f;
  f.covered = true;
  for (int k = 0; k < 3; ++k) {
    f.e[k] = plane_at_pixel(p.e[k], p.dedx[k], p.dedy[k], x, y);
    f.inside_edge[k] = f.e[k] > 0.0 || (f.e[k] == 0.0 && p.owns_ties[k]);
    f.covered = f.covered && f.inside_edge[k];
  }
  f.z = plane_at_pixel(p.z, p.dzdx, p.dzdy, x, y);
  f.depth = float(f.z);
  return f;
}

std::vector<TriangleRef> triangles_in_drawing_order(const Frame& frame, const Order& order) {
  std::vector<TriangleRef> submitted;  // object by object, primID by primID
  for (std::size_t object = 0; object < frame.objects.size(); ++object)
    for (std::size_t prim = 0; prim < frame.objects[object].triangle_count(); ++prim)
      submitted.push_back({std::int32_t(object), std::int32_t(prim)});
  std::vector<TriangleRef> drawn;
  for (const std::uint32_t i : drawing_order(submitted.size(), order))
    drawn.push_back(submitted[i]);
  return drawn;
}

HitBuffer rasterize_reference(const Frame& frame, const RasterOptions& options,
                              RenderCounters* counters) {
  const int width = frame.width(), height = frame.height();
  const GuardBand band = guard_band(frame.camera);
  RenderCounters count;

  // lecture 04: Z-buffer[i, j] <- FAR
  std::vector<float> zbuffer(std::size_t(width) * std::size_t(height), kDepthClear);
  HitBuffer hits(width, height);  // every pixel the background

  // lecture 04: for each triangle A (in submission order unless --order says otherwise)
  for (const TriangleRef ref : triangles_in_drawing_order(frame, options.order)) {
    ++count.triangles_in;
    if (is_culled(frame, ref)) {  // stage 2: --cull back
      ++count.triangles_culled;
      continue;
    }
    // Stages 2-5: assemble, clip, divide, viewport; a clipped triangle is a fan of pieces.
    std::array<WindowTriangle, kMaxPolygonVertices - 2> pieces;
    const ClippedPolygon polygon = clip_to_window(frame, band, ref, pieces);
    if (polygon.count == 0 || polygon.clipped) ++count.triangles_clipped;
    for (int piece = 0; piece < polygon.triangle_count(); ++piece) {
      const TriangleSetup s = setup_triangle(pieces[std::size_t(piece)], options.fill_rule,
                                             frame.options.interp, width, height);  // stage 6
      if (s.degenerate) continue;
      ++count.triangles_setup;
      const PixelPlanes p = pixel_planes(s);
      const ResolveSetup winner = resolve_setup(s);

      // lecture 04: for every pixel in A (the pixels of its bounding box)
      for (int y = s.bounds.y0; y <= s.bounds.y1; ++y) {
        for (int x = s.bounds.x0; x <= s.bounds.x1; ++x) {
          // lecture 04: compute depth z of A at (i, j) (if the pixel centre is inside A)
          const PixelFragment f = fragment_at(p, x, y);
          if (!f.covered) continue;
          const float z = f.depth;
          ++count.fragments_tested;
          // lecture 04: the z-buffer test (GL_LESS: "if z > Z-buffer[i, j]" with z flipped)
          float& stored = zbuffer[std::size_t(y) * std::size_t(width) + std::size_t(x)];
          if (options.depth_test && !depth_test_passes(z, stored)) {
            ++count.fragments_failed;
            continue;
          }
          // lecture 04: Z-buffer[i, j] <- z; Framebuffer[i, j] <- (this triangle's Hit)
          stored = z;
          hits.set(x, y, resolve_hit(winner, frame.options.interp, x, y));  // stage 10
          ++count.fragments_passed;
        }
      }
    }
  }
  if (counters) {
    for (std::size_t i = 0; i < hits.size(); ++i)
      if (hits.object[i] != kBackground) ++count.pixels_shaded;
    *counters = count;
  }
  return hits;
}

Framebuffer render_reference(const Frame& frame, const RasterOptions& options, HitBuffer* hits,
                             RenderCounters* counters) {
  const HitBuffer h = rasterize_reference(frame, options, counters);
  Framebuffer fb = shade_pixels(frame, h, options.aovs);  // stage 11, one pixel at a time
  if (hits) *hits = h;
  return fb;
}

}  // namespace rayster::raster
