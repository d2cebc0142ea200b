#include "compare/against.h"

#include <OpenImageIO/imagebuf.h>
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "common/image_io.h"
#include "compare/report.h"
#include "raster/raster.h"
#include "raycast/embree_scene.h"
#include "raycast/raycaster.h"

namespace rayster::compare {

namespace {

namespace fs = std::filesystem;

// What each catalogue mistake looks like, and what to check, in a student's words: for a
// student who wrote a rasterizer, and for one who wrote a ray caster.
struct StudentWords {
  std::string_view mutation, raster, raycast;
};
constexpr std::array<StudentWords, 4> kWords{{
    {"pixel-corner",
     "every outline is shifted by half a pixel towards the top left: your image is sampled at "
     "the pixel's corner (x, y) instead of its centre (x + 0.5, y + 0.5). Check where you "
     "evaluate the edge functions (at the pixel centre) and your viewport transform",
     "every outline is shifted by half a pixel towards the top left: your rays go through the "
     "pixel's corner (x, y) instead of its centre (x + 0.5, y + 0.5). Check how you compute the "
     "point P_ij on the image plane"},
    {"no-depth-test",
     "where objects overlap, the one drawn later covers the one in front of it: the depth test "
     "is missing (or reversed). Keep a fragment only if its z is nearer than the z-buffer's, and "
     "then store its z",
     "where objects overlap, a farther surface is shown instead of the nearest one: keep the "
     "nearest intersection (the smallest t over all objects), not the last one found"},
    {"affine",
     "visibility is right, but textures and highlights bend along each triangle's diagonal: you "
     "interpolate texture coordinates (and the other varyings) linearly in screen space. "
     "Interpolate them divided by w, and 1/w, and divide per pixel (perspective-correct)",
     "visibility is right, but textures and highlights bend along each triangle's diagonal: "
     "the barycentrics you interpolate with are the projected triangle's (screen space), not "
     "those of the ray's hit point on the triangle"},
    {"no-near-clip",
     "geometry nearer than the near plane shows (a box that crosses the near plane is closed "
     "instead of cut open): clip triangles against the near plane before the divide",
     "geometry nearer than the near plane shows (a box that crosses the near plane is closed "
     "instead of cut open): start your rays at the near plane (t_near), not at the eye"},
}};

std::string student_words(const Mutation& m, std::string_view as) {
  for (const StudentWords& w : kWords)
    if (w.mutation == m.name) {
      const std::string_view renderer = as.empty() ? m.renderer : as;
      return std::string(renderer == "raster" ? w.raster : w.raycast);
    }
  return std::string(m.change);
}

// The largest difference of R, G, B in 1/255 levels; an 8-bit image against Rayster's colour
// rounded to 8 bits as its PNGs store it (image_io.h's to_8bit).
double levels(const vec4& rayster, const vec4& image, bool eight_bit) {
  double d = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double l =
        eight_bit ? std::abs(double(to_8bit(rayster[c])) - std::round(double(image[c]) * 255.0))
                  : std::abs(double(rayster[c]) - double(image[c])) * 255.0;
    d = std::max(d, l);
  }
  return d;
}

// Whether the image's colour lies in the box spanned by two of Rayster's colours, widened by
// `allowed` levels (at 8-bit precision for an 8-bit image).
bool between(const vec4& image, const vec4& a, const vec4& b, bool eight_bit, double allowed) {
  for (int c = 0; c < 3; ++c) {
    const double v = eight_bit ? std::round(double(image[c]) * 255.0) : double(image[c]) * 255.0;
    const double va = eight_bit ? double(to_8bit(a[c])) : double(a[c]) * 255.0;
    const double vb = eight_bit ? double(to_8bit(b[c])) : double(b[c]) * 255.0;
    if (v < std::min(va, vb) - allowed || v > std::max(va, vb) + allowed) return false;
  }
  return true;
}

int id_of(float v) {
  return std::isfinite(v) && v >= 0.0f ? int(std::lround(v)) : kBackground;
}

std::string rgb(vec3 c) {
  return fmt::format("({:.0f}, {:.0f}, {:.0f})", c.x * 255.0f, c.y * 255.0f, c.z * 255.0f);
}

std::size_t allowed_ties(std::size_t covered, double fraction, const Tolerances& tol) {
  return std::max(tol.min_ties, std::size_t(std::floor(fraction * double(covered))));
}

// Side a: Rayster's render, with its frame and hits; side b: the graded image.
CompareInput compare_input(const GradeInput& in) {
  CompareInput c;
  c.mode = "against";
  c.scene = in.scene.empty() ? "(built-in default scene)" : in.scene;
  c.shading = in.shading;
  c.threads = in.threads;
  const Reference& ref = *in.reference;
  const std::string label =
      ref.renderer == "raster" ? "Rayster (rasterizer)" : "Rayster (ray caster)";
  c.a = {label, in.explain_base, &ref.fb, ref.frame.get(), &ref.hits, in.explain_base};
  c.b = {fs::path(in.image->path).filename().string(),
         in.image->path,
         &in.image->fb,
         nullptr,
         nullptr,
         ""};
  c.geometry = ref.frame.get();
  return c;
}

void grade_colour(const GradeInput& in, const Tolerances& tol, GradeResult& r) {
  const Framebuffer& ref = in.reference->fb;
  const Framebuffer& img = in.image->fb;
  const bool eight = in.image->eight_bit;
  const double allowed = double(tol.max_color_diff) * 255.0;  // one level
  const vec4 background(in.reference->frame->scene->image.background, 0.0f);
  const int w = ref.width, h = ref.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = ref.index(x, y);
      const double l = levels(ref.color[i], img.color[i], eight);
      if (l > r.max_levels) {
        r.max_levels = l;
        r.max_at = {x, y};
      }
      const bool surface = ref.object_id[i] != kBackground;
      if (surface) ++r.covered;
      if (l <= allowed) {
        r.verdict[i] = Verdict::Agree;
        continue;
      }
      // A tie: a neighbour shows another surface (another object or the background: a
      // silhouette; another triangle of the object: an edge), and the image's colour lies
      // within the colours Rayster has here and at those neighbours, as where the image's
      // coverage picked one of those surfaces (or, at a crossing, a third triangle there).
      bool silhouette = false, edge = false;
      vec4 lo = ref.color[i], hi = ref.color[i];
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int qx = x + dx, qy = y + dy;
          if ((dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
          const std::size_t q = ref.index(qx, qy);
          const bool other_object = ref.object_id[q] != ref.object_id[i];
          if (!other_object && ref.prim_id[q] == ref.prim_id[i]) continue;
          (other_object ? silhouette : edge) = true;
          lo = glm::min(lo, ref.color[q]);
          hi = glm::max(hi, ref.color[q]);
        }
      if (!between(img.color[i], lo, hi, eight, allowed)) silhouette = edge = false;
      if (silhouette) {
        r.verdict[i] = Verdict::SilhouetteTie;
        ++r.silhouette_ties;
      } else if (edge) {
        r.verdict[i] = Verdict::EdgeTie;
        ++r.edge_ties;
      } else {
        r.verdict[i] = Verdict::Mismatch;
        ++r.mismatches;
        if (!surface) {
          ++r.coverage_extra;
          ++r.covered;
        } else if (levels(background, img.color[i], eight) <= allowed) {
          ++r.coverage_missing;
        } else {
          ++r.wrong_colour;
        }
      }
    }
  r.agree = r.verdict.size() - r.mismatches - r.edge_ties - r.silhouette_ties;
  const std::size_t edge_allowed = allowed_ties(r.covered, tol.max_edge_tie_fraction, tol);
  const std::size_t sil_allowed = allowed_ties(r.covered, tol.max_silhouette_tie_fraction, tol);
  r.ties_allowed = std::min(edge_allowed, sil_allowed);
  r.checks.push_back({"mismatches", fmt::format("<= {} pixels", tol.max_mismatches),
                      double(r.mismatches), double(tol.max_mismatches),
                      r.mismatches <= tol.max_mismatches});
  r.checks.push_back({"edge ties",
                      fmt::format("<= {:g}% of covered pixels (at least {} pixels allowed)",
                                  tol.max_edge_tie_fraction * 100.0, tol.min_ties),
                      double(r.edge_ties), double(edge_allowed), r.edge_ties <= edge_allowed});
  r.checks.push_back({"silhouette ties",
                      fmt::format("<= {:g}% of covered pixels (at least {} pixels allowed)",
                                  tol.max_silhouette_tie_fraction * 100.0, tol.min_ties),
                      double(r.silhouette_ties), double(sil_allowed),
                      r.silhouette_ties <= sil_allowed});
  r.pass = std::all_of(r.checks.begin(), r.checks.end(), [](const Check& k) { return k.pass; });

  // The worst pixels: mismatches (largest difference first), then ties; spread out.
  std::vector<std::pair<double, std::size_t>> mism, ties;
  for (std::size_t i = 0; i < r.verdict.size(); ++i) {
    if (r.verdict[i] == Verdict::Agree) continue;
    const double l = levels(ref.color[i], img.color[i], eight);
    (r.verdict[i] == Verdict::Mismatch ? mism : ties).emplace_back(l, i);
  }
  auto pick = [&](std::vector<std::pair<double, std::size_t>>& group, int n) {
    std::stable_sort(group.begin(), group.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    int taken = 0;
    for (const auto& [l, i] : group) {
      if (taken == n) break;
      const ivec2 p(int(i % std::size_t(w)), int(i / std::size_t(w)));
      const bool near = std::any_of(r.worst.begin(), r.worst.end(), [&](const GradePixel& o) {
        return std::abs(o.p.x - p.x) < 10 && std::abs(o.p.y - p.y) < 10;
      });
      if (near) continue;
      std::string why;
      if (r.verdict[i] == Verdict::Mismatch) {
        const bool surface = ref.object_id[i] != kBackground;
        why = !surface ? "mismatch: a surface where the scene has background"
              : levels(background, img.color[i], eight) <= allowed
                  ? "mismatch: background where the scene has a surface"
                  : "mismatch: another colour inside a surface";
      } else {
        why = r.verdict[i] == Verdict::SilhouetteTie ? "silhouette tie" : "edge tie";
      }
      why += fmt::format(" ({:.0f}/255)", l);
      r.worst.push_back({p, why, vec3(ref.color[i]), vec3(img.color[i]),
                         fmt::format("{} --explain {},{}", in.explain_base, p.x, p.y)});
      ++taken;
    }
  };
  pick(mism, kWorstMismatches);
  pick(ties, kWorstTies);
}

void grade_aovs(const GradeInput& in, const Tolerances& tol, GradeResult& r) {
  const CompareInput c = compare_input(in);
  r.full = run_compare(c, tol);
  const CompareResult& cr = *r.full;
  const Classification& cl = cr.classes;
  r.covered = cl.covered;
  r.mismatches = cl.count(PixelClass::Mismatch);
  r.edge_ties = cl.count(PixelClass::EdgeTie) + cl.count(PixelClass::CrossingTie) +
                cl.count(PixelClass::CoplanarTie) + cl.count(PixelClass::ShadingTie);
  r.silhouette_ties = cl.count(PixelClass::SilhouetteTie);
  r.agree = cl.count(PixelClass::Agree);
  r.ties_allowed = allowed_ties(cl.covered, tol.max_silhouette_tie_fraction, tol);
  const auto* d = static_cast<const float*>(cr.color.per_pixel.localpixels());
  for (std::size_t i = 0; i < cl.pixel_count(); ++i) {
    const PixelClass k = class_of(cl.detail[i]);
    const double l = levels(in.reference->fb.color[i], in.image->fb.color[i], false);
    if (l > r.max_levels) {
      r.max_levels = l;
      r.max_at = {int(i % std::size_t(cl.width)), int(i / std::size_t(cl.width))};
    }
    r.verdict[i] = k == PixelClass::Agree
                       ? (d && d[i] > tol.max_color_diff ? Verdict::Mismatch : Verdict::Agree)
                   : k == PixelClass::Mismatch      ? Verdict::Mismatch
                   : k == PixelClass::SilhouetteTie ? Verdict::SilhouetteTie
                                                    : Verdict::EdgeTie;
  }
  r.checks = cr.checks;
  r.pass = cr.agree;
  for (const WorstPixel& wp : cr.worst) {
    const std::size_t i = in.reference->fb.index(wp.p.x, wp.p.y);
    r.worst.push_back({wp.p, wp.why, vec3(in.reference->fb.color[i]), vec3(in.image->fb.color[i]),
                       explain_command(c.a, wp.p)});
  }
}

// The kinds of difference, in words (after the catalogue's matches).
void describe_kinds(const GradeInput& in, const Tolerances& tol, GradeResult& r) {
  auto add = [&](std::string key, std::size_t n, std::string words) {
    if (n > 0) r.diagnosis.push_back({std::move(key), std::move(words), n});
  };
  if (!r.full) {
    add("coverage_missing", r.coverage_missing,
        fmt::format("{} pixels show the background where the scene has a surface: triangles "
                    "missing or not filled there (check your coverage test, culling and "
                    "clipping)",
                    r.coverage_missing));
    add("coverage_extra", r.coverage_extra,
        fmt::format("{} pixels show a surface where the scene has only background: something is "
                    "drawn outside its triangles (check your coverage test and viewport "
                    "transform)",
                    r.coverage_extra));
    add("wrong_colour", r.wrong_colour,
        fmt::format("{} pixels inside surfaces have another colour: another surface is in front "
                    "there, or the shading (lighting, interpolation, texture) differs; explain "
                    "one of the pixels below in Rayster and compare step by step",
                    r.wrong_colour));
  } else {
    const Classification& cl = r.full->classes;
    const Framebuffer& ref = in.reference->fb;
    const Framebuffer& img = in.image->fb;
    std::size_t farther = 0, before_near = 0;
    const float near = in.reference->frame->scene->camera.near;
    for (std::size_t i = 0; i < cl.pixel_count(); ++i) {
      const Detail dt = cl.detail[i];
      if (dt != Detail::OtherObject && dt != Detail::OtherTriangle) continue;
      if (img.z[i] > ref.z[i]) ++farther;
      if (img.z[i] < near) ++before_near;
    }
    const std::size_t other = cl.count(Detail::OtherObject) + cl.count(Detail::OtherTriangle);
    add("depth_order", other,
        fmt::format("{} pixels show another surface than the nearest ({} of them a farther one, "
                    "{} one nearer than the near plane): the depth order is wrong (the depth "
                    "test, the nearest hit, or near-plane clipping)",
                    other, farther, before_near));
    add("depth", cl.count(Detail::Depth),
        fmt::format("{} pixels show the right triangle at another depth: check the Z you write "
                    "(eye depth at the pixel, interpolated perspective-correctly)",
                    cl.count(Detail::Depth)));
    add("coverage_missing", cl.count(Detail::CoverageA) + cl.count(Detail::CrackInB),
        fmt::format("{} pixels show the background (or a surface behind) where the scene's "
                    "nearest surface covers the pixel centre: check your coverage test, culling "
                    "and clipping",
                    cl.count(Detail::CoverageA) + cl.count(Detail::CrackInB)));
    add("coverage_extra", cl.count(Detail::CoverageB) + cl.count(Detail::CrackInA),
        fmt::format("{} pixels show a surface whose triangle does not cover the pixel centre: "
                    "check your coverage test and viewport transform",
                    cl.count(Detail::CoverageB) + cl.count(Detail::CrackInA)));
    const ColorStats& s = r.full->color.stats;
    if (s.max > tol.max_color_diff)
      add("shading", s.over_bound,
          fmt::format("{} pixels see the right triangle at the right depth but with another "
                      "colour (up to {:.0f}/255): the shading differs (lighting, interpolation "
                      "of the varyings, texture lookup)",
                      s.over_bound, s.max * 255.0));
  }
  const std::size_t ties = r.edge_ties + r.silhouette_ties;
  const bool ties_failed = std::any_of(r.checks.begin(), r.checks.end(), [](const Check& k) {
    return !k.pass && k.name.find("ties") != std::string::npos;
  });
  if (ties_failed)
    add("outlines", ties,
        fmt::format("{} pixels on outlines and triangle edges differ, more than a correct "
                    "renderer's coverage rule explains (at most {} per kind): outlines are in "
                    "the wrong place",
                    ties, r.ties_allowed));
}

// The catalogue's signatures: the image of each mistake on this scene, rendered by Rayster.
void match_catalogue(const GradeInput& in, const Tolerances& tol, GradeResult& r) {
  if (!in.render_mutated) return;
  const Framebuffer& ref = in.reference->fb;
  const Framebuffer& img = in.image->fb;
  const bool eight = in.image->eight_bit;
  const double allowed = double(tol.max_color_diff) * 255.0;
  std::vector<std::uint8_t> differs(ref.pixel_count());
  std::size_t n_differs = 0;
  for (std::size_t i = 0; i < ref.pixel_count(); ++i) {
    differs[i] = levels(ref.color[i], img.color[i], eight) > allowed;
    n_differs += differs[i];
  }
  if (n_differs == 0) return;
  std::vector<Finding> matches;
  for (const Mutation& m : mutation_catalogue()) {
    const Framebuffer mutated = in.render_mutated(m);
    std::size_t own = 0, reproduced = 0, explained = 0;
    for (std::size_t i = 0; i < ref.pixel_count(); ++i) {
      const bool same = levels(mutated.color[i], img.color[i], eight) <= allowed;
      if (levels(ref.color[i], mutated.color[i], false) > allowed) {
        ++own;
        reproduced += same;
      }
      if (differs[i]) explained += same;
    }
    if (own == 0) continue;  // this mistake shows nowhere in this scene
    Finding f{std::string(m.name),
              student_words(m, in.as),
              explained,
              true,
              double(explained) / double(n_differs),
              double(reproduced) / double(own)};
    if (f.reproduced >= kSignatureReproduced && f.explained >= kSignatureExplained)
      matches.push_back(std::move(f));
  }
  std::stable_sort(matches.begin(), matches.end(), [](const Finding& a, const Finding& b) {
    return a.explained * a.reproduced > b.explained * b.reproduced;
  });
  r.diagnosis.insert(r.diagnosis.begin(), matches.begin(), matches.end());
}

}  // namespace

GradedImage read_graded_image(const std::string& path) {
  GradedImage g;
  g.path = path;
  OIIO::ImageBuf image(path);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw InputError(path, "--against", fmt::format("cannot read image: {}", image.geterror()));
  const OIIO::ImageSpec& spec = image.spec();
  int rgb_ch[3] = {spec.channelindex("R"), spec.channelindex("G"), spec.channelindex("B")};
  if (rgb_ch[0] < 0 || rgb_ch[1] < 0 || rgb_ch[2] < 0) {
    if (spec.nchannels < 3)
      throw InputError(
          path, "--against",
          fmt::format("has {} channel(s); a colour image (R, G, B) is needed", spec.nchannels));
    rgb_ch[0] = 0, rgb_ch[1] = 1, rgb_ch[2] = 2;
  }
  const int alpha = spec.channelindex("A");
  const int z = spec.channelindex("Z"), oid = spec.channelindex("objectID"),
            pid = spec.channelindex("primID");
  const int n[3] = {spec.channelindex("N.x"), spec.channelindex("N.y"), spec.channelindex("N.z")};
  g.has_aovs = z >= 0 && oid >= 0 && pid >= 0;
  g.eight_bit = image.nativespec().format == OIIO::TypeDesc::UINT8;
  g.fb = Framebuffer(spec.width, spec.height, vec3(0.0f), g.has_aovs);
  const auto* px = static_cast<const float*>(image.localpixels());
  const std::size_t nc = std::size_t(spec.nchannels);
  for (std::size_t i = 0; i < g.fb.pixel_count(); ++i) {
    const float* p = px + nc * i;
    g.fb.color[i] = vec4(p[rgb_ch[0]], p[rgb_ch[1]], p[rgb_ch[2]], alpha >= 0 ? p[alpha] : 1.0f);
    if (!g.has_aovs) continue;
    g.fb.z[i] = p[z];
    g.fb.object_id[i] = id_of(p[oid]);
    g.fb.prim_id[i] = id_of(p[pid]);
    if (n[0] >= 0 && n[1] >= 0 && n[2] >= 0) g.fb.normal[i] = vec3(p[n[0]], p[n[1]], p[n[2]]);
  }
  return g;
}

Reference render_reference(const Scene& scene, const RenderOptions& options,
                           std::string_view renderer, const Mutation* mutation) {
  Reference out;
  out.renderer = std::string(mutation ? mutation->renderer : renderer);
  const MutatedOptions mo = apply(mutation, options, raster::RasterOptions{});
  if (out.renderer == "raycast") {
    out.frame = std::make_unique<Frame>(scene, mo.raycast);
    const raycast::EmbreeScene embree(*out.frame, raycast::render_scene_options(*out.frame, true));
    raycast::RaycastOptions ro;
    ro.robust = true;
    ro.progress = false;
    out.fb = raycast::render(embree, ro, &out.hits);
  } else {
    out.frame = std::make_unique<Frame>(scene, mo.raster);
    out.fb = raster::render(*out.frame, mo.raster_only, &out.hits);
  }
  return out;
}

GradeResult grade(const GradeInput& in, const Tolerances& tol) {
  const Framebuffer& ref = in.reference->fb;
  const Framebuffer& img = in.image->fb;
  if (ref.width != img.width || ref.height != img.height)
    throw InputError(in.image->path, "--against",
                     fmt::format("is {}x{} but the scene renders {}x{}", img.width, img.height,
                                 ref.width, ref.height));
  GradeResult r;
  r.width = ref.width;
  r.height = ref.height;
  r.verdict.assign(ref.pixel_count(), Verdict::Agree);
  r.mode = in.image->has_aovs ? "aovs" : in.image->eight_bit ? "colour, 8-bit" : "colour, float";
  if (in.image->has_aovs)
    grade_aovs(in, tol, r);
  else
    grade_colour(in, tol, r);
  if (!r.pass) {
    describe_kinds(in, tol, r);
    match_catalogue(in, tol, r);
  }
  return r;
}

std::string grade_text(const GradeInput& in, const GradeResult& r) {
  const std::string scene = in.scene.empty() ? "(built-in default scene)" : in.scene;
  std::string s = fmt::format("rayster compare {} --against {}: {}\n", scene, in.image->path,
                              r.pass ? "PASS" : "FAIL");
  const std::string ref = in.reference->renderer == "raster" ? "rasterizer" : "ray caster";
  if (r.full)
    s += fmt::format(
        "  judged: with the image's own AOVs (Z, objectID, primID) against "
        "Rayster's {}, ties checked against the scene's triangles\n",
        ref);
  else
    s += fmt::format(
        "  judged: colour only ({}; one level of rounding allowed), visibility "
        "from Rayster's {} AOVs\n",
        in.image->eight_bit ? "8-bit" : "float", ref);
  s += fmt::format(
      "  pixels: {} ({} covered); agree {}, silhouette ties {}, edge ties {}, "
      "mismatches {}\n",
      r.verdict.size(), r.covered, r.agree, r.silhouette_ties, r.edge_ties, r.mismatches);
  if (r.max_at.x >= 0)
    s += fmt::format("  largest colour difference: {:.0f}/255 at ({}, {})\n", r.max_levels,
                     r.max_at.x, r.max_at.y);
  for (const Check& k : r.checks)
    if (!k.pass) s += fmt::format("  failed: {} {:g} (rule {})\n", k.name, k.value, k.rule);
  if (!r.diagnosis.empty()) {
    s += "diagnosis:\n";
    for (const Finding& f : r.diagnosis) {
      if (f.catalogue)
        s += fmt::format(
            "  - looks like \"{}\" (mutation catalogue; it explains {:.0f}% of the differing "
            "pixels and the image shows {:.0f}% of that mistake's own): {}\n",
            f.key, f.explained * 100.0, f.reproduced * 100.0, f.words);
      else
        s += fmt::format("  - {}\n", f.words);
    }
  }
  if (!r.worst.empty()) {
    s += "worst pixels (Rayster's colour, yours; the command explains it in Rayster):\n";
    for (const GradePixel& p : r.worst)
      s += fmt::format("  ({}, {}) {}: {} vs {}\n      {}\n", p.p.x, p.p.y, p.why, rgb(p.rayster),
                       rgb(p.image), p.explain);
  }
  return s;
}

nlohmann::json grade_json(const GradeInput& in, const GradeResult& r) {
  nlohmann::json diagnosis = nlohmann::json::array();
  for (const Finding& f : r.diagnosis) {
    nlohmann::json j = {{"key", f.key}, {"words", f.words}, {"catalogue", f.catalogue}};
    if (f.catalogue) {
      j["explained"] = f.explained;
      j["reproduced"] = f.reproduced;
    } else {
      j["pixels"] = f.pixels;
    }
    diagnosis.push_back(j);
  }
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& k : r.checks)
    checks.push_back({{"name", k.name},
                      {"rule", k.rule},
                      {"value", k.value},
                      {"limit", k.limit},
                      {"pass", k.pass}});
  nlohmann::json worst = nlohmann::json::array();
  for (const GradePixel& p : r.worst)
    worst.push_back({{"x", p.p.x},
                     {"y", p.p.y},
                     {"why", p.why},
                     {"rayster", {p.rayster.x, p.rayster.y, p.rayster.z}},
                     {"image", {p.image.x, p.image.y, p.image.z}},
                     {"explain", p.explain}});
  return {{"tool", "rayster compare --against"},
          {"rayster", RAYSTER_VERSION},
          {"scene", in.scene.empty() ? "(built-in default scene)" : in.scene},
          {"image", in.image->path},
          {"as", in.as.empty() ? "unspecified" : in.as},
          {"reference", in.reference->renderer},
          {"shading", in.shading},
          {"mode", r.mode},
          {"width", r.width},
          {"height", r.height},
          {"verdict", r.pass ? "pass" : "fail"},
          {"diagnosis_key", r.diagnosis.empty() ? "" : r.diagnosis.front().key},
          {"pixels",
           {{"covered", r.covered},
            {"agree", r.agree},
            {"silhouette_ties", r.silhouette_ties},
            {"edge_ties", r.edge_ties},
            {"mismatches", r.mismatches}}},
          {"max_levels", r.max_levels},
          {"checks", checks},
          {"diagnosis", diagnosis},
          {"worst", worst}};
}

void write_grade(const GradeInput& in, const GradeResult& r, const std::string& dir) {
  const fs::path out(dir);
  if (r.full) write_report(compare_input(in), *r.full, dir);
  write_png(in.reference->fb, (out / "rayster.png").string());
  // The image, dimmed, with its ties yellow and its mismatches red.
  OIIO::ImageBuf map(OIIO::ImageSpec(r.width, r.height, 3, OIIO::TypeDesc::FLOAT));
  auto* px = static_cast<float*>(map.localpixels());
  for (std::size_t i = 0; i < r.verdict.size(); ++i) {
    const vec4& c = in.image->fb.color[i];
    vec3 v = vec3(c) * 0.35f;
    if (r.verdict[i] == Verdict::Mismatch) v = vec3(1.0f, 0.1f, 0.1f);
    if (r.verdict[i] == Verdict::SilhouetteTie || r.verdict[i] == Verdict::EdgeTie)
      v = vec3(1.0f, 0.9f, 0.1f);
    for (int k = 0; k < 3; ++k) px[3 * i + std::size_t(k)] = v[k];
  }
  write_image(map, (out / "against.png").string());
  write_atomically((out / "against.json").string(), [&](const std::string& tmp) {
    std::ofstream(tmp) << grade_json(in, r).dump(2) << "\n";
  });
}

}  // namespace rayster::compare
