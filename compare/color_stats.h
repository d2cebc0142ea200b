// color_stats.h: how different the colours are where the renderers agree on visibility.
//
// Only the agreeing surface pixels (same triangle, same depth) are compared: there the two
// renderers ran the same fragment shader on the same triangle, and any difference comes from
// the barycentrics each found (or from a mutation such as affine interpolation). Ties and
// mismatches are counted by the classes instead.
//
// The statistics are OpenImageIO's: b's colours are taken on the agreeing pixels and a's
// elsewhere (so that only agreeing pixels can differ), and ImageBufAlgo::compare measures
// that against a, over the agreeing pixels' bounding box in bands of rows run in parallel:
// the largest difference and where it is, the pixels over the bound, the sum of squares
// (so the RMS over the agreeing pixels) and from it the PSNR. The per-pixel map the report
// draws is ImageBufAlgo::absdiff and maxchan of the same pair.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cstddef>

#include "common/framebuffer.h"
#include "common/math.h"
#include "compare/classify.h"
#include "compare/tolerances.h"

namespace rayster::compare {

struct ColorStats {
  std::size_t pixels = 0;      // agreeing surface pixels compared
  double max = 0.0;            // largest |a - b| of any channel (R, G, B; colours in [0, 1])
  double rms = 0.0;            // root mean square over those pixels and the three channels
  double psnr_db = 0.0;        // 20 log10(1 / rms); infinite for identical colours
  ivec2 max_at{-1, -1};        // where `max` is
  std::size_t over_bound = 0;  // pixels with a channel above Tolerances::max_color_diff
  std::size_t nonfinite = 0;   // agreeing pixels with a NaN or infinite colour (a failure)
};

// Wraps a framebuffer's colours (RGBA float, no copy) as an ImageBuf; read-only use.
OIIO::ImageBuf color_view(const Framebuffer& fb);

struct ColorDifference {
  OIIO::ImageBuf b_on_agree;  // RGBA: b's colour on agreeing surface pixels, a's elsewhere
  ColorStats stats;
  // 1 channel: max over R, G, B of |a - b| on agreeing pixels, 0 elsewhere. Only made by
  // add_per_pixel (for the maps and the worst pixels), not by color_difference.
  OIIO::ImageBuf per_pixel;
};

// The statistics (the gate's numbers). `compared`: the pixels measured, the agreeing ones
// (SameTriangle) by default; Detail::Coplanar for the coplanar ties' own colour check (there
// each renderer shaded its own one of two coincident triangles, so only the colours can say
// whether the choice mattered).
ColorDifference color_difference(const Framebuffer& a, const Framebuffer& b,
                                 const Classification& classes, const Tolerances& tol,
                                 int threads = 0, Detail compared = Detail::SameTriangle);
// Fills diff.per_pixel.
void add_per_pixel(ColorDifference& diff, const Framebuffer& a, int threads = 0);

}  // namespace rayster::compare
