// terms_export.h: `--terms OUT.exr` of `rayster raycast` and `rayster raster`: the image split
// into the terms of the OpenGL lighting equation (seed: "Shading in OpenGL"; docs/conventions.md,
// "Shading"), one RGB layer per term, for lecture 10's decomposition figures.
//
//   emission | global_ambient | light<i>_ambient | light<i>_diffuse | light<i>_specular | texture
//
// Each term is what compare/terms.h re-shades a hit with (common's lighting_terms, where the
// shader program lights: flat at the centroid, Gouraud at the vertices then blended, Phong at
// the fragment): unclamped, already times att_i * spot_i, before the texture. With a texture
// the `texture` layer holds the texel GL_MODULATE multiplies by (1 where an object has none).
// So, per pixel, colour = clamp(sum of the terms) * texture. Background pixels are 0.
#pragma once

#include <string>
#include <vector>

#include "common/frame.h"
#include "common/hit.h"

namespace rayster::app {

// The layer names in file order, e.g. {"emission", "global_ambient", "light0_ambient", ...}.
std::vector<std::string> term_layer_names(const Frame& frame);

// Throws InputError unless `path` is a writable .exr name (called before rendering).
void check_terms_output(const std::string& path, const std::string& scene_path);

// Writes the terms of every hit as a float EXR with channels LAYER.R LAYER.G LAYER.B,
// atomically; the attribute "rayster:terms" lists each layer with its light's name.
void write_terms_exr(const Frame& frame, const HitBuffer& hits, const std::string& path);

}  // namespace rayster::app
