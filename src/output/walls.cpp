#include "output/walls.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "output/vtk.hpp"
#include "walls/mesh.hpp"
#include "walls/motion.hpp"
#include "walls/shape.hpp"

namespace fracdem::io {
namespace {

constexpr int kRound = 64;  // segments around a disc, cylinder or cone

// the drawing: points (the wall's own frame until placed), triangles (3-D) or segments (2-D), per cell its wall
struct Drawing {
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 3>> triangles;
  std::vector<std::array<std::int64_t, 2>> segments;
  std::vector<std::int32_t> triangle_wall, segment_wall;
  std::int64_t add(const Vec3& p) {
    points.push_back(p);
    return static_cast<std::int64_t>(points.size()) - 1;
  }
  void triangle(std::int64_t a, std::int64_t b, std::int64_t c, std::int32_t w) {
    triangles.push_back({a, b, c}), triangle_wall.push_back(w);
  }
  void segment(std::int64_t a, std::int64_t b, std::int32_t w) {
    segments.push_back({a, b}), segment_wall.push_back(w);
  }
};

struct Box {
  Vec3 lo, hi;
};

// where the infinite walls are cut: the domain, or the particles' and walls' box padded by a fifth
Box scene(const Model& m, const State& st) {
  if (m.domain.bounded) return {m.domain.lower, m.domain.upper};
  Box b{Vec3{INFINITY, INFINITY, INFINITY}, Vec3{-INFINITY, -INFINITY, -INFINITY}};
  const auto see = [&](const Vec3& x, double r) {
    for (int k = 0; k < 3; ++k) b.lo[k] = std::min(b.lo[k], x[k] - r), b.hi[k] = std::max(b.hi[k], x[k] + r);
  };
  for (std::size_t i = 0; i < st.particles.size(); ++i) see(st.particles.x[i], st.particles.radius[i]);
  for (const auto& w : m.walls) see(w.point, 0.0);
  double span = 0.0;
  for (int k = 0; k < m.dim; ++k) span = std::max(span, b.hi[k] - b.lo[k]);
  if (!(span > 0.0)) span = 1.0;
  for (int k = 0; k < 3; ++k) {
    const bool used = k < m.dim;
    b.lo[k] = used ? b.lo[k] - 0.2 * span : 0.0, b.hi[k] = used ? b.hi[k] + 0.2 * span : 0.0;
  }
  return b;
}

// the plane (point p, unit normal n) cut to box b: a convex polygon in 3-D, a segment in 2-D
void plane(Drawing& d, const Vec3& p, const Vec3& n, const Box& b, int dim, std::int32_t w) {
  std::vector<Vec3> cut;
  const auto corner = [&](int c) {
    return Vec3{(c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, dim == 3 && (c & 4) ? b.hi.z : b.lo.z};
  };
  for (int c = 0; c < (dim == 3 ? 8 : 4); ++c)
    for (int k = 0; k < dim; ++k) {
      const int e = c | (1 << k);
      if (e == c) continue;
      const Vec3 a = corner(c), z = corner(e);
      const double fa = dot(a - p, n), fz = dot(z - p, n);
      if ((fa < 0.0) != (fz < 0.0) || fa == 0.0) cut.push_back(a + (z - a) * (fa / (fa - fz)));
    }
  if (cut.size() < 2) return;
  Vec3 c;
  for (const auto& q : cut) c += q * (1.0 / static_cast<double>(cut.size()));
  if (dim == 2) {
    auto [lo, hi] = std::minmax_element(cut.begin(), cut.end(), [&](const Vec3& x, const Vec3& y) {
      const Vec3 t{-n.y, n.x, 0.0};
      return dot(x, t) < dot(y, t);
    });
    d.segment(d.add(*lo), d.add(*hi), w);
    return;
  }
  const Vec3 a = walls::normal_to(n), bb = cross(n, a);
  std::sort(cut.begin(), cut.end(), [&](const Vec3& x, const Vec3& y) {
    return std::atan2(dot(x - c, bb), dot(x - c, a)) < std::atan2(dot(y - c, bb), dot(y - c, a));
  });
  const std::int64_t mid = d.add(c), first = static_cast<std::int64_t>(d.points.size());
  for (const auto& q : cut) d.add(q);
  const auto k = static_cast<std::int64_t>(cut.size());
  for (std::int64_t q = 0; q < k; ++q) d.triangle(mid, first + q, first + (q + 1) % k, w);
}

// a surface of revolution: rings at (s, r) along the axis (one ring and the centre: a disc)
void revolved(Drawing& d, const Vec3& apex, const Vec3& axis, double s0, double r0, double s1, double r1, int dim,
              std::int32_t w) {
  const Vec3 a = dim == 3 ? walls::normal_to(axis) : Vec3{1.0, 0.0, 0.0}, b = cross(axis, a);
  const auto ring = [&](double s, double r) {
    const auto first = static_cast<std::int64_t>(d.points.size());
    for (int q = 0; q < kRound; ++q) {
      const double t = 2.0 * std::numbers::pi * q / kRound;
      d.add(apex + axis * s + a * (r * std::cos(t)) + b * (r * std::sin(t)));
    }
    return first;
  };
  if (dim == 2) {  // a circle
    const auto first = ring(0.0, r0);
    for (int q = 0; q < kRound; ++q) d.segment(first + q, first + (q + 1) % kRound, w);
    return;
  }
  const auto p = ring(s0, r0), z = ring(s1, r1);
  for (int q = 0; q < kRound; ++q) {
    const int n = (q + 1) % kRound;
    d.triangle(p + q, p + n, z + n, w), d.triangle(p + q, z + n, z + q, w);
  }
}

void draw(Drawing& d, const Wall& wl, const Box& b, int dim, std::int32_t w) {
  switch (wl.kind) {
    case WallKind::Mesh: {
      if (wl.facet != 0) return;  // (the facets share the mesh: drawn once)
      const auto first = static_cast<std::int64_t>(d.points.size());
      for (const auto& v : wl.mesh->vertices()) d.add(v);
      for (const auto& t : wl.mesh->triangles()) d.triangle(first + t[0], first + t[1], first + t[2], w);
      return;
    }
    case WallKind::Plane:
      return plane(d, wl.point, wl.normal, b, dim, w);
    case WallKind::Rectangle: {
      const Vec3 u = wl.u * wl.half[0], v = wl.v * wl.half[1];
      const auto p0 = d.add(wl.point - u - v), p1 = d.add(wl.point + u - v), p2 = d.add(wl.point + u + v),
                 p3 = d.add(wl.point - u + v);
      d.triangle(p0, p1, p2, w), d.triangle(p0, p2, p3, w);
      return;
    }
    case WallKind::Disc: {
      const Vec3 a = walls::normal_to(wl.normal), bb = cross(wl.normal, a);
      const auto ring = [&](double r) {
        const auto first = static_cast<std::int64_t>(d.points.size());
        for (int q = 0; q < kRound; ++q) {
          const double t = 2.0 * std::numbers::pi * q / kRound;
          d.add(wl.point + a * (r * std::cos(t)) + bb * (r * std::sin(t)));
        }
        return first;
      };
      if (wl.inner_radius > 0.0) {  // an annulus
        const auto in = ring(wl.inner_radius), out = ring(wl.radius);
        for (int q = 0; q < kRound; ++q) {
          const int n = (q + 1) % kRound;
          d.triangle(in + q, out + q, out + n, w), d.triangle(in + q, out + n, in + n, w);
        }
        return;
      }
      const auto c = d.add(wl.point), first = ring(wl.radius);
      for (int q = 0; q < kRound; ++q) d.triangle(c, first + q, first + (q + 1) % kRound, w);
      return;
    }
    case WallKind::Cylinder:
    case WallKind::Cone: {
      double s0 = wl.s0, s1 = wl.s1;
      if (!wl.bounded) {  // the box's extent along the axis
        s0 = INFINITY, s1 = -INFINITY;
        for (int c = 0; c < 8; ++c) {
          const Vec3 x{(c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z};
          const double s = dot(x - wl.point, wl.axis);
          s0 = std::min(s0, s), s1 = std::max(s1, s);
        }
      }
      return revolved(d, wl.point, wl.axis, s0, wl.r0, s1, wl.r1, dim, w);
    }
  }
}

}  // namespace

std::string walls_rows(const Model& m, const State& st) {
  std::string rows;
  const auto loads = wall_loads(m, st);
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    WallLoad l = loads[w];
    if (w > 0 && m.walls[w].group == m.walls[w - 1].group) continue;  // a mesh's facets: one row, their sum
    for (std::size_t v = w + 1; v < m.walls.size() && m.walls[v].group == m.walls[w].group; ++v)
      l.force += loads[v].force, l.torque += loads[v].torque;
    fmt::format_to(std::back_inserter(rows), "{:.15g},{},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},", st.time,
                   m.walls[w].name, l.point.x, l.point.y, l.point.z, l.velocity.x, l.velocity.y, l.velocity.z);
    fmt::format_to(std::back_inserter(rows), "{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g}\n", l.force.x, l.force.y,
                   l.force.z, l.torque.x, l.torque.y, l.torque.z);
  }
  return rows;
}

bool walls_drawn(const Model& m) { return m.dim >= 2 && !m.walls.empty(); }

std::vector<std::int32_t> moving_walls(const Model& m) {
  std::vector<std::int32_t> out;
  for (const Wall& w : m.walls)
    if (w.moves() && (out.empty() || out.back() != w.group)) out.push_back(w.group);
  return out;
}

bool still_walls(const Model& m) {
  return std::any_of(m.walls.begin(), m.walls.end(), [](const Wall& w) { return !w.moves(); });
}

std::string walls_vtp(const Model& m, const State& st, std::int32_t group) {
  Drawing d;
  const Box b = scene(m, st);
  std::vector<double> points, velocity;
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    if (group >= 0 ? m.walls[w].group != group : m.walls[w].moves()) continue;
    const auto first = d.points.size();
    // an infinite wall is cut to the box where the wall stands now (in its own frame)
    const walls::Pose p = walls::pose(m.walls[w], st.walls[w], st.time, st.time);
    Box own = b;
    if (!p.turned) own = {b.lo - p.shift, b.hi - p.shift};
    draw(d, m.walls[w], own, m.dim, m.walls[w].group);
    for (std::size_t q = first; q < d.points.size(); ++q) {
      const Vec3 x = p.point_to_world(d.points[q]), v = p.surface_velocity(x);
      for (int k = 0; k < 3; ++k) points.push_back(x[k]), velocity.push_back(v[k]);
    }
  }
  const bool lines = m.dim == 2;
  std::vector<std::int64_t> connectivity, offsets;
  if (lines)
    for (const auto& s : d.segments) connectivity.insert(connectivity.end(), s.begin(), s.end());
  else
    for (const auto& t : d.triangles) connectivity.insert(connectivity.end(), t.begin(), t.end());
  const std::size_t cells = lines ? d.segments.size() : d.triangles.size(), per = lines ? 2 : 3;
  for (std::size_t c = 0; c < cells; ++c) offsets.push_back(static_cast<std::int64_t>((c + 1) * per));
  const std::vector<std::int32_t>& wall = lines ? d.segment_wall : d.triangle_wall;
  std::string data;
  std::vector<std::size_t> at;
  const auto add = [&](const auto& v) {
    at.push_back(data.size());
    append_block(data, v);
  };
  add(velocity), add(wall), add(points), add(connectivity), add(offsets);
  const char* tag = lines ? "Lines" : "Polys";
  std::string xml =
      polydata_head(st.time) +
      fmt::format(
          "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
          "NumberOfPolys=\"{}\">\n"
          "      <PointData Vectors=\"velocity\">\n"
          "        <DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"appended\" "
          "offset=\"{}\"/>\n"
          "      </PointData>\n"
          "      <CellData Scalars=\"wall\">\n"
          "        <DataArray type=\"Int32\" Name=\"wall\" format=\"appended\" offset=\"{}\"/>\n"
          "      </CellData>\n"
          "      <Points>\n"
          "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n"
          "      </Points>\n"
          "      <{}>\n"
          "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n"
          "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n"
          "      </{}>\n"
          "    </Piece>\n"
          "  </PolyData>\n"
          "  <AppendedData encoding=\"raw\">\n_",
          d.points.size(), lines ? cells : 0, lines ? 0 : cells, at[0], at[1], at[2], tag, at[3], at[4], tag);
  xml += data;
  xml += kPolydataTail;
  return xml;
}

}  // namespace fracdem::io
