// fragment_stage.h: from "this triangle, at these barycentrics" to a coloured pixel, shared by
// both renderers: interpolate the varyings, run the fragment shader, write the AOVs.
#pragma once

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/shader_program.h"
#include "common/tiles.h"

namespace rayster {

// The fragment shader's inputs at a (non-background) hit.
FragmentIn fragment_inputs(const Frame& frame, const Hit& hit);
// The fragment shader's output at a (non-background) hit.
FragmentOut shade_hit(const Frame& frame, const Hit& hit);

// The fragment stage as it reads: every pixel shaded from its hit, one at a time (shade_hit),
// into a framebuffer cleared to the background (with every AOV, or the colour only). The
// reference renderers' (raster/reference.h, raycast/reference.h); shade_tile below is the
// render's batched version of the same program.
Framebuffer shade_pixels(const Frame& frame, const HitBuffer& hits, bool aovs = true);

// Shades the pixels of `tile` from their hits and writes every AOV `fb` holds (all, or the
// colour only), background pixels included (their clear values). The render path: fragments are
// shaded in batches of one object (fragment_batch.h, fragment_stage_batch.cpp); shade_hit is
// the same program on one.
void shade_tile(const Frame& frame, const HitBuffer& hits, const Tile& tile, Framebuffer& fb);
// The whole image, tiles in parallel. Returns a framebuffer cleared to the scene's background.
Framebuffer shade_image(const Frame& frame, const HitBuffer& hits);

}  // namespace rayster
