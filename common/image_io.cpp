#include "common/image_io.h"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "common/error.h"
#include "common/hit.h"
#include "common/input_file.h"
#include "common/tiles.h"

namespace rayster {

namespace fs = std::filesystem;

std::uint8_t to_8bit(float c) {
  return std::uint8_t(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

void check_output_path(const std::string& path) {
  if (path.empty()) throw InputError("", "", "an output path is empty");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError(path, "", "is a folder, not a file to write");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw InputError(path, "", fmt::format("cannot write: folder {} does not exist", dir.string()));
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError(path, "",
                     fmt::format("cannot write: folder {} is not writable", dir.string()));
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  static std::atomic<int> counter{0};
  // The commands check their outputs before they render; this is the last line of defence
  // (common/input_file.h): no file this run read is ever replaced.
  check_not_an_input(path, "");
  const fs::path p(path);
  // The temporary keeps the extension, so OpenImageIO picks the same format from it.
  const fs::path tmp = p.parent_path() / fmt::format(".{}.tmp-{}-{}{}", p.stem().string(), getpid(),
                                                     counter++, p.extension().string());
  try {
    write(tmp.string());
    fs::rename(tmp, p);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    if (const auto* input = dynamic_cast<const InputError*>(&e)) throw *input;
    throw InputError(path, "", fmt::format("cannot write: {}", e.what()));
  }
}

namespace {

void write_imagebuf(const OIIO::ImageBuf& image, const std::string& tmp) {
  if (!image.write(tmp)) throw std::runtime_error(image.geterror());
}

}  // namespace

void write_image(const OIIO::ImageBuf& image, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) { write_imagebuf(image, tmp); });
}

void set_fast_png(OIIO::ImageSpec& spec) {
  spec.attribute("png:compressionLevel", 1);
  spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
}

void write_png(const Framebuffer& fb, const std::string& path, bool fast) {
  OIIO::ImageSpec spec(fb.width, fb.height, 3, OIIO::TypeDesc::UINT8);
  if (fast) set_fast_png(spec);
  OIIO::ImageBuf image(spec, OIIO::InitializePixels::No);
  auto* pixels = static_cast<std::uint8_t*>(image.localpixels());
  for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) pixels[3 * i + c] = to_8bit(fb.color[i][c]);
  }
  write_image(image, path);
}

namespace {
constexpr int kExrChannels = 10;
const char* const kExrChannelNames[kExrChannels] = {"R",        "G",      "B",   "A",   "Z",
                                                    "objectID", "primID", "N.x", "N.y", "N.z"};
}  // namespace

void write_exr(const Framebuffer& fb, const std::string& path) {
  // A colour-only framebuffer has nothing for the other channels: a caller's mistake.
  if (!fb.has_aovs()) throw std::logic_error("write_exr: the framebuffer was rendered colour-only");
  OIIO::ImageSpec spec(fb.width, fb.height, kExrChannels, OIIO::TypeDesc::FLOAT);
  spec.channelnames.assign(std::begin(kExrChannelNames), std::end(kExrChannelNames));
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  spec.attribute("compression", "zip");
  spec.attribute("rayster:background_id", -1);
  OIIO::ImageBuf image(spec);
  auto* px = static_cast<float*>(image.localpixels());
  for (std::size_t i = 0; i < fb.pixel_count(); ++i) {
    float* p = px + kExrChannels * i;
    p[0] = fb.color[i].x;
    p[1] = fb.color[i].y;
    p[2] = fb.color[i].z;
    p[3] = fb.color[i].w;
    p[4] = fb.z[i];
    p[5] = float(fb.object_id[i]);  // exact below 2^24
    p[6] = float(fb.prim_id[i]);
    p[7] = fb.normal[i].x;
    p[8] = fb.normal[i].y;
    p[9] = fb.normal[i].z;
  }
  write_image(image, path);
}

namespace {
// An ID channel's value as an int: negatives and values past int32 (some tools store the
// background as "all bits set", 4294967295) are the background.
std::int32_t id_from_float(float v) {
  return (v >= 0.0f && v < 2147483648.0f) ? std::int32_t(v) : kBackground;
}
}  // namespace

Framebuffer read_exr(const std::string& path) {
  OIIO::ImageBuf image(path);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw InputError(path, "", fmt::format("cannot read image: {}", image.geterror()));
  const OIIO::ImageSpec& spec = image.spec();
  int channel[kExrChannels];
  for (int c = 0; c < kExrChannels; ++c) {
    channel[c] = spec.channelindex(kExrChannelNames[c]);
    if (channel[c] < 0)
      throw InputError(path, fmt::format("channel {}", kExrChannelNames[c]),
                       "missing (Rayster AOVs need R G B A Z objectID primID N.x N.y N.z)");
  }
  Framebuffer fb(spec.width, spec.height, vec3(0.0f));
  const int nc = spec.nchannels;
  const auto* px = static_cast<const float*>(image.localpixels());
  const std::size_t w = std::size_t(spec.width);
  parallel_for_index(std::size_t(spec.height), 0, [&](std::size_t row) {
    for (std::size_t i = row * w; i < (row + 1) * w; ++i) {
      const float* p = px + std::size_t(nc) * i;
      fb.color[i] = vec4(p[channel[0]], p[channel[1]], p[channel[2]], p[channel[3]]);
      fb.z[i] = p[channel[4]];
      fb.object_id[i] = id_from_float(p[channel[5]]);
      fb.prim_id[i] = id_from_float(p[channel[6]]);
      fb.normal[i] = vec3(p[channel[7]], p[channel[8]], p[channel[9]]);
    }
  });
  return fb;
}

}  // namespace rayster
