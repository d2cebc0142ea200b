// report.h: what `rayster compare` leaves in its output folder, and the summary it prints.
//
//   a.png, b.png       the two renders (8-bit, as the renderers write them)
//   renders.png        both side by side           classes.png     the classes, with a legend
//   depth.png          both eye depths, one scale   depth_diff.png  the eye-depth difference
//   color_diff.png     the colour difference
//   terms.png          the colour difference per lighting term and light (scene mode)
//   crops/worst-N.png  the worst pixels, enlarged
//   report.json        every number (counts per class, colour statistics, per-term maxima,
//                      tolerances, checks, verdict, inputs, versions, worst pixels)
//   report.html        one self-contained page for a person, images by relative path
//
// Every file is written atomically (common/image_io.h), report.html last.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "compare/compare.h"

namespace rayster::compare {

// report.json's content. `crops`: the crop file of each worst pixel (relative to the folder).
nlohmann::json report_json(const CompareInput& in, const CompareResult& r, const Tolerances& tol);

// Writes every file above into `dir` (which must exist). Returns the path of report.html.
std::string write_report(const CompareInput& in, const CompareResult& r, const std::string& dir,
                         const Tolerances& tol = kTolerances);

// The few lines printed on stdout: classes, colour difference, verdict, report path.
std::string summary_text(const CompareInput& in, const CompareResult& r,
                         const std::string& report_path);

// The two commands that explain pixel p in each renderer ("" where a side has none).
std::string explain_command(const AovSet& side, ivec2 p);

}  // namespace rayster::compare
