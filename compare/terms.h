// terms.h: the colour difference split by lighting term and by light (docs/conventions.md,
// "Shading"):
//
//   emission e_m | global ambient a_m * A_global | per light i: ambient, diffuse, specular
//   (each already times att_i * spot_i) | texture: the texel GL_MODULATE multiplies by
//
// Both renderers' hits are re-shaded term by term with common's lighting_terms, where the
// shader program lights (flat: the centroid with the face normal; Gouraud: each vertex, the
// terms then blended with the hit's weights; Phong: the fragment, with the interpolated
// normal renormalized), exactly as shading_explain.cpp explains one pixel. A term's map is
// max over R, G, B of |term_a - term_b| on the agreeing surface pixels. The terms are the
// unclamped contributions, before the clamp and before the texture; the texture term is
// |texel_a - texel_b|. So a term can differ where the final colour does not (clamped), and a
// shading change that moves only texture coordinates shows only in the texture term.
//
// Needs the hits (barycentrics), so it runs in scene mode only: an AOV file has no
// barycentrics (docs/compare.md, "File mode").
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <string>
#include <vector>

#include "common/frame.h"
#include "common/hit.h"
#include "compare/classify.h"

namespace rayster::compare {

struct TermDifference {
  std::vector<std::string> names;  // one per channel: "emission", "global ambient",
                                   // "light 0 ambient", ..., "texture" (if any textures)
  std::vector<int> light;          // per channel: the light index, or -1
  OIIO::ImageBuf per_pixel;        // one float channel per term
  std::vector<double> max;         // per term (computePixelStats)
  std::vector<double> rms;         // per term, over the agreeing surface pixels
};

TermDifference term_differences(const Frame& frame_a, const HitBuffer& hits_a, const Frame& frame_b,
                                const HitBuffer& hits_b, const Classification& classes,
                                int threads = 0);

// The terms of one hit, in TermDifference's channel order, RGB each (for tests and
// --explain-like checks): emission, global ambient, per light (ambient, diffuse, specular),
// then the texel if `with_texture`.
std::vector<vec3> hit_terms(const Frame& frame, const Hit& hit, bool with_texture);

}  // namespace rayster::compare
