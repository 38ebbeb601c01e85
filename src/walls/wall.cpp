// A wall's prescribed translation: a vibration, or a velocity table integrated exactly (docs/model.md, "Walls").
#include <algorithm>
#include <cmath>

#include "fracdem/walls.hpp"

namespace fracdem {
namespace {

// the displacement since times[0] of the piecewise-linear velocity (held at its end values)
Vec3 since_first(const Wall& w, double t) {
  const auto& T = w.times;
  const auto& V = w.velocities;
  if (t <= T.front()) return V.front() * (t - T.front());
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  const double h = t - T[k];
  if (k + 1 == T.size()) return w.displaced[k] + V[k] * h;
  const Vec3 a = (V[k + 1] - V[k]) * (1.0 / (T[k + 1] - T[k]));
  return w.displaced[k] + V[k] * h + a * (0.5 * h * h);
}

}  // namespace

Vec3 Wall::offset(double t) const {
  if (!velocities.empty()) return since_first(*this, t) - since_first(*this, start_time);
  return direction * (amplitude * std::sin(omega * t + phase));
}

Vec3 Wall::velocity(double t) const {
  if (!velocities.empty()) {
    if (t <= times.front()) return velocities.front();
    if (t >= times.back()) return velocities.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double f = (t - times[k]) / (times[k + 1] - times[k]);
    return velocities[k] + (velocities[k + 1] - velocities[k]) * f;
  }
  return direction * (amplitude * omega * std::cos(omega * t + phase));
}

}  // namespace fracdem
