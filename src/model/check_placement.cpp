// Where the particles are at the start, checked before anything runs (model/checker.hpp): inside
// the domain, in front of every wall, overlapping nothing; and the insert regions inside the domain.
#include "model/checker.hpp"
#include "neighbor/list.hpp"
#include "walls/motion.hpp"
#include "walls/shape.hpp"

namespace fracdem::model {

void check_placement(Checker& ck, const Model& m, const Particles& ps, const neighbor::Box& box) {
  for (const auto& in : m.inserters)
    for (int k = 0; k < m.dim && m.domain.bounded; ++k)
      if (!m.domain.periodic[k] && (in.lower[k] < m.domain.lower[k] || in.upper[k] > m.domain.upper[k]))
        ck.bad("insert", fmt::format("an insert region leaves the domain on axis {} ([{}, {}] not in [{}, {}])", k,
                                     in.lower[k], in.upper[k], m.domain.lower[k], m.domain.upper[k]));

  // initial geometry: inside the domain, in front of every wall, no overlaps
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Vec3& x = ps.x[i];
    for (int k = 0; k < m.dim && m.domain.bounded; ++k)
      if (!m.domain.periodic[k] && (x[k] < m.domain.lower[k] || x[k] > m.domain.upper[k]))
        ck.bad(fmt::format("particles[{}].position", i),
               fmt::format("particle {} is outside the domain on axis {} ({} not in [{}, {}])", i, k, x[k],
                           m.domain.lower[k], m.domain.upper[k]));
    for (std::size_t w = 0; w < m.walls.size(); ++w) {
      const Wall& wl = m.walls[w];
      const double dist = walls::nearest(wl, walls::pose(wl, WallState{}, m.start_time, m.start_time).to_wall(x)).gap;
      if (dist <= 0.0)
        ck.bad(fmt::format("particles[{}].position", i),
               fmt::format("particle {} is behind wall '{}' (its centre is {} m on the wrong side)", i, m.walls[w].name,
                           -dist));
      else if (dist < ps.radius[i] - m.eps)  // touching to within eps is touching
        ck.bad(fmt::format("particles[{}].position", i),
               fmt::format("particle {} overlaps wall '{}' by {} m at the start (move it at least {} m from the wall)",
                           i, m.walls[w].name, ps.radius[i] - dist, ps.radius[i]));
    }
  }
  // overlaps within eps are touching (a lattice of spacing one diameter has them by rounding);
  // beyond, the first few are named and the rest counted
  std::size_t overlaps = 0;
  constexpr std::size_t kNamed = 10;
  neighbor::List touching;
  touching.build(box, ps.x, ps.radius, 0.0, 1);
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::int32_t q = touching.row_upper(i); q < touching.row_end(i); ++q) {
      const std::int32_t j = touching.partner[q];
      const double overlap = ps.radius[i] + ps.radius[j] - norm(box.separation(ps.x[i], ps.x[j]));
      if (overlap <= m.eps) continue;
      if (++overlaps <= kNamed)
        ck.bad(fmt::format("particles[{}].position", j),
               fmt::format("particles {} and {} overlap by {:.6g} m at the start (contacts must begin during the run)",
                           i, j, overlap));
    }
  if (overlaps > kNamed)
    ck.bad("particles", fmt::format("{} more overlapping pairs at the start ({} in all)", overlaps - kNamed, overlaps));
}

}  // namespace fracdem::model
