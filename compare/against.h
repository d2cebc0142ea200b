// against.h: `rayster compare SCENE --against IMAGE`: grading an image made by another
// renderer (a student's) against Rayster's own render of the same scene (docs/grading.md).
//
// IMAGE is whatever the other renderer writes, judged by what it carries:
//   aovs        an OpenEXR file with Rayster's AOV channels (R G B A Z objectID primID, N.*
//               optional): the full classification of run_compare, Rayster's render as side a
//               (with its frame and hits), the image as side b, ties checked against the
//               scene's triangles, the usual gate.
//   colour      anything else OpenImageIO reads with at least R, G, B: visibility is judged
//               from Rayster's own AOVs. A pixel whose colour differs by more than one level
//               (1/255; an 8-bit image is compared with Rayster's colour rounded to 8 bits, so
//               one level of rounding is not an error) is a tie where Rayster's 3x3
//               neighbourhood holds another surface (a silhouette, or a triangle edge inside
//               an object: a correct renderer may differ there by a pixel's coverage), and a
//               mismatch everywhere else. The gate: no mismatch, and ties within the
//               fractions of compare/tolerances.h.
//
// Then the diagnosis, in a student's words: the mutation catalogue's signatures (the image
// each deliberate mistake of compare/mutations.h makes on this very scene, rendered by
// Rayster) that the image reproduces, and the kinds of difference the classes found.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/frame.h"
#include "common/framebuffer.h"
#include "common/hit.h"
#include "common/scene.h"
#include "compare/compare.h"
#include "compare/mutations.h"
#include "compare/tolerances.h"

namespace rayster::compare {

// The image being graded.
struct GradedImage {
  std::string path;
  bool has_aovs = false;   // Z, objectID and primID present: the full classification
  bool eight_bit = false;  // stored as 8-bit integers: compared at 8-bit precision
  Framebuffer fb;          // colour always (alpha 1 if the file has none); AOVs when has_aovs
};

// Reads IMAGE; throws InputError (path, what is wrong) for a file OpenImageIO cannot read or
// one without three colour channels.
GradedImage read_graded_image(const std::string& path);

// Rayster's render of the scene: a renderer's frame, hits and framebuffer (with AOVs).
struct Reference {
  std::string renderer;  // "raycast" or "raster"
  std::unique_ptr<Frame> frame;
  HitBuffer hits;
  Framebuffer fb;
};
// Renders `scene` (which must outlive the result) with `renderer` ("raycast": Embree in its
// robust mode, as compare's scene mode runs it; "raster"), under `mutation` if not null (the
// mutation's own renderer then, whatever `renderer` says).
Reference render_reference(const Scene& scene, const RenderOptions& options,
                           std::string_view renderer, const Mutation* mutation = nullptr);

// One line of the diagnosis.
struct Finding {
  std::string key;    // a catalogue mutation's name, or a kind: "coverage_missing", ...
  std::string words;  // what it looks like and what to check, for the student
  std::size_t pixels = 0;
  bool catalogue = false;   // a mutation's signature matched
  double explained = 0.0;   // catalogue: share of the image's differing pixels it explains
  double reproduced = 0.0;  // catalogue: share of the mutation's own differences reproduced
};

// The per-pixel verdict of the colour mode (and of the AOV mode, from its classes).
enum class Verdict : std::uint8_t { Agree, EdgeTie, SilhouetteTie, Mismatch };

struct GradePixel {
  ivec2 p{0};
  std::string why;      // "mismatch: background where the scene has a surface", ...
  vec3 rayster{0.0f};   // Rayster's colour there
  vec3 image{0.0f};     // the graded image's
  std::string explain;  // the command that explains the pixel in Rayster
};

struct GradeResult {
  std::string mode;  // "aovs", "colour, 8-bit" or "colour, float"
  bool pass = false;
  int width = 0, height = 0;
  std::size_t covered = 0;  // pixels with a surface in Rayster's render (colour mode), or either
  std::size_t agree = 0, edge_ties = 0, silhouette_ties = 0, mismatches = 0;
  std::size_t ties_allowed = 0;                                            // per tie class
  std::size_t coverage_missing = 0, coverage_extra = 0, wrong_colour = 0;  // colour mode kinds
  double max_levels = 0.0;  // largest colour difference anywhere, in 1/255 levels
  ivec2 max_at{-1, -1};
  std::vector<Verdict> verdict;       // per pixel
  std::vector<Check> checks;          // the gate
  std::optional<CompareResult> full;  // aovs mode: run_compare's result
  std::vector<Finding> diagnosis;     // catalogue matches first, then the kinds
  std::vector<GradePixel> worst;
};

struct GradeInput {
  const Reference* reference = nullptr;  // Rayster's correct render
  const GradedImage* image = nullptr;
  std::string scene;         // the scene's path ("" = the built-in default scene)
  std::string shading;       // as given to the student
  std::string as;            // "raycast", "raster" or "" (the kind of renderer the student wrote)
  std::string explain_base;  // "rayster raycast SCENE --shading S --size WxH" (before --explain)
  // Rayster's render under a catalogue mutation (colour only is used); null: no catalogue.
  std::function<Framebuffer(const Mutation&)> render_mutated;
  int threads = 0;
};

// A catalogue mutation's signature matches when the image reproduces at least this share of
// the pixels where the mutation changes Rayster's render, and the mutation explains at least
// this share of the pixels where the image differs from it (docs/grading.md, "Diagnosis").
inline constexpr double kSignatureReproduced = 0.6;
inline constexpr double kSignatureExplained = 0.5;

// Classifies, gates, diagnoses. The image must be the reference's size.
GradeResult grade(const GradeInput& in, const Tolerances& tol = kTolerances);

// What is printed on stdout (and is the report's text).
std::string grade_text(const GradeInput& in, const GradeResult& r);
// against.json's content.
nlohmann::json grade_json(const GradeInput& in, const GradeResult& r);
// Writes into `dir` (which must exist): against.json, rayster.png (Rayster's render) and
// against.png (the image's pixels, ties yellow, mismatches red); in aovs mode also the full
// compare report (report.html, ...). Every file atomically.
void write_grade(const GradeInput& in, const GradeResult& r, const std::string& dir);

}  // namespace rayster::compare
