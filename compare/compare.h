// compare.h: `rayster compare` without the command line: two AOV sets in, classes,
// statistics, the gate's verdict and the worst pixels out (run_compare); then every map, the
// crops, report.json and report.html written into a folder (report.h).
//
// Read in this order: tolerances.h (the numbers), classify.h (the classes), color_stats.h and
// terms.h (the colour difference, whole and by lighting term), this file (the gate), maps.h
// and report.h (what a person sees), mutations.h (how the gate is shown to fail).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "compare/classify.h"
#include "compare/color_stats.h"
#include "compare/depth_precision.h"
#include "compare/mutations.h"
#include "compare/terms.h"
#include "compare/tolerances.h"

namespace rayster::compare {

// One of the two AOV sets.
struct AovSet {
  std::string label;                // "ray caster", "rasterizer", or the file's name
  std::string source;               // how it was made: a command line, or the file's path
  const Framebuffer* fb = nullptr;  // the AOVs (required)
  const Frame* frame = nullptr;     // scene mode: the frame it was rendered with
  const HitBuffer* hits = nullptr;  // scene mode: its visibility buffer (barycentrics)
  std::string explain;              // command to explain a pixel, before " --explain X,Y"
};

// A difference between the renderers that is known and documented, by design (a GL pair,
// gl_differences.h): what it is, why, and how many pixels it accounts for.
struct KnownDifference {
  std::string key;   // "vertex_snapping", "flat_provoking_vertex", ...
  std::string what;  // one sentence for the report
  std::size_t pixels = 0;
};

struct CompareInput {
  std::string mode;                    // "scene" or "files"
  std::string scene;                   // what the scene is ("" in file mode without --scene)
  std::string shading = "unknown";     // flat, gouraud, phong (file mode: as given, or unknown)
  std::string interp = "perspective";  // the rasterizer's interpolation
  AovSet a, b;
  const Frame* geometry = nullptr;     // for the tie classes (scene mode, or --scene)
  const Mutation* mutation = nullptr;  // --mutate
  float color_scale = 0.0f;            // colour heat map full scale (0: the largest difference)
  int threads = 0;
  std::vector<KnownDifference> known;  // by-design differences (a GL pair), shown in the report
};

// One condition of the gate.
struct Check {
  std::string name;  // "mismatches", "edge ties", ...
  std::string rule;  // "<= 0 pixels", "<= 0.2% of covered pixels", ...
  double value = 0.0, limit = 0.0;
  bool pass = true;
};

// A pixel worth looking at: a mismatch, a tie, or one of the largest colour differences.
struct WorstPixel {
  ivec2 p{0};
  Detail detail = Detail::SameTriangle;
  std::string why;     // "largest colour difference 0.0123", "mismatch: other object in front"
  double score = 0.0;  // how bad, within its group
};

struct MutationOutcome {
  bool detected = false;  // compare reported it as disagreement with the expected class
  std::string observed;   // what compare saw, in words
};

struct CompareResult {
  Classification classes;
  ColorDifference color;
  // The colours on the coplanar ties (two coincident triangles, each renderer shading its
  // own): the gate passes those ties only when these are within the colour bound.
  ColorStats coplanar_color;
  std::optional<TermDifference> terms;  // scene mode only
  // Whether a z-buffer could separate the depths seen (with a camera: scene mode, --scene).
  std::optional<DepthPrecision> depth_precision;
  std::vector<Check> checks;
  bool agree = false;  // every check passes
  std::vector<WorstPixel> worst;
  std::optional<MutationOutcome> mutation;
  // Milliseconds: the gate's numbers (classify + color: the "core" of docs/performance.md),
  // the per-pixel colour map with the worst pixels, and the per-term re-shading.
  double classify_ms = 0.0, color_ms = 0.0, details_ms = 0.0, terms_ms = 0.0;
};

// Classifies, measures, gates. Throws InputError for inputs that cannot be compared (sizes
// differ, IDs that are not in the scene).
CompareResult run_compare(const CompareInput& in, const Tolerances& tol = kTolerances);

// How many pixels of each group the report enlarges.
inline constexpr int kWorstMismatches = 3, kWorstTies = 2, kWorstColors = 3;
// The worst pixels, spread out (no two closer than a crop's half-width).
std::vector<WorstPixel> worst_pixels(const Classification& classes, const ColorDifference& color);

// Exit codes of `rayster compare` (bad input is common's kExitBadInput, 2).
inline constexpr int kExitAgree = 0;
inline constexpr int kExitDisagree = 1;

}  // namespace rayster::compare
