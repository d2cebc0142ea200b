#include "compare/maps.h"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/image_io.h"

namespace rayster::compare {

namespace IBA = OIIO::ImageBufAlgo;
using OIIO::ImageBuf;
using OIIO::ROI;

namespace {

// Labels in DejaVu Sans (Debian's fonts-dejavu-core); OpenImageIO finds it by name otherwise.
const std::string& font() {
  static const std::string f = [] {
    const char* path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    std::error_code ec;
    return std::filesystem::exists(path, ec) ? std::string(path) : std::string("DejaVuSans");
  }();
  return f;
}

constexpr vec3 kPanel{0.08f, 0.08f, 0.09f};  // background of bands and canvases
constexpr vec3 kText{0.92f, 0.92f, 0.92f};
constexpr vec3 kBackgroundGrey{0.13f, 0.13f, 0.15f};   // not compared: background in both
constexpr vec3 kNotComparedGrey{0.55f, 0.55f, 0.55f};  // not compared: a tie or a mismatch
constexpr float kDim = 0.3f;                           // the render under the classes

// Every map is built in its final form, 8-bit RGB: nothing is converted when it is written,
// and a paste of a float image (a colour bar's ramp) converts once, as it lands.
ImageBuf rgb8(int w, int h) {
  return ImageBuf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8), OIIO::InitializePixels::No);
}

ImageBuf canvas(int w, int h, vec3 c) {
  ImageBuf out = rgb8(w, h);
  IBA::fill(out, {c.x, c.y, c.z});
  return out;
}

using Rgb8 = std::array<std::uint8_t, 3>;

Rgb8 rgb8_of(vec3 c) {
  return {to_8bit(c.x), to_8bit(c.y), to_8bit(c.z)};
}

// A colour map sampled once (ImageBufAlgo::color_map over a ramp of kLutSize values) and
// looked up per pixel: one pass from value to 8-bit colour.
constexpr int kLutSize = 1024;
struct ColorLut {
  std::vector<Rgb8> rgb;
  explicit ColorLut(std::string_view map) : rgb(kLutSize) {
    ImageBuf ramp(OIIO::ImageSpec(kLutSize, 1, 1, OIIO::TypeDesc::FLOAT));
    auto* v = static_cast<float*>(ramp.localpixels());
    for (int i = 0; i < kLutSize; ++i) v[i] = float(i) / float(kLutSize - 1);
    const ImageBuf colors = IBA::color_map(ramp, 0, map);
    for (int i = 0; i < kLutSize; ++i) {
      float c[3];
      colors.getpixel(i, 0, c, 3);
      rgb[std::size_t(i)] = rgb8_of(vec3(c[0], c[1], c[2]));
    }
  }
  // pos in [0, 1]
  const Rgb8& operator()(float pos) const {
    const int i = int(std::lround(std::clamp(pos, 0.0f, 1.0f) * float(kLutSize - 1)));
    return rgb[std::size_t(i)];
  }
};

const ColorLut& lut(std::string_view map) {
  static std::mutex guard;
  static std::vector<std::pair<std::string, std::unique_ptr<ColorLut>>> luts;
  std::lock_guard lock(guard);
  for (const auto& [name, l] : luts)
    if (name == map) return *l;
  luts.emplace_back(std::string(map), std::make_unique<ColorLut>(map));
  return *luts.back().second;
}

std::uint8_t* rgb8_pixels(ImageBuf& image) {
  return static_cast<std::uint8_t*>(image.localpixels());
}

void put(std::uint8_t* px, std::size_t i, const Rgb8& c) {
  px[3 * i] = c[0];
  px[3 * i + 1] = c[1];
  px[3 * i + 2] = c[2];
}

void text(ImageBuf& dst, int x, int y, std::string_view s, int size, vec3 c = kText,
          IBA::TextAlignX ax = IBA::TextAlignX::Left) {
  IBA::render_text(dst, x, y, s, size, font(), {c.x, c.y, c.z}, ax, IBA::TextAlignY::Top);
}

int text_width(std::string_view s, int size) {
  const ROI r = IBA::text_size(s, size, font());
  return r.defined() ? r.width() : int(s.size()) * size * 3 / 5;
}

void paste(ImageBuf& dst, int x, int y, const ImageBuf& src) {
  IBA::paste(dst, x, y, 0, 0, src);
}

// Rows stacked top to bottom, each centred, on the panel colour.
ImageBuf stack(const std::vector<const ImageBuf*>& rows) {
  int w = 0, h = 0;
  for (const ImageBuf* r : rows) {
    w = std::max(w, r->spec().width);
    h += r->spec().height;
  }
  ImageBuf out = canvas(w, h, kPanel);
  int y = 0;
  for (const ImageBuf* r : rows) {
    paste(out, (w - r->spec().width) / 2, y, *r);
    y += r->spec().height;
  }
  return out;
}

int lines_width(const std::vector<std::string>& lines, int f) {
  int w = 0;
  for (const std::string& l : lines) w = std::max(w, text_width(l, f));
  return w + f;  // margins
}

// Lines of text as a band `width` wide (wider if a line needs it).
ImageBuf text_band(const std::vector<std::string>& lines, int width, int f) {
  const int line = f + f / 3, m = f / 2;
  ImageBuf band = canvas(std::max(width, lines_width(lines, f)),
                         2 * m + line * int(lines.size()) - f / 3, kPanel);
  for (std::size_t i = 0; i < lines.size(); ++i) text(band, m, m + line * int(i), lines[i], f);
  return band;
}

struct Tick {
  float at;  // 0 .. 1 along the bar
  std::string label;
};

// A colour bar: the map's gradient left (0) to right (1), ticks and their labels below,
// markers (e.g. a tolerance) as white lines across it with labels above the bar.
ImageBuf color_bar(int width, std::string_view map, const std::vector<Tick>& ticks,
                   const std::vector<Tick>& markers, int f, bool reversed = false) {
  const int m = f / 2, bar_h = f, tick_h = f / 3;
  const int marker_h = markers.empty() ? 0 : f + f / 4;
  const int bw = std::max(16, width - 2 * m);
  ImageBuf band = canvas(width, m + marker_h + bar_h + tick_h + f + m, kPanel);
  const int y_bar = m + marker_h;
  // Reversed: the map's top (1) on the left; the ticks are positions along the bar either way.
  const float left = reversed ? 1.0f : 0.0f, right = 1.0f - left;
  const ImageBuf ramp =
      IBA::fill({left}, {right}, {left}, {right}, ROI(0, bw, 0, bar_h, 0, 1, 0, 1));
  paste(band, m, y_bar, IBA::color_map(ramp, 0, map));
  for (const Tick& t : ticks) {
    const int x = m + int(std::lround(t.at * float(bw - 1)));
    IBA::render_line(band, x, y_bar + bar_h, x, y_bar + bar_h + tick_h,
                     {kText.x, kText.y, kText.z});
    const auto align = t.at <= 0.0f   ? IBA::TextAlignX::Left
                       : t.at >= 1.0f ? IBA::TextAlignX::Right
                                      : IBA::TextAlignX::Center;
    text(band, x, y_bar + bar_h + tick_h + 1, t.label, f, kText, align);
  }
  for (const Tick& t : markers) {
    const int x = m + int(std::lround(std::clamp(t.at, 0.0f, 1.0f) * float(bw - 1)));
    IBA::render_line(band, x, y_bar - f / 4, x, y_bar + bar_h - 1, {1.0f, 1.0f, 1.0f});
    IBA::render_line(band, x + 1, y_bar, x + 1, y_bar + bar_h - 1, {0.0f, 0.0f, 0.0f});
    const int half = text_width(t.label, f) / 2;
    text(band, std::clamp(x, m + half, width - m - half), m, t.label, f, vec3(1.0f),
         IBA::TextAlignX::Center);
  }
  return band;
}

// "1.2e-06 (0.0003/255)"
std::string with_levels(double v) {
  return fmt::format("{:.3g} ({:.3g}/255)", v, v * 255.0);
}

int band_width(int image_width, int f) {
  return std::max(image_width, 36 * f);
}

}  // namespace

vec3 detail_color(Detail d) {
  switch (d) {
    case Detail::BothBackground:
    case Detail::SameTriangle:
      return vec3(kDim);
    case Detail::SharedEdge:
      return {1.0f, 0.85f, 0.0f};  // yellow
    case Detail::SharedVertex:
      return {0.75f, 0.9f, 0.1f};  // yellow-green
    case Detail::NearbyTriangle:
      return {1.0f, 0.7f, 0.3f};  // light orange
    case Detail::Crossing:
      return {1.0f, 0.55f, 0.85f};  // pink
    case Detail::Coplanar:
      return {0.0f, 0.6f, 0.55f};  // teal
    case Detail::SilhouetteA:
      return {0.0f, 0.85f, 1.0f};  // cyan
    case Detail::SilhouetteB:
      return {0.3f, 0.55f, 1.0f};  // blue
    case Detail::SilhouetteOverA:
      return {0.45f, 1.0f, 0.85f};  // aquamarine
    case Detail::SilhouetteOverB:
      return {0.6f, 0.6f, 1.0f};  // lavender
    case Detail::ShadingTie:
      return {0.85f, 0.7f, 0.45f};  // tan
    case Detail::OtherObject:
      return {1.0f, 0.1f, 0.1f};  // red
    case Detail::OtherTriangle:
      return {0.85f, 0.2f, 1.0f};  // magenta
    case Detail::Depth:
      return {1.0f, 0.5f, 0.0f};  // orange
    case Detail::CoverageA:
      return {1.0f, 1.0f, 1.0f};  // white
    case Detail::CoverageB:
      return {0.2f, 1.0f, 0.3f};  // green
    case Detail::CrackInA:
      return {0.55f, 0.0f, 0.0f};  // dark red
    case Detail::CrackInB:
      return {0.0f, 0.45f, 0.1f};  // dark green
  }
  return vec3(1.0f);
}

int font_size_for(int image_height) {
  return std::clamp(image_height / 22, 12, 20);
}

ImageBuf render_image(const Framebuffer& fb) {
  // As the renderers write their PNGs (common/image_io.h, to_8bit: clamped, rounded).
  ImageBuf rgb = rgb8(fb.width, fb.height);
  std::uint8_t* px = rgb8_pixels(rgb);
  for (std::size_t i = 0; i < fb.pixel_count(); ++i)
    put(px, i, {to_8bit(fb.color[i].x), to_8bit(fb.color[i].y), to_8bit(fb.color[i].z)});
  return rgb;
}

ImageBuf side_by_side(const std::vector<ImageBuf>& images, const std::vector<std::string>& labels,
                      int f) {
  const int gap = f, label_h = f + f / 2;
  int w = gap, h = 0;
  for (const ImageBuf& im : images) {
    w += im.spec().width + gap;
    h = std::max(h, im.spec().height);
  }
  ImageBuf out = canvas(w, label_h + h + gap, kPanel);
  int x = gap;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (i < labels.size()) text(out, x, f / 4, labels[i], f);
    paste(out, x, label_h, images[i]);
    x += images[i].spec().width + gap;
  }
  return out;
}

ImageBuf class_layer(const Framebuffer& base, const Classification& classes) {
  return class_layer(render_image(base), classes);
}

ImageBuf class_layer(const ImageBuf& render, const Classification& classes) {
  // The dimmed render where the pixel agrees, the kind's colour elsewhere, in one pass.
  ImageBuf out = rgb8(classes.width, classes.height);
  std::uint8_t* px = rgb8_pixels(out);
  const ImageBuf base =
      render.spec().format == OIIO::TypeDesc::UINT8 ? render : render.copy(OIIO::TypeDesc::UINT8);
  const auto* in = static_cast<const std::uint8_t*>(base.localpixels());
  std::array<Rgb8, kDetailCount> colors{};
  for (int k = 0; k < kDetailCount; ++k) colors[std::size_t(k)] = rgb8_of(detail_color(Detail(k)));
  for (std::size_t i = 0; i < classes.pixel_count(); ++i) {
    const Detail d = classes.detail[i];
    if (class_of(d) != PixelClass::Agree) {
      put(px, i, colors[std::size_t(d)]);
    } else {
      for (int c = 0; c < 3; ++c)
        px[3 * i + std::size_t(c)] =
            std::uint8_t(std::lround(float(in[3 * i + std::size_t(c)]) * kDim));
    }
  }
  return out;
}

ImageBuf with_class_legend(const ImageBuf& layer, const Classification& classes, int f) {
  struct Entry {
    vec3 color;
    std::string label;
  };
  std::vector<Entry> entries;
  entries.push_back({vec3(kDim), fmt::format("agree: {}", classes.count(PixelClass::Agree))});
  for (int k = 0; k < kDetailCount; ++k) {
    const Detail d = Detail(k);
    const PixelClass c = class_of(d);
    if (c == PixelClass::Agree) continue;
    if (classes.count(d) == 0) continue;  // only what is in the image; report.html lists all
    entries.push_back(
        {detail_color(d), fmt::format("{}: {}: {}", name(c), name(d), classes.count(d))});
  }
  if (entries.size() == 1) entries.push_back({vec3(kDim), "nothing else: every pixel agrees"});
  const int width = band_width(layer.spec().width, f);
  const int m = f / 2, row = f + f / 2;
  int col_w = 0;
  for (const Entry& e : entries) col_w = std::max(col_w, f + m + text_width(e.label, f) + 2 * m);
  const int columns = std::max(1, (width - m) / std::max(1, col_w));
  const int rows = (int(entries.size()) + columns - 1) / columns;
  const std::string header = classes.geometry_checked
                                 ? "classes (a vs b); ties checked against the scene's triangles"
                                 : "classes (a vs b); no scene: ties by the image-based rules";
  ImageBuf band = canvas(width, m + row + rows * row + m, kPanel);
  text(band, m, m, header, f);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int cx = m + int(i) % columns * col_w, cy = m + row + int(i) / columns * row;
    const vec3 c = entries[i].color;
    IBA::render_box(band, cx, cy, cx + f - 1, cy + f - 1, {c.x, c.y, c.z}, true);
    text(band, cx + f + m, cy, entries[i].label, f);
  }
  return stack({&layer, &band});
}

float HeatScale::position(double v) const {
  if (!(v > 0.0)) return 0.0f;
  if (linear()) return float(std::clamp(v / linear_full, 0.0, 1.0));
  const double lo = std::log10(log_low), hi = std::log10(log_high);
  return float(std::clamp((std::log10(v) - lo) / (hi - lo), 0.0, 1.0));
}

std::string HeatScale::describe() const {
  return linear() ? fmt::format("linear scale, 0 .. {}", with_levels(linear_full))
                  : fmt::format("log scale, {:.0e} .. {:g}", log_low, log_high);
}

namespace {

std::vector<Tick> heat_ticks(const HeatScale& s) {
  if (s.linear())
    return {{0.0f, "0"},
            {0.5f, fmt::format("{:.3g}", s.linear_full / 2)},
            {1.0f, with_levels(s.linear_full)}};
  std::vector<Tick> ticks;
  const int lo = int(std::lround(std::log10(s.log_low))),
            hi = int(std::lround(std::log10(s.log_high)));
  for (int e = lo; e <= hi; e += 2)
    ticks.push_back({s.position(std::pow(10.0, e)), e == 0 ? "1" : fmt::format("1e{}", e)});
  ticks.front().label = fmt::format("<= 1e{}", lo);
  return ticks;
}

}  // namespace

ImageBuf heat_layer(const ImageBuf& values, int channel, const HeatScale& scale,
                    const Classification& classes, std::string_view color_map) {
  const int nc = values.nchannels();
  const auto* v = static_cast<const float*>(values.localpixels());
  const ColorLut& map = lut(color_map);
  const Rgb8 background = rgb8_of(kBackgroundGrey), not_compared = rgb8_of(kNotComparedGrey);
  ImageBuf rgb = rgb8(classes.width, classes.height);
  std::uint8_t* px = rgb8_pixels(rgb);
  // Pixels that were not compared (not SameTriangle) grey.
  for (std::size_t i = 0; i < classes.pixel_count(); ++i) {
    const Detail d = classes.detail[i];
    put(px, i,
        d == Detail::SameTriangle
            ? map(scale.position(v[i * std::size_t(nc) + std::size_t(channel)]))
        : d == Detail::BothBackground ? background
                                      : not_compared);
  }
  return rgb;
}

ImageBuf color_difference_map(const ColorDifference& diff, const Classification& classes,
                              const HeatScale& scale, const Tolerances& tol, int f) {
  const ColorStats& s = diff.stats;
  const ImageBuf layer = heat_layer(diff.per_pixel, 0, scale, classes, "inferno");
  const std::vector<std::string> lines{
      "colour difference: max over R, G, B of |a - b| on agreeing pixels (colours in [0, 1])",
      fmt::format(
          "max {} at ({}, {});  RMS {:.3g};  PSNR {}", with_levels(s.max), s.max_at.x, s.max_at.y,
          s.rms,
          std::isfinite(s.psnr_db) ? fmt::format("{:.1f} dB", s.psnr_db) : "inf (identical)"),
      fmt::format("{}; gate: max <= {}, RMS <= {:.3g}", scale.describe(),
                  with_levels(tol.max_color_diff), tol.max_color_rms),
      "grey: not compared (tie or mismatch, see classes.png); dark: background in both"};
  const int width = std::max(layer.spec().width, lines_width(lines, f));
  const ImageBuf title = text_band(lines, width, f);
  std::vector<Tick> markers;
  if (!scale.linear() || tol.max_color_diff <= scale.linear_full)
    markers.push_back({scale.position(tol.max_color_diff), "gate bound"});
  const ImageBuf bar = color_bar(width, "inferno", heat_ticks(scale), markers, f);
  return stack({&layer, &title, &bar});
}

namespace {
constexpr float kLogLow = -9.0f;  // depth map: 1e-9 (and 0) at the bottom, 1 at the top
float depth_position(double rel) {
  if (rel <= 0.0) return 0.0f;
  return std::clamp((float(std::log10(rel)) - kLogLow) / -kLogLow, 0.0f, 1.0f);
}
}  // namespace

ImageBuf depth_layer(const Classification& classes) {
  const ColorLut& map = lut("turbo");
  const Rgb8 background = rgb8_of(kBackgroundGrey), not_compared = rgb8_of(kNotComparedGrey);
  ImageBuf rgb = rgb8(classes.width, classes.height);
  std::uint8_t* px = rgb8_pixels(rgb);
  // Only pixels with a surface in both images have a depth difference.
  for (std::size_t i = 0; i < classes.pixel_count(); ++i) {
    const float rel = classes.depth_rel[i];
    put(px, i,
        rel >= 0.0f                                   ? map(depth_position(rel))
        : classes.detail[i] == Detail::BothBackground ? background
                                                      : not_compared);
  }
  return rgb;
}

ImageBuf depth_difference_map(const Classification& classes, const Tolerances& tol, int f) {
  const ImageBuf layer = depth_layer(classes);
  const std::vector<std::string> lines{
      "eye-depth difference |d_a - d_b| / max(d_a, d_b), log scale",
      fmt::format("same triangle: largest {:.3g}; tolerance {:.3g} relative + {:.3g}",
                  classes.max_depth_rel_agree, tol.depth_rel, tol.depth_abs),
      "light grey: a surface in one image only; dark: background in both"};
  const int width = std::max(layer.spec().width, lines_width(lines, f));
  const ImageBuf title = text_band(lines, width, f);
  std::vector<Tick> ticks;
  for (int e = int(kLogLow); e <= 0; e += 3)
    ticks.push_back({depth_position(std::pow(10.0, e)), e == 0 ? "1" : fmt::format("1e{}", e)});
  ticks.front().label = "<= 1e-9";
  const ImageBuf bar = color_bar(
      width, "turbo", ticks,
      {{depth_position(tol.depth_rel), fmt::format("tolerance {:.0e}", tol.depth_rel)}}, f);
  return stack({&layer, &title, &bar});
}

namespace {

// The eye-depth map's colours: bright (the map's top) near, dark far, so that the nearest
// surface stands out, as in the rasterizer's --steps depth frames.
constexpr std::string_view kDepthMap = "viridis";

}  // namespace

DepthRange visible_depths(const std::vector<const Framebuffer*>& images) {
  DepthRange r;
  bool any = false;
  for (const Framebuffer* fb : images) {
    for (std::size_t i = 0; i < fb->pixel_count(); ++i) {
      const float z = fb->z[i];
      if (fb->object_id[i] < 0 || !std::isfinite(z)) continue;
      r.lo = any ? std::min(r.lo, double(z)) : double(z);
      r.hi = any ? std::max(r.hi, double(z)) : double(z);
      any = true;
    }
  }
  r.empty = !any;
  return r;
}

ImageBuf eye_depth_layer(const Framebuffer& fb, const DepthRange& range) {
  // Positions 1 (near, bright) .. 0 (far) over the visible range; a range of one depth
  // (a plane facing the eye) is drawn bright.
  const double span = range.hi - range.lo;
  const ColorLut& map = lut(kDepthMap);
  const Rgb8 background = rgb8_of(kBackgroundGrey);
  ImageBuf rgb = rgb8(fb.width, fb.height);
  std::uint8_t* px = rgb8_pixels(rgb);
  for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
    const bool surface = fb.object_id[i] >= 0 && std::isfinite(fb.z[i]);
    put(px, i,
        !surface     ? background
        : span > 0.0 ? map(float((range.hi - double(fb.z[i])) / span))
                     : map(1.0f));
  }
  return rgb;
}

ImageBuf eye_depth_map(const std::vector<const Framebuffer*>& images,
                       const std::vector<std::string>& labels, int f) {
  const DepthRange range = visible_depths(images);
  std::vector<ImageBuf> layers;
  for (const Framebuffer* fb : images) layers.push_back(eye_depth_layer(*fb, range));
  const ImageBuf row = side_by_side(layers, labels, f);
  const std::vector<std::string> lines{
      range.empty ? std::string("eye depth: no surface in either image")
                  : fmt::format("eye depth (scene units), on one scale over the depths visible: "
                                "{:.6g} .. {:.6g}",
                                range.lo, range.hi),
      "bright: near, dark: far; grey: background (nothing drawn)"};
  const int width = std::max(row.spec().width, lines_width(lines, f));
  const ImageBuf title = text_band(lines, width, f);
  // Near on the left, as the bright end of the map.
  std::vector<Tick> ticks;
  const int n = range.empty || range.hi <= range.lo ? 1 : 5;
  for (int k = 0; k < n; ++k) {
    const float at = n == 1 ? 0.0f : float(k) / float(n - 1);
    const double d = range.lo + double(at) * (range.hi - range.lo);
    ticks.push_back({at, range.empty ? std::string("-") : fmt::format("{:.4g}", d)});
  }
  ticks.front().label += " (near)";
  if (n > 1) ticks.back().label += " (far)";
  const ImageBuf bar = color_bar(width, kDepthMap, ticks, {}, f, true);
  return stack({&row, &title, &bar});
}

ImageBuf terms_grid(const TermDifference& terms, const Classification& classes,
                    const HeatScale& scale, const Tolerances& tol, int f) {
  // Tiles at most 400 pixels wide: the grid has a dozen of them.
  const int w = classes.width, h = classes.height;
  const float shrink = std::min(1.0f, 400.0f / float(w));
  const int tw = std::max(1, int(std::lround(float(w) * shrink)));
  const int th = std::max(1, int(std::lround(float(h) * shrink)));
  const int gap = f / 2, label_h = f + f / 2;
  std::vector<ImageBuf> tiles;
  for (std::size_t c = 0; c < terms.names.size(); ++c) {
    ImageBuf tile = heat_layer(terms.per_pixel, int(c), scale, classes, "inferno");
    if (shrink < 1.0f) tile = IBA::resample(tile, true, ROI(0, tw, 0, th, 0, 1, 0, 3));
    const std::string label = fmt::format("{}: max {:.3g}", terms.names[c], terms.max[c]);
    ImageBuf labelled = canvas(std::max(tw, text_width(label, f) + gap), label_h + th, kPanel);
    text(labelled, 0, f / 4, label, f);
    paste(labelled, 0, label_h, tile);
    tiles.push_back(std::move(labelled));
  }
  int cell_w = tw;
  for (const ImageBuf& t : tiles) cell_w = std::max(cell_w, t.spec().width);
  // Row 0: emission, global ambient (and texture); then one row per light.
  std::vector<std::vector<std::size_t>> rows{{0, 1}};
  for (std::size_t c = 2; c < terms.names.size(); ++c) {
    if (terms.light[c] < 0) {
      rows[0].push_back(c);
    } else {
      if (rows.size() < std::size_t(terms.light[c]) + 2) rows.emplace_back();
      rows.back().push_back(c);
    }
  }
  const int cols = 3;
  const int grid_w = gap + cols * (cell_w + gap),
            grid_h = gap + int(rows.size()) * (label_h + th + gap);
  ImageBuf grid = canvas(grid_w, grid_h, kPanel);
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < rows[r].size(); ++k)
      paste(grid, gap + int(k) * (cell_w + gap), gap + int(r) * (label_h + th + gap),
            tiles[rows[r][k]]);
  const std::vector<std::string> lines{
      "colour difference per lighting term and light: max over R, G, B of |term_a - term_b|",
      "agreeing pixels; unclamped contributions, before the texture; texture: |texel_a - texel_b|",
      fmt::format("every tile on one {}", scale.describe())};
  const int width = std::max(grid_w, lines_width(lines, f));
  const ImageBuf title = text_band(lines, width, f);
  std::vector<Tick> markers;
  if (!scale.linear() || tol.max_color_diff <= scale.linear_full)
    markers.push_back({scale.position(tol.max_color_diff), "gate bound"});
  const ImageBuf bar = color_bar(width, "inferno", heat_ticks(scale), markers, f);
  return stack({&title, &grid, &bar});
}

ImageBuf crop_panels(const std::vector<ImageBuf>& panels, const std::vector<std::string>& labels,
                     ivec2 p, const std::string& title, int f) {
  const int w = panels.front().spec().width, h = panels.front().spec().height;
  const int size = 2 * kCropRadius + 1;
  const int cw = std::min(size, w), ch = std::min(size, h);
  const int x0 = std::clamp(p.x - kCropRadius, 0, w - cw),
            y0 = std::clamp(p.y - kCropRadius, 0, h - ch);
  const int zw = cw * kCropZoom, zh = ch * kCropZoom;
  std::vector<ImageBuf> zoomed;
  for (const ImageBuf& panel : panels) {
    const ImageBuf cut = IBA::cut(panel, ROI(x0, x0 + cw, y0, y0 + ch, 0, 1, 0, 3));
    ImageBuf z = IBA::resample(cut, false, ROI(0, zw, 0, zh, 0, 1, 0, 3));
    // The pixel itself, outlined white then black so it shows on any colour.
    const int bx = (p.x - x0) * kCropZoom, by = (p.y - y0) * kCropZoom;
    IBA::render_box(z, bx - 1, by - 1, bx + kCropZoom, by + kCropZoom, {1.0f, 1.0f, 1.0f});
    IBA::render_box(z, bx - 2, by - 2, bx + kCropZoom + 1, by + kCropZoom + 1, {0.0f, 0.0f, 0.0f});
    zoomed.push_back(std::move(z));
  }
  const ImageBuf row = side_by_side(zoomed, labels, f);
  const ImageBuf head = text_band({title, fmt::format("pixels {}..{} x {}..{}, each enlarged {}x",
                                                      x0, x0 + cw - 1, y0, y0 + ch - 1, kCropZoom)},
                                  row.spec().width, f);
  return stack({&head, &row});
}

void write_map(ImageBuf image, const std::string& path) {
  // Converted to 8 bits as the file is written, without an 8-bit copy in memory.
  image.set_write_format(OIIO::TypeDesc::UINT8);
  set_fast_png(image.specmod());
  write_image(image, path);
}

}  // namespace rayster::compare
