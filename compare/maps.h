// maps.h: the images `rayster compare` writes, with OpenImageIO's ImageBufAlgo (color_map for
// the heat maps, sampled once into a table; render_text for every label and number; fill and
// paste for layout; resample for the enlarged crops and the term grid). Every image is built
// in its final form, 8-bit RGB, each pixel written once: no float intermediates to convert,
// composite or zero (docs/performance.md, "Compare"). docs/compare.md, "Reading the maps",
// says how to read each one.
//
//   renders.png     a | b side by side, labelled
//   classes.png     the classes colour-coded over a dimmed render of a, with a legend
//   depth.png       a's and b's eye depth on one scale over the visible depths, with a colour
//                   bar in eye depth
//   depth_diff.png  |d_a - d_b| / max(d_a, d_b), log scale, with a colour bar
//   color_diff.png  max over R, G, B of |a - b| on agreeing pixels, with a colour bar and scale
//   terms.png       the same, split per lighting term and per light (scene mode)
//   crops/*.png     a, b, classes and colour difference around one pixel, enlarged
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <string>
#include <string_view>
#include <vector>

#include "common/framebuffer.h"
#include "compare/classify.h"
#include "compare/compare.h"
#include "compare/terms.h"
#include "compare/tolerances.h"

namespace rayster::compare {

// The colour of each detail in classes.png (agreeing pixels: none, the dimmed render shows).
vec3 detail_color(Detail d);

// The label size for maps of an image this tall.
int font_size_for(int image_height);

// The render's colour as 8-bit RGB, exactly as the renderers write their PNGs.
OIIO::ImageBuf render_image(const Framebuffer& fb);
// Images of the same height side by side, each with its label above.
OIIO::ImageBuf side_by_side(const std::vector<OIIO::ImageBuf>& images,
                            const std::vector<std::string>& labels, int font_size);

// The classes over the render of `base`, dimmed (no legend).
OIIO::ImageBuf class_layer(const Framebuffer& base, const Classification& classes);
// ... over `render` (render_image of a), made once for several maps.
OIIO::ImageBuf class_layer(const OIIO::ImageBuf& render, const Classification& classes);
// ... with a legend: the colour and count of every kind present in the image.
OIIO::ImageBuf with_class_legend(const OIIO::ImageBuf& layer, const Classification& classes,
                                 int font_size);

// How a difference becomes a position on a colour map. By default a log scale from 1e-8
// (float noise on colours in [0, 1]) to 1, so that agreement, precision noise and a real
// difference all show, with the gate's bound marked; `--color-scale X` asks for a linear
// scale from 0 to X instead.
struct HeatScale {
  double linear_full = 0.0;  // > 0: linear, 0 .. linear_full; 0: logarithmic
  double log_low = 1e-8, log_high = 1.0;
  static HeatScale from_option(float color_scale) { return {double(color_scale)}; }
  bool linear() const { return linear_full > 0.0; }
  float position(double v) const;  // 0 .. 1
  std::string describe() const;    // "log scale, 1e-08 .. 1" / "linear scale, 0 .. 0.004"
};

// A one-channel map through a colour map ("inferno", "turbo"); pixels that were not compared
// (not SameTriangle) in grey: dark for background in both, light for ties and mismatches.
OIIO::ImageBuf heat_layer(const OIIO::ImageBuf& values, int channel, const HeatScale& scale,
                          const Classification& classes, std::string_view color_map = "inferno");
// The colour difference heat map with its colour bar (numbers in colour units and 8-bit
// levels, the gate's bound marked) and the statistics.
OIIO::ImageBuf color_difference_map(const ColorDifference& diff, const Classification& classes,
                                    const HeatScale& scale, const Tolerances& tol, int font_size);
// log10 of the relative eye-depth difference with its colour bar; the depth tolerance marked.
OIIO::ImageBuf depth_layer(const Classification& classes);
OIIO::ImageBuf depth_difference_map(const Classification& classes, const Tolerances& tol,
                                    int font_size);
// The eye depths visible in the images (covered pixels): the range the depth map spreads
// its colours over, so that what is seen is not crowded into one end of the scale.
struct DepthRange {
  double lo = 0.0, hi = 0.0;
  bool empty = true;
};
DepthRange visible_depths(const std::vector<const Framebuffer*>& images);
// One image's eye depth through the colour map over `range` (bright near, dark far), the
// background grey.
OIIO::ImageBuf eye_depth_layer(const Framebuffer& fb, const DepthRange& range);
// Each image's eye depth side by side on one scale, with a colour bar labelled in eye depth.
OIIO::ImageBuf eye_depth_map(const std::vector<const Framebuffer*>& images,
                             const std::vector<std::string>& labels, int font_size);
// Every term's map in a grid, on one scale, with one colour bar.
OIIO::ImageBuf terms_grid(const TermDifference& terms, const Classification& classes,
                          const HeatScale& scale, const Tolerances& tol, int font_size);

// Enlarged neighbourhoods of `p` in each panel (same size images), the pixel outlined.
inline constexpr int kCropRadius = 10;  // 21 x 21 pixels
inline constexpr int kCropZoom = 8;
OIIO::ImageBuf crop_panels(const std::vector<OIIO::ImageBuf>& panels,
                           const std::vector<std::string>& labels, ivec2 p,
                           const std::string& title, int font_size);

// As an 8-bit PNG, atomically, encoded for speed (common/image_io.h, set_fast_png).
void write_map(OIIO::ImageBuf image, const std::string& path);

}  // namespace rayster::compare
