// The scenario reader: every key, every generator, and errors located at FILE:LINE:COL.
#include "scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "fracdem/simulation.hpp"

namespace fracdem::io {
namespace {

const char* kFull = R"(name: full
dimension: 2
time: {end: 0.01, step: 1.0e-6, start: 0.0}
integrator: rk4
gravity: [0.0, -9.81]
event_tolerance: 1.0e-12
neighbor: {method: linked-cells, skin: 1.0e-4}
domain: {lower: [0.0, 0.0], upper: [0.1, 0.1], periodic: [true, false]}
contact:
  law: fractional
  alpha: 0.3
  contact_time: 1.0e-4
  restitution: 0.8
  history: direct-linear
  history_tolerance: 1.0e-10
  no_tension: true
interactions:
  - {between: [grain, plate], alpha: 0.5, overlap: vector}
  - {between: [grain, glass], law: spring-dashpot, stiffness: 5000.0, damping: 0.01}
walls:
  - {name: plate, point: [0.0, 0.0], normal: [0.0, 1.0], vibration: {amplitude: 1.0e-4, frequency: 50.0, phase: 0.1}}
materials:
  grain: {density: 1175.0}
  glass: {density: 2500.0}
particles:
  - {material: grain, radius: 0.001, position: [0.05, 0.05], velocity: [0.1, 0.0]}
  - {material: glass, radius: 0.002, mass: 1.0e-4, position: [0.02, 0.05]}
generate:
  - lattice: {kind: hexagonal, spacing: 0.003, counts: [4, 3], origin: [0.01, 0.08]}
    particle: {material: grain, radius: 0.001}
    velocity: {uniform: [-0.1, 0.1], seed: 7}
  - random: {region: {lower: [0.06, 0.01], upper: [0.099, 0.04]}, count: 20, seed: 3}
    particle: {material: glass, radius: {uniform: [0.0008, 0.0012]}}
    velocity: {normal: 0.05, seed: 4}
body_forces:
  - {constant: [0.0, 0.0], amplitude: [1.0e-6, 0.0], frequency: 10.0, particles: [0, 1]}
output: {directory: out/full, every: 1.0e-3, formats: [csv], checkpoint_every: 0.005}
)";

TEST(Scenario, ReadsEveryKey) {
  const Scenario sc = parse_scenario(kFull, "full.yaml");
  const Spec& s = sc.spec;
  EXPECT_EQ(sc.name, "full");
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.integrator, IntegratorKind::RK4);
  EXPECT_DOUBLE_EQ(sc.end_time, 0.01);
  EXPECT_DOUBLE_EQ(s.gravity.y, -9.81);
  EXPECT_EQ(*s.event_tolerance, 1e-12);
  EXPECT_EQ(s.neighbor, NeighborKind::LinkedCells);
  EXPECT_TRUE(s.domain->periodic[0]);
  EXPECT_EQ(*s.contact.history, fractional::Scheme::DirectLinear);
  EXPECT_TRUE(*s.contact.no_tension);
  ASSERT_EQ(s.interactions.size(), 2u);
  EXPECT_EQ(*s.interactions[1].law.kind, laws::Kind::SpringDashpot);
  EXPECT_EQ(*s.interactions[0].law.overlap, Overlap::Vector);
  EXPECT_FALSE(s.contact.overlap.has_value());
  EXPECT_DOUBLE_EQ(s.walls[0].vibration->frequency, 50.0);
  EXPECT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.particles.size(), 2u + 12u + 20u);
  EXPECT_EQ(s.body_forces[0].particles.size(), 2u);
  EXPECT_FALSE(sc.output.vtk);
  EXPECT_DOUBLE_EQ(sc.output.checkpoint_every, 0.005);
  // it compiles: the generated particles overlap nothing
  const Compiled c = compile(s);
  for (const auto& p : c.problems) ADD_FAILURE() << p.where << ": " << p.what;
}

TEST(Scenario, GeneratorsAreSeededAndReproducible) {
  const Scenario a = parse_scenario(kFull, "a.yaml"), b = parse_scenario(kFull, "b.yaml");
  for (std::size_t i = 0; i < a.spec.particles.size(); ++i) {
    EXPECT_EQ(a.spec.particles[i].position, b.spec.particles[i].position);
    EXPECT_EQ(a.spec.particles[i].velocity, b.spec.particles[i].velocity);
  }
  // the random packing stays in its region, a radius from its faces, and overlaps nothing
  const auto& ps = a.spec.particles;
  for (std::size_t i = 14; i < ps.size(); ++i) {
    EXPECT_GE(ps[i].position.x - ps[i].radius, 0.06 - 1e-15);
    EXPECT_LE(ps[i].position.y + ps[i].radius, 0.04 + 1e-15);
    EXPECT_GE(ps[i].radius, 0.0008);
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE(norm(ps[i].position - ps[j].position), ps[i].radius + ps[j].radius);
  }
}

TEST(Scenario, LatticesInEveryDimension) {
  for (int dim = 1; dim <= 3; ++dim) {
    for (const char* kind : {"cubic", "hexagonal"}) {
      const std::string counts = dim == 1 ? "[5]" : dim == 2 ? "[5, 4]" : "[5, 4, 3]";
      const std::string origin = dim == 1 ? "[0.01]" : dim == 2 ? "[0.01, 0.01]" : "[0.01, 0.01, 0.01]";
      const std::string text =
          "dimension: " + std::to_string(dim) +
          "\ntime: {end: 1.0, step: 1.0e-6}\ncontact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}\n"
          "generate:\n  - lattice: {kind: " +
          kind + ", spacing: 0.01, counts: " + counts + ", origin: " + origin +
          "}\n    particle: {radius: 0.004, mass: 1.0e-5}\n";
      const Scenario sc = parse_scenario(text, "lattice.yaml");
      const std::size_t want = dim == 1 ? 5 : dim == 2 ? 20 : 60;
      ASSERT_EQ(sc.spec.particles.size(), want) << kind << " " << dim;
      // nearest neighbours are one spacing apart in both kinds
      double nearest = 1.0;
      for (std::size_t i = 1; i < want; ++i)
        nearest = std::min(nearest, norm(sc.spec.particles[i].position - sc.spec.particles[0].position));
      EXPECT_NEAR(nearest, 0.01, 1e-12) << kind << " " << dim;
      EXPECT_TRUE(compile(sc.spec).ok());
    }
  }
}

TEST(Scenario, ParticlesFromCsv) {
  const auto dir = std::filesystem::temp_directory_path() / "fracdem_csv_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "p.csv")
      << "radius,mass,x,y,vx,vy,material\n0.001,1e-5,0.0,0.0,1.0,0.0,a\n0.001,1e-5,0.01,0.0,-1.0,0.5,b\n";
  std::ofstream(dir / "s.yaml") << "dimension: 2\ntime: {end: 1.0, step: 1.0e-6}\n"
                                   "contact: {law: spring-dashpot, contact_time: 1.0e-4, restitution: 0.9}\n"
                                   "generate:\n  - file: p.csv\n";
  const Scenario sc = load_scenario((dir / "s.yaml").string());
  ASSERT_EQ(sc.spec.particles.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.spec.particles[1].velocity.y, 0.5);
  EXPECT_EQ(sc.spec.particles[1].material, "b");
  // a bad cell is reported at the CSV's own line and column
  std::ofstream(dir / "p.csv") << "radius,mass,x,y,vx,vy\n0.001,1e-5,0.0,0.0,1.0,0.0\n0.001,oops,0.01,0.0,-1.0,0.5\n";
  try {
    load_scenario((dir / "s.yaml").string());
    FAIL() << "accepted a bad cell";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics.size(), 1u);
    EXPECT_EQ(format(e.diagnostics[0]), (dir / "p.csv").string() + ":3:7: mass must be a number, got 'oops'");
  }
}

// every problem in one pass, each at its line and column
TEST(Scenario, ErrorsAreLocatedAndAllReported) {
  const char* text = R"(dimension: 2
time: {end: 1.0, stpe: 1.0e-6}
gravity: [0.0, -9.81, 0.0]
contact:
  law: fractional
  alfa: 0.3
  restitution: high
  overlap: sideways
particles:
  - {radius: 0.001, position: [0.0, 0.0], colour: red}
)";
  try {
    parse_scenario(text, "bad.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    std::vector<std::string> got;
    for (const auto& d : e.diagnostics) got.push_back(format(d));
    const std::vector<std::string> want{
        "bad.yaml:2:18: unknown key 'stpe' in time (did you mean 'step'?)",
        "bad.yaml:2:7: time has no 'step' (s)",
        "bad.yaml:3:10: gravity has 3 components, the dimension is 2 (give 2 numbers)",
        "bad.yaml:6:3: unknown key 'alfa' in contact (did you mean 'alpha'?)",
        "bad.yaml:7:16: contact.restitution must be a number, got 'high'",
        "bad.yaml:8:12: contact.overlap 'sideways' is not one of normal, vector",
        "bad.yaml:10:43: unknown key 'colour' in particles[0] (valid keys: material, radius, mass, position, velocity, "
        "angular_velocity, inertia)",
    };
    EXPECT_EQ(got, want);
  }
}

TEST(Scenario, CompileProblemsPointIntoTheFile) {
  const char* text =
      "dimension: 1\ntime: {end: 1.0, step: 1.0e-6}\ncontact: {law: fractional, alpha: 1.5, contact_time: 1.0e-4, "
      "restitution: 0.9}\nparticles:\n  - {radius: -0.001, mass: 1.0e-5, position: [0.0]}\n";
  const Scenario sc = parse_scenario(text, "c.yaml");
  const Compiled c = compile(sc.spec);
  ASSERT_FALSE(c.ok());
  std::vector<std::string> got;
  for (const auto& p : c.problems) got.push_back(format({sc.locate(p.where), p.what}));
  EXPECT_NE(std::find(got.begin(), got.end(), "c.yaml:5:14: particle 0: radius must be positive (m), got -0.001"),
            got.end());
  EXPECT_NE(std::find(got.begin(), got.end(), "c.yaml:3:35: alpha must be in [0, 1], got 1.5"), got.end()) << got[0];
}

}  // namespace
}  // namespace fracdem::io
