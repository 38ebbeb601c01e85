// Triangle mesh walls: the mesh checked, its facets, and the nearest point of a facet
// (docs/model.md, "Mesh walls").
#include "walls/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fmt/format.h"

namespace fracdem::walls {
namespace {

std::int64_t key(std::int64_t a, std::int64_t b, std::int64_t c) { return (a * 2097152 + b) * 2097152 + c; }

}  // namespace

// Ericson, Real-Time Collision Detection, 5.1.5: the nearest point of triangle abc to x
Mesh::Near Mesh::closest(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  Near n;
  const auto done = [&](const Vec3& p, int feature) {
    n.p = p, n.feature = feature, n.d2 = dot(x - p, x - p);
    return n;
  };
  const Vec3 ab = b - a, ac = c - a, ap = x - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return done(a, 0);
  const Vec3 bp = x - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return done(b, 1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return done(a + ab * (d1 / (d1 - d3)), 3);
  const Vec3 cp = x - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return done(c, 2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return done(a + ac * (d2 / (d2 - d6)), 5);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return done(b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))), 4);
  const double denom = 1.0 / (va + vb + vc);
  return done(a + ab * (vb * denom) + ac * (vc * denom), 6);
}

std::shared_ptr<const Mesh> Mesh::build(const std::vector<std::array<Vec3, 3>>& tris, double crease_angle, bool closed,
                                        std::vector<MeshProblem>& problems) {
  auto m = std::shared_ptr<Mesh>(new Mesh());
  const double edge = m->weld(tris, problems);
  if (problems.empty()) m->connect(closed, edge, problems);
  if (!problems.empty()) return m;
  m->group(crease_angle);
  m->pseudo_normals();
  m->cell_ = std::max(edge, 1e-3 * m->diag_);
  m->index();
  return m;
}

// the vertices welded where they are equal (an STL repeats each at every triangle), the
// triangles and their normals; returns the mean edge length
double Mesh::weld(const std::vector<std::array<Vec3, 3>>& tris, std::vector<MeshProblem>& problems) {
  std::map<std::array<double, 3>, std::int32_t> at;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const auto& t : tris)
    for (const auto& v : t)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  diag_ = norm(hi - lo);
  lo_ = lo, hi_ = hi;
  const double diag = diag_;
  double edges = 0.0;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    std::array<std::int32_t, 3> ids{};
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = tris[t][k];
      auto [it, fresh] = at.try_emplace({v.x, v.y, v.z}, static_cast<std::int32_t>(vertices_.size()));
      if (fresh) vertices_.push_back(v);
      ids[k] = it->second;
      edges += norm(tris[t][(k + 1) % 3] - v);
    }
    const Vec3 n = cross(tris[t][1] - tris[t][0], tris[t][2] - tris[t][0]);
    const double area2 = norm(n);
    if (!(area2 > 1e-12 * diag * diag) || ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2]) {
      problems.push_back({static_cast<std::int64_t>(t), "is degenerate (no area): remove it"});
      continue;
    }
    triangles_.push_back(ids);
    normal_.push_back(n * (1.0 / area2));
  }
  return edges / (3.0 * static_cast<double>(tris.size()));
}

// the triangles' neighbours across their edges, and the problems of the connections
void Mesh::connect(bool closed, double mean_edge, std::vector<MeshProblem>& problems) {
  const std::size_t nt = triangles_.size();
  // edges: each shared by two triangles that run it in opposite directions, or on the boundary
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::pair<std::int32_t, int>>> edge;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = triangles_[t][k], b = triangles_[t][(k + 1) % 3];
      edge[{std::min(a, b), std::max(a, b)}].push_back({static_cast<std::int32_t>(t), k});
    }
  neighbor_.assign(nt, {-1, -1, -1});
  std::vector<std::pair<std::int32_t, std::int32_t>> boundary;
  for (const auto& [ab, uses] : edge) {
    const Vec3 mid = (vertices_[ab.first] + vertices_[ab.second]) * 0.5;
    const auto where = [&] { return fmt::format("at ({:.6g}, {:.6g}, {:.6g})", mid.x, mid.y, mid.z); };
    if (uses.size() > 2) {
      problems.push_back({uses[0].first, fmt::format("shares an edge {} with {} other triangles (an edge joins at "
                                                     "most two)",
                                                     where(), uses.size() - 1)});
    } else if (uses.size() == 2) {
      const auto [t, k] = uses[0];
      const auto [u, j] = uses[1];
      if (triangles_[t][k] == triangles_[u][j])
        problems.push_back({u, fmt::format("is oriented against triangle {}, its neighbour {} (their normals must "
                                           "point to the same side)",
                                           t, where())});
      neighbor_[t][k] = u, neighbor_[u][j] = t;
    } else {
      boundary.push_back(ab);
      if (closed && boundary.size() == 1)
        problems.push_back({uses[0].first, fmt::format("has an open edge {}: the mesh is to be closed", where())});
    }
  }
  // a gap: a vertex of the boundary on another boundary edge, or close to it, without sharing it
  const double tol = 1e-3 * mean_edge;
  const auto on_other_edge = [&](std::int32_t v) {
    for (const auto& [a, b] : boundary) {
      if (v == a || v == b) continue;
      const Vec3 &x = vertices_[v], &pa = vertices_[a], &pb = vertices_[b];
      const Vec3 e = pb - pa;
      const double s = std::clamp(dot(x - pa, e) / dot(e, e), 0.0, 1.0);
      if (norm(pa + e * s - x) < tol) return true;
    }
    return false;
  };
  for (std::size_t q = 0; q < boundary.size() && problems.size() < 20; ++q)
    for (const std::int32_t v : {boundary[q].first, boundary[q].second})
      if (on_other_edge(v)) {
        const Vec3& x = vertices_[v];
        problems.push_back({edge[boundary[q]][0].first,
                            fmt::format("has a vertex at ({:.6g}, {:.6g}, {:.6g}) that touches another triangle's "
                                        "edge without sharing it: a gap or crack in the mesh (join the triangles)",
                                        x.x, x.y, x.z)});
        break;
      }
}

// the facets: flood fill across edges whose triangles' normals differ by less than the crease angle
void Mesh::group(double crease_angle) {
  const std::size_t nt = triangles_.size();
  facet_of_.assign(nt, -1);
  const double cos_crease = std::cos(crease_angle);
  for (std::size_t s = 0; s < nt; ++s) {
    if (facet_of_[s] >= 0) continue;
    const auto f = static_cast<std::int32_t>(facet_normal_.size());
    std::vector<std::int32_t> stack{static_cast<std::int32_t>(s)};
    facet_of_[s] = f;
    Vec3 sum;
    while (!stack.empty()) {
      const std::int32_t t = stack.back();
      stack.pop_back();
      const auto& tv = triangles_[t];
      sum += normal_[t] * norm(cross(vertices_[tv[1]] - vertices_[tv[0]], vertices_[tv[2]] - vertices_[tv[0]]));
      for (int k = 0; k < 3; ++k)
        if (const std::int32_t u = neighbor_[t][k];
            u >= 0 && facet_of_[u] < 0 && dot(normal_[t], normal_[u]) >= cos_crease)
          facet_of_[u] = f, stack.push_back(u);
    }
    facet_normal_.push_back(sum * (1.0 / norm(sum)));
  }
}

void Mesh::pseudo_normals() {
  const std::size_t nt = triangles_.size();
  // pseudo-normals of the vertices inside a facet (angle-weighted: Baerentzen and Aanaes 2005)
  const std::size_t nv = vertices_.size();
  vertex_normal_.assign(nv, Vec3{});
  vertex_facets_.assign(nv, {});
  std::vector<bool> rim(nv, false);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto& tv = triangles_[t];
      const std::int32_t v = tv[k];
      auto& fs = vertex_facets_[v];
      if (std::find(fs.begin(), fs.end(), facet_of_[t]) == fs.end()) fs.push_back(facet_of_[t]);
      const std::int32_t u = neighbor_[t][k];
      if (u < 0 || facet_of_[u] != facet_of_[t]) rim[tv[k]] = rim[tv[(k + 1) % 3]] = true;
      const Vec3 e1 = vertices_[tv[(k + 1) % 3]] - vertices_[v], e2 = vertices_[tv[(k + 2) % 3]] - vertices_[v];
      vertex_normal_[v] += normal_[t] * std::acos(std::clamp(dot(e1, e2) / (norm(e1) * norm(e2)), -1.0, 1.0));
    }
  for (std::size_t v = 0; v < nv; ++v) {
    const double l = norm(vertex_normal_[v]);
    vertex_normal_[v] = rim[v] || !(l > 0.0) ? Vec3{} : vertex_normal_[v] * (1.0 / l);
  }
}

void Mesh::index() {
  cells_.clear();
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    Vec3 a{INFINITY, INFINITY, INFINITY}, b{-INFINITY, -INFINITY, -INFINITY};
    for (const auto v : triangles_[t])
      for (int k = 0; k < 3; ++k) a[k] = std::min(a[k], vertices_[v][k]), b[k] = std::max(b[k], vertices_[v][k]);
    std::int64_t i0[3], i1[3];
    for (int k = 0; k < 3; ++k)
      i0[k] = static_cast<std::int64_t>(std::floor((a[k] - lo_[k]) / cell_)),
      i1[k] = static_cast<std::int64_t>(std::floor((b[k] - lo_[k]) / cell_));
    for (auto x = i0[0]; x <= i1[0]; ++x)
      for (auto y = i0[1]; y <= i1[1]; ++y)
        for (auto z = i0[2]; z <= i1[2]; ++z)
          cells_.push_back({key(x + 1, y + 1, z + 1), static_cast<std::int32_t>(t)});
  }
  std::sort(cells_.begin(), cells_.end());
}

Mesh::Near Mesh::facet_near(std::int32_t f, const Vec3& x, double reach) const {
  Near best;
  for (int k = 0; k < 3; ++k)  // (beyond the mesh's box: nothing is near)
    if (x[k] < lo_[k] - reach || x[k] > hi_[k] + reach) return best;
  std::int64_t i0[3], i1[3];
  for (int k = 0; k < 3; ++k) {
    i0[k] = static_cast<std::int64_t>(std::floor((x[k] - reach - lo_[k]) / cell_));
    i1[k] = static_cast<std::int64_t>(std::floor((x[k] + reach - lo_[k]) / cell_));
    // (outside the mesh's cells on an axis: nothing is near)
    i0[k] = std::max<std::int64_t>(i0[k], -1), i1[k] = std::min<std::int64_t>(i1[k], 2097150);
    if (i0[k] > i1[k]) return best;
  }
  for (auto a = i0[0]; a <= i1[0]; ++a)
    for (auto b = i0[1]; b <= i1[1]; ++b)
      for (auto c = i0[2]; c <= i1[2]; ++c) {
        const std::int64_t kk = key(a + 1, b + 1, c + 1);
        for (auto it = std::lower_bound(cells_.begin(), cells_.end(), std::pair<std::int64_t, std::int32_t>{kk, -1});
             it != cells_.end() && it->first == kk; ++it) {
          const std::int32_t t = it->second;
          if (facet_of_[t] != f) continue;
          const auto& tv = triangles_[t];
          Near n = closest(x, vertices_[tv[0]], vertices_[tv[1]], vertices_[tv[2]]);
          // (ties between triangles sharing the point: the lower index, whatever the cell order)
          if (n.d2 < best.d2 || (n.d2 == best.d2 && t < best.t)) n.t = t, best = n;
        }
      }
  if (best.d2 > reach * reach) best = Near{};
  return best;
}

// the surface view of facet f at its nearest point n: signed inside the facet (by the face's
// normal, an inner edge's two faces', an inner vertex's pseudo-normal), unsigned on its rim
Surface Mesh::view(const Near& n, const Vec3& x, std::int32_t f) const {
  const std::int32_t t = n.t;
  Vec3 side;  // the pseudo-normal where the point is inside the facet
  if (n.feature == 6) {
    side = normal_[t];
  } else if (n.feature >= 3) {
    const std::int32_t u = neighbor_[t][n.feature - 3];
    if (u >= 0 && facet_of_[u] == f) side = normal_[t] + normal_[u];
  } else {
    side = vertex_normal_[triangles_[t][n.feature]];
  }
  const Vec3 d = x - n.p;
  const double g = std::sqrt(n.d2);
  if (side == Vec3{}) return g > 0.0 ? Surface{g, d * (1.0 / g)} : Surface{0.0, normal_[t]};
  const double sign = dot(d, side) < 0.0 ? -1.0 : 1.0;
  if (!(g > 0.0)) return {0.0, normal_[t]};
  return {sign * g, d * (sign / g)};
}

Surface Mesh::nearest(std::int32_t f, const Vec3& x, double reach) const {
  const Near n = facet_near(f, x, reach);
  if (n.t < 0) return {reach, facet_normal_[f]};
  // on a crease (an edge or vertex shared with other facets): the nearest facet owns the point,
  // and of two equally near (the convex side) the one x faces more
  std::vector<std::int32_t> others;
  if (n.feature == 6) return view(n, x, f);  // inside a triangle: no crease
  if (n.feature >= 3) {
    const std::int32_t u = neighbor_[n.t][n.feature - 3];
    if (u >= 0 && facet_of_[u] != f) others.push_back(facet_of_[u]);
  } else {
    for (const auto g : vertex_facets_[triangles_[n.t][n.feature]])
      if (g != f) others.push_back(g);
  }
  const double tol = 1e-9 * cell_;
  for (const auto g : others) {
    const Near o = facet_near(g, x, reach);
    if (o.t < 0) continue;
    const double dg = std::sqrt(o.d2), df = std::sqrt(n.d2);
    const bool tie = std::abs(dg - df) <= tol;
    const double face_f = dot(x - n.p, facet_normal_[f]), face_g = dot(x - o.p, facet_normal_[g]);
    if (dg < df - tol || (tie && (face_g > face_f || (face_g == face_f && g < f)))) return {reach, facet_normal_[f]};
  }
  return view(n, x, f);
}

Surface mesh_nearest(const Wall& w, const Vec3& x) { return w.mesh->nearest(w.facet, x, w.reach); }

}  // namespace fracdem::walls
