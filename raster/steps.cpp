#include "raster/steps.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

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

std::size_t step_frame_count(std::size_t triangles, int every) {
  if (every < 1) return 0;
  return (triangles + std::size_t(every) - 1) / std::size_t(every);
}

void check_steps(const StepsOptions& o, std::size_t triangles) {
  if (o.every < 1)
    throw InputError("", "--every",
                     fmt::format("must be at least 1 (triangles per frame), got {}", o.every));
  const std::size_t frames = step_frame_count(triangles, o.every);
  if (frames > kMaxStepFrames) {
    const std::size_t need = (triangles + kMaxStepFrames - 1) / kMaxStepFrames;
    throw InputError(
        "", "--steps",
        fmt::format("{} triangles at --every {} make {} frames, more than the limit of "
                    "{}; use --every {} or more",
                    triangles, o.every, frames, kMaxStepFrames, need));
  }
  std::error_code ec;
  const fs::path dir(o.dir);
  if (o.dir.empty()) throw InputError("", "--steps", "the folder name is empty");
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw InputError(o.dir, "--steps", "exists and is not a folder");
    if (access(dir.c_str(), W_OK) != 0)
      throw InputError(o.dir, "--steps", "folder is not writable");
    return;
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec))
    throw InputError(o.dir, "--steps",
                     fmt::format("cannot create: folder {} does not exist", parent.string()));
  if (access(parent.c_str(), W_OK) != 0)
    throw InputError(o.dir, "--steps",
                     fmt::format("cannot create: folder {} is not writable", parent.string()));
}

namespace {

OIIO::ImageBuf color_image(const Framebuffer& fb) {
  OIIO::ImageBuf image(OIIO::ImageSpec(fb.width, fb.height, 3, OIIO::TypeDesc::UINT8));
  auto* px = static_cast<std::uint8_t*>(image.localpixels());
  for (std::size_t i = 0; i < fb.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) px[3 * i + c] = to_8bit(fb.color[i][c]);
  return image;
}

// Text with the first font OpenImageIO can find; false when there is none.
class Labeller {
 public:
  bool draw(OIIO::ImageBuf& dst, int x, int y, const std::string& text, int size) {
    if (failed_) return false;
    static const char* const kFonts[] = {"DejaVuSans",
                                         "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", ""};
    const float white[3] = {1.0f, 1.0f, 1.0f};
    for (std::size_t i = font_; i < std::size(kFonts); ++i) {
      if (IBA::render_text(dst, x, y, text, size, kFonts[i], white)) {
        font_ = i;
        return true;
      }
      (void)dst.geterror();  // clear the message, try the next font
    }
    failed_ = true;
    return false;
  }
  bool ok() const { return !failed_; }

 private:
  std::size_t font_ = 0;
  bool failed_ = false;
};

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
OIIO::ImageBuf depth_image(const std::vector<float>& depth, int w, int h, const DepthScale& s,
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

// The triangles drawn in this step (drawing positions [begin, end)), outlined on `image`.
void outline_step(OIIO::ImageBuf& image, const Frame& frame, const FrameGeometry& g,
                  std::size_t begin, std::size_t end) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;  // a triangle is in several bins
  const float yellow[3] = {1.0f, 0.85f, 0.1f};
  for (const BinEntry& e : g.bins.entries) {
    const std::size_t at = g.draw_position(e);
    if (at < begin || at >= end || !seen.insert({e.object, e.prim}).second) continue;
    const WindowTriangle t = g.triangle(frame, e);
    for (int k = 0; k < 3; ++k) {
      const vec3& a = t.v[std::size_t(k)].p_window;
      const vec3& b = t.v[std::size_t((k + 1) % 3)].p_window;
      IBA::render_line(image, int(std::floor(a.x)), int(std::floor(a.y)), int(std::floor(b.x)),
                       int(std::floor(b.y)), yellow);
    }
  }
}

// The step's fragments: green where one passed the depth test, red where all failed, the
// colour frame dimmed elsewhere.
OIIO::ImageBuf mask_image(const OIIO::ImageBuf& color, const std::vector<std::uint8_t>& step) {
  OIIO::ImageBuf mask = color.copy(OIIO::TypeDesc::UINT8);
  auto* px = static_cast<std::uint8_t*>(mask.localpixels());
  for (std::size_t i = 0; i < step.size(); ++i) {
    std::uint8_t* c = px + 3 * i;
    if (step[i] == 1) {
      c[0] = 40, c[1] = 220, c[2] = 60;
    } else if (step[i] == 2) {
      c[0] = 230, c[1] = 40, c[2] = 40;
    } else {
      for (int k = 0; k < 3; ++k) c[k] = std::uint8_t(c[k] / 3);
    }
  }
  return mask;
}

// One animated GIF through OpenImageIO's GIF writer (multi-image), written atomically.
void write_animation(const std::vector<OIIO::ImageBuf>& frames, const std::string& path) {
  if (frames.empty()) return;
  write_atomically(path, [&](const std::string& tmp) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp);
    if (!out || !out->supports("multiimage"))
      throw std::runtime_error("OpenImageIO cannot write an animated GIF here");
    std::vector<OIIO::ImageSpec> specs(frames.size(), frames.front().spec());
    for (OIIO::ImageSpec& spec : specs) {
      const int fps[2] = {kAnimationFps, 1};
      spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
      spec.attribute("gif:LoopCount", 0);  // loop for ever
    }
    if (!out->open(tmp, int(specs.size()), specs.data())) throw std::runtime_error(out->geterror());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (i > 0 && !out->open(tmp, specs[i], OIIO::ImageOutput::AppendSubimage))
        throw std::runtime_error(out->geterror());
      if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].localpixels()))
        throw std::runtime_error(out->geterror());
    }
    if (!out->close()) throw std::runtime_error(out->geterror());
  });
}

OIIO::ImageBuf thumbnail(const OIIO::ImageBuf& src, int tw, int th, OIIO::ROI from = {}) {
  const OIIO::ImageBuf part = from.defined() ? IBA::cut(src, from) : src;
  OIIO::ImageBuf t(OIIO::ImageSpec(tw, th, 3, OIIO::TypeDesc::FLOAT));
  IBA::resize(t, part, "box");  // a thumbnail: the cheap filter is plenty
  return t;
}

}  // namespace

// lecture 05: the z-buffer, triangle by triangle
StepsResult write_steps(const Frame& frame, const RasterOptions& options,
                        const StepsOptions& steps) {
  const int w = frame.width(), h = frame.height();
  std::error_code ec;
  fs::create_directory(steps.dir, ec);
  if (!fs::is_directory(steps.dir, ec))
    throw InputError(steps.dir, "--steps", "cannot create the folder");

  FrameGeometry g;
  tbb::task_arena arena(frame.options.threads > 0 ? frame.options.threads
                                                  : tbb::task_arena::automatic);
  arena.execute([&] {
    bin_frame(frame, g);  // stages 2-7, once
    order_bins(g, options.order);
  });
  const Bins& bins = g.bins;
  const std::size_t tiles = bins.tiles.size();

  // The depth scale: the eye depths visible in the final image (a render first), so that the
  // colours spread over what is seen; window depth would crowd it all towards 1.
  DepthScale scale{1e30, 0.0};
  {
    Rasterizer full(options);
    const HitBuffer& final_hits = full.rasterize(frame);
    for (std::size_t i = 0; i < final_hits.size(); ++i)
      if (final_hits.object[i] >= 0) {
        scale.lo = std::min(scale.lo, double(final_hits.depth[i]));
        scale.hi = std::max(scale.hi, double(final_hits.depth[i]));
      }
  }
  if (scale.lo >= scale.hi) scale = {frame.camera.near(), frame.camera.far()};

  std::vector<std::unique_ptr<TileState>> state(tiles);
  for (std::size_t t = 0; t < tiles; ++t) {
    state[t] = std::make_unique<TileState>();
    state[t]->clear(bins.tiles[t], true);  // Z-buffer <- FAR everywhere, no fragments yet
  }
  RasterOptions draw_options = options;
  draw_options.count_coverage = true;  // fragments per pixel: which pixels this step covered
  std::vector<std::size_t> cursor(tiles, 0);
  HitBuffer hits(w, h);
  std::vector<float> depth(std::size_t(w) * h, kDepthClear);
  // Per pixel, this step's fragments: 0 none, 1 one passed the depth test, 2 all failed.
  std::vector<std::uint8_t> step(std::size_t(w) * h, 0);
  std::vector<OIIO::ImageBuf> animation;

  const std::size_t frames = step_frame_count(g.triangle_count, steps.every);
  const std::size_t animation_every = (frames + kMaxAnimationFrames - 1) / kMaxAnimationFrames;
  const std::size_t sheet = std::min(frames, kContactSheetFrames);
  std::vector<std::size_t> pick;  // frames on the contact sheet (1-based), evenly spaced
  for (std::size_t i = 1; i <= sheet; ++i) pick.push_back((i * frames + sheet - 1) / sheet);
  const int tw = std::min(w, 200), th = std::max(1, int(std::lround(double(tw) * h / w)));
  std::vector<std::pair<OIIO::ImageBuf, OIIO::ImageBuf>> thumbs;
  Labeller labels;
  const std::vector<std::array<std::uint8_t, 3>> lut = colormap_lut();

  for (std::size_t f = 1; f <= frames; ++f) {
    const std::size_t end = std::min(g.triangle_count, f * std::size_t(steps.every));
    arena.execute([&] {
      tbb::parallel_for(std::size_t(0), tiles, [&](std::size_t t) {
        const std::span<const BinEntry> bin = bins.bin(t);
        std::size_t k = cursor[t];
        while (k < bin.size() && g.draw_position(bin[k]) < end) ++k;
        TileState& s = *state[t];
        const Tile& tile = s.tile;
        std::vector<std::uint16_t> covered_before(s.coverage, s.coverage + TileState::kPixels);
        draw_bin(frame, g, bin.subspan(cursor[t], k - cursor[t]), draw_options, s);  // 6, 8, 9
        cursor[t] = k;
        resolve_tile(s, frame.options.interp, hits);  // stage 10
        for (int y = tile.y0; y < tile.y1; ++y)
          for (int x = tile.x0; x < tile.x1; ++x) {
            const int l = s.local_index(x, y);
            const std::size_t i = std::size_t(y) * w + x;
            // Passed: the stored depth went down (z < stored), or no test at all.
            const bool covered = s.coverage[l] != covered_before[std::size_t(l)];
            const bool passed = !options.depth_test || s.depth[l] < depth[i];
            step[i] = !covered ? 0 : passed ? 1 : 2;
            depth[i] = s.depth[l];
          }
      });
    });
    const Framebuffer fb = shade_image(frame, hits);  // stage 11, the shared fragment stage
    const std::string number = fmt::format("{:04d}", f);
    const std::size_t begin = (f - 1) * std::size_t(steps.every);
    const OIIO::ImageBuf color = color_image(fb);  // the buffer as it is: the last one = render
    OIIO::ImageBuf mask = mask_image(color, step);
    outline_step(mask, frame, g, begin, end);
    write_image(color, (fs::path(steps.dir) / ("color_" + number + ".png")).string());
    write_image(mask, (fs::path(steps.dir) / ("mask_" + number + ".png")).string());
    if ((f - 1) % animation_every == 0 || f == frames) {
      OIIO::ImageBuf pair(OIIO::ImageSpec(2 * w, h, 3, OIIO::TypeDesc::UINT8));
      OIIO::ImageBuf outlined = color.copy(OIIO::TypeDesc::UINT8);
      outline_step(outlined, frame, g, begin, end);
      IBA::paste(pair, 0, 0, 0, 0, outlined);
      IBA::paste(pair, w, 0, 0, 0, mask);
      animation.push_back(std::move(pair));
    }
    OIIO::ImageBuf depth_rgb = depth_image(depth, w, h, scale, frame.camera, lut);
    if (std::find(pick.begin(), pick.end(), f) != pick.end())
      thumbs.emplace_back(thumbnail(color, tw, th),
                          thumbnail(depth_rgb, tw, th, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3)));
    label_scale(depth_rgb, w, h, scale, labels);
    write_image(depth_rgb, (fs::path(steps.dir) / ("depth_" + number + ".png")).string());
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
      const std::size_t after = std::min(g.triangle_count, pick[i] * std::size_t(steps.every));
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
