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

#include <cstddef>
#include <string>

#include "common/frame.h"
#include "raster/options.h"

namespace rayster::raster {

// At most this many frames (files pile up fast); raise --every for bigger scenes.
inline constexpr std::size_t kMaxStepFrames = 2000;
inline constexpr std::size_t kContactSheetFrames = 48;
inline constexpr std::size_t kMaxAnimationFrames = 200;
inline constexpr int kAnimationFps = 4;

struct StepsOptions {
  std::string dir;  // created if missing (its parent must exist)
  int every = 1;    // triangles per frame, >= 1
};

std::size_t step_frame_count(std::size_t triangles, int every);
// Throws InputError (naming the option) for every < 1, more than kMaxStepFrames frames, or a
// folder that cannot be created or written. Writes nothing.
void check_steps(const StepsOptions& options, std::size_t triangles);

struct StepsResult {
  std::size_t frames = 0;
  bool labels = true;  // false when no font was found for the scale labels
};
// Renders and writes every frame and the contact sheet (call check_steps first).
StepsResult write_steps(const Frame& frame, const RasterOptions& options,
                        const StepsOptions& steps);

}  // namespace rayster::raster
