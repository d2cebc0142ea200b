// mutations.h: the mutation catalogue, deliberate mistakes in one renderer that `rayster
// compare --mutate NAME` must catch, each with the class it must be caught as. They prove
// that the gate can fail (tests/equivalence.cmake runs every one and expects exit code 1 and
// the expected class), and they are a lab for students: predict what the maps will show,
// then run it (docs/compare.md, "Mutation catalogue").
//
// A mutation only changes options the renderers already honour (RenderOptions,
// RenderOptions::mutations, raster::RasterOptions), never the compare logic.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "common/render_options.h"
#include "raster/options.h"

namespace rayster::compare {

// What compare must report for a mutation to count as caught.
enum class Expected {
  Shading,   // the colour difference over agreeing pixels exceeds its bound (visibility fine)
  Coverage,  // mismatch pixels of kind "coverage": a surface in one image, background in the other
  OtherObject,    // mismatch pixels of kind "other object in front"
  OtherTriangle,  // mismatch pixels of kind "other triangle in front" (same object)
  Depth,          // mismatch pixels of kind "depth": same triangle, different eye depth
};
std::string_view to_string(Expected e);  // "shading", "coverage", ...

struct Mutation {
  std::string_view name;      // --mutate NAME
  std::string_view renderer;  // "raycast" or "raster": the one that is changed
  std::string_view change;    // what is changed, in the lecture's words
  std::string_view lesson;    // what the maps show, and why
  Expected expected;          // how compare must classify it
  std::string_view scene;     // the scene it is demonstrated on (relative to the source tree)
  std::string_view hook;      // the renderer option it sets
};

// Every mutation, in catalogue order.
std::span<const Mutation> mutation_catalogue();
// The mutation called `name`; throws InputError (listing the names) when there is none.
const Mutation& find_mutation(const std::string& name);

// The options each renderer runs with under `m`.
struct MutatedOptions {
  RenderOptions raycast;
  RenderOptions raster;
  raster::RasterOptions raster_only;
};
MutatedOptions apply(const Mutation* m, const RenderOptions& base,
                     const raster::RasterOptions& raster_base);

// The catalogue as text (rayster compare --list-mutations).
std::string catalogue_text();

}  // namespace rayster::compare
