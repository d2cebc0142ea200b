// steps.h: `rayster raster --steps DIR [--every N]`, the seed's z-buffer pseudocode watched:
// the colour buffer and the depth buffer after every triangle (or every N triangles) in
// submission order, as numbered PNGs, plus a contact sheet.
//
//   DIR/color_0001.png   the image so far (the shared fragment stage, shade_image, run on
//                        the visibility buffer as it stands; the last one is the render)
//   DIR/mask_0001.png    the step's triangles outlined and their fragments: green where one
//                        passed the depth test, red where all failed, the image dimmed elsewhere
//   DIR/depth_0001.png   the z-buffer: each pixel's window depth as eye depth through a colour
//                        map (viridis; bright is near), spread over the eye depths visible in
//                        the final image (the same scale in every frame), pixels still at the
//                        clear value 1 (FAR) in dark grey, with a colour bar labelled in eye
//                        depth. With
//                        --no-depth-test the z-buffer is never written (as in OpenGL, where
//                        disabling GL_DEPTH_TEST also stops depth writes), so it stays clear.
//   DIR/contact_sheet.png   up to 48 of the steps, evenly spaced, the last one included
//   DIR/steps.gif        the sequence animated (colour, outlined, and mask side by side;
//   OpenImageIO's
//                        GIF writer does multi-image files), at most kMaxAnimationFrames frames
//                        (every k-th step beyond that, the last one included)
//
// Frame k shows the buffers after triangles 0 .. min(k N, T) - 1 in the drawing order
// (--order; T: all triangles of the scene, culled and off-screen ones included, so frame
// numbers map to triangle numbers).
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/steps_io.h"
#include "raster/options.h"

namespace rayster::raster {

using rayster::kMaxAnimationFrames;
using rayster::kMaxStepFrames;
using rayster::step_frame_count;
inline constexpr std::size_t kContactSheetFrames = 48;

struct StepsOptions {
  std::string dir;  // created if missing (its parent must exist)
  int every = 1;    // triangles per frame, >= 1
};

// Throws InputError (naming the option) for every < 1, more than kMaxStepFrames frames, or a
// folder that cannot be created or written. Writes nothing.
void check_steps(const StepsOptions& options, std::size_t triangles);

// The z-buffer algorithm one step at a time, the same stages the render runs (bin_frame once,
// then draw_bin and resolve_tile per tile, the shared fragment stage on the visibility buffer
// as it stands): what --steps writes and what the viewer's step-through shows.
class Stepper {
 public:
  Stepper(const Frame& frame, const RasterOptions& options);
  ~Stepper();
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  // Triangles submitted (culled and off-screen ones included, so steps map to triangles).
  std::size_t triangle_count() const;
  // Draws the triangles at drawing positions [drawn(), end): the buffers then hold the state
  // after triangles 0 .. end - 1, and the step's masks mark this call's fragments.
  void draw_until(std::size_t end);
  std::size_t drawn() const;

  const HitBuffer& hits() const;
  // The colour buffer as it is: the shared fragment stage on the visibility buffer so far
  // (after the last triangle, the render).
  Framebuffer shade() const;
  // The last draw_until's triangles (object, prim), those with fragments on screen.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> step_triangles() const;
  // The last draw_until's pixels: with a fragment that passed the depth test, with fragments
  // that all failed.
  std::size_t step_passed() const;
  std::size_t step_failed() const;
  // Eye depths mapped to bright (near) and dark (far): those visible in the final image.
  std::pair<double, double> depth_range() const;

  // The last draw_until's triangles outlined (yellow) on `image`.
  void outline(OIIO::ImageBuf& image) const;
  // `color` with the step's fragments green where one passed the depth test, red where all
  // failed, dimmed elsewhere, and the step's triangles outlined.
  OIIO::ImageBuf mask_image(const OIIO::ImageBuf& color) const;
  // The z-buffer through the colour map over depth_range(), FAR in dark grey, with the colour
  // bar under it; its labels in eye depth when `labels` is given.
  OIIO::ImageBuf depth_image(Labeller* labels) const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

struct StepsResult {
  std::size_t frames = 0;
  bool labels = true;  // false when no font was found for the scale labels
};
// Renders and writes every frame and the contact sheet (call check_steps first).
StepsResult write_steps(const Frame& frame, const RasterOptions& options,
                        const StepsOptions& steps);

}  // namespace rayster::raster
