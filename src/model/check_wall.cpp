// A wall's shape and motion, checked and normalised (docs/scenario.md, "Walls").
#include <cmath>
#include <numbers>

#include "model/checker.hpp"
#include "walls/mesh.hpp"

namespace fracdem::model {
namespace {

// a unit vector from v, or a problem at `where`
Vec3 unit(Checker& ck, const std::string& where, const Vec3& v, int dim, const char* what, const char* hint = "") {
  ck.check_vec(where, v, dim, what);
  const double n = norm(v);
  if (!(n > 0.0 && std::isfinite(n))) {
    ck.bad(where, fmt::format("the {} must be a non-zero vector{}", what, hint));
    return {};
  }
  return v * (1.0 / n);
}

void positive(Checker& ck, const std::string& where, double v, const char* what) {
  if (!(v > 0.0 && std::isfinite(v))) ck.bad(where, fmt::format("{} must be positive, got {}", what, v));
}

// a mesh's triangles checked and indexed (each problem at its triangle, and its line of the file)
void mesh(Checker& ck, const WallSpec& ws, const std::string& where, Wall& wall) {
  std::vector<walls::MeshProblem> problems;
  if (!(ws.crease_angle >= 0.0 && ws.crease_angle <= std::numbers::pi))
    ck.bad(where + ".mesh.crease_angle",
           fmt::format("crease_angle must be between 0 and pi (rad), got {}", ws.crease_angle));
  if (ws.triangles.empty()) {
    ck.bad(where + ".mesh", "the mesh has no triangles");
    return;
  }
  wall.mesh = walls::Mesh::build(ws.triangles, ws.crease_angle, ws.closed, problems);
  for (std::size_t q = 0; q < problems.size() && q < 10; ++q) {
    const auto t = problems[q].triangle;
    const int line = t >= 0 && static_cast<std::size_t>(t) < ws.triangle_lines.size() ? ws.triangle_lines[t] : 0;
    const std::string file = ws.mesh_file.empty() ? "the mesh" : ws.mesh_file;
    ck.bad(where + ".mesh", fmt::format("triangle {} ({}{}) {}", t, file, line > 0 ? fmt::format(" line {}", line) : "",
                                        problems[q].what));
  }
  if (problems.size() > 10)
    ck.bad(where + ".mesh", fmt::format("and {} more problems of the mesh", problems.size() - 10));
  if (!problems.empty()) wall.mesh.reset();
}

void shape(Checker& ck, const WallSpec& ws, const std::string& where, int dim, Wall& wall) {
  const bool three = dim == 3;
  const char* names[] = {"plane", "rectangle", "disc", "cylinder", "cone", "mesh"};
  const char* name = names[static_cast<int>(ws.kind)];
  if (!three && ws.kind != WallKind::Plane && ws.kind != WallKind::Cylinder)
    ck.bad(where, fmt::format("a {} wall needs 3 dimensions (in {}-D: plane{})", name, dim,
                              dim == 2 ? " or cylinder, a circle about the z axis" : ""));
  if (dim == 1 && ws.kind == WallKind::Cylinder) ck.bad(where, "a cylinder wall needs 2 or 3 dimensions");
  ck.check_vec(where + ".point", ws.point, dim, "point");
  wall.point = ws.point;
  switch (ws.kind) {
    case WallKind::Plane:
      wall.normal = unit(ck, where + ".normal", ws.normal, dim, "normal", " pointing into the domain");
      break;
    case WallKind::Rectangle: {
      wall.normal = unit(ck, where + ".rectangle.normal", ws.normal, dim, "normal");
      const Vec3 u = unit(ck, where + ".rectangle.u", ws.u, dim, "side direction u");
      wall.u = u - wall.normal * dot(u, wall.normal);
      const double nu = norm(wall.u);
      if (!(nu > 1e-6))
        ck.bad(where + ".rectangle.u", "u must not be parallel to the normal (it gives the first side's direction)");
      else
        wall.u = wall.u * (1.0 / nu);
      wall.v = cross(wall.normal, wall.u);
      positive(ck, where + ".rectangle.size", ws.size[0], "the first side's length (m)");
      positive(ck, where + ".rectangle.size", ws.size[1], "the second side's length (m)");
      wall.half[0] = 0.5 * ws.size[0], wall.half[1] = 0.5 * ws.size[1];
      break;
    }
    case WallKind::Disc:
      wall.normal = unit(ck, where + ".disc.normal", ws.normal, dim, "normal");
      positive(ck, where + ".disc.radius", ws.radius, "the radius (m)");
      wall.radius = ws.radius;
      if (ws.radius > 0.0 && !(ws.inner_radius >= 0.0 && ws.inner_radius < ws.radius))
        ck.bad(where + ".disc.inner_radius",
               fmt::format("inner_radius (the hole's, m) must be at least 0 and below the radius {}, got {}", ws.radius,
                           ws.inner_radius));
      wall.inner_radius = ws.inner_radius;
      break;
    case WallKind::Cylinder:
      wall.axis = three ? unit(ck, where + ".cylinder.axis", ws.axis, 3, "axis") : Vec3{0.0, 0.0, 1.0};
      positive(ck, where + ".cylinder.radius", ws.radius, "the radius (m)");
      wall.radius = ws.radius;
      wall.bounded = ws.length.has_value();
      if (ws.length) positive(ck, where + ".cylinder.length", *ws.length, "the length (m)");
      if (ws.length && !three) ck.bad(where + ".cylinder.length", "in 2-D a cylinder is a circle: give no length");
      wall.s0 = 0.0, wall.s1 = ws.length.value_or(1.0), wall.r0 = wall.r1 = ws.radius;
      break;
    case WallKind::Mesh:
      if (three) mesh(ck, ws, where, wall);
      break;
    case WallKind::Cone: {
      wall.axis = unit(ck, where + ".cone.axis", ws.axis, 3, "axis");
      const double a = ws.half_angle;
      if (!(a > 0.0 && a < 0.5 * std::numbers::pi - 1e-6))
        ck.bad(where + ".cone.half_angle",
               fmt::format("half_angle must be between 0 and pi/2 (rad, from the axis), got {}", a));
      if (!(ws.from >= 0.0 && ws.to > ws.from && std::isfinite(ws.to)))
        ck.bad(where + ".cone.from",
               fmt::format("from and to are distances from the apex along the axis, 0 <= from < to (m), got {} "
                           "and {}",
                           ws.from, ws.to));
      wall.s0 = ws.from, wall.s1 = ws.to, wall.r0 = ws.from * std::tan(a), wall.r1 = ws.to * std::tan(a);
      break;
    }
  }
  wall.side = ws.side;
}

void vibration(Checker& ck, const VibrationSpec& vb, const std::string& where, int dim, Wall& wall) {
  if (!(vb.amplitude >= 0.0 && std::isfinite(vb.amplitude)))
    ck.bad(where + ".amplitude", fmt::format("amplitude must be zero or positive (m), got {}", vb.amplitude));
  if (!(vb.frequency >= 0.0 && std::isfinite(vb.frequency)))
    ck.bad(where + ".frequency", fmt::format("frequency must be zero or positive (Hz), got {}", vb.frequency));
  wall.amplitude = vb.amplitude;
  wall.omega = 2.0 * std::numbers::pi * vb.frequency;
  wall.phase = vb.phase;
  if (!std::isfinite(wall.amplitude * wall.omega * wall.omega))
    ck.bad(where + ".frequency", fmt::format("the wall's acceleration A (2 pi f)^2 = {:.4g} m/s^2 is beyond double "
                                             "precision",
                                             wall.amplitude * wall.omega * wall.omega));
  if (vb.direction) wall.direction = unit(ck, where + ".direction", *vb.direction, dim, "direction");
}

void velocity(Checker& ck, const VelocitySpec& vs, const std::string& where, int dim, Wall& wall) {
  for (std::size_t k = 0; k < vs.values.size(); ++k) ck.check_vec(where, vs.values[k], dim, "velocity");
  if (vs.times.empty()) {  // constant
    wall.times = {wall.start_time};
    wall.velocities = vs.values;
  } else {
    if (vs.times.size() != vs.values.size())
      ck.bad(where + ".values", fmt::format("the velocity table has {} times and {} values: give one value per time",
                                            vs.times.size(), vs.values.size()));
    for (std::size_t k = 1; k < vs.times.size(); ++k)
      if (!(vs.times[k] > vs.times[k - 1]))
        ck.bad(where + ".times",
               fmt::format("times must increase: times[{}] = {} after {}", k, vs.times[k], vs.times[k - 1]));
    wall.times = vs.times;
    wall.velocities = vs.values;
    wall.velocities.resize(wall.times.size());
  }
  wall.displaced.assign(wall.times.size(), Vec3{});
  for (std::size_t k = 1; k < wall.times.size(); ++k)
    wall.displaced[k] = wall.displaced[k - 1] +
                        (wall.velocities[k - 1] + wall.velocities[k]) * (0.5 * (wall.times[k] - wall.times[k - 1]));
}

void rotation(Checker& ck, const RotationSpec& rs, const std::string& where, int dim, Wall& wall) {
  if (dim == 1) ck.bad(where, "a wall rotates in 2 or 3 dimensions");
  ck.check_vec(where + ".axis_point", rs.axis_point, dim, "axis_point");
  wall.axis_point = rs.axis_point;
  if (dim == 3) {
    if (!rs.axis)
      ck.bad(where, "rotation needs an axis (a direction; the rotation is right-handed about it)");
    else
      wall.spin_axis = unit(ck, where + ".axis", *rs.axis, 3, "axis");
  } else {
    if (rs.axis) ck.bad(where + ".axis", "in 2-D a wall rotates about the z axis: give no axis");
    wall.spin_axis = {0.0, 0.0, 1.0};
  }
  if (!std::isfinite(rs.rate)) ck.bad(where + ".rate", "the rate must be finite (rad/s)");
  wall.rotates = true;
  wall.rate = rs.rate;
}

void servo(Checker& ck, const ServoSpec& sv, const std::string& where, Wall& wall) {
  if (wall.kind != WallKind::Plane && wall.kind != WallKind::Rectangle && wall.kind != WallKind::Disc)
    ck.bad(where, "a servo moves a wall along its normal: a plane, rectangle or disc");
  if (sv.stress.has_value() == sv.force.has_value())
    ck.bad(where, "a servo holds either a stress (Pa) or a force (N): give one of them");
  positive(ck, where + ".gain", sv.gain, "the gain (m/s per Pa, or per N with force)");
  positive(ck, where + ".max_speed", sv.max_speed, "max_speed (m/s)");
  if (sv.area) positive(ck, where + ".area", *sv.area, "the area (m^2)");
  if (sv.force && sv.area) ck.bad(where + ".area", "an area goes with a stress, not with a force");
  wall.servo = true;
  wall.max_speed = sv.max_speed;
  if (sv.force) {
    if (!(*sv.force >= 0.0 && std::isfinite(*sv.force)))
      ck.bad(where + ".force",
             fmt::format("the force must be zero or positive (N, pressing on the wall), got {}", *sv.force));
    wall.target = sv.force.value_or(0.0);
    wall.gain = sv.gain;
    return;
  }
  if (sv.stress && !(*sv.stress >= 0.0 && std::isfinite(*sv.stress)))
    ck.bad(where + ".stress", fmt::format("the stress must be zero or positive (Pa), got {}", *sv.stress));
  wall.area = sv.area.value_or(wall.kind == WallKind::Rectangle ? 4.0 * wall.half[0] * wall.half[1]
                               : wall.kind == WallKind::Disc    ? std::numbers::pi * wall.radius * wall.radius
                                                                : -1.0);  // a plane's: the domain's (servo_areas)
  wall.target = sv.stress.value_or(0.0);                               // a stress until the area is known (servo_areas)
  wall.gain = sv.gain;
}

}  // namespace

Wall check_wall(Checker& ck, const WallSpec& ws, const std::string& where, int dim, double start_time) {
  Wall wall;
  wall.kind = ws.kind;
  wall.start_time = start_time;
  shape(ck, ws, where, dim, wall);
  wall.direction = wall.normal;
  const int translations = ws.vibration.has_value() + ws.velocity.has_value() + ws.servo.has_value();
  if (translations > 1)
    ck.bad(where, "a wall moves by one of vibration, velocity or servo (rotation beside either of the first two)");
  if (ws.servo && ws.rotation) ck.bad(where + ".servo", "a servo wall moves along its normal: it cannot also rotate");
  if (ws.vibration) vibration(ck, *ws.vibration, where + ".vibration", dim, wall);
  if (ws.velocity) velocity(ck, *ws.velocity, where + ".velocity", dim, wall);
  if (ws.rotation) rotation(ck, *ws.rotation, where + ".rotation", dim, wall);
  if (ws.servo) servo(ck, *ws.servo, where + ".servo", wall);
  return wall;
}

void servo_areas(Checker& ck, Model& m) {
  for (std::size_t w = 0; w < m.walls.size(); ++w) {
    Wall& wl = m.walls[w];
    if (!wl.servo) continue;
    if (wl.area < 0.0) {
      // a plane's stress area: the domain's cross-section normal to it (the plane along an axis)
      int axis = -1;
      for (int k = 0; k < m.dim; ++k)
        if (std::abs(wl.normal[k]) == 1.0) axis = k;
      wl.area = 1.0;
      for (int k = 0; k < m.dim; ++k)
        if (k != axis) wl.area *= m.domain.length()[k];
      if (axis < 0 || !m.domain.bounded) {
        ck.bad(fmt::format("walls[{}].servo.area", wl.group),
               "a servo plane's stress needs its area: give servo.area (m^2), or a domain and a normal along an "
               "axis (its cross-section is the area)");
        wl.area = 1.0;
      }
    }
    if (wl.area > 0.0) wl.target *= wl.area, wl.gain /= wl.area;  // the stress target and gain as forces
  }
}

}  // namespace fracdem::model
