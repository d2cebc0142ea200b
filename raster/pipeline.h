// pipeline.h: the rasterizer's stages, numbered, one type in and one type out each
// (seed: "3D Geometry Pipeline" and "Warping space": warp all of space so that all the rays are
// parallel, then drop z and draw, keeping z for visibility).
//
//   stage                    function (file): in -> out
//   1  vertex stage (shared)  run_vertex_stage (common/vertex_stage.h): Object -> ShadedObject
//                             run by make_frame: object -> world -> eye -> clip, varyings
//   2  primitive assembly     assemble (assemble.h): 3 indices -> ClipTriangle
//                             "v_i^1, v_i^2, v_i^3 -> triangle"; --cull back drops back faces
//   3  clipping               clip_triangle (clip.h): ClipTriangle -> ClippedPolygon
//                             in homogeneous clip space, before the divide: near and far
//                             planes always, x and y only against a wide guard band
//   4  perspective divide     perspective_divide (viewport.h): ClipVertex -> NdcVertex
//                             the warp itself: afterwards all rays are parallel to z
//   5  viewport               viewport (viewport.h): NdcVertex -> WindowVertex
//                             Camera::ndc_to_window: image x, y (y down), depth in [0, 1]
//   6  triangle setup         setup_triangle (setup.h): WindowTriangle -> TriangleSetup
//                             edge functions, fill rule, planes for z, 1/w, b/w
//   7  binning (fast only)    bin_frame (bin.h): Frame -> Bins (128x128 tiles)
//   8  rasterization          fragment_at (reference.h), rasterize_in_tile (rasterize.h):
//                             TriangleSetup x pixel -> fragment; "during rasterization, the z
//                             value can be computed incrementally (fast!)": exact steps
//   9  depth test             depth_test_passes (zbuffer.h): fragment z vs Z-buffer[i, j]
//                             the seed's "if z > Z-buffer[i, j]", with GL's z flipped
//   10 resolve                resolve_hit, resolve_tile (zbuffer.h): winner -> Hit per pixel
//                             the winner's barycentrics and eye depth (the visibility buffer)
//   11 fragment stage (shared) shade_pixels, shade_tile (common/fragment_stage.h): Hit -> AOVs
//   12 framebuffer and AOVs   Framebuffer, write_png/write_exr (common/)
//
// Two loops run these stages. The reference loop, rasterize_reference (reference.cpp), is the
// seed's z-buffer as the slide reads: for each triangle, stages 2-6, then for each pixel of its
// bounding box stages 8-10 (fragment_at, depth_test_passes, resolve_hit), then shade_pixels.
// The fast one (raster.h) bins the frame (7) and draws each 128x128 tile in parallel:
// rasterize_in_tile, resolve_tile, shade_tile; tests/test_raster_reference.cpp holds the two
// to the same HitBuffer, bit for bit.
//
// Stages 2-10 are the only code that differs from the ray caster (raycast/reference.cpp finds
// the same Hit per pixel with a ray). explain.h runs them for one pixel and prints every value;
// steps.h runs them a triangle at a time and saves the buffers.
//
// Where the seed's z-buffer pseudocode puts "color <- shader(A, i, j)" inside the loop over the
// triangle's pixels, this rasterizer resolves visibility first and shades each pixel once,
// afterwards, from its winning Hit (stages 10-11). For opaque surfaces the image is the same:
// a fragment that loses the depth test is never seen, so shading it is wasted work. This is a
// visibility buffer (deferred shading): only each pixel's final winner is shaded. It is not
// early z, which tests depth before the fragment shader but still shades every fragment that
// passes when it is drawn, later overwritten ones included.
#pragma once

#include "common/render_options.h"
#include "raster/assemble.h"
#include "raster/bin.h"
#include "raster/clip.h"
#include "raster/rasterize.h"
#include "raster/setup.h"
#include "raster/viewport.h"
#include "raster/zbuffer.h"
