// render_options.h: the choices a render makes that the scene file does not (command-line flags).
#pragma once

#include <string>

namespace rayster {

// Interpolation modes, named as the seed names them (docs/conventions.md, "Shading").
enum class ShadingMode {
  Flat,     // one colour per triangle: face normal, lit once at the centroid
  Gouraud,  // "Old pipeline": the vertex shader lights each vertex; colours are interpolated
  Phong,    // "Programmable pipeline": normals are interpolated; the fragment shader lights
};

// How the rasterizer interpolates varyings across a triangle (the ray caster is always
// perspective-correct: its barycentrics are found on the triangle itself).
enum class Interpolation {
  Perspective,  // weights divided by w, then renormalized: correct
  Affine,       // weights linear in screen space: the artifact the seed warns about
};

enum class CullMode { None, Back };  // OpenGL's default is no culling

// Deliberate mistakes, for teaching and for proving that the compare gate can fail
// (docs/compare.md, "mutation catalogue"). All off in a normal render.
struct Mutations {
  bool pixel_corner_rays = false;  // ray caster: rays through pixel corners (x, y), not centres
  bool no_near_clip = false;       // ray caster: rays start at the eye (tnear = 0), not at near
};

// Which code renders the image (--path): the fast one (tiles, packets, vectors; the default)
// or the reference one, written as the lectures' slides read (raster/reference.cpp,
// raycast/reference.cpp), which the tests prove gives the same hits.
enum class RenderPath { Fast, Reference };

// The choices every stage reads from the Frame (frame.options), in both renderers.
struct RenderOptions {
  ShadingMode shading = ShadingMode::Phong;
  Interpolation interp = Interpolation::Perspective;
  CullMode cull = CullMode::None;
  int threads = 0;  // worker threads, every parallel loop of the render; 0 = one per core
  RenderPath path = RenderPath::Fast;
  Mutations mutations;
};

// What a renderer's outer loop keeps and writes: the same two choices in both renderers
// (raster::RasterOptions and raycast::RaycastOptions are made of these and their own).
struct OutputOptions {
  bool keep_hits = true;  // keep the image's visibility buffer (the renderer's hits())
  bool aovs = true;       // every AOV; false: the colour only (Framebuffer::has_aovs)
};

std::string to_string(ShadingMode m);    // "flat", "gouraud", "phong"
std::string to_string(Interpolation i);  // "perspective", "affine"
std::string to_string(CullMode c);       // "none", "back"
std::string to_string(RenderPath p);     // "fast", "reference"

}  // namespace rayster
