#include "raster/steps.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <set>
#include <utility>
#include <vector>

#include "common/error.h"
#include "common/fragment_stage.h"
#include "common/image_io.h"
#include "raster/bin.h"
#include "raster/raster.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

namespace fs = std::filesystem;
namespace IBA = OIIO::ImageBufAlgo;

void check_steps(const StepsOptions& o, std::size_t triangles) {
  check_steps_folder(o.dir, triangles, o.every, "triangles");
}

namespace {

constexpr int kBarHeight = 48;  // the scale bar under the depth image

struct DepthScale {
  double lo = 0.0, hi = 1.0;  // the eye depths mapped to bright (near) and dark (far)
};

// The colour map, sampled once: ImageBufAlgo::color_map over a ramp of kLutSize values.
constexpr int kLutSize = 1024;
std::vector<std::array<std::uint8_t, 3>> colormap_lut() {
  OIIO::ImageBuf ramp(OIIO::ImageSpec(kLutSize, 1, 1, OIIO::TypeDesc::FLOAT));
  auto* v = static_cast<float*>(ramp.localpixels());
  for (int i = 0; i < kLutSize; ++i) v[i] = float(i) / float(kLutSize - 1);
  const OIIO::ImageBuf rgb = IBA::color_map(ramp, 0, "viridis");
  std::vector<std::array<std::uint8_t, 3>> lut(kLutSize);
  for (int i = 0; i < kLutSize; ++i) {
    float c[3];
    rgb.getpixel(i, 0, c, 3);
    for (int k = 0; k < 3; ++k) lut[std::size_t(i)][std::size_t(k)] = to_8bit(c[k]);
  }
  return lut;
}

// The z-buffer through the colour map (bright = near), never-written pixels dark grey, and
// under it the scale bar: the colour map from near (left) to far (right).
OIIO::ImageBuf depth_rgb(const std::vector<float>& depth, int w, int h, const DepthScale& s,
                         const Camera& cam, const std::vector<std::array<std::uint8_t, 3>>& lut) {
  OIIO::ImageBuf image(OIIO::ImageSpec(w, h + kBarHeight, 3, OIIO::TypeDesc::UINT8));
  IBA::zero(image);
  auto* px = static_cast<std::uint8_t*>(image.localpixels());
  auto put = [&](std::size_t i, const std::array<std::uint8_t, 3>& c) {
    px[3 * i] = c[0];
    px[3 * i + 1] = c[1];
    px[3 * i + 2] = c[2];
  };
  auto lookup = [&](float t) {  // t in [0, 1]
    return lut[std::size_t(std::lround(std::clamp(t, 0.0f, 1.0f) * float(kLutSize - 1)))];
  };
  const double range = std::max(s.hi - s.lo, 1e-12);
  const std::array<std::uint8_t, 3> cleared{31, 31, 31};
  for (std::size_t i = 0; i < depth.size(); ++i)
    put(i, depth[i] >= kDepthClear
               ? cleared
               : lookup(float((s.hi - cam.eye_depth_from_window(depth[i])) / range)));
  const int bar_x0 = 4, bar_x1 = std::max(bar_x0 + 2, w - 4);
  for (int y = h + 4; y < h + 14; ++y)
    for (int x = bar_x0; x < bar_x1; ++x)
      put(std::size_t(y) * w + x, lookup(1.0f - float(x - bar_x0) / float(bar_x1 - bar_x0 - 1)));
  return image;
}

// The colour bar's labels in eye depth: five ticks from near (left) to far (right).
void label_scale(OIIO::ImageBuf& image, int w, int h, const DepthScale& s, Labeller& labels) {
  const int bar_x0 = 4, bar_x1 = std::max(bar_x0 + 2, w - 4);
  for (int k = 0; k <= 4; ++k) {
    const double d = s.lo + (s.hi - s.lo) * k / 4.0;
    const int x = bar_x0 + (bar_x1 - bar_x0 - 1) * k / 4;
    labels.draw(image, std::clamp(x - 10, 0, std::max(0, w - 36)), h + 27, fmt::format("{:.3g}", d),
                11);
  }
  labels.draw(image, 4, h + 42, "eye depth (bright: near); grey: FAR", 11);
}

}  // namespace

struct Stepper::State {
  const Frame& frame;
  RasterOptions options;
  RasterOptions draw_options;
  FrameGeometry g;
  tbb::task_arena arena;
  DepthScale scale{1e30, 0.0};
  std::vector<std::unique_ptr<TileState>> tiles;
  std::vector<std::size_t> cursor;
  HitBuffer hits;
  std::vector<float> depth;
  // Per pixel, the last step's fragments: 0 none, 1 one passed the depth test, 2 all failed.
  std::vector<std::uint8_t> step;
  std::size_t begin = 0, end = 0;  // the last step: drawing positions [begin, end)
  std::vector<std::array<std::uint8_t, 3>> lut = colormap_lut();

  State(const Frame& f, const RasterOptions& o)
      : frame(f),
        options(o),
        draw_options(o),
        arena(render_arena(f.options.threads)),
        hits(f.width(), f.height()),
        depth(std::size_t(f.width()) * f.height(), kDepthClear),
        step(std::size_t(f.width()) * f.height(), 0) {}
};

Stepper::Stepper(const Frame& frame, const RasterOptions& options)
    : s_(std::make_unique<State>(frame, options)) {
  State& s = *s_;
  s.arena.execute([&] {
    bin_frame(frame, s.g);  // stages 2-7, once
    order_bins(s.g, options.order);
  });
  // The depth scale: the eye depths visible in the final image (a render first), so that the
  // colours spread over what is seen; window depth would crowd it all towards 1.
  {
    Rasterizer full(options);
    const HitBuffer& final_hits = full.rasterize(frame);
    for (std::size_t i = 0; i < final_hits.size(); ++i)
      if (final_hits.object[i] >= 0) {
        s.scale.lo = std::min(s.scale.lo, double(final_hits.depth[i]));
        s.scale.hi = std::max(s.scale.hi, double(final_hits.depth[i]));
      }
  }
  if (s.scale.lo >= s.scale.hi) s.scale = {frame.camera.near(), frame.camera.far()};
  const std::size_t n = s.g.bins.tiles.size();
  s.tiles.resize(n);
  s.cursor.assign(n, 0);
  for (std::size_t t = 0; t < n; ++t) {
    s.tiles[t] = std::make_unique<TileState>();
    s.tiles[t]->clear(s.g.bins.tiles[t], true);  // Z-buffer <- FAR everywhere, no fragments yet
  }
  s.draw_options.count_coverage = true;  // fragments per pixel: which pixels a step covered
}

Stepper::~Stepper() = default;

std::size_t Stepper::triangle_count() const {
  return s_->g.triangle_count;
}
std::size_t Stepper::drawn() const {
  return s_->end;
}
const HitBuffer& Stepper::hits() const {
  return s_->hits;
}
std::pair<double, double> Stepper::depth_range() const {
  return {s_->scale.lo, s_->scale.hi};
}

// lecture 05: the z-buffer, triangle by triangle
void Stepper::draw_until(std::size_t end) {
  State& s = *s_;
  end = std::clamp(end, s.end, s.g.triangle_count);
  s.begin = s.end;
  s.end = end;
  const Bins& bins = s.g.bins;
  const Frame& frame = s.frame;
  const int w = frame.width();
  s.arena.execute([&] {
    tbb::parallel_for(std::size_t(0), bins.tiles.size(), [&](std::size_t t) {
      const std::span<const BinEntry> bin = bins.bin(t);
      std::size_t k = s.cursor[t];
      while (k < bin.size() && s.g.draw_position(bin[k]) < end) ++k;
      TileState& ts = *s.tiles[t];
      const Tile& tile = ts.tile;
      std::vector<std::uint16_t> covered_before(ts.coverage, ts.coverage + TileState::kPixels);
      draw_bin(frame, s.g, bin.subspan(s.cursor[t], k - s.cursor[t]), s.draw_options,
               ts);  // 6, 8, 9
      s.cursor[t] = k;
      resolve_tile(ts, frame.options.interp, s.hits);  // stage 10
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          const int l = ts.local_index(x, y);
          const std::size_t i = std::size_t(y) * w + x;
          // Passed: the stored depth went down (z < stored), or no test at all.
          const bool covered = ts.coverage[l] != covered_before[std::size_t(l)];
          const bool passed = !s.options.depth_test || ts.depth[l] < s.depth[i];
          s.step[i] = !covered ? 0 : passed ? 1 : 2;
          s.depth[i] = ts.depth[l];
        }
    });
  });
}

Framebuffer Stepper::shade() const {
  return shade_image(s_->frame, s_->hits);
}  // stage 11

std::vector<std::pair<std::uint32_t, std::uint32_t>> Stepper::step_triangles() const {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;  // a triangle is in several bins
  for (const BinEntry& e : s_->g.bins.entries) {
    const std::size_t at = s_->g.draw_position(e);
    if (at >= s_->begin && at < s_->end) seen.insert({e.object, e.prim});
  }
  return {seen.begin(), seen.end()};
}

std::size_t Stepper::step_passed() const {
  return std::size_t(std::count(s_->step.begin(), s_->step.end(), std::uint8_t(1)));
}
std::size_t Stepper::step_failed() const {
  return std::size_t(std::count(s_->step.begin(), s_->step.end(), std::uint8_t(2)));
}

void Stepper::outline(OIIO::ImageBuf& image) const {
  const State& s = *s_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;  // a triangle is in several bins
  const float yellow[3] = {1.0f, 0.85f, 0.1f};
  for (const BinEntry& e : s.g.bins.entries) {
    const std::size_t at = s.g.draw_position(e);
    if (at < s.begin || at >= s.end || !seen.insert({e.object, e.prim}).second) continue;
    const WindowTriangle t = s.g.triangle(s.frame, e);
    for (int k = 0; k < 3; ++k) {
      const vec3& a = t.v[std::size_t(k)].p_window;
      const vec3& b = t.v[std::size_t((k + 1) % 3)].p_window;
      IBA::render_line(image, int(std::floor(a.x)), int(std::floor(a.y)), int(std::floor(b.x)),
                       int(std::floor(b.y)), yellow);
    }
  }
}

OIIO::ImageBuf Stepper::mask_image(const OIIO::ImageBuf& color) const {
  OIIO::ImageBuf mask = color.copy(OIIO::TypeDesc::UINT8);
  auto* px = static_cast<std::uint8_t*>(mask.localpixels());
  for (std::size_t i = 0; i < s_->step.size(); ++i) {
    std::uint8_t* c = px + 3 * i;
    if (s_->step[i] == 1) {
      c[0] = 40, c[1] = 220, c[2] = 60;
    } else if (s_->step[i] == 2) {
      c[0] = 230, c[1] = 40, c[2] = 40;
    } else {
      for (int k = 0; k < 3; ++k) c[k] = std::uint8_t(c[k] / 3);
    }
  }
  outline(mask);
  return mask;
}

OIIO::ImageBuf Stepper::depth_image(Labeller* labels) const {
  const int w = s_->frame.width(), h = s_->frame.height();
  OIIO::ImageBuf image = depth_rgb(s_->depth, w, h, s_->scale, s_->frame.camera, s_->lut);
  if (labels) label_scale(image, w, h, s_->scale, *labels);
  return image;
}

StepsResult write_steps(const Frame& frame, const RasterOptions& options,
                        const StepsOptions& steps) {
  const int w = frame.width(), h = frame.height();
  make_steps_folder(steps.dir);
  Stepper stepper(frame, options);
  std::vector<OIIO::ImageBuf> animation;

  const std::size_t triangles = stepper.triangle_count();
  const std::size_t frames = step_frame_count(triangles, steps.every);
  const std::size_t sheet = std::min(frames, kContactSheetFrames);
  std::vector<std::size_t> pick;  // frames on the contact sheet (1-based), evenly spaced
  for (std::size_t i = 1; i <= sheet; ++i) pick.push_back((i * frames + sheet - 1) / sheet);
  const int tw = std::min(w, 200), th = std::max(1, int(std::lround(double(tw) * h / w)));
  std::vector<std::pair<OIIO::ImageBuf, OIIO::ImageBuf>> thumbs;
  Labeller labels;

  for (std::size_t f = 1; f <= frames; ++f) {
    stepper.draw_until(std::min(triangles, f * std::size_t(steps.every)));
    const std::string number = fmt::format("{:04d}", f);
    const OIIO::ImageBuf color = color_image(stepper.shade());  // the last one = the render
    const OIIO::ImageBuf mask = stepper.mask_image(color);
    write_image(color, (fs::path(steps.dir) / ("color_" + number + ".png")).string());
    write_image(mask, (fs::path(steps.dir) / ("mask_" + number + ".png")).string());
    if (in_animation(f, frames)) {
      OIIO::ImageBuf pair(OIIO::ImageSpec(2 * w, h, 3, OIIO::TypeDesc::UINT8));
      OIIO::ImageBuf outlined = color.copy(OIIO::TypeDesc::UINT8);
      stepper.outline(outlined);
      IBA::paste(pair, 0, 0, 0, 0, outlined);
      IBA::paste(pair, w, 0, 0, 0, mask);
      animation.push_back(std::move(pair));
    }
    OIIO::ImageBuf depth = stepper.depth_image(nullptr);
    if (std::find(pick.begin(), pick.end(), f) != pick.end())
      thumbs.emplace_back(thumbnail(color, tw, th),
                          thumbnail(depth, tw, th, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3)));
    const auto [lo, hi] = stepper.depth_range();
    label_scale(depth, w, h, DepthScale{lo, hi}, labels);
    write_image(depth, (fs::path(steps.dir) / ("depth_" + number + ".png")).string());
  }

  // The contact sheet: colour above depth, "after triangle k" on each cell.
  if (!thumbs.empty()) {
    const int columns = std::min<int>(8, int(thumbs.size()));
    const int rows = (int(thumbs.size()) + columns - 1) / columns;
    const int pad = 6, label = 16, cw = tw + pad, ch = label + 2 * th + pad;
    OIIO::ImageBuf sheet_image(
        OIIO::ImageSpec(columns * cw + pad, rows * ch + pad, 3, OIIO::TypeDesc::FLOAT));
    const float grey[3] = {0.2f, 0.2f, 0.2f};
    IBA::fill(sheet_image, grey);
    for (std::size_t i = 0; i < thumbs.size(); ++i) {
      const int x = pad + int(i % columns) * cw, y = pad + int(i / columns) * ch;
      const std::size_t after = std::min(triangles, pick[i] * std::size_t(steps.every));
      labels.draw(sheet_image, x, y + 12, fmt::format("#{}: {} triangle(s)", pick[i], after), 11);
      IBA::paste(sheet_image, x, y + label, 0, 0, thumbs[i].first);
      IBA::paste(sheet_image, x, y + label + th, 0, 0, thumbs[i].second);
    }
    sheet_image.set_write_format(OIIO::TypeDesc::UINT8);
    write_image(sheet_image, (fs::path(steps.dir) / "contact_sheet.png").string());
  }
  write_animation(animation, (fs::path(steps.dir) / "steps.gif").string());
  return {frames, labels.ok()};
}

}  // namespace rayster::raster
