#pragma once
// A triangle mesh wall (docs/model.md, "Mesh walls"): its triangles grouped into facets, the
// connected regions whose neighbouring triangles meet at less than the crease angle. Each facet is
// one wall of the model (one contact per particle and facet), so a particle rolling across the
// seams inside a facet keeps one contact, its history and springs with it; where a facet meets
// another at a convex crease, a particle touching the crease belongs to one of them (the one it
// touches already, else the one it faces more), never to both.
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "walls/shape.hpp"

namespace fracdem::walls {

/// What is wrong with a mesh, at a triangle (its index in the file's order).
struct MeshProblem {
  std::int64_t triangle = -1;
  std::string what;
};

class Mesh {
 public:
  /// The mesh of `triangles` (oriented: each normal, by the right-hand rule, points to where the
  /// particles are). Problems (a degenerate triangle, an edge of three triangles, neighbours
  /// oriented against each other, a gap between triangles that nearly meet, an open edge of a
  /// `closed` mesh) go into `problems`.
  static std::shared_ptr<const Mesh> build(const std::vector<std::array<Vec3, 3>>& triangles, double crease_angle,
                                           bool closed, std::vector<MeshProblem>& problems);

  std::int32_t facets() const { return static_cast<std::int32_t>(facet_normal_.size()); }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<std::int32_t, 3>>& triangles() const { return triangles_; }
  const std::vector<std::int32_t>& facet_of() const { return facet_of_; }
  const std::vector<Vec3>& facet_normal() const { return facet_normal_; }

  /// Facet f's surface as a wall sees x: its nearest point's gap and normal, signed where the
  /// point is inside the facet (its pseudo-normal says the side), unsigned on the facet's rim. A
  /// point on a crease belongs to the facet it is nearest, and where two are equally near (the
  /// convex side of a crease) to the one it faces more: to the others, and beyond `reach` of
  /// every triangle of f, the facet is `reach` away.
  Surface nearest(std::int32_t f, const Vec3& x, double reach) const;

 private:
  struct Near {
    double d2 = INFINITY;
    Vec3 p;
    int feature = 6;  // 0..2 vertex k, 3..5 edge from vertex k to k + 1, 6 face
    std::int32_t t = -1;
  };
  static Near closest(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);
  Near facet_near(std::int32_t f, const Vec3& x, double reach) const;
  Surface view(const Near& n, const Vec3& x, std::int32_t f) const;
  double weld(const std::vector<std::array<Vec3, 3>>& tris, std::vector<MeshProblem>& problems);
  void connect(bool closed, double mean_edge, std::vector<MeshProblem>& problems);
  void group(double crease_angle);
  void pseudo_normals();
  void index();

  std::vector<Vec3> vertices_;
  std::vector<std::array<std::int32_t, 3>> triangles_;
  std::vector<Vec3> normal_;                           // per triangle, unit
  std::vector<std::array<std::int32_t, 3>> neighbor_;  // per triangle edge k (k, k+1): the other triangle, or -1
  std::vector<std::int32_t> facet_of_;
  std::vector<Vec3> facet_normal_;   // mean, unit
  std::vector<Vec3> vertex_normal_;  // angle-weighted pseudo-normal within its facet (zero: on a facet's rim)
  std::vector<std::vector<std::int32_t>> vertex_facets_;  // the facets a vertex's triangles are in
  // the cell index: (cell key, triangle) pairs sorted by key
  double cell_ = 1.0, diag_ = 0.0;
  Vec3 lo_, hi_;  // the mesh's box
  std::vector<std::pair<std::int64_t, std::int32_t>> cells_;
};

}  // namespace fracdem::walls
