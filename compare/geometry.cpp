#include "compare/geometry.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace rayster::compare {

namespace {

// Signed distances to the two planes the renderers clip against (>= 0 inside).
double near_distance(const dvec4& p) {
  return p.z + p.w;
}  // z >= -w
double far_distance(const dvec4& p) {
  return p.w - p.z;
}  // z <= w

struct Labelled {
  dvec4 p;
  EdgeSource source;  // of the edge from this vertex to the next
};

// One Sutherland-Hodgman pass over a closed polygon: keeps the part where plane(p) >= 0.
// Each output vertex carries the source of the edge that leaves it: the input edge it lies
// on, or `along` for the stretch on the clipping plane.
template <class Plane>
int clip_polygon(const Labelled* in, int n, Labelled* out, Plane plane, EdgeSource along) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Labelled& a = in[i];
    const Labelled& b = in[(i + 1) % n];
    const double da = plane(a.p), db = plane(b.p);
    if (da >= 0.0) {
      out[m++] = a;
      if (db < 0.0) out[m++] = {a.p + (b.p - a.p) * (da / (da - db)), along};  // leaving
    } else if (db >= 0.0) {
      out[m++] = {a.p + (b.p - a.p) * (da / (da - db)), a.source};  // entering
    }
  }
  return m;
}

// The same for a segment [a, b] (or a point): keeps its inside part.
template <class Plane>
int clip_segment(const dvec4* in, int n, dvec4* out, Plane plane) {
  if (n == 1) {
    if (plane(in[0]) < 0.0) return 0;
    out[0] = in[0];
    return 1;
  }
  const double da = plane(in[0]), db = plane(in[1]);
  if (da < 0.0 && db < 0.0) return 0;
  const dvec4 cut = in[0] + (in[1] - in[0]) * (da / (da - db));
  out[0] = da < 0.0 ? cut : in[0];
  out[1] = db < 0.0 ? cut : in[1];
  return 2;
}

// The viewport transform of Camera::ndc_to_window, in double: y flips (rows from the top).
dvec2 to_image(const dvec4& p, double w, double h) {
  return dvec2((p.x / p.w + 1.0) * 0.5 * w, (1.0 - p.y / p.w) * 0.5 * h);
}

}  // namespace

ImagePolygon clip_and_project(std::span<const dvec4> p_clip, const Camera& camera) {
  const int n = int(std::min<std::size_t>(p_clip.size(), 3));
  const double w = camera.width(), h = camera.height();
  ImagePolygon out;
  if (n == 3) {
    Labelled a[8], b[8];
    for (int k = 0; k < 3; ++k) a[k] = {p_clip[std::size_t(k)], EdgeSource(k)};
    int m = clip_polygon(a, 3, b, near_distance, kNearPlane);
    m = clip_polygon(b, m, a, far_distance, kFarPlane);
    for (int i = 0; i < m && out.count < int(out.v.size()); ++i) {
      out.v[std::size_t(out.count)] = to_image(a[i].p, w, h);
      out.source[std::size_t(out.count++)] = a[i].source;
    }
    return out;
  }
  dvec4 a[2], b[2];
  std::copy_n(p_clip.begin(), n, a);
  int m = clip_segment(a, n, b, near_distance);
  m = clip_segment(b, m, a, far_distance);
  for (int i = 0; i < m; ++i) out.v[std::size_t(out.count++)] = to_image(a[i], w, h);
  return out;
}

double distance_to_segment(dvec2 p, dvec2 a, dvec2 b) {
  const dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

double distance_to_boundary(dvec2 p, const ImagePolygon& poly, unsigned edges) {
  if (poly.count == 0) return kFar;
  if (poly.count == 1) return glm::length(p - poly.v[0]);
  if (poly.count == 2) return distance_to_segment(p, poly.v[0], poly.v[1]);
  double d = kFar;
  for (int i = 0; i < poly.count; ++i) {
    if (!(edges & (1u << unsigned(poly.source[std::size_t(i)])))) continue;
    d = std::min(d, distance_to_segment(p, poly.v[std::size_t(i)],
                                        poly.v[std::size_t((i + 1) % poly.count)]));
  }
  return d;
}

bool inside(dvec2 p, const ImagePolygon& poly) {
  if (poly.count < 3) return false;
  bool pos = false, neg = false;
  for (int i = 0; i < poly.count; ++i) {
    const dvec2 a = poly.v[i], b = poly.v[(i + 1) % poly.count];
    const double e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    pos |= e > 0.0;
    neg |= e < 0.0;
  }
  return !(pos && neg);
}

// Per object: every vertex's welded id (vertices at the same position, within the mesh's
// epsilon, get one id) and every triangle edge keyed by its two welded ids, sorted.
struct SceneGeometry::EdgeIndex {
  std::vector<std::uint32_t> weld;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;  // (edge key, prim)
};

namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

struct Cell {
  std::int64_t x, y, z;
  bool operator==(const Cell&) const = default;
};
struct CellHash {
  std::size_t operator()(const Cell& c) const {
    return std::size_t(c.x * 73856093LL ^ c.y * 19349663LL ^ c.z * 83492791LL);
  }
};

// Union-find over a hash grid of cells eps wide: positions within eps get one id.
std::vector<std::uint32_t> weld(const std::vector<vec3>& positions, float eps) {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = std::uint32_t(i);
  auto root = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double cell = eps > 0.0f ? double(eps) : 1e-30;
  const double eps2 = double(eps) * double(eps);
  std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash> grid;
  grid.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const vec3& p = positions[i];
    const Cell c{std::int64_t(std::floor(p.x / cell)), std::int64_t(std::floor(p.y / cell)),
                 std::int64_t(std::floor(p.z / cell))};
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find(Cell{c.x + dx, c.y + dy, c.z + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            const glm::dvec3 d = glm::dvec3(positions[j]) - glm::dvec3(p);
            if (glm::dot(d, d) <= eps2) parent[root(std::uint32_t(i))] = root(j);
          }
        }
    grid[c].push_back(std::uint32_t(i));
  }
  for (std::size_t i = 0; i < n; ++i) parent[i] = root(std::uint32_t(i));
  return parent;
}

}  // namespace

SceneGeometry::~SceneGeometry() = default;

const SceneGeometry::EdgeIndex& SceneGeometry::edge_index(int object) const {
  const std::size_t o = std::size_t(object);
  std::call_once(edge_once_[o], [&] {
    const ShadedObject& so = frame_->objects[o];
    auto index = std::make_unique<EdgeIndex>();
    index->weld = weld(so.object->mesh.positions, position_eps_[o]);
    index->edges.reserve(3 * so.triangle_count());
    for (std::size_t t = 0; t < so.triangle_count(); ++t) {
      const uvec3& tri = so.indices(t);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = index->weld[tri[k]], b = index->weld[tri[(k + 1) % 3]];
        if (a != b) index->edges.emplace_back(edge_key(a, b), std::uint32_t(t));
      }
    }
    std::sort(index->edges.begin(), index->edges.end());
    edges_[o] = std::move(index);
  });
  return *edges_[o];
}

unsigned SceneGeometry::outline_edges(int object, int prim) const {
  const EdgeIndex& index = edge_index(object);
  const ShadedObject& o = frame_->objects[std::size_t(object)];
  const uvec3& tri = o.indices(std::size_t(prim));
  const bool facing = o.triangles[std::size_t(prim)].front_facing;
  // A triangle's welded corners, sorted: two triangles with the same are one face twice.
  auto corners = [&](std::size_t t) {
    const uvec3& c = o.indices(t);
    std::array<std::uint32_t, 3> w{index.weld[c[0]], index.weld[c[1]], index.weld[c[2]]};
    std::sort(w.begin(), w.end());
    return w;
  };
  const auto own = corners(std::size_t(prim));
  unsigned mask = (1u << kNearPlane) | (1u << kFarPlane);
  for (int k = 0; k < 3; ++k) {
    const std::uint64_t key = edge_key(index.weld[tri[k]], index.weld[tri[(k + 1) % 3]]);
    auto it = std::lower_bound(index.edges.begin(), index.edges.end(),
                               std::make_pair(key, std::uint32_t(0)));
    bool interior = false;
    // A duplicate of this face (same corners) does not continue the surface past the edge.
    for (; it != index.edges.end() && it->first == key; ++it)
      if (it->second != std::uint32_t(prim) && o.triangles[it->second].front_facing == facing &&
          corners(it->second) != own)
        interior = true;
    if (!interior) mask |= 1u << unsigned(k);
  }
  return mask;
}

SceneGeometry::SceneGeometry(const Frame& frame, float position_rel)
    : frame_(&frame), edge_once_(frame.objects.size()), edges_(frame.objects.size()) {
  position_eps_.reserve(frame.objects.size());
  for (const ShadedObject& o : frame.objects) {
    const auto& positions = o.object->mesh.positions;
    vec3 lo(0.0f), hi(0.0f);
    if (!positions.empty()) lo = hi = positions[0];
    for (const vec3& p : positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    position_eps_.push_back(position_rel * glm::length(hi - lo));
  }
}

bool SceneGeometry::contains(int object, int prim) const {
  return object >= 0 && std::size_t(object) < frame_->objects.size() && prim >= 0 &&
         std::size_t(prim) < frame_->objects[std::size_t(object)].triangle_count();
}

SharedCorners SceneGeometry::shared_corners(int object, int p, int q) const {
  const ShadedObject& o = frame_->objects[std::size_t(object)];
  const uvec3& tp = o.indices(std::size_t(p));
  const uvec3& tq = o.indices(std::size_t(q));
  const auto& positions = o.object->mesh.positions;
  const float eps2 = position_eps_[std::size_t(object)] * position_eps_[std::size_t(object)];
  SharedCorners s;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const vec3 d = positions[tp[i]] - positions[tq[j]];
      if (tp[i] == tq[j] || glm::dot(d, d) <= eps2) {
        s.of_p[s.count++] = i;
        break;
      }
    }
  }
  return s;
}

dvec4 SceneGeometry::clip_vertex(int object, int prim, int corner) const {
  const ShadedObject& o = frame_->objects[std::size_t(object)];
  return dvec4(o.p_clip[o.indices(std::size_t(prim))[corner]]);
}

ImagePolygon SceneGeometry::triangle(int object, int prim) const {
  const dvec4 v[3] = {clip_vertex(object, prim, 0), clip_vertex(object, prim, 1),
                      clip_vertex(object, prim, 2)};
  return clip_and_project(v, frame_->camera);
}

double SceneGeometry::depth_gradient(int object, int prim, dvec2 p) const {
  const ShadedObject& o = frame_->objects[std::size_t(object)];
  const uvec3& tri = o.indices(std::size_t(prim));
  const glm::dvec3 e0(o.varyings[tri[0]].p_eye), e1(o.varyings[tri[1]].p_eye),
      e2(o.varyings[tri[2]].p_eye);
  const glm::dvec3 n = glm::cross(e1 - e0, e2 - e0);
  const Camera& camera = frame_->camera;
  const mat4& P = camera.projection();
  // The eye-space ray through image point q, scaled so that its parameter is the eye depth
  // (Camera::ray's construction, in double); the plane n.(p - e0) = 0 meets it at t.
  auto depth = [&](dvec2 q) {
    const double x_ndc = q.x / camera.width() * 2.0 - 1.0,
                 y_ndc = 1.0 - q.y / camera.height() * 2.0;
    const glm::dvec3 dir((x_ndc + P[2][0]) / P[0][0], (y_ndc + P[2][1]) / P[1][1], -1.0);
    const double den = glm::dot(n, dir);
    return den != 0.0 ? glm::dot(n, e0) / den : kFar;
  };
  const double gx = std::fabs(depth(p + dvec2(0.5, 0.0)) - depth(p - dvec2(0.5, 0.0)));
  const double gy = std::fabs(depth(p + dvec2(0.0, 0.5)) - depth(p - dvec2(0.0, 0.5)));
  const double g = std::max(gx, gy);
  return std::isfinite(g) ? g : kFar;
}

bool SceneGeometry::coplanar(int object_a, int prim_a, int object_b, int prim_b, double rel) const {
  using Corners = std::array<glm::dvec3, 3>;
  auto corners = [&](int object, int prim) {
    const ShadedObject& o = frame_->objects[std::size_t(object)];
    const uvec3& tri = o.indices(std::size_t(prim));
    return Corners{glm::dvec3(o.varyings[tri[0]].p_eye), glm::dvec3(o.varyings[tri[1]].p_eye),
                   glm::dvec3(o.varyings[tri[2]].p_eye)};
  };
  const Corners a = corners(object_a, prim_a), b = corners(object_b, prim_b);
  double scale = 0.0;
  for (const Corners* t : {&a, &b})
    for (const glm::dvec3& p : *t) scale = std::max(scale, glm::length(p));
  const double eps = rel * scale;
  // Whether q's corners lie within eps of t's plane.
  auto on_plane = [eps](const Corners& t, const Corners& q) {
    const glm::dvec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
    const double len = glm::length(n);
    if (!(len > 0.0)) return false;
    for (const glm::dvec3& p : q)
      if (!(std::fabs(glm::dot(n, p - t[0])) <= eps * len)) return false;
    return true;
  };
  return on_plane(a, b) && on_plane(b, a);
}

ImagePolygon SceneGeometry::shared_feature(int object, int prim, const SharedCorners& s) const {
  if (s.count >= 3) return triangle(object, prim);
  dvec4 v[2];
  for (int i = 0; i < s.count; ++i) v[i] = clip_vertex(object, prim, s.of_p[i]);
  return clip_and_project(std::span<const dvec4>(v, std::size_t(s.count)), frame_->camera);
}

}  // namespace rayster::compare
