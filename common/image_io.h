// image_io.h: every image Rayster writes or reads goes through OpenImageIO, and every file is
// written to a temporary file in the target folder and renamed into place, so a failed or
// interrupted write never leaves a half-written file or clobbers an existing one.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cstdint>
#include <functional>
#include <string>

#include "common/framebuffer.h"

namespace rayster {

// round(clamp(c) * 255), as a fixed-function framebuffer stores a colour (docs/conventions.md).
std::uint8_t to_8bit(float c);

// PNG encoding for images written on every run of an interactive tool (compare's maps and
// renders, the viewer): zlib level 1 and no row filter instead of libpng's level 6 with
// adaptive filtering; same pixels, files about 1.5x larger, encoding several times cheaper
// (docs/performance.md, "Compare").
void set_fast_png(OIIO::ImageSpec& spec);

// The colour as an 8-bit RGB PNG (`fast`: set_fast_png).
void write_png(const Framebuffer& fb, const std::string& path, bool fast = false);
// All AOVs as a float OpenEXR file with channels R G B A Z objectID primID N.x N.y N.z
// (IDs stored as float, exact below 2^24; background -1).
void write_exr(const Framebuffer& fb, const std::string& path);
// Reads a file with (at least) those channels; throws InputError naming file and channel.
Framebuffer read_exr(const std::string& path);
// Writes any image OpenImageIO can (PNG, EXR, ...), atomically.
void write_image(const OIIO::ImageBuf& image, const std::string& path);

// Throws InputError unless `path` can be created (its folder exists and is writable, and it
// is not a folder). Called before rendering, so a bad -o fails fast.
void check_output_path(const std::string& path);
// Calls write(tmp) with a temporary path beside `path`, then renames tmp onto path. On any
// error the temporary file is removed and an InputError naming `path` is thrown.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

}  // namespace rayster
