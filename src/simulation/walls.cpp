// What the particles exert on the walls, and the servo walls' motion from it (docs/model.md, "Walls").
#include <algorithm>
#include <vector>

#include "contact/friction.hpp"
#include "contact/state_geometry.hpp"
#include "core/exact_sum.hpp"
#include "fracdem/simulation.hpp"
#include "simulation/walls.hpp"

namespace fracdem {

std::vector<WallLoad> wall_loads(const Model& m, const State& st) {
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  std::vector<WallLoad> out(m.walls.size());
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const walls::Pose p = contact::wall_pose(m, st, w, st.time);
    out[w].point = walls::reference(m.walls[w], p);
    out[w].velocity = p.surface_velocity(out[w].point);
  }
  // each wall's contacts summed exactly (the same bits in any order of slots or of particles in
  // memory, and split between processes: their sums add as the words of exact sums)
  struct Part {
    std::int32_t wall;
    Vec3 f, torque;
  };
  std::vector<Part> parts;
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k) || ct.j[k] >= 0 || !ct.touching(k)) continue;
    const contact::WallContact wc = contact::state_wall_contact(m, st, P.x, P.v, st.time, k);
    Vec3 f = wc.g.e * ct.force(k);  // on the wall
    if (m.rotation) f += contact::at3(contact::friction_half(m, ct, k, ct.parity) + laws::friction::kFt);
    if (m.vector_offset >= 0) f += contact::committed_off_normal(m, ct, k);
    const std::int32_t w = wall_of(ct.j[k]);
    parts.push_back({w, f, cross(wc.point - out[w].point, f)});
  }
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.wall < b.wall; });
  for (std::size_t first = 0; first < parts.size();) {
    const std::int32_t w = parts[first].wall;
    core::ExactSum sum[6];  // force, torque
    std::size_t q = first;
    for (; q < parts.size() && parts[q].wall == w; ++q)
      for (int a = 0; a < 3; ++a) sum[a] += parts[q].f[a], sum[3 + a] += parts[q].torque[a];
    out[w].force = {sum[0].value(), sum[1].value(), sum[2].value()};
    out[w].torque = {sum[3].value(), sum[4].value(), sum[5].value()};
    first = q;
  }
  return out;
}

namespace walls {

void servo_velocities(const Model& m, State& st) {
  if (std::none_of(m.walls.begin(), m.walls.end(), [](const Wall& w) { return w.servo; })) return;
  const std::vector<WallLoad> loads = wall_loads(m, st);
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const Wall& wl = m.walls[w];
    if (!wl.servo) continue;
    const double pressing = -dot(loads[w].force, wl.normal);  // the particles push it back along -normal
    const double speed = std::clamp(wl.gain * (wl.target - pressing), -wl.max_speed, wl.max_speed);
    st.walls[w].velocity = wl.normal * speed;
  }
}

void servo_advance(const Model& m, State& st, double dt) {
  for (std::size_t w = 0; w < m.walls.size(); ++w)
    if (m.walls[w].servo) st.walls[w].offset += st.walls[w].velocity * dt;
}

}  // namespace walls
}  // namespace fracdem
