#include "compare/mutations.h"

#include <fmt/core.h>

#include <array>

#include "common/error.h"

namespace rayster::compare {

std::string_view to_string(Expected e) {
  switch (e) {
    case Expected::Shading:
      return "shading";
    case Expected::Coverage:
      return "coverage";
    case Expected::OtherObject:
      return "other object";
    case Expected::OtherTriangle:
      return "other triangle";
    case Expected::Depth:
      return "depth";
  }
  return "?";
}

namespace {

constexpr std::array<Mutation, 4> kCatalogue{{
    {"affine", "raster",
     "the rasterizer interpolates varyings affinely in screen space (--interp affine) instead of "
     "perspective-correctly",
     "visibility is untouched (every pixel still sees the same triangle at the same depth), but "
     "texture coordinates, eye-space points and normals are blended with the wrong weights: the "
     "checkerboard bends along each triangle's diagonal. Caught as a colour difference over "
     "agreeing pixels; the per-term maps put it in the texture term",
     Expected::Shading, "scenes/checker_plane.json", "RenderOptions::interp = Affine (raster)"},
    {"pixel-corner", "raycast",
     "the ray caster shoots its rays through the pixel's corner (x, y) instead of its centre "
     "(x + 0.5, y + 0.5): the image is shifted by half a pixel",
     "every silhouette moves by half a pixel, so a rim of pixels along every outline has a "
     "surface in one image and background in the other, too far from any edge to be a tie. "
     "Caught as coverage mismatches (and depth mismatches on sloped surfaces)",
     Expected::Coverage, "", "RenderOptions::mutations.pixel_corner_rays (raycast)"},
    {"no-depth-test", "raster",
     "the rasterizer draws without the depth test (--no-depth-test): the last triangle drawn "
     "wins, nearest or not",
     "wherever objects overlap on screen, the one later in the scene file covers the one in "
     "front of it: the seed's z-buffer without its \"if z > Z-buffer[i, j]\". Caught as "
     "mismatches of kind \"other object in front\" (and \"other triangle\" within one object)",
     Expected::OtherObject, "scenes/overlap.json", "raster::RasterOptions::depth_test = false"},
    {"no-near-clip", "raycast",
     "the ray caster starts its rays at the eye (tnear = 0) instead of at the near plane",
     "the rasterizer clips everything nearer than the near plane; the ray caster now sees it. "
     "The box that pokes through the near plane is closed again in the ray caster's image and "
     "cut open in the rasterizer's, which looks into it. Caught as mismatches of kind "
     "\"other triangle in front\" with depths below near",
     Expected::OtherTriangle, "scenes/near_crossing.json",
     "RenderOptions::mutations.no_near_clip (raycast)"},
}};

}  // namespace

std::span<const Mutation> mutation_catalogue() {
  return kCatalogue;
}

const Mutation& find_mutation(const std::string& name) {
  for (const Mutation& m : kCatalogue)
    if (m.name == name) return m;
  std::string names;
  for (const Mutation& m : kCatalogue)
    names += fmt::format("{}{}", names.empty() ? "" : ", ", m.name);
  throw InputError("", "--mutate", fmt::format("unknown mutation \"{}\" (known: {})", name, names));
}

MutatedOptions apply(const Mutation* m, const RenderOptions& base,
                     const raster::RasterOptions& raster_base) {
  MutatedOptions out{base, base, raster_base};
  // The ray caster is perspective-correct by construction; --interp is the rasterizer's.
  out.raycast.interp = Interpolation::Perspective;
  if (!m) return out;
  if (m->name == "affine") out.raster.interp = Interpolation::Affine;
  if (m->name == "pixel-corner") out.raycast.mutations.pixel_corner_rays = true;
  if (m->name == "no-depth-test") out.raster_only.depth_test = false;
  if (m->name == "no-near-clip") out.raycast.mutations.no_near_clip = true;
  return out;
}

std::string catalogue_text() {
  std::string s =
      "Mutation catalogue (docs/compare.md): rayster compare [SCENE] --mutate NAME --out DIR\n"
      "Without SCENE each mutation runs on its own scene. Each must make compare exit 1.\n";
  for (const Mutation& m : kCatalogue) {
    s += fmt::format(
        "\n{} ({}; caught as: {})\n  change: {}\n  lesson: {}\n  scene:  {}\n  run:    rayster "
        "compare --mutate {} --out out/{}\n  hook:   {}\n",
        m.name, m.renderer, to_string(m.expected), m.change, m.lesson,
        m.scene.empty() ? std::string("the built-in default scene") : std::string(m.scene), m.name,
        m.name, m.hook);
  }
  return s;
}

}  // namespace rayster::compare
