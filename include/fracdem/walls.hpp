#pragma once
// Walls: their shapes and their motions, as the user gives them (WallSpec) and as the model holds
// them (Wall). A wall's shape is given where it stands at the model's start time; its motion
// moves it rigidly from there (docs/model.md, "Walls"). The motion of a servo wall depends on the
// run: its offset lives in the State (WallState).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fracdem/vec.hpp"

namespace fracdem {
namespace walls {
class Mesh;  // a mesh wall's triangles, facets and their index (built by compile)
}

// Plane: infinite, one-sided (a particle behind it is pushed back out). Rectangle, Disc: bounded
// plates, touched from either side. Cylinder, Cone: surfaces of revolution, one-sided along their
// length (the side the particles are on), touched by their rims from either side.
// Mesh: a triangle mesh (an STL file), one-sided where its triangles face (docs/model.md, "Mesh walls").
enum class WallKind : std::uint8_t { Plane, Rectangle, Disc, Cylinder, Cone, Mesh };
enum class WallSide : std::uint8_t { Inner, Outer };  // of a cylinder or cone: where the particles are

/// A sinusoidal displacement of a wall: x(t) = A sin(2 pi f t + phase) along `direction`.
struct VibrationSpec {
  double amplitude = 0.0;         // m
  double frequency = 0.0;         // Hz
  double phase = 0.0;             // rad
  std::optional<Vec3> direction;  // unit; default the wall's normal
};

/// A prescribed translation velocity: constant (one value), or piecewise linear in time through
/// (times[k], values[k]) and held at its end values outside them.
struct VelocitySpec {
  std::vector<double> times;  // s, increasing; empty: constant
  std::vector<Vec3> values;   // m/s
};

/// Rotation about a fixed axis at a constant angular velocity (right-handed about `axis`).
struct RotationSpec {
  Vec3 axis_point;
  std::optional<Vec3> axis;  // 3-D; in 2-D the z axis
  double rate = 0.0;         // rad/s
};

/// Servo control: the wall moves along its normal at v = gain (target - stress), |v| <= max_speed,
/// to hold the normal stress (or force) the particles exert on it.
struct ServoSpec {
  std::optional<double> stress;  // Pa (2-D: N/m), over `area`
  std::optional<double> force;   // N, instead of stress
  std::optional<double> area;    // m^2; default the plate's, or the domain's cross-section
  double gain = 0.0;             // m/(s Pa), or m/(s N) with force
  double max_speed = 0.0;        // m/s
};

/// A wall: a plane by {name, point, normal} (its first fields, the spec of a plane), or a shape of
/// another kind; and its motion.
struct WallSpec {
  std::string name;
  Vec3 point;   // plane: a point of it; rectangle, disc: the centre; cylinder: axis_point; cone: apex
  Vec3 normal;  // plane (into the domain), rectangle, disc
  // motion: at most one of vibration, velocity, servo; rotation besides either of the first two
  std::optional<VibrationSpec> vibration;
  WallKind kind = WallKind::Plane;
  Vec3 u{};                        // rectangle: the direction of its first side
  Vec3 axis{};                     // cylinder, cone (2-D cylinder: the z axis)
  double size[2] = {0.0, 0.0};     // rectangle: side lengths along u and normal x u, m
  double radius = 0.0;             // disc, cylinder, m
  double inner_radius = 0.0;       // disc: the radius of a round hole at its centre (an outlet), m
  std::optional<double> length{};  // cylinder: from axis_point along axis, m; absent: infinite
  double half_angle = 0.0;         // cone, rad
  double from = 0.0, to = 0.0;     // cone: distances from the apex along the axis, m
  WallSide side = WallSide::Inner;
  std::optional<VelocitySpec> velocity{};
  std::optional<RotationSpec> rotation{};
  std::optional<ServoSpec> servo{};
  std::string material{};  // the wall's material for hertz-mindlin ("": each particle's own)
  // mesh: its triangles where the scenario puts them (each normal, by the right-hand rule, towards
  // the particles), the file line of each (0: none), the crease angle between its facets
  std::vector<std::array<Vec3, 3>> triangles{};
  std::vector<int> triangle_lines{};
  std::string mesh_file{};
  double crease_angle = 0.5235987755982988;  // rad (30 degrees)
  bool closed = false;                       // every edge must join two triangles
};

/// A wall as the model holds it (compile() checks and normalises the spec).
struct Wall {
  std::string name;
  WallKind kind = WallKind::Plane;
  WallSide side = WallSide::Inner;
  Vec3 point, normal;           // normal unit (plane: into the domain)
  Vec3 u, v;                    // rectangle: unit sides (v = normal x u)
  double half[2] = {0.0, 0.0};  // rectangle: half sides, m
  double radius = 0.0;          // disc, m
  double inner_radius = 0.0;    // disc: its hole's, m
  Vec3 axis;                    // cylinder, cone: unit
  // cylinder, cone: the surface is the segment (s0, r0)-(s1, r1) in (distance along the axis from
  // `point`, distance from the axis), turned about the axis; bounded false: an infinite line
  double s0 = 0.0, r0 = 0.0, s1 = 0.0, r1 = 0.0;
  bool bounded = true;
  // motion
  double amplitude = 0.0, omega = 0.0, phase = 0.0;  // vibration: m, rad/s, rad
  Vec3 direction;                                    // of the vibration, unit
  std::vector<double> times;                         // velocity table (one entry: constant)
  std::vector<Vec3> velocities;
  std::vector<Vec3> displaced;  // the displacement at each time of the table, from the start time
  double start_time = 0.0;      // s, where a prescribed translation and rotation start
  bool rotates = false;
  Vec3 axis_point, spin_axis;  // rotation
  double rate = 0.0;           // rad/s
  bool servo = false;
  double target = 0.0, gain = 0.0, max_speed = 0.0;  // servo, as a force: N, m/(s N), m/s
  double area = 0.0;                                 // servo's stress area, m^2 (0: by force)
  std::int32_t material = -1;                        // hertz-mindlin: its material (-1: the particle's)
  // the scenario's wall this is (a mesh is a wall per facet: each facet of it one of the model's)
  std::int32_t group = 0;
  std::shared_ptr<const walls::Mesh> mesh;  // mesh: its triangles (shared by its facets)
  std::int32_t facet = -1;                  // mesh: the facet this wall is
  double reach = 0.0;                       // mesh: how far from it a point is searched for, m

  /// Whether the wall ever moves.
  bool moves() const { return servo || rotates || !velocities.empty() || (amplitude > 0.0 && omega > 0.0); }
  /// A prescribed translation (vibration or velocity) at time t: displacement and velocity.
  Vec3 offset(double t) const;
  Vec3 velocity(double t) const;
};

/// A servo wall's motion during the run (the State holds one per wall; unused for the others).
struct WallState {
  Vec3 offset;    // from where the scenario placed it, at the State's time, m
  Vec3 velocity;  // over the step in progress, m/s
};

}  // namespace fracdem
