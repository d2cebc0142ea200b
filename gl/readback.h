// readback.h: GL's buffers into common's Framebuffer. GL's rows start at the bottom
// (window y up); the Framebuffer's at the top (docs/conventions.md image coordinates), so row r of
// GL is image row height - 1 - r.
#pragma once

#include <cstdint>
#include <vector>

#include "common/camera.h"
#include "common/framebuffer.h"

namespace rayster::gl {

// glReadPixels of the current colour buffer as float RGBA, image rows (top first).
std::vector<vec4> read_color();
// glReadPixels of the depth buffer (window z in [0, 1]), image rows.
std::vector<float> read_depth();
// (The Z AOV is Camera::eye_depth_from_window of each depth value: glDepthRange(0, 1),
// GL_NEGATIVE_ONE_TO_ONE, the same inversion the rasterizer's step frames use.)

// The ID pass's colours back into IDs: `first_ids[i]` is object i's first global ID
// (mesh_buffers.h's encode_id; ascending). Sets object_id and prim_id (background: -1) and
// returns the pixels whose colour decoded to no triangle (0 for a correct pass).
std::size_t decode_ids(const std::vector<vec4>& colors, const std::vector<std::uint32_t>& first_ids,
                       std::uint32_t end_id, Framebuffer& fb);

}  // namespace rayster::gl
