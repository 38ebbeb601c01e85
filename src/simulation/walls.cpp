// What the particles exert on the walls, and the servo walls' motion from it (docs/model.md, "Walls").
#include <algorithm>
#include <functional>
#include <vector>

#include "contact/friction.hpp"
#include "contact/state_geometry.hpp"
#include "core/exact_sum.hpp"
#include "fracdem/simulation.hpp"
#include "simulation/cache.hpp"
#include "simulation/walls.hpp"

namespace fracdem {

namespace {

// each wall's load, its sums handed to `reduce` (the processes of a split run add theirs) first
std::vector<WallLoad> loads(const Model& m, const State& st,
                            const std::function<void(std::vector<core::ExactSum>&)>* reduce) {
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
  std::vector<core::ExactSum> sum(6 * m.walls.size());  // per wall: force, torque
  for (const Part& q : parts)
    for (int a = 0; a < 3; ++a) sum[6 * q.wall + a] += q.f[a], sum[6 * q.wall + 3 + a] += q.torque[a];
  if (reduce) (*reduce)(sum);
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    out[w].force = {sum[6 * w].value(), sum[6 * w + 1].value(), sum[6 * w + 2].value()};
    out[w].torque = {sum[6 * w + 3].value(), sum[6 * w + 4].value(), sum[6 * w + 5].value()};
  }
  return out;
}

}  // namespace

std::vector<WallLoad> wall_loads(const Model& m, const State& st) { return loads(m, st, nullptr); }

namespace walls {

void servo_velocities(const Model& m, State& st) {
  if (std::none_of(m.walls.begin(), m.walls.end(), [](const Wall& w) { return w.servo; })) return;
  // (a split run: the loads of every process's particles)
  const auto* reduce =
      st.cache && st.cache->contact.split.reduce_walls ? &st.cache->contact.split.reduce_walls : nullptr;
  const std::vector<WallLoad> load = loads(m, st, reduce);
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    const Wall& wl = m.walls[w];
    if (!wl.servo) continue;
    const double pressing = -dot(load[w].force, wl.normal);  // the particles push it back along -normal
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
