// steps_io.h: what `raster --steps DIR` and `raycast --steps DIR` share (the algorithm watched
// step by step, docs/raster.md and docs/raycast.md): the steps folder's checks, the colour
// frame of a framebuffer, labels on a frame, thumbnails and the animated file (an animated
// GIF through OpenImageIO's GIF writer, which writes multi-image files).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cstddef>
#include <string>
#include <vector>

#include "common/framebuffer.h"

namespace rayster {

inline constexpr std::size_t kMaxStepFrames = 2000;      // files pile up fast
inline constexpr std::size_t kMaxAnimationFrames = 200;  // every k-th step beyond that
inline constexpr int kAnimationFps = 4;

// Frames for `items` items (triangles, tiles) at `every` per frame; 0 for every < 1.
std::size_t step_frame_count(std::size_t items, int every);

// Throws InputError naming --every (below 1), --steps (more than kMaxStepFrames frames of
// `items` `what`, or a folder that cannot be created or written). Writes nothing.
void check_steps_folder(const std::string& dir, std::size_t items, int every,
                        const std::string& what);
// Creates the folder if missing (InputError when it cannot).
void make_steps_folder(const std::string& dir);

// The framebuffer's colour as an 8-bit RGB image (the buffer as it is).
OIIO::ImageBuf color_image(const Framebuffer& fb);

// Text with the first font OpenImageIO can find; false when there is none.
class Labeller {
 public:
  bool draw(OIIO::ImageBuf& dst, int x, int y, const std::string& text, int size);
  bool ok() const { return !failed_; }

 private:
  std::size_t font_ = 0;
  bool failed_ = false;
};

// `src` (or its region `from`) scaled to tw x th with the box filter (float RGB).
OIIO::ImageBuf thumbnail(const OIIO::ImageBuf& src, int tw, int th, OIIO::ROI from = {});

// Which of `frames` frames (1-based) go into the animation: every k-th, the last included.
bool in_animation(std::size_t frame, std::size_t frames);

// One animated GIF of `frames` (8-bit RGB, all the same size), looping, kAnimationFps,
// written atomically. Nothing for no frames.
void write_animation(const std::vector<OIIO::ImageBuf>& frames, const std::string& path);

}  // namespace rayster
