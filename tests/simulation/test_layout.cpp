// Where the particles are in memory never changes the result: a run started from its particles in
// a shuffled order, or re-sorted at another rate, ends in the same bytes (its checkpoint encoding,
// which lists particles by id and contacts by their pairs' ids) with the same event log. Forces
// are summed in the order of partner ids, events applied in the order of their pairs' ids, and the
// sums over particles and contacts are exact. This is what lets a run be split between processes
// (each holding its particles in its own order) and give the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/simulation.hpp"
#include "simulation/cache.hpp"
#include "simulation/population.hpp"
#include "support/lattice.hpp"
#include "support/list_counts.hpp"
#include "support/scenario_file.hpp"

namespace fracdem {
namespace {

using testing::spec_of;

// the State's particles in a random order (a fixed seed)
State shuffled(const State& st, unsigned seed) {
  State out = st;
  out.cache.renew();
  std::vector<std::int32_t> from(out.particles.size());
  std::iota(from.begin(), from.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(from.begin(), from.end(), rng);
  population::reorder(out, *out.cache, from);
  return out;
}

// the bytes of the State after `steps`, and how many contacts began
std::pair<std::string, std::int64_t> run(const Model& m, State st, int steps) {
  for (int n = 0; n < steps; ++n) step(m, st);
  return {io::encode_checkpoint(m, {st, {}, 0.0}), st.contacts_begun};
}

struct Case {
  std::string file;
  int steps;
  std::optional<Overlap> overlap;  // (the fractional law's vector overlap in place of the scenario's)
};

TEST(Layout, SameBitsWhereverTheParticlesAreInMemory) {
  const std::string tests = FRACDEM_TEST_DATA;
  const Case cases[] = {
      {tests + "/scenarios/pour.yaml", 12000, {}},       // insertion and removal
      {tests + "/scenarios/friction2d.yaml", 3000, {}},  // friction and rolling
      {tests + "/scenarios/cohesive2d.yaml", 3000, {}},  // the fractional law, fast histories
      {tests + "/scenarios/cohesive2d.yaml", 2000, Overlap::Vector},
      {tests + "/scenarios/walls3d.yaml", 3000, {}},          // moving, servo and finite walls
      {tests + "/../examples/shear/cell.yaml", 400, {}},      // Lees-Edwards shear, friction
      {tests + "/../examples/walls/hopper.yaml", 15000, {}},  // a mesh wall, pouring
  };
  for (const Case& k : cases) {
    Spec spec = spec_of(k.file);
    if (k.overlap) spec.contact.overlap = k.overlap;
    for (const IntegratorKind integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
      spec.integrator = integ;
      Compiled c = compile(spec);
      ASSERT_TRUE(c.ok()) << k.file << ": " << c.problems[0].where << ": " << c.problems[0].what;
      const std::string label = k.file + (integ == IntegratorKind::RK4 ? " (RK4)" : " (Verlet)");
      const auto reference = run(c.model, c.state, k.steps);
      EXPECT_GT(reference.second, 20) << label;  // contacts came and went
      EXPECT_TRUE(run(c.model, shuffled(c.state, 1), k.steps) == reference) << label << ": shuffled";
      Model resorted = c.model;
      resorted.sort_every = 7;
      resorted.threads = 2;
      EXPECT_TRUE(run(resorted, shuffled(c.state, 2), k.steps) == reference) << label << ": re-sorted every 7 steps";
    }
  }
}

// each row's count of the contacts in its lower slots matches what the slots hold after every
// step, through insertions, removals, re-sorts, renumberings and events, on both integrators and
// two threads (support/list_counts.hpp); returns the pair contacts counted over the run and how
// many particles left it
std::pair<std::int64_t, std::int64_t> lower_counts_over(Spec spec, int steps, IntegratorKind integ) {
  spec.integrator = integ;
  Compiled c = compile(spec);
  EXPECT_TRUE(c.ok());
  Model m = c.model;
  m.threads = 2, m.sort_every = 50;
  State st = c.state;
  std::int64_t counted = 0;
  for (int n = 0; n < steps; ++n) {
    step(m, st);
    const std::int64_t here = testing::lower_counts_checked(st, "step " + std::to_string(n));
    if (here < 0) return {-1, 0};
    counted += here;
  }
  return {counted, st.particles_removed};
}

TEST(Layout, EachRowCountsTheContactsInItsLowerSlots) {
  const std::string tests = FRACDEM_TEST_DATA;
  for (const IntegratorKind integ : {IntegratorKind::Verlet, IntegratorKind::RK4}) {
    SCOPED_TRACE(integ == IntegratorKind::RK4 ? "RK4" : "Verlet");
    // a dense gas: 1.5 contacts per particle begin at once, and most end within 1000 steps
    EXPECT_GT(lower_counts_over(testing::lattice_gas(8, 1.0, 0.1, 3), 1000, integ).first, 100000);
    const auto pour = lower_counts_over(spec_of(tests + "/scenarios/pour.yaml"), 12000, integ);
    EXPECT_GT(pour.first, 1000);  // particles poured in, and out through the remove plane
    EXPECT_GT(pour.second, 10);
    EXPECT_GT(lower_counts_over(spec_of(tests + "/scenarios/walls3d.yaml"), 3000, integ).first, 1000);
    EXPECT_GT(lower_counts_over(spec_of(tests + "/scenarios/cohesive2d.yaml"), 3000, integ).first, 50000);
  }
}

// many particles removed at once (their contacts' ends logged, their kinetic energy carried out):
// the same bytes from any memory order
TEST(Layout, RemovingManyAtOnceIsTheSameWhereverTheyAre) {
  Compiled c = compile(spec_of(std::string(FRACDEM_TEST_DATA) + "/../examples/shear/cell.yaml"));
  ASSERT_TRUE(c.ok());
  State st = c.state;
  for (int n = 0; n < 300; ++n) step(c.model, st);
  std::string reference;
  for (const unsigned seed : {0u, 1u, 2u}) {
    State s = seed == 0 ? st : shuffled(st, seed);
    if (!s.cache) s.cache.renew();
    std::vector<std::uint8_t> flag(s.particles.size());
    for (std::size_t i = 0; i < flag.size(); ++i) flag[i] = s.particles.id[i] % 3 == 0;
    population::remove(c.model, s, *s.cache, flag);
    population::settle(s, s.cache->population.carried);
    for (int n = 0; n < 200; ++n) step(c.model, s);
    const std::string bytes = io::encode_checkpoint(c.model, {s, {}, 0.0});
    if (seed == 0) {
      reference = bytes;
      EXPECT_GT(st.contacts.size(), 10u);  // contacts ended with the particles
    } else {
      EXPECT_TRUE(bytes == reference) << "shuffled with seed " << seed;
    }
  }
}

// The law's coefficients where they follow from each pair's masses (from t_c and e) are kept per
// contact and follow it through renumberings and re-sorts: every live contact's are the closed
// form k = m_eff (pi^2 + ln^2 e) / t_c^2, c = -2 m_eff ln e / t_c of its own pair. Where they are
// given directly, no contact keeps any: each reads its law's.
TEST(Layout, EachContactKeepsItsOwnPairsCoefficients) {
  Spec spec = testing::lattice_gas(8, 1.0, 0.1, 3);
  spec.contact.stiffness.reset(), spec.contact.damping.reset();
  const double tc = 4e-5, e = 0.8;
  spec.contact.contact_time = tc, spec.contact.restitution = e;
  for (std::size_t p = 0; p < spec.particles.size(); ++p)
    spec.particles[p].mass = *spec.particles[p].mass * (1.0 + 0.25 * static_cast<double>(p % 5));
  Compiled c = compile(spec);
  ASSERT_TRUE(c.ok()) << c.problems[0].what;
  Model m = c.model;
  m.threads = 2, m.sort_every = 7;
  State st = c.state;
  ASSERT_TRUE(st.contacts.has_pair_coefficients());
  const double ln_e = std::log(e);
  std::int64_t checked = 0;
  for (int n = 0; n < 300; ++n) {
    step(m, st);
    const Contacts& ct = st.contacts;
    for (std::size_t k = 0; k < ct.capacity(); ++k) {
      if (!ct.is_live(k)) continue;
      const double mi = 1.0 / st.particles.inv_mass[ct.i[k]], mj = 1.0 / st.particles.inv_mass[ct.j[k]];
      const double m_eff = mi * mj / (mi + mj);
      const double want_k = m_eff * (std::numbers::pi * std::numbers::pi + ln_e * ln_e) / (tc * tc);
      const double want_c = -2.0 * m_eff * ln_e / tc;
      ASSERT_NEAR(ct.coefficients(k)[0], want_k, 1e-12 * want_k) << "step " << n << ", contact " << k;
      ASSERT_NEAR(ct.coefficients(k)[1], want_c, 1e-12 * want_c) << "step " << n << ", contact " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100000);  // (1.5 contacts per particle begin at once)

  Compiled given = compile(testing::lattice_gas(8, 1.0, 0.1, 3));
  ASSERT_TRUE(given.ok());
  State sg = given.state;
  for (int n = 0; n < 20; ++n) step(given.model, sg);
  EXPECT_FALSE(sg.contacts.has_pair_coefficients());
  EXPECT_TRUE(sg.contacts.pair_coef.empty());
  ASSERT_GT(sg.contacts.size(), 100u);
  for (const std::int32_t k : sg.contacts.ordered()) {
    EXPECT_EQ(sg.contacts.coefficients(static_cast<std::size_t>(k))[0], 6669.0);  // the lattice's k and c
    EXPECT_EQ(sg.contacts.coefficients(static_cast<std::size_t>(k))[1], 0.01422);
  }
}

}  // namespace
}  // namespace fracdem
