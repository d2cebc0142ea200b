#include "raster/steps.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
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
  float lo = 0.0f, hi = 1.0f;  // the window depths mapped to bright and dark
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
                           const std::vector<std::array<std::uint8_t, 3>>& lut) {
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
  const float range = std::max(s.hi - s.lo, 1e-12f);
  const std::array<std::uint8_t, 3> cleared{31, 31, 31};
  for (std::size_t i = 0; i < depth.size(); ++i)
    put(i, depth[i] >= kDepthClear ? cleared : lookup((s.hi - depth[i]) / range));
  const int bar_x0 = 4, bar_x1 = std::max(bar_x0 + 2, w - 4);
  for (int y = h + 4; y < h + 14; ++y)
    for (int x = bar_x0; x < bar_x1; ++x)
      put(std::size_t(y) * w + x, lookup(1.0f - float(x - bar_x0) / float(bar_x1 - bar_x0 - 1)));
  return image;
}

// The scale's labels: window depth and the eye depth it stands for.
void label_scale(OIIO::ImageBuf& image, int h, const DepthScale& s, const Camera& cam,
                 Labeller& labels) {
  labels.draw(image, 4, h + 28,
              fmt::format("bright: near, z {:.5f} (eye depth {:.4g})", s.lo,
                          cam.eye_depth_from_window(s.lo)),
              11);
  labels.draw(image, 4, h + 42,
              fmt::format("dark: far, z {:.5f} (eye depth {:.4g}); grey: FAR", s.hi,
                          cam.eye_depth_from_window(s.hi)),
              11);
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

  // The depth scale: the window depths any fragment can have (the binned triangles' corners).
  DepthScale scale{1.0f, 0.0f};
  for (const BinEntry& entry : bins.entries)
    for (const WindowVertex& v : g.triangle(frame, entry).v) {
      const float z = std::clamp(v.p_window.z, 0.0f, 1.0f);
      scale.lo = std::min(scale.lo, z);
      scale.hi = std::max(scale.hi, z);
    }
  if (scale.lo >= scale.hi)
    scale = {std::max(0.0f, scale.lo - 1e-3f), std::min(1.0f, scale.hi + 1e-3f)};

  std::vector<std::unique_ptr<TileState>> state(tiles);
  for (std::size_t t = 0; t < tiles; ++t) {
    state[t] = std::make_unique<TileState>();
    state[t]->clear(bins.tiles[t]);  // Z-buffer <- FAR everywhere
  }
  std::vector<std::size_t> cursor(tiles, 0);
  HitBuffer hits(w, h);
  std::vector<float> depth(std::size_t(w) * h, kDepthClear);

  const std::size_t frames = step_frame_count(g.triangle_count, steps.every);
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
        draw_bin(frame, g, bin.subspan(cursor[t], k - cursor[t]), options, s);  // stages 6, 8, 9
        cursor[t] = k;
        resolve_tile(s, frame.options.interp, hits);  // stage 10
        const Tile& tile = s.tile;
        for (int y = tile.y0; y < tile.y1; ++y)
          std::copy_n(s.depth + (y - tile.y0) * TileState::kSide, tile.width(),
                      depth.begin() + std::ptrdiff_t(std::size_t(y) * w + tile.x0));
      });
    });
    const Framebuffer fb = shade_image(frame, hits);  // stage 11, the shared fragment stage
    const std::string number = fmt::format("{:04d}", f);
    write_png(fb, (fs::path(steps.dir) / ("color_" + number + ".png")).string());
    OIIO::ImageBuf depth_rgb = depth_image(depth, w, h, scale, lut);
    if (std::find(pick.begin(), pick.end(), f) != pick.end())
      thumbs.emplace_back(thumbnail(color_image(fb), tw, th),
                          thumbnail(depth_rgb, tw, th, OIIO::ROI(0, w, 0, h, 0, 1, 0, 3)));
    label_scale(depth_rgb, h, scale, frame.camera, labels);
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
  return {frames, labels.ok()};
}

}  // namespace rayster::raster
