// explain.cpp: one pixel of the ray caster, step by step (see explain.h).
#include "raycast/explain.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "common/image_io.h"
#include "common/tiles.h"
#include "raycast/raycaster.h"

namespace rayster::raycast {

namespace {

// Embree hands the filter the context pointer we passed to rtcIntersect1, so the context can
// carry our own fields after Embree's.
struct RecordingContext {
  RTCIntersectContext embree;  // first member: the filter casts back from it
  std::vector<Crossing>* crossings;
};

// Seed: "Intersect ray with each object": every candidate Embree's traversal proposes is
// written down and rejected, so the ray goes on to the next one; in the end every triangle
// the ray crosses in [tnear, tfar] has been seen once (or twice: a duplicate is dropped below).
void record_and_continue(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const RecordingContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    Crossing c;
    c.object = std::int32_t(RTCHitN_geomID(args->hit, args->N, i));
    c.prim = std::int32_t(RTCHitN_primID(args->hit, args->N, i));
    c.t = RTCRayN_tfar(args->ray, args->N, i);  // the candidate's distance
    c.b1 = RTCHitN_u(args->hit, args->N, i);
    c.b2 = RTCHitN_v(args->hit, args->N, i);
    context->crossings->push_back(c);
    args->valid[i] = 0;  // reject: keep looking
  }
}

// Every candidate Embree proposes for `ray` in `scene` (built with the context-filter flag):
// geomID, primID, t, u, v as Embree reports them.
std::vector<Crossing> record_crossings(RTCScene scene, const Ray& ray) {
  std::vector<Crossing> found;
  RecordingContext context;
  rtcInitIntersectContext(&context.embree);
  context.embree.filter = record_and_continue;
  context.crossings = &found;

  RTCRayHit rayhit;
  rayhit.ray.org_x = ray.origin.x;
  rayhit.ray.org_y = ray.origin.y;
  rayhit.ray.org_z = ray.origin.z;
  rayhit.ray.dir_x = ray.direction.x;
  rayhit.ray.dir_y = ray.direction.y;
  rayhit.ray.dir_z = ray.direction.z;
  rayhit.ray.tnear = ray.tnear;
  rayhit.ray.tfar = ray.tfar;
  rayhit.ray.time = 0.0f;
  rayhit.ray.mask = ~0u;
  rayhit.ray.id = 0;
  rayhit.ray.flags = 0;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context.embree, &rayhit);
  check_embree_error("tracing the explain ray");
  return found;
}

// The crossings in increasing t, ties broken by (objectID, primID), each triangle once.
std::vector<Crossing> sorted_crossings(const Frame& frame, std::vector<Crossing> found) {
  std::sort(found.begin(), found.end(), [](const Crossing& a, const Crossing& b) {
    if (a.t != b.t) return a.t < b.t;
    if (a.object != b.object) return a.object < b.object;
    return a.prim < b.prim;
  });
  // A triangle can be proposed twice (a BVH may reference it from two leaves); keep its first.
  std::vector<Crossing> crossings;
  std::set<std::pair<std::int32_t, std::int32_t>> seen;
  for (Crossing c : found) {
    if (!seen.insert({c.object, c.prim}).second) continue;
    c.front_facing =
        frame.objects[std::size_t(c.object)].triangles[std::size_t(c.prim)].front_facing;
    c.culled = frame.options.cull == CullMode::Back && !c.front_facing;
    crossings.push_back(c);
  }
  return crossings;
}

// Every crossing of `ray`, in increasing t, ties broken by (objectID, primID).
std::vector<Crossing> all_crossings(const Frame& frame, const Ray& ray, bool robust) {
  EmbreeSceneOptions options;
  options.robust = robust;
  options.context_filter = true;
  options.threads = frame.options.threads;
  const EmbreeScene recording_scene(frame, options);
  return sorted_crossings(frame, record_crossings(recording_scene.handle(), ray));
}

// The same in warped space: each candidate (a piece of a warped triangle) named by its original
// triangle, with the eye depth and perspective-correct weights the warped render computes.
std::vector<Crossing> all_warped_crossings(const Frame& frame, const Ray& ray, bool robust) {
  EmbreeSceneOptions options;
  options.robust = robust;
  options.context_filter = true;
  options.threads = frame.options.threads;
  const WarpedScene recording_scene(frame, options);  // no culling: back faces are listed
  std::vector<Crossing> found = record_crossings(recording_scene.handle(), ray);
  for (Crossing& c : found) {
    const Hit hit = recording_scene.hit(unsigned(c.object), unsigned(c.prim), c.b1, c.b2);
    c.t_ndc = c.t;
    c.t = hit.depth;
    c.prim = hit.prim;
    c.b1 = hit.b1;
    c.b2 = hit.b2;
  }
  return sorted_crossings(frame, std::move(found));
}

// The render's hit for `pixel`: the whole tile around it traced exactly as the render traces
// it (same packets), so even a tie on a shared edge comes out as in the image.
template <class Trace>
Hit render_hit(const Frame& frame, ivec2 pixel, Trace trace) {
  for (const Tile& tile : make_tiles(frame.width(), frame.height(), kRaycastTileSize)) {
    if (pixel.x < tile.x0 || pixel.x >= tile.x1 || pixel.y < tile.y0 || pixel.y >= tile.y1)
      continue;
    HitBuffer hits(frame.width(), frame.height());
    trace(tile, hits);
    return hits.at(pixel.x, pixel.y);
  }
  return Hit{};
}

void check_pixel(const Frame& frame, ivec2 pixel) {
  if (pixel.x < 0 || pixel.y < 0 || pixel.x >= frame.width() || pixel.y >= frame.height()) {
    throw InputError(
        "", "--explain",
        fmt::format("pixel ({}, {}) is outside the {}x{} image (x in [0, {}], y in [0, {}])",
                    pixel.x, pixel.y, frame.width(), frame.height(), frame.width() - 1,
                    frame.height() - 1));
  }
}

bool same_depth(float a, float b) {
  return std::abs(a - b) <= 1e-6f * std::max(std::abs(a), 1.0f);
}

std::string object_label(const Frame& frame, std::int32_t id) {
  return fmt::format("{} (objectID {})", frame.objects[std::size_t(id)].object->name, id);
}

std::string indent(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) out += line.empty() ? "\n" : prefix + line + "\n";
  return out;
}

}  // namespace

namespace {

// Steps 2 (object by object) and 3 once the crossings and the render's hit are known.
void select_nearest(RayExplanation& e, const Frame& frame) {
  // ... object by object, the ones the ray misses too.
  for (std::size_t o = 0; o < frame.objects.size(); ++o) {
    ObjectOnRay object;
    object.object = std::int32_t(o);
    object.triangles = frame.objects[o].triangle_count();
    for (std::size_t i = 0; i < e.crossings.size(); ++i)
      if (e.crossings[i].object == object.object) object.crossings.push_back(i);
    e.objects.push_back(object);
  }
  // 3. Select nearest intersection: the first crossing the render may keep...
  for (std::size_t i = 0; i < e.crossings.size(); ++i) {
    if (!e.crossings[i].culled) {
      e.nearest = i;
      break;
    }
  }
  // ... which must be the render's own hit (or, on a shared edge, one at the same depth).
  if (e.render_hit.background()) {
    e.matches_render = !e.nearest;
  } else {
    e.matches_render = false;
    for (std::size_t i = 0; i < e.crossings.size(); ++i) {
      const Crossing& c = e.crossings[i];
      if (c.culled || c.object != e.render_hit.object || c.prim != e.render_hit.prim) continue;
      if (e.nearest && same_depth(c.t, e.crossings[*e.nearest].t) &&
          same_depth(c.t, e.render_hit.depth)) {
        e.nearest = i;
        e.matches_render = true;
      }
      break;
    }
  }
  if (e.nearest) {
    const float t = e.crossings[*e.nearest].t;
    for (std::size_t i = 0; i < e.crossings.size(); ++i) {
      if (i != *e.nearest && !e.crossings[i].culled && same_depth(e.crossings[i].t, t))
        e.tie = true;
    }
  }
  if (!e.render_hit.background()) e.shading = explain_shading(frame, e.render_hit);
}

}  // namespace

// lecture 01: every crossing along the ray, then the nearest
RayExplanation explain_pixel(const EmbreeScene& scene, ivec2 pixel) {
  const Frame& frame = scene.frame();
  check_pixel(frame, pixel);
  RayExplanation e;
  e.pixel = pixel;
  // 1. Send ray from eye through pixel centre.
  e.ray = cast_ray(frame, pixel.x, pixel.y);
  // 2. Intersect ray with each object.
  e.crossings = all_crossings(frame, e.ray, scene.options().robust);
  e.render_hit = render_hit(
      frame, pixel, [&](const Tile& tile, HitBuffer& hits) { trace_tile(scene, tile, hits); });
  select_nearest(e, frame);
  return e;
}

RayExplanation explain_pixel(const WarpedScene& scene, ivec2 pixel, bool robust) {
  const Frame& frame = scene.frame();
  check_pixel(frame, pixel);
  RayExplanation e;
  e.pixel = pixel;
  e.warped = true;
  // 1. Send a parallel ray through the pixel centre, in NDC.
  e.ray = warped_ray(frame, pixel.x, pixel.y);
  // 2. Intersect it with each warped object.
  e.crossings = all_warped_crossings(frame, e.ray, robust);
  e.render_hit = render_hit(frame, pixel, [&](const Tile& tile, HitBuffer& hits) {
    trace_tile_warped(scene, tile, hits);
  });
  select_nearest(e, frame);
  return e;
}

std::string to_string(const RayExplanation& e, const Frame& frame) {
  std::string s;
  const std::string scene_name =
      frame.scene->path.empty() ? "the built-in default scene" : frame.scene->path;
  s += fmt::format("Ray casting pixel ({}, {}) of a {}x{} image\n", e.pixel.x, e.pixel.y,
                   frame.width(), frame.height());
  s += fmt::format("scene: {}; shading: {}; cull: {}\n\n", scene_name,
                   rayster::to_string(frame.options.shading),
                   rayster::to_string(frame.options.cull));

  if (e.warped) {
    s += "1. Send a parallel ray through the pixel centre (--warped: space warped into NDC)\n";
    s += fmt::format("   pixel centre   ({}, {})  image coordinates, y down from the top\n",
                     e.pixel.x + 0.5f, e.pixel.y + 0.5f);
    s += fmt::format("   origin         {}\n", rayster::to_string(e.ray.origin));
    s += "                  NDC: the pixel centre through the inverse viewport, on the near "
         "plane z_ndc = -1\n";
    s += fmt::format("   direction      {}\n", rayster::to_string(e.ray.direction));
    s += "                  +z_ndc for every pixel: after the warp the eye is at infinity and "
         "all rays are parallel\n";
    s += fmt::format(
        "   t              [{}, {}]  from the near plane to the far plane z_ndc = 1\n\n",
        e.ray.tnear, e.ray.tfar);
    s += "2. Intersect ray with each (warped) object\n";
    s += "   t below is the eye depth, from the warped hit's 1/w (t_ndc = z_ndc + 1 is the ray's "
         "own parameter; both give the same order)\n";
  } else {
    s += "1. Send ray from eye through pixel centre\n";
    s += fmt::format("   pixel centre   ({}, {})  image coordinates, y down from the top\n",
                     e.pixel.x + 0.5f, e.pixel.y + 0.5f);
    s += fmt::format("   origin         {}\n", rayster::to_string(e.ray.origin));
    s += "                  world space: the eye point (COP), C\n";
    s += fmt::format("   direction      {}\n", rayster::to_string(e.ray.direction));
    s += "                  world space, scaled so that its component along the view axis is 1:\n"
         "                  the ray parameter t is the eye depth\n";
    s += fmt::format("   tnear          {}  = near: nothing nearer than the near plane counts\n",
                     e.ray.tnear);
    s += fmt::format("   tfar           {}  = far: nothing beyond the far plane counts\n\n",
                     e.ray.tfar);

    s += "2. Intersect ray with each object\n";
  }
  if (e.crossings.empty()) {
    s += "   The ray crosses no surface between near and far.\n\n";
  } else {
    s += fmt::format("   The ray crosses {} triangle{} between near and far, in increasing t:\n",
                     e.crossings.size(), e.crossings.size() == 1 ? "" : "s");
    s += fmt::format("   {:>3}  {:<14} {:<28} {:>8}  {:<10} {:<10} {}\n", "#", "t (eye depth)",
                     "object", "triangle", "b1", "b2", "facing");
    for (std::size_t i = 0; i < e.crossings.size(); ++i) {
      const Crossing& c = e.crossings[i];
      std::string note;
      if (e.nearest && i == *e.nearest)
        note = "  <- nearest";
      else if (c.culled)
        note = "  (culled: --cull back)";
      s += fmt::format("   {:>3}  {:<14.6f} {:<28} {:>8}  {:<10.6f} {:<10.6f} {}{}\n", i + 1, c.t,
                       object_label(frame, c.object), c.prim, c.b1, c.b2,
                       c.front_facing ? "front" : "back", note);
    }
    s += e.warped
             ? "   (b1, b2: the perspective-correct weights of the triangle's vertices 1 and 2, "
               "from Embree's u, v on the warped piece, divided by w and renormalised;\n"
             : "   (b1, b2: the barycentric weights of the triangle's vertices 1 and 2, "
               "Embree's u, v;\n";
    s += "    front: the vertices run counter-clockwise as seen from the eye)\n\n";
  }

  s += "   Object by object:\n";
  for (const ObjectOnRay& o : e.objects) {
    std::string what = "missed";
    if (!o.crossings.empty()) {
      std::string list;
      for (const std::size_t i : o.crossings)
        list += fmt::format("{}#{}", list.empty() ? "" : ", ", i + 1);
      what = fmt::format("crossed {} time{} ({}), nearest at t = {:.6f}", o.crossings.size(),
                         o.crossings.size() == 1 ? "" : "s", list, e.crossings[o.crossings[0]].t);
    }
    s += fmt::format("     {:<32} {:>7} triangle{}  {}\n", object_label(frame, o.object),
                     o.triangles, o.triangles == 1 ? " " : "s", what);
  }
  s += "\n";

  s += "3. Select nearest intersection\n";
  if (!e.nearest) {
    const vec3 bg = frame.scene->image.background;
    s += fmt::format("   No intersection: the pixel shows the background {} with alpha 0;\n",
                     rayster::to_string(bg));
    s += "   Z = +inf, objectID = primID = -1.\n";
  } else {
    const Crossing& c = e.crossings[*e.nearest];
    s += fmt::format("   Nearest: crossing #{}, {}, triangle {}, at t = {}\n", *e.nearest + 1,
                     object_label(frame, c.object), c.prim, c.t);
    if (e.warped)
      s += fmt::format("   hit point      {}  NDC, origin + t_ndc * direction (t_ndc = {})\n",
                       rayster::to_string(e.ray.at(c.t_ndc)), c.t_ndc);
    else
      s += fmt::format("   hit point      {}  world space, origin + t * direction\n",
                       rayster::to_string(e.ray.at(c.t)));
    s += fmt::format("   barycentrics   ({}, {}, {})  weights of vertices 0, 1, 2\n",
                     1.0f - c.b1 - c.b2, c.b1, c.b2);
    if (e.tie) {
      s += "   Tie: another triangle is crossed at the same depth (the ray passes through a\n"
           "   shared edge or vertex); the render keeps the one Embree reported first.\n";
    }
  }
  if (e.matches_render) {
    s += e.render_hit.background()
             ? "   The render finds no hit here either.\n"
             : fmt::format(
                   "   The render's hit for this pixel is the same: objectID {}, primID {}, Z = "
                   "{}.\n",
                   e.render_hit.object, e.render_hit.prim, e.render_hit.depth);
  } else {
    s +=
        e.render_hit.background()
            ? "   WARNING: the render finds no hit for this pixel.\n"
            : fmt::format("   WARNING: the render's hit differs: objectID {}, primID {}, Z = {}.\n",
                          e.render_hit.object, e.render_hit.prim, e.render_hit.depth);
  }
  s += "\nShading\n";
  if (e.shading) {
    s += indent(rayster::to_string(*e.shading, frame), "   ");
  } else {
    s += "   None: background pixels are not shaded.\n";
  }
  return s;
}

nlohmann::json to_json(const RayExplanation& e, const Frame& frame) {
  using nlohmann::json;
  json j;
  j["renderer"] = "raycast";
  j["warped"] = e.warped;
  j["pixel"] = {e.pixel.x, e.pixel.y};
  j["image"] = {{"width", frame.width()}, {"height", frame.height()}};
  j["scene"] = frame.scene->path;
  j["shading_mode"] = rayster::to_string(frame.options.shading);
  j["cull"] = rayster::to_string(frame.options.cull);
  j["ray"] = {{"pixel_centre", rayster::to_json(vec2(e.pixel.x + 0.5f, e.pixel.y + 0.5f))},
              {"origin", rayster::to_json(e.ray.origin)},
              {"direction", rayster::to_json(e.ray.direction)},
              {"tnear", e.ray.tnear},
              {"tfar", e.ray.tfar}};
  json crossings = json::array();
  for (const Crossing& c : e.crossings) {
    crossings.push_back({{"object", c.object},
                         {"object_name", frame.objects[std::size_t(c.object)].object->name},
                         {"prim", c.prim},
                         {"t", c.t},
                         {"b1", c.b1},
                         {"b2", c.b2},
                         {"point", rayster::to_json(e.ray.at(e.warped ? c.t_ndc : c.t))},
                         {"t_ndc", e.warped ? json(c.t_ndc) : json(nullptr)},
                         {"facing", c.front_facing ? "front" : "back"},
                         {"culled", c.culled}});
  }
  j["crossings"] = crossings;
  json objects = json::array();
  for (const ObjectOnRay& o : e.objects)
    objects.push_back({{"object", o.object},
                       {"object_name", frame.objects[std::size_t(o.object)].object->name},
                       {"triangles", o.triangles},
                       {"crossings", o.crossings},
                       {"missed", o.crossings.empty()}});
  j["objects"] = objects;
  j["nearest"] = e.nearest ? json(*e.nearest) : json(nullptr);
  if (e.render_hit.background()) {
    j["render_hit"] = nullptr;
  } else {
    j["render_hit"] = {{"object", e.render_hit.object},
                       {"prim", e.render_hit.prim},
                       {"depth", e.render_hit.depth},
                       {"b1", e.render_hit.b1},
                       {"b2", e.render_hit.b2}};
  }
  j["matches_render"] = e.matches_render;
  j["tie"] = e.tie;
  j["shading"] = e.shading ? rayster::to_json(*e.shading, frame) : json(nullptr);
  return j;
}

}  // namespace rayster::raycast
