#include "compare/color_stats.h"

#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "common/tiles.h"

namespace rayster::compare {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::ImageBuf color_view(const Framebuffer& fb) {
  const OIIO::ImageSpec spec(fb.width, fb.height, 4, OIIO::TypeDesc::FLOAT);
  // ImageBuf wraps caller memory through a non-const pointer; nothing here writes to it.
  return OIIO::ImageBuf(spec, const_cast<vec4*>(fb.color.data()));
}

namespace {

bool finite(vec4 c) {
  return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

}  // namespace

ColorDifference color_difference(const Framebuffer& a, const Framebuffer& b,
                                 const Classification& classes, const Tolerances& tol, int threads,
                                 Detail compared) {
  const int w = a.width, h = a.height;
  ColorDifference out;
  ColorStats& s = out.stats;
  out.b_on_agree.reset(OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::FLOAT));
  auto* px = static_cast<vec4*>(out.b_on_agree.localpixels());

  // b's colour on the agreeing pixels, a's elsewhere; and the bounding box of the agreeing
  // pixels: outside it both images are a's, so ImageBufAlgo::compare need not visit it.
  int x0 = w, x1 = 0, y0 = h, y1 = 0;
  std::mutex merge;
  parallel_for_index(std::size_t(h), threads, [&](std::size_t row) {
    std::size_t pixels = 0, nonfinite = 0;
    int lo = w, hi = -1;
    const std::size_t begin = row * std::size_t(w);
    for (int x = 0; x < w; ++x) {
      const std::size_t i = begin + std::size_t(x);
      const bool agree = classes.detail[i] == compared;
      px[i] = agree ? b.color[i] : a.color[i];
      if (!agree) continue;
      ++pixels;
      nonfinite += finite(a.color[i]) && finite(b.color[i]) ? 0 : 1;
      lo = std::min(lo, x);
      hi = x;
    }
    std::lock_guard lock(merge);
    s.pixels += pixels;
    s.nonfinite += nonfinite;
    if (pixels) {
      x0 = std::min(x0, lo);
      x1 = std::max(x1, hi + 1);
      y0 = std::min(y0, int(row));
      y1 = std::max(y1, int(row) + 1);
    }
  });
  if (s.pixels == 0) {
    s.psnr_db = std::numeric_limits<double>::infinity();  // nothing differs
    return out;
  }

  // R, G, B only: alpha is d_m's alpha on a surface, not a colour. ImageBufAlgo::compare
  // runs on one thread, so the box is cut into bands of rows compared in parallel and the
  // bands' results merged: the largest error (and where), the failures, the sums of squares.
  const OIIO::ImageBuf ia = color_view(a);
  const int rows = y1 - y0;
  const int bands = std::max(1, std::min(rows / 16, 64));
  auto band_begin = [&](int k) { return y0 + int((long long)k * rows / bands); };
  std::vector<IBA::CompareResults> band{std::size_t(bands)};
  parallel_for_index(std::size_t(bands), threads, [&](std::size_t k) {
    const OIIO::ROI roi(x0, x1, band_begin(int(k)), band_begin(int(k) + 1), 0, 1, 0, 3);
    // (.error only says that some pixel exceeded the threshold: nfail > 0.)
    band[k] = IBA::compare(ia, out.b_on_agree, tol.max_color_diff, tol.max_color_diff, roi, 1);
  });
  double sum2 = 0.0;
  for (int k = 0; k < bands; ++k) {
    const IBA::CompareResults& r = band[std::size_t(k)];
    const double values = double(x1 - x0) * double(band_begin(k + 1) - band_begin(k)) * 3.0;
    sum2 += r.rms_error * r.rms_error * values;
    s.over_bound += std::size_t(r.nfail);
    if (r.maxerror > s.max) {
      s.max = r.maxerror;
      s.max_at = ivec2(r.maxx, r.maxy);
    }
  }
  // Only the agreeing pixels can differ: the mean is over them.
  s.rms = std::sqrt(sum2 / (3.0 * double(s.pixels)));
  s.psnr_db =
      s.rms > 0.0 ? 20.0 * std::log10(1.0 / s.rms) : std::numeric_limits<double>::infinity();
  return out;
}

void add_per_pixel(ColorDifference& diff, const Framebuffer& a, int threads) {
  const int w = a.width, h = a.height;
  OIIO::ImageBuf d(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT));
  IBA::absdiff(d, color_view(a), diff.b_on_agree, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3), threads);
  diff.per_pixel.clear();
  if (!IBA::maxchan(diff.per_pixel, d, {}, threads) || diff.per_pixel.has_error())
    throw std::runtime_error("colour difference: maxchan failed: " + diff.per_pixel.geterror());
}

}  // namespace rayster::compare
