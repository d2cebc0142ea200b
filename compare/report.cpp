#include "compare/report.h"

#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <fmt/core.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "common/image_io.h"
#include "common/tiles.h"
#include "compare/maps.h"

namespace rayster::compare {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json finite_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string percent(std::size_t n, std::size_t total) {
  if (total == 0) return "0%";
  const double p = 100.0 * double(n) / double(total);
  return n == 0 ? "0%" : p >= 0.01 ? fmt::format("{:.2f}%", p) : fmt::format("{:.2g}%", p);
}

std::string object_name(const CompareInput& in, int object) {
  if (object < 0) return "background";
  const Frame* f = in.geometry ? in.geometry : in.a.frame;
  if (f && std::size_t(object) < f->scene->objects.size())
    return f->scene->objects[std::size_t(object)].name;
  return "";
}

json pixel_json(const CompareInput& in, const Framebuffer& fb, ivec2 p) {
  const std::size_t i = fb.index(p.x, p.y);
  const vec4 c = fb.color[i];
  return {{"object", fb.object_id[i]},
          {"object_name", object_name(in, fb.object_id[i])},
          {"prim", fb.prim_id[i]},
          {"depth", finite_or_null(fb.z[i])},
          {"color", {c.x, c.y, c.z, c.w}}};
}

std::string crop_file(std::size_t k) {
  return fmt::format("crops/worst-{}.png", k + 1);
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string css_color(vec3 c) {
  return fmt::format("rgb({},{},{})", int(std::lround(c.x * 255)), int(std::lround(c.y * 255)),
                     int(std::lround(c.z * 255)));
}

void write_text(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw std::runtime_error("write failed");
  });
}

std::string verdict_words(const CompareResult& r) {
  if (r.agree) return "AGREE: every check within its tolerance";
  if (r.depth_precision && r.depth_precision->limits())
    return "DISAGREE: " + describe(*r.depth_precision);
  return "DISAGREE";
}

json color_stats_json(const ColorStats& s) {
  return {{"pixels", s.pixels},
          {"max", s.max},
          {"max_8bit_levels", s.max * 255.0},
          {"max_at", {s.max_at.x, s.max_at.y}},
          {"rms", s.rms},
          {"psnr_db", finite_or_null(s.psnr_db)},
          {"over_bound", s.over_bound},
          {"nonfinite", s.nonfinite}};
}

std::string pixel_summary(const CompareInput& in, const Framebuffer& fb, ivec2 p) {
  const std::size_t i = fb.index(p.x, p.y);
  if (fb.object_id[i] < 0) return "background";
  const vec4 c = fb.color[i];
  return fmt::format("object {} ({}) triangle {}, depth {:.7g}, colour ({:.4f}, {:.4f}, {:.4f})",
                     fb.object_id[i], object_name(in, fb.object_id[i]), fb.prim_id[i], fb.z[i], c.x,
                     c.y, c.z);
}

}  // namespace

std::string explain_command(const AovSet& side, ivec2 p) {
  if (side.explain.empty()) return "";
  return fmt::format("{} --explain {},{}", side.explain, p.x, p.y);
}

json report_json(const CompareInput& in, const CompareResult& r, const Tolerances& tol) {
  const Classification& c = r.classes;
  json classes = json::object(), details = json::object();
  for (int k = 0; k < kClassCount; ++k)
    classes[std::string(key(PixelClass(k)))] = c.class_counts[std::size_t(k)];
  for (int k = 0; k < kDetailCount; ++k)
    details[std::string(key(Detail(k)))] = c.detail_counts[std::size_t(k)];
  const ColorStats& s = r.color.stats;
  json checks = json::array();
  for (const Check& k : r.checks)
    checks.push_back({{"name", k.name},
                      {"rule", k.rule},
                      {"value", finite_or_null(k.value)},
                      {"limit", k.limit},
                      {"pass", k.pass}});
  json worst = json::array();
  for (std::size_t k = 0; k < r.worst.size(); ++k) {
    const WorstPixel& w = r.worst[k];
    const std::size_t i = std::size_t(w.p.y) * std::size_t(c.width) + std::size_t(w.p.x);
    json explain = json::array();
    for (const AovSet* side : {&in.a, &in.b})
      if (!side->explain.empty()) explain.push_back(explain_command(*side, w.p));
    worst.push_back(
        {{"x", w.p.x},
         {"y", w.p.y},
         {"class", std::string(key(class_of(w.detail)))},
         {"detail", std::string(key(w.detail))},
         {"why", w.why},
         {"depth_rel", c.depth_rel[i] >= 0.0f ? finite_or_null(c.depth_rel[i]) : json(nullptr)},
         {"distance_px", c.distance_px[i] >= 0.0f ? json(c.distance_px[i]) : json(nullptr)},
         {"color_diff", static_cast<const float*>(r.color.per_pixel.localpixels())[i]},
         {"a", pixel_json(in, *in.a.fb, w.p)},
         {"b", pixel_json(in, *in.b.fb, w.p)},
         {"crop", crop_file(k)},
         {"explain", explain}});
  }
  json terms = {{"available", r.terms.has_value()}};
  if (r.terms) {
    json list = json::array();
    for (std::size_t t = 0; t < r.terms->names.size(); ++t)
      list.push_back({{"term", r.terms->names[t]},
                      {"light", r.terms->light[t] >= 0 ? json(r.terms->light[t]) : json(nullptr)},
                      {"max", r.terms->max[t]},
                      {"rms", r.terms->rms[t]}});
    terms["terms"] = list;
  } else {
    terms["why"] = "per-term maps need the hits' barycentrics: scene mode only";
  }
  json j = {{"tool", "rayster compare"},
            {"verdict", r.agree ? "agree" : "disagree"},
            {"exit_code", r.agree ? kExitAgree : kExitDisagree},
            {"mode", in.mode},
            {"scene", in.scene},
            {"shading", in.shading},
            {"interp", in.interp},
            {"size", {c.width, c.height}},
            {"a", {{"label", in.a.label}, {"source", in.a.source}}},
            {"b", {{"label", in.b.label}, {"source", in.b.source}}},
            {"geometry_checked", c.geometry_checked},
            {"versions",
             {{"rayster", RAYSTER_VERSION},
              {"openimageio", OIIO_VERSION_STRING},
              {"embree", RTC_VERSION_STRING}}},
            {"tolerances", to_json(tol)},
            {"pixels", c.pixel_count()},
            {"covered_pixels", c.covered},
            {"classes", classes},
            {"details", details},
            {"depth",
             {{"max_rel_same_triangle", c.max_depth_rel_agree},
              {"max_tolerance_used", c.max_depth_usage}}},
            {"tie_distance_max_px", c.max_tie_distance_px},
            {"color", color_stats_json(s)},
            {"coplanar_color", color_stats_json(r.coplanar_color)},
            {"depth_precision", r.depth_precision ? to_json(*r.depth_precision) : json(nullptr)},
            {"terms", terms},
            {"checks", checks},
            {"worst_pixels", worst},
            {"timing_ms",
             {{"classify", r.classify_ms},
              {"color", r.color_ms},
              {"core", r.classify_ms + r.color_ms},
              {"per_pixel_and_worst", r.details_ms},
              {"terms", r.terms_ms}}}};
  json known = json::array();
  for (const KnownDifference& k : in.known)
    known.push_back({{"key", k.key}, {"what", k.what}, {"pixels", k.pixels}});
  j["known_differences"] = known;
  if (in.mutation) {
    j["mutation"] = {{"name", in.mutation->name},
                     {"renderer", in.mutation->renderer},
                     {"change", in.mutation->change},
                     {"expected", to_string(in.mutation->expected)},
                     {"detected", r.mutation && r.mutation->detected},
                     {"observed", r.mutation ? r.mutation->observed : ""}};
  } else {
    j["mutation"] = nullptr;
  }
  return j;
}

namespace {

std::string html_page(const CompareInput& in, const CompareResult& r, const Tolerances& tol,
                      bool have_terms) {
  const Classification& c = r.classes;
  const ColorStats& s = r.color.stats;
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  h += fmt::format("<title>rayster compare: {}</title>\n", html_escape(verdict_words(r)));
  h += R"(<style>
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:2em auto;max-width:1400px;padding:0 1em;color:#222;background:#fafafa}
h1{font-size:1.5em} h2{font-size:1.2em;margin-top:2em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:.5em 0} td,th{border:1px solid #ccc;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eee} td.n{text-align:right;font-variant-numeric:tabular-nums}
.verdict{padding:.6em 1em;font-size:1.2em;font-weight:bold;border-radius:4px;display:inline-block}
.agree{background:#d8f5d8;color:#145214} .disagree{background:#fadada;color:#7a1010}
.pass{color:#145214} .fail{color:#a01010;font-weight:bold}
.sw{display:inline-block;width:1em;height:1em;border:1px solid #555;vertical-align:middle}
img{max-width:100%;image-rendering:pixelated;border:1px solid #999}
pre{background:#eee;padding:.4em .6em;overflow-x:auto;margin:.2em 0}
.note{color:#555;max-width:60em} figure{margin:1em 0} figcaption{color:#555;max-width:60em}
</style></head><body>
)";
  h += fmt::format("<h1>rayster compare: {} vs {}</h1>\n", html_escape(in.a.label),
                   html_escape(in.b.label));
  h += fmt::format("<p class=\"verdict {}\">{}</p>\n", r.agree ? "agree" : "disagree",
                   html_escape(verdict_words(r)));
  if (in.mutation) {
    const bool caught = r.mutation && r.mutation->detected;
    h += fmt::format(
        "<p class=\"verdict {}\">mutation <code>{}</code> ({}): expected {}; {}</p>\n"
        "<p class=\"note\">{}<br>{}</p>\n",
        caught ? "agree" : "disagree", html_escape(in.mutation->name),
        html_escape(in.mutation->renderer), html_escape(to_string(in.mutation->expected)),
        caught ? "caught" : "NOT caught", html_escape(in.mutation->change),
        html_escape(r.mutation ? r.mutation->observed : ""));
  }

  if (!in.known.empty()) {
    h += "<h2>Known differences (by design)</h2>\n<p class=\"note\">OpenGL differs from Rayster's "
         "renderers in these documented ways (docs/gl.md); the classes below already allow for "
         "them.</p>\n"
         "<table><tr><th>difference</th><th>pixels</th><th>what it is</th></tr>\n";
    for (const KnownDifference& k : in.known)
      h += fmt::format("<tr><td><code>{}</code></td><td>{}</td><td>{}</td></tr>\n",
                       html_escape(k.key), k.pixels, html_escape(k.what));
    h += "</table>\n";
  }

  // Inputs.
  h += "<h2>Inputs</h2>\n<table>\n";
  auto row = [&](std::string_view k, std::string_view v) {
    h += fmt::format("<tr><th>{}</th><td>{}</td></tr>\n", html_escape(k), html_escape(v));
  };
  row("mode", in.mode == "scene" ? "scene: both renders made in this run"
                                 : "files: two AOV files made earlier");
  row("scene", in.scene.empty() ? "(none given: ties by the image-based rules)" : in.scene);
  row("size", fmt::format("{}x{}", c.width, c.height));
  row("shading", in.shading);
  row("interpolation (rasterizer)", in.interp);
  row(fmt::format("a: {}", in.a.label), in.a.source);
  row(fmt::format("b: {}", in.b.label), in.b.source);
  row("versions", fmt::format("rayster {}, OpenImageIO {}, Embree {}", RAYSTER_VERSION,
                              OIIO_VERSION_STRING, RTC_VERSION_STRING));
  h += "</table>\n";

  // The gate.
  h += "<h2>Checks (the "
       "gate)</h2>\n<table><tr><th>check</th><th>value</th><th>rule</th><th></th></tr>\n";
  for (const Check& k : r.checks) {
    const std::string value = k.name.find("ties") != std::string::npos
                                  ? fmt::format("{:.4g}%", k.value * 100.0)
                                  : fmt::format("{:.4g}", k.value);
    h += fmt::format(
        "<tr><td>{}</td><td class=\"n\">{}</td><td>{}</td><td class=\"{}\">{}</td></tr>\n",
        html_escape(k.name), value, html_escape(k.rule), k.pass ? "pass" : "fail",
        k.pass ? "pass" : "FAIL");
  }
  h += "</table>\n";

  // Classes.
  h += fmt::format(
      "<h2>Classes</h2>\n<p class=\"note\">{} pixels, {} with a surface in at least one image. "
      "{}</p>\n",
      c.pixel_count(), c.covered,
      c.geometry_checked
          ? "Ties were checked against the scene's triangles (shared vertices by index and "
            "position, distances in pixels after projection and near/far clipping)."
          : "No scene was given: ties were decided by the image-based rules of docs/compare.md, "
            "which cannot tell a tie from a one-pixel shift.");
  h += "<table><tr><th></th><th>class</th><th>kind</th><th>pixels</th><th>of all</th></tr>\n";
  for (int k = 0; k < kDetailCount; ++k) {
    const Detail d = Detail(k);
    if (c.geometry_checked && d == Detail::NearbyTriangle) continue;
    if (!c.geometry_checked &&
        (d == Detail::SharedEdge || d == Detail::SharedVertex || d == Detail::Coplanar))
      continue;
    h += fmt::format(
        "<tr><td><span class=\"sw\" style=\"background:{}\"></span></td><td>{}</td><td>{}</td>"
        "<td class=\"n\">{}</td><td class=\"n\">{}</td></tr>\n",
        css_color(detail_color(d)), name(class_of(d)), name(d), c.count(d),
        percent(c.count(d), c.pixel_count()));
  }
  h += "</table>\n";
  h += fmt::format(
      "<p class=\"note\">Largest relative depth difference on agreeing pixels: {:.3g}, "
      "{:.0f}% of the depth tolerance there. Largest distance of a tie from its edge (or "
      "between a shading tie's two points): {:.3g} px (tolerances {:g} and {:g} px).</p>\n",
      c.max_depth_rel_agree, 100.0 * c.max_depth_usage, c.max_tie_distance_px, tol.edge_tie_px,
      tol.silhouette_px);

  // Colour.
  h += "<h2>Colour difference over agreeing pixels</h2>\n<table>\n";
  row("pixels compared", fmt::format("{}", s.pixels));
  row("max |a - b| (any channel)", fmt::format("{:.4g} = {:.4g} 8-bit levels, at ({}, {})", s.max,
                                               s.max * 255.0, s.max_at.x, s.max_at.y));
  row("RMS", fmt::format("{:.4g}", s.rms));
  row("PSNR",
      std::isfinite(s.psnr_db) ? fmt::format("{:.2f} dB", s.psnr_db) : "infinite (identical)");
  row("pixels over the bound", fmt::format("{} (bound {:.4g})", s.over_bound, tol.max_color_diff));
  h += "</table>\n";
  if (c.count(PixelClass::CoplanarTie) > 0) {
    const ColorStats& cs = r.coplanar_color;
    h += fmt::format(
        "<p class=\"note\">Coplanar ties ({} pixels): two coincident triangles, each renderer "
        "shading the one it found. They pass the gate only if their colours agree within the "
        "bound: max |a - b| {:.4g} = {:.4g} 8-bit levels at ({}, {}), RMS {:.4g}.</p>\n",
        cs.pixels, cs.max, cs.max * 255.0, cs.max_at.x, cs.max_at.y, cs.rms);
  }
  if (r.terms) {
    h += "<table><tr><th>term</th><th>max |a - b|</th><th>RMS</th></tr>\n";
    for (std::size_t t = 0; t < r.terms->names.size(); ++t)
      h += fmt::format(
          "<tr><td>{}</td><td class=\"n\">{:.4g}</td><td class=\"n\">{:.4g}</td></tr>\n",
          html_escape(r.terms->names[t]), r.terms->max[t], r.terms->rms[t]);
    h += "</table>\n";
  } else {
    h += "<p class=\"note\">Per-term maps need each hit's barycentrics, which AOV files do not "
         "store: run <code>rayster compare SCENE</code> (scene mode) for them.</p>\n";
  }

  if (r.depth_precision) {
    const DepthPrecision& p = *r.depth_precision;
    const auto pct = [&](std::size_t n) { return percent(n, p.covered); };
    h += "<h2>Depth precision</h2>\n";
    h += fmt::format("<p class=\"{}\">{}</p>\n", p.limits() ? "fail" : "note",
                     html_escape(describe(p)));
    h += "<table>\n";
    row("near, far, far/near", fmt::format("{:g}, {:g}, {:.3g}", p.near, p.far, p.ratio));
    row("visible eye depths", fmt::format("{:.6g} .. {:.6g}", p.nearest, p.farthest));
    row("window depth rounds to 1 (the cleared far value)",
        fmt::format("{} of {} covered pixels ({})", p.at_far, p.covered, pct(p.at_far)));
    row("two surfaces on one window depth", fmt::format("{} pixels ({})", p.merged, pct(p.merged)));
    row("mismatches explained", fmt::format("{} of {}", p.explained, p.mismatches));
    row("one float step of window depth at the farthest depth",
        std::isfinite(p.step_rel_at_farthest)
            ? fmt::format("{:.3g} of the depth", p.step_rel_at_farthest)
            : std::string("none left (window depth is 1)"));
    h += "</table>\n<p class=\"note\">The rasterizer keeps window depth z_w = (z_ndc + 1) / 2 "
         "as a float; for a perspective projection it is about 1 - near / d far from the eye, so "
         "a large far/near ratio crowds every distant depth into the last float values below 1 "
         "(lecture 04). The ray caster compares eye depths and has no such limit.</p>\n";
  }

  // Images.
  auto figure = [&](const char* file, const char* caption) {
    h += fmt::format(
        "<figure><a href=\"{0}\"><img src=\"{0}\" "
        "alt=\"{0}\"></a><figcaption>{1}</figcaption></figure>\n",
        file, caption);
  };
  h += "<h2>Renders</h2>\n";
  figure("renders.png", "a (left) and b (right), as the renderers write them (a.png, b.png).");
  h += "<h2>Maps</h2>\n";
  figure("classes.png",
         "Visibility classes over a dimmed render of a. Agreeing pixels show the dimmed render; "
         "every other pixel is painted in its class's colour (legend below the image and in the "
         "table above). Ties are expected only along shared edges and outlines, as single pixels; "
         "any mismatch colour fails the gate.");
  figure("depth.png",
         "Eye depth of a (left) and b (right) on one scale, spread over the depths visible in "
         "either image (the colour bar gives them in scene units): bright is near, dark far, "
         "grey background. Where one image has a surface and the other none, or another "
         "surface, the two panels differ.");
  figure(
      "depth_diff.png",
      "Relative eye-depth difference where both images have a surface, on a log scale from "
      "1e-9 to 1, the depth tolerance marked on the bar. Agreeing surfaces sit at the bottom of "
      "the scale (floating-point noise); a bright pixel is a depth mismatch or another surface.");
  figure("color_diff.png",
         "Colour difference on agreeing pixels: max over R, G, B of |a - b|. By default on a log "
         "scale from 1e-8 to 1, so that float noise (around 1e-7), a difference you could see "
         "(1/255 and up, the gate's bound is marked on the bar) and agreement (black) all show; "
         "--color-scale X draws it linearly from 0 to X instead.");
  if (have_terms)
    figure(
        "terms.png",
        "The colour difference split by lighting term and light (emission, global ambient, and "
        "each light's ambient, diffuse, specular), re-shaded from each renderer's hits, plus "
        "the texture lookup. It tells which part of the lighting equation the difference is in.");

  // Worst pixels.
  h += "<h2>Worst pixels</h2>\n";
  if (r.worst.empty())
    h += "<p class=\"note\">Every pixel agrees and no colour differs: nothing to enlarge.</p>\n";
  for (std::size_t k = 0; k < r.worst.size(); ++k) {
    const WorstPixel& w = r.worst[k];
    h += fmt::format("<h3>({}, {}): {}</h3>\n", w.p.x, w.p.y, html_escape(w.why));
    h += fmt::format("<p>a ({}): {}<br>b ({}): {}</p>\n", html_escape(in.a.label),
                     html_escape(pixel_summary(in, *in.a.fb, w.p)), html_escape(in.b.label),
                     html_escape(pixel_summary(in, *in.b.fb, w.p)));
    figure(crop_file(k).c_str(),
           "a, b, classes and colour difference, enlarged; the pixel outlined.");
    for (const AovSet* side : {&in.a, &in.b})
      if (!side->explain.empty())
        h += fmt::format("<pre>{}</pre>\n", html_escape(explain_command(*side, w.p)));
  }

  // Tolerances.
  h += "<h2>Tolerances</h2>\n<p class=\"note\">From compare/tolerances.h; docs/compare.md "
       "justifies each.</p>\n<pre>";
  h += html_escape(to_string(tol));
  h += "</pre>\n<p class=\"note\">Every number on this page is also in <a "
       "href=\"report.json\">report.json</a>.</p>\n";
  h += "</body></html>\n";
  return h;
}

}  // namespace

namespace {

// Every image of the report. Each is made and encoded in its own task (OpenImageIO encodes a
// PNG on one thread); the crops wait for the layers they are cut from.
void write_images(const CompareInput& in, const CompareResult& r, const fs::path& out,
                  const Tolerances& tol) {
  std::error_code ec;
  const int f = font_size_for(r.classes.height);
  auto path = [&](const std::string& name) { return (out / name).string(); };
  const HeatScale scale = HeatScale::from_option(in.color_scale);
  if (!r.terms) fs::remove(out / "terms.png", ec);  // not from an earlier scene-mode run

  OIIO::ImageBuf ra, rb, classes, heat;
  tbb::task_group images;
  auto finish = [&] {
    try {
      images.wait();
    } catch (...) {
      // The first failure is the one reported.
    }
  };
  try {
    images.run([&] { write_png(*in.a.fb, path("a.png"), true); });
    images.run([&] { write_png(*in.b.fb, path("b.png"), true); });
    images.run([&] { write_map(depth_difference_map(r.classes, tol, f), path("depth_diff.png")); });
    images.run([&] {
      write_map(
          eye_depth_map({in.a.fb, in.b.fb},
                        {fmt::format("a: {}", in.a.label), fmt::format("b: {}", in.b.label)}, f),
          path("depth.png"));
    });
    images.run([&] {
      write_map(color_difference_map(r.color, r.classes, scale, tol, f), path("color_diff.png"));
    });
    if (r.terms)
      images.run(
          [&] { write_map(terms_grid(*r.terms, r.classes, scale, tol, f), path("terms.png")); });
    tbb::parallel_invoke([&] { ra = render_image(*in.a.fb); }, [&] { rb = render_image(*in.b.fb); },
                         [&] { classes = class_layer(*in.a.fb, r.classes); },
                         [&] { heat = heat_layer(r.color.per_pixel, 0, scale, r.classes); });
  } catch (...) {
    images.cancel();
    finish();
    throw;
  }
  images.run([&] {
    write_map(side_by_side({ra, rb},
                           {fmt::format("a: {}", in.a.label), fmt::format("b: {}", in.b.label)}, f),
              path("renders.png"));
  });
  images.run([&] { write_map(with_class_legend(classes, r.classes, f), path("classes.png")); });

  // Crops: a, b, classes and the colour difference (on the map's scale) around each pixel.
  const std::vector<OIIO::ImageBuf> panels{ra, rb, classes, heat};
  const std::vector<std::string> labels{"a: " + in.a.label, "b: " + in.b.label, "classes",
                                        "colour diff"};
  for (std::size_t k = 0; k < r.worst.size(); ++k) {
    images.run([&, k] {
      const WorstPixel& w = r.worst[k];
      write_map(
          crop_panels(panels, labels, w.p, fmt::format("({}, {}): {}", w.p.x, w.p.y, w.why), f),
          path(crop_file(k)));
    });
  }
  images.wait();
  // Crops from an earlier run into the same folder would be listed nowhere: remove them.
  for (std::size_t k = r.worst.size(); fs::exists(out / crop_file(k), ec); ++k)
    fs::remove(out / crop_file(k), ec);
}

}  // namespace

std::string write_report(const CompareInput& in, const CompareResult& r, const std::string& dir,
                         const Tolerances& tol) {
  const fs::path out(dir);
  std::error_code ec;
  fs::create_directories(out / "crops", ec);
  tbb::task_arena arena = render_arena(in.threads);
  arena.execute([&] { write_images(in, r, out, tol); });
  // The reports last: a page never points at an image that is not there yet.
  write_text((out / "report.json").string(), report_json(in, r, tol).dump(2) + "\n");
  const std::string html = (out / "report.html").string();
  write_text(html, html_page(in, r, tol, r.terms.has_value()));
  return html;
}

std::string summary_text(const CompareInput& in, const CompareResult& r,
                         const std::string& report) {
  const Classification& c = r.classes;
  const ColorStats& s = r.color.stats;
  std::string t = fmt::format("rayster compare: {} vs {}; {}{}, {}x{}\n", in.a.label, in.b.label,
                              in.scene.empty() ? "no scene" : in.scene,
                              in.shading == "unknown" ? "" : ", " + in.shading, c.width, c.height);
  for (int k = 0; k < kClassCount; ++k) {
    const PixelClass pc = PixelClass(k);
    std::string extra;
    if (pc == PixelClass::Mismatch && c.count(pc) > 0) {
      for (int d = 0; d < kDetailCount; ++d)
        if (class_of(Detail(d)) == pc && c.count(Detail(d)) > 0)
          extra += fmt::format("{}{} {}", extra.empty() ? "  (" : ", ", c.count(Detail(d)),
                               name(Detail(d)));
      extra += ")";
    }
    t += fmt::format("  {:<15}{:>9}  {:>7}{}\n", name(pc), c.count(pc),
                     percent(c.count(pc), c.pixel_count()), extra);
  }
  t += fmt::format(
      "  colour difference on agreeing pixels: max {:.3g} ({:.3g}/255), RMS {:.3g}, PSNR {}\n",
      s.max, s.max * 255.0, s.rms,
      std::isfinite(s.psnr_db) ? fmt::format("{:.1f} dB", s.psnr_db) : "inf");
  if (c.count(PixelClass::CoplanarTie) > 0)
    t += fmt::format("  colour on coplanar ties: max {:.3g} ({:.3g}/255)\n", r.coplanar_color.max,
                     r.coplanar_color.max * 255.0);
  if (r.depth_precision && (r.depth_precision->at_far > 0 || r.depth_precision->merged > 0) &&
      !r.depth_precision->limits())
    t += fmt::format("  depth precision: {}\n", describe(*r.depth_precision));
  for (const KnownDifference& k : in.known)
    t += fmt::format("  by design: {} ({} pixels): {}\n", k.key, k.pixels, k.what);
  t += fmt::format("  verdict: {}\n", verdict_words(r));
  for (const Check& k : r.checks)
    if (!k.pass) t += fmt::format("    failed: {} = {:.4g} (rule {})\n", k.name, k.value, k.rule);
  if (in.mutation && r.mutation)
    t += fmt::format("  mutation {}: expected {}: {} ({})\n", in.mutation->name,
                     to_string(in.mutation->expected),
                     r.mutation->detected ? "caught" : "NOT CAUGHT", r.mutation->observed);
  t += fmt::format("  report: {}\n", report);
  return t;
}

}  // namespace rayster::compare
