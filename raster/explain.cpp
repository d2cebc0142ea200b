// explain.cpp: one pixel of the rasterizer, stage by stage (see explain.h).
#include "raster/explain.h"

#include <fmt/core.h>

#include <cstring>
#include <memory>

#include "common/error.h"
#include "raster/assemble.h"
#include "raster/bin.h"
#include "raster/raster.h"
#include "raster/reference.h"
#include "raster/viewport.h"
#include "raster/zbuffer.h"

namespace rayster::raster {

using nlohmann::json;
using rayster::to_json;
using rayster::to_string;

namespace {

// The vertex in every space the pipeline takes it through.
void fill_spaces(const Frame& frame, TriangleAtPixel& t) {
  const ShadedObject& object = frame.objects[std::size_t(t.ref.object)];
  const uvec3& index = object.indices(std::size_t(t.ref.prim));
  for (int k = 0; k < 3; ++k) {
    const std::size_t i = index[k];
    t.p_object[k] = object.object->mesh.positions[i];
    t.p_world[k] = object.p_world[i];
    t.p_eye[k] = vec3(object.uniforms.model_view * vec4(t.p_object[k], 1.0f));
    t.p_clip[k] = object.p_clip[i];
    if (t.p_clip[k].w > 0.0f) {
      const NdcVertex ndc = perspective_divide({glm::dvec4(t.p_clip[k]), glm::dvec3(0.0)});
      t.p_ndc[k] = vec3(ndc.p_ndc);
      t.p_window[k] = viewport(frame.camera, ndc).p_window;
    }
  }
  t.front_facing = object.triangles[std::size_t(t.ref.prim)].front_facing;
}

bool same_hit(const Hit& a, const Hit& b) {
  return a.object == b.object && a.prim == b.prim && a.depth == b.depth && a.b1 == b.b1 &&
         a.b2 == b.b2;
}

}  // namespace

RasterExplanation explain_pixel(const Frame& frame, const RasterOptions& options, ivec2 pixel) {
  const int width = frame.width(), height = frame.height();
  if (pixel.x < 0 || pixel.y < 0 || pixel.x >= width || pixel.y >= height)
    throw InputError(
        "", "--explain",
        fmt::format("pixel {},{} is outside the {}x{} image (x in [0, {}], y in [0, {}])", pixel.x,
                    pixel.y, width, height, width - 1, height - 1));
  RasterExplanation e;
  e.pixel = pixel;
  e.options = options;
  e.tile = tile_of(pixel.x, pixel.y, width, height);
  const Interpolation interp = frame.options.interp;
  const GuardBand band = guard_band(frame.camera);
  std::vector<std::size_t> first_triangle;  // per object: its first submission index
  for (std::size_t o = 0, n = 0; o < frame.objects.size(); n += frame.objects[o++].triangle_count())
    first_triangle.push_back(n);

  // raster/reference.cpp's loop at this one pixel: only the triangles whose bounding box covers
  // it can change its z-buffer entry, so only they are followed.
  float zbuffer = kDepthClear;  // Z-buffer[i, j] <- FAR
  std::optional<ResolveSetup> winner;
  for (const TriangleRef ref : triangles_in_drawing_order(frame, options.order)) {
    std::array<WindowTriangle, kMaxPolygonVertices - 2> fan;
    const ClippedPolygon polygon = clip_to_window(frame, band, ref, fan);  // stages 2-5
    TriangleAtPixel t;
    for (int i = 0; i < polygon.triangle_count(); ++i) {
      if (!pixel_bounds(fan[i].v, width, height).contains(pixel.x, pixel.y)) continue;
      PieceAtPixel piece;
      piece.piece = i;
      piece.window = fan[i];
      piece.setup = setup_triangle(fan[i], options.fill_rule, interp, width, height);  // 6
      t.pieces.push_back(piece);
    }
    if (t.pieces.empty()) continue;
    t.sequence = first_triangle[std::size_t(ref.object)] + std::size_t(ref.prim);
    t.ref = ref;
    t.polygon = polygon;
    fill_spaces(frame, t);
    t.culled = is_culled(frame, ref);
    const std::size_t index = e.triangles.size();
    for (PieceAtPixel& piece : t.pieces) {
      const TriangleSetup& s = piece.setup;
      if (s.degenerate) continue;
      const PixelPlanes planes = pixel_planes(s);
      piece.fragment = fragment_at(planes, pixel.x, pixel.y);  // the edge functions, z
      piece.dzdx = planes.dzdx;
      piece.dzdy = planes.dzdy;
      piece.z_right_stepped = piece.fragment.z + planes.dzdx;
      piece.z_right_direct =
          plane_at_pixel(planes.z, planes.dzdx, planes.dzdy, pixel.x + 1, pixel.y);
      const double sum = piece.fragment.e[0] + piece.fragment.e[1] + piece.fragment.e[2];
      for (int k = 0; k < 3; ++k) piece.screen_weights[k] = piece.fragment.e[k] / sum;
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          piece.affine_weights[j] += piece.screen_weights[k] * piece.window.v[k].weights[j];
      piece.hit = resolve_hit(resolve_setup(s), interp, pixel.x, pixel.y);  // stage 10
      if (t.culled) continue;
      // The depth test against what this pixel's z-buffer entry holds at that moment.
      piece.tested = piece.fragment.covered;
      piece.stored_depth = zbuffer;
      if (winner) piece.stored_winner = e.winner;
      if (!piece.tested) continue;
      piece.passed = !options.depth_test || depth_test_passes(piece.fragment.depth, zbuffer);
      if (!piece.passed) continue;
      zbuffer = piece.fragment.depth;  // Z-buffer[i, j] <- z; Framebuffer[i, j] <- this one
      winner = resolve_setup(s);
      e.winner = index;
      e.winner_piece = piece.piece;
    }
    e.triangles.push_back(std::move(t));
  }

  e.final_depth = zbuffer;
  if (winner) e.hit = resolve_hit(*winner, interp, pixel.x, pixel.y);
  // The full render (through the path --path chose), to show the explanation is its decision.
  if (frame.options.path == RenderPath::Reference) {
    e.render_hit = rasterize_reference(frame, options).at(pixel.x, pixel.y);
  } else {
    Rasterizer renderer(options);
    e.render_hit = renderer.rasterize(frame).at(pixel.x, pixel.y);
  }
  e.matches_render = same_hit(e.hit, e.render_hit);
  if (!e.hit.background()) e.shading = explain_shading(frame, e.hit);
  return e;
}

namespace {

std::string object_label(const Frame& frame, TriangleRef ref) {
  return fmt::format("object {} \"{}\", primID {}", ref.object,
                     frame.objects[std::size_t(ref.object)].object->name, ref.prim);
}

std::string clip_planes(std::uint16_t bits) {
  std::string s;
  for (std::uint16_t bit = 1; bit <= kViewTop; bit = std::uint16_t(bit << 1))
    if (bits & bit) {
      if (!s.empty()) s += ", ";
      s += plane_name(bit);
    }
  return s;
}

std::string clipping_text(const ClippedPolygon& p) {
  if (p.trivially_accepted())
    return "inside the near, far and guard-band planes: unchanged (trivially accepted)";
  return fmt::format(
      "vertices outside {}; Sutherland-Hodgman cut it at {}: a polygon of {} "
      "vertices, drawn as a fan of {} triangle(s)",
      clip_planes(p.outcode_or & kClipPlanes), clip_planes(p.clipped), p.count, p.triangle_count());
}

std::string edge_verdict(const EdgeFunction& edge, double e, bool inside, FillRule rule) {
  if (e > 0.0) return "> 0: inside";
  if (e < 0.0) return "< 0: outside";
  if (rule == FillRule::Inclusive) return "= 0: on the edge; inclusive rule: inside";
  const std::string kind = edge.is_left()  ? "a left edge"
                           : edge.is_top() ? "a top edge"
                                           : "neither left nor top";
  return fmt::format("= 0: on the edge, which is {}; top-left rule: {}", kind,
                     inside ? "inside" : "outside");
}

// Whether stepping one pixel right gives the plane's own value (in double, and as the
// z-buffer's float): the rounding of the two sums may differ in the last bit of a double.
std::string stepping_verdict(double stepped, double direct) {
  if (stepped == direct) return "equal";
  std::int64_t a = 0, b = 0;
  std::memcpy(&a, &stepped, sizeof a);
  std::memcpy(&b, &direct, sizeof b);
  const std::int64_t ulps = a > b ? a - b : b - a;
  return fmt::format("{} ulp(s) of a double apart (rounding), {} as z-buffer floats", ulps,
                     float(stepped) == float(direct) ? "equal" : "different");
}

std::string vec3s(const std::array<vec3, 3>& v) {
  return fmt::format("{}  {}  {}", to_string(v[0]), to_string(v[1]), to_string(v[2]));
}

std::string optional_vec3s(const std::array<std::optional<vec3>, 3>& v) {
  std::string s;
  for (int k = 0; k < 3; ++k) {
    if (k) s += "  ";
    s += v[k] ? to_string(*v[k]) : std::string("(behind the eye: w <= 0)");
  }
  return s;
}

std::string triangle_name(const RasterExplanation& e, std::size_t i, const Frame& frame) {
  const TriangleAtPixel& t = e.triangles[i];
  return fmt::format("submission #{} ({})", t.sequence, object_label(frame, t.ref));
}

}  // namespace

std::string to_string(const RasterExplanation& e, const Frame& frame) {
  const bool depth_test = e.options.depth_test;
  std::string s;
  s += fmt::format(
      "Rasterizing pixel ({}, {}): centre ({}, {}) in image coordinates (x right, y down)\n",
      e.pixel.x, e.pixel.y, e.pixel.x + 0.5, e.pixel.y + 0.5);
  s += fmt::format("  image {}x{}, shading {}, interpolation {}, culling {}, fill rule {}\n",
                   frame.width(), frame.height(), to_string(frame.options.shading),
                   to_string(frame.options.interp), to_string(frame.options.cull),
                   to_string(e.options.fill_rule));
  s += depth_test
           ? "  depth test GL_LESS on window depth in [0, 1], cleared to 1 (the seed's "
             "\"z > Z-buffer\" with z flipped)\n"
           : "  no depth test (--no-depth-test): every fragment is drawn, the last one wins\n";
  s += "  the loop of raster/reference.cpp; edge functions and z are planes evaluated from the "
       "image's first pixel centre (0.5, 0.5): v(x, y) = (v0 + y dv/dy) + x dv/dx\n";
  s += fmt::format("  Z-buffer[{}, {}] <- 1 (FAR)\n", e.pixel.x, e.pixel.y);
  s += fmt::format("{} triangle(s) have a bounding box covering the pixel, in {}:\n",
                   e.triangles.size(),
                   e.options.order.kind == DrawOrder::Submission
                       ? std::string("submission order")
                       : "drawing order " + to_string(e.options.order));

  for (std::size_t i = 0; i < e.triangles.size(); ++i) {
    const TriangleAtPixel& t = e.triangles[i];
    s += fmt::format("\n[{}] {}, {}\n", i + 1, triangle_name(e, i, frame),
                     t.front_facing ? "front-facing" : "back-facing");
    s += "  1 vertex stage:   v0, v1, v2\n";
    s += fmt::format("    object  {}\n", vec3s(t.p_object));
    s += fmt::format("    world   {}\n", vec3s(t.p_world));
    s += fmt::format("    eye     {}\n", vec3s(t.p_eye));
    s += fmt::format("    clip    {}  {}  {}\n", to_string(t.p_clip[0]), to_string(t.p_clip[1]),
                     to_string(t.p_clip[2]));
    s += fmt::format("    NDC     {}\n", optional_vec3s(t.p_ndc));
    s += fmt::format("    window  {}\n", optional_vec3s(t.p_window));
    if (t.culled) {
      s += "  2 assembly: a back face, dropped by --cull back\n";
      continue;
    }
    s += fmt::format("  3 clipping: {}\n", clipping_text(t.polygon));
    for (const PieceAtPixel& p : t.pieces) {
      const TriangleSetup& st = p.setup;
      if (!t.polygon.trivially_accepted()) {
        s += fmt::format(
            "  piece {} of the fan (weights of the original v0, v1, v2 at its corners):\n",
            p.piece);
        for (int k = 0; k < 3; ++k)
          s += fmt::format("    window {}  weights {}\n", to_string(p.window.v[k].p_window),
                           to_string(p.window.v[k].weights));
      }
      if (st.degenerate) {
        s += "  6 setup: zero area: no fragments (as in OpenGL)\n";
        continue;
      }
      s += fmt::format(
          "  6 setup: 2 x signed area {:.9g} ({} on screen), pixel box [{}, {}] x [{}, {}]\n",
          st.area2, st.area2 > 0 ? "clockwise" : "counter-clockwise", st.bounds.x0, st.bounds.x1,
          st.bounds.y0, st.bounds.y1);
      s += fmt::format("  8 coverage at the centre ({}, {}):\n", e.pixel.x + 0.5, e.pixel.y + 0.5);
      const int from[3] = {1, 2, 0}, to[3] = {2, 0, 1};
      for (int k = 0; k < 3; ++k)
        s += fmt::format("    E{} (edge v{} -> v{}) = {:.17g}  {}\n", k, from[k], to[k],
                         p.fragment.e[k],
                         edge_verdict(st.edge[k], p.fragment.e[k], p.fragment.inside_edge[k],
                                      e.options.fill_rule));
      s += fmt::format("    covered: {}\n", p.fragment.covered ? "yes, a fragment" : "no");
      s += fmt::format(
          "    barycentrics in screen space ({:.6g}, {:.6g}, {:.6g}) of this piece's corners\n",
          p.screen_weights[0], p.screen_weights[1], p.screen_weights[2]);
      s += fmt::format(
          "      of the triangle: affine ({:.6g}, {:.6g}, {:.6g}), perspective-correct "
          "({:.6g}, {:.6g}, {:.6g})\n",
          p.affine_weights[0], p.affine_weights[1], p.affine_weights[2],
          1.0 - double(p.hit.b1) - double(p.hit.b2), p.hit.b1, p.hit.b2);
      s += fmt::format(
          "    depth: window z {:.9g} (z-buffer float {:.9g}), eye depth 1/(1/w) = {:.9g}\n",
          p.fragment.z, p.fragment.depth, p.hit.depth);
      s += fmt::format(
          "    z plane: dz/dx = {:.9g}, dz/dy = {:.9g} per pixel\n"
          "      one pixel right: z + dz/dx = {:.17g}, the plane at ({}, {}) = {:.17g}: {}\n",
          p.dzdx, p.dzdy, p.z_right_stepped, e.pixel.x + 1, e.pixel.y, p.z_right_direct,
          stepping_verdict(p.z_right_stepped, p.z_right_direct));
      if (!p.tested) continue;
      const std::string stored =
          p.stored_winner ? fmt::format("{:.9g}, from [{}]", p.stored_depth, *p.stored_winner + 1)
                          : fmt::format("{:.9g}, cleared (FAR)", p.stored_depth);
      if (depth_test)
        s += fmt::format(
            "  9 depth test: {:.9g} < Z-buffer[{}, {}] = {}: {}\n", p.fragment.depth, e.pixel.x,
            e.pixel.y, stored,
            p.passed ? "pass; Z-buffer and winner take this fragment" : "fail; discarded");
      else
        s += fmt::format(
            "  9 no depth test: drawn over {} (last writer wins)\n",
            p.stored_winner ? fmt::format("[{}]", *p.stored_winner + 1) : "the background");
    }
  }

  s += "\n";
  if (!e.winner) {
    s += "Winner: none; the pixel shows the background\n";
  } else {
    s += fmt::format("Winner: [{}] {}\n", *e.winner + 1, triangle_name(e, *e.winner, frame));
    s += fmt::format(
        "  10 resolve: Hit eye depth {:.9g}, b1 {:.9g}, b2 {:.9g} (vertex 0 gets {:.9g})\n",
        e.hit.depth, e.hit.b1, e.hit.b2, 1.0 - double(e.hit.b1) - double(e.hit.b2));
  }
  s += fmt::format("  the full render stored {} for this pixel\n",
                   e.matches_render ? "the same Hit" : "a DIFFERENT Hit (please report this)");
  if (e.shading) {
    s += "\n";
    s += to_string(*e.shading, frame);
  }
  return s;
}

json to_json(const RasterExplanation& e, const Frame& frame) {
  json triangles = json::array();
  for (const TriangleAtPixel& t : e.triangles) {
    json vertices = json::array();
    for (int k = 0; k < 3; ++k)
      vertices.push_back({{"object", to_json(t.p_object[k])},
                          {"world", to_json(t.p_world[k])},
                          {"eye", to_json(t.p_eye[k])},
                          {"clip", to_json(t.p_clip[k])},
                          {"ndc", t.p_ndc[k] ? to_json(*t.p_ndc[k]) : json(nullptr)},
                          {"window", t.p_window[k] ? to_json(*t.p_window[k]) : json(nullptr)}});
    json pieces = json::array();
    for (const PieceAtPixel& p : t.pieces) {
      json corners = json::array();
      for (int k = 0; k < 3; ++k)
        corners.push_back({{"window", to_json(p.window.v[k].p_window)},
                           {"inv_w", p.window.v[k].inv_w},
                           {"weights", to_json(p.window.v[k].weights)}});
      json jp = {{"piece", p.piece}, {"corners", corners}, {"degenerate", p.setup.degenerate}};
      if (!p.setup.degenerate) {
        const TriangleSetup& st = p.setup;
        json edges = json::array();
        for (int k = 0; k < 3; ++k)
          edges.push_back({{"value", p.fragment.e[k]},
                           {"dx", st.edge[k].a},
                           {"dy", st.edge[k].b},
                           {"left", st.edge[k].is_left()},
                           {"top", st.edge[k].is_top()},
                           {"owns_ties", st.edge[k].owns_ties},
                           {"inside", p.fragment.inside_edge[k]}});
        jp["area2"] = st.area2;
        jp["bounds"] = {st.bounds.x0, st.bounds.y0, st.bounds.x1, st.bounds.y1};
        jp["edges"] = edges;
        jp["covered"] = p.fragment.covered;
        jp["screen_weights"] = p.screen_weights;
        jp["affine_weights"] = p.affine_weights;
        jp["weights"] = {1.0 - double(p.hit.b1) - double(p.hit.b2), p.hit.b1, p.hit.b2};
        jp["window_depth"] = p.fragment.z;
        jp["zbuffer_depth"] = p.fragment.depth;
        jp["eye_depth"] = p.hit.depth;
        jp["z_plane"] = {{"dzdx", p.dzdx},
                         {"dzdy", p.dzdy},
                         {"right_stepped", p.z_right_stepped},
                         {"right_direct", p.z_right_direct},
                         {"equal", p.z_right_stepped == p.z_right_direct},
                         {"equal_as_float", float(p.z_right_stepped) == float(p.z_right_direct)}};
        if (p.tested) {
          jp["depth_test"] = {
              {"stored", p.stored_depth},
              {"stored_from", p.stored_winner ? json(*p.stored_winner) : json(nullptr)},
              {"passed", p.passed}};
        }
      }
      pieces.push_back(jp);
    }
    json clipping = {{"trivially_accepted", t.polygon.trivially_accepted()},
                     {"outside", clip_planes(t.polygon.outcode_or & kClipPlanes)},
                     {"cut_by", clip_planes(t.polygon.clipped)},
                     {"polygon_vertices", t.polygon.count},
                     {"pieces", t.polygon.triangle_count()}};
    triangles.push_back({{"sequence", t.sequence},
                         {"object", t.ref.object},
                         {"object_name", frame.objects[std::size_t(t.ref.object)].object->name},
                         {"prim", t.ref.prim},
                         {"front_facing", t.front_facing},
                         {"culled", t.culled},
                         {"vertices", vertices},
                         {"clipping", clipping},
                         {"pieces", pieces}});
  }
  auto hit_json = [](const Hit& h) -> json {
    if (h.background()) return nullptr;
    return {{"object", h.object}, {"prim", h.prim}, {"depth", h.depth}, {"b1", h.b1}, {"b2", h.b2}};
  };
  json j = {{"renderer", "raster"},
            {"loop", "raster/reference.cpp"},
            {"order", to_string(e.options.order)},
            {"pixel", {e.pixel.x, e.pixel.y}},
            {"centre", {e.pixel.x + 0.5, e.pixel.y + 0.5}},
            {"image", {frame.width(), frame.height()}},
            {"shading", to_string(frame.options.shading)},
            {"interp", to_string(frame.options.interp)},
            {"cull", to_string(frame.options.cull)},
            {"depth_test", e.options.depth_test},
            {"fill_rule", to_string(e.options.fill_rule)},
            {"tile", {e.tile.x0, e.tile.y0, e.tile.x1, e.tile.y1}},
            {"triangles", triangles},
            {"winner", e.winner ? json(*e.winner) : json(nullptr)},
            {"hit", hit_json(e.hit)},
            {"final_zbuffer", e.final_depth},
            {"render_hit", hit_json(e.render_hit)},
            {"matches_render", e.matches_render}};
  if (e.shading) j["shading"] = to_json(*e.shading, frame);
  return j;
}

}  // namespace rayster::raster
