// Particles moved from one State to another, in random batches, with their contacts: the State
// they arrive in is the same (its checkpoint bytes) and goes on the same bits as the one they left.
#include "domain/migrate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/simulation.hpp"
#include "support/scenario_file.hpp"

namespace fracdem::domain {
namespace {

using testing::spec_of;

std::string bytes(const Model& m, const State& st) { return io::encode_checkpoint(m, {st, {}, 0.0}); }

// every particle of `from` moved into an emptied copy of it, in random batches (and, with `flip`,
// into a table that commits at the other parity)
State moved(const Model& m, const State& from, unsigned seed, bool flip) {
  State to = from;
  drop_particles(to, std::vector<std::uint8_t>(to.particles.size(), 1));
  EXPECT_EQ(to.particles.size(), 0u);
  EXPECT_EQ(to.contacts.size(), 0u);
  if (flip) to.contacts.parity = 1 - to.contacts.parity;
  std::vector<std::int32_t> rows(from.particles.size());
  std::iota(rows.begin(), rows.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(rows.begin(), rows.end(), rng);
  for (std::size_t first = 0; first < rows.size();) {
    const std::size_t n = std::min(rows.size() - first, std::size_t{1} + rng() % 40);
    const std::vector<std::int32_t> batch(rows.begin() + first, rows.begin() + first + n);
    EXPECT_EQ(unpack_particles(m, to, pack_particles(m, from, batch)), n);
    first += n;
  }
  return to;
}

struct Case {
  std::string file;
  int steps;
  std::optional<Overlap> overlap;
};

TEST(Migrate, MovedParticlesGoOnAsIfTheyHadStayed) {
  const std::string tests = FRACDEM_TEST_DATA;
  const Case cases[] = {
      {tests + "/scenarios/cohesive2d.yaml", 6000, {}},  // the fractional law, fast histories
      {tests + "/scenarios/cohesive2d.yaml", 6000, Overlap::Vector},
      {tests + "/scenarios/walls3d.yaml", 15000, {}},     // wall contacts, moving and servo walls, friction
      {tests + "/../examples/shear/cell.yaml", 300, {}},  // Lees-Edwards shear, friction's springs
  };
  for (const Case& k : cases) {
    Spec spec = spec_of(k.file);
    if (k.overlap) spec.contact.overlap = k.overlap;
    Compiled c = compile(spec);
    ASSERT_TRUE(c.ok()) << k.file;
    State a = c.state;
    for (int n = 0; n < k.steps; ++n) step(c.model, a);
    ASSERT_GT(a.contacts.size(), 5u) << k.file;
    for (const bool flip : {false, true}) {
      State b = moved(c.model, a, 3 + flip, flip);
      EXPECT_EQ(b.contacts.size(), a.contacts.size()) << k.file;
      EXPECT_TRUE(bytes(c.model, b) == bytes(c.model, a)) << k.file << ": as moved";
      State a2 = a;
      for (int n = 0; n < 500; ++n) step(c.model, a2), step(c.model, b);
      EXPECT_TRUE(bytes(c.model, b) == bytes(c.model, a2))
          << k.file << (flip ? " (other parity)" : "") << ": 500 steps on";
    }
  }
}

// the State split in two as a process holds its share: the particles of one half, then the other
// half's as ghosts (no contacts between two ghosts, no ghost's walls), then the contacts its own
// half had put back: every contact with an owned partner is there, as it was, and no other
TEST(Migrate, GhostsKeepTheContactsOfTheParticlesOwnedOnly) {
  const std::string tests = FRACDEM_TEST_DATA;
  Compiled c = compile(spec_of(tests + "/scenarios/walls3d.yaml"));
  ASSERT_TRUE(c.ok());
  State whole = c.state;
  for (int n = 0; n < 15000; ++n) step(c.model, whole);
  const Particles& P = whole.particles;
  std::vector<std::int32_t> mine, theirs;
  for (std::size_t i = 0; i < P.size(); ++i) (P.id[i] % 2 ? theirs : mine).push_back(static_cast<std::int32_t>(i));
  State share = whole;
  std::vector<std::uint8_t> flag(P.size(), 1);
  drop_particles(share, flag);
  ASSERT_EQ(unpack_particles(c.model, share, pack_particles(c.model, whole, mine)), mine.size());
  ASSERT_EQ(unpack_particles(c.model, share, pack_particles(c.model, whole, theirs, false), true), theirs.size());
  EXPECT_EQ(share.ghosts, theirs.size());
  const std::size_t first = share.contacts.size();
  // the contacts between an owned particle and a ghost come back from the owned side's bytes
  const std::size_t back = unpack_contacts(c.model, share, pack_particles(c.model, whole, mine));
  EXPECT_GT(back, 0u);
  EXPECT_EQ(share.contacts.size(), first + back);
  // every contact of `whole` with an even partner is there once, and only those
  std::size_t expected = 0;
  const Contacts& W = whole.contacts;
  for (std::size_t k = 0; k < W.capacity(); ++k)
    if (W.is_live(k)) expected += P.id[W.i[k]] % 2 == 0 || (W.j[k] >= 0 && P.id[W.j[k]] % 2 == 0);
  EXPECT_EQ(share.contacts.size(), expected);
  const Contacts& S = share.contacts;
  for (std::size_t k = 0; k < S.capacity(); ++k)
    if (S.is_live(k)) {
      EXPECT_TRUE(share.owns(S.i[k]) || (S.j[k] >= 0 && share.owns(S.j[k]))) << "contact " << k;
    }
  // a second time: nothing more (each is held once)
  EXPECT_EQ(unpack_contacts(c.model, share, pack_particles(c.model, whole, mine)), 0u);
  EXPECT_EQ(unpack_contacts(c.model, share, pack_particles(c.model, whole, theirs)), 0u);
}

// a particle resting on a floor with the fractional law for 10^5 steps, and one on top of it: their
// contacts' histories (compressed) move with them
TEST(Migrate, AContactHistoryOfATenthOfAMillionStepsMoves) {
  Spec s;
  s.dimension = 2;
  s.step = 2e-6;
  s.gravity = {0, -9.81, 0};
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = 0.3;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.5;
  s.contact.history = fractional::Scheme::Fast;
  s.walls = {{"floor", {0, 0, 0}, {0, 1, 0}, std::nullopt}};
  s.particles.push_back({1e-3, 1e-5, "g", {0.01, 0.001, 0}, {}, {}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "g", {0.01, 0.003, 0}, {}, {}, std::nullopt});
  Compiled c = compile(s);
  ASSERT_TRUE(c.ok()) << c.problems[0].where << ": " << c.problems[0].what;
  State a = c.state;
  for (int n = 0; n < 100000; ++n) step(c.model, a);
  ASSERT_EQ(a.contacts.size(), 2u);  // the floor's and the pair's, from the first steps
  for (std::size_t k = 0; k < a.contacts.capacity(); ++k)
    if (a.contacts.is_live(k)) {
      EXPECT_LT(a.contacts.t_begin[k], 0.01);
    }
  State b = moved(c.model, a, 9, false);
  EXPECT_TRUE(bytes(c.model, b) == bytes(c.model, a));
  for (int n = 0; n < 2000; ++n) step(c.model, a), step(c.model, b);
  EXPECT_TRUE(bytes(c.model, b) == bytes(c.model, a));
}

// bytes that do not decode, or a particle the State holds already: refused, and the State that
// receives them (holding particles and contacts of its own) is as it was
TEST(Migrate, BadBytesAndAParticleHereAlreadyAreRefused) {
  Compiled c = compile(spec_of(std::string(FRACDEM_TEST_DATA) + "/scenarios/cohesive2d.yaml"));
  ASSERT_TRUE(c.ok());
  State st = c.state;
  for (int n = 0; n < 6000; ++n) step(c.model, st);
  // the half with the lower ids leaves for another State holding the rest
  std::vector<std::int32_t> rows;
  std::vector<std::uint8_t> flag(st.particles.size(), 0);
  for (std::size_t i = 0; i < st.particles.size(); ++i)
    if (st.particles.id[i] < static_cast<std::int64_t>(st.particles.size() / 2))
      rows.push_back(static_cast<std::int32_t>(i)), flag[i] = 1;
  const std::string packed = pack_particles(c.model, st, rows);
  EXPECT_THROW(unpack_particles(c.model, st, packed), std::invalid_argument);  // here already
  State rest = st;
  drop_particles(rest, flag);
  ASSERT_GT(rest.contacts.size(), 5u);
  const std::string before = bytes(c.model, rest);
  for (const std::size_t cut : {std::size_t{3}, packed.size() / 2, packed.size() - 1}) {
    EXPECT_THROW(unpack_particles(c.model, rest, packed.substr(0, cut)), std::invalid_argument) << cut;
    EXPECT_TRUE(bytes(c.model, rest) == before) << "cut at " << cut << " of " << packed.size();
  }
  std::string bent = packed;
  bent[8 + 3 * 24 + 8 + 7] ^=
      static_cast<char>(0x80);  // the first particle's mass (after count, x, v, f, radius) negative
  EXPECT_THROW(unpack_particles(c.model, rest, bent), std::invalid_argument);
  EXPECT_TRUE(bytes(c.model, rest) == before);
  // and whole, every contact is back: the State as it was before the half left
  EXPECT_EQ(unpack_particles(c.model, rest, packed), rows.size());
  EXPECT_EQ(rest.contacts.size(), st.contacts.size());
  for (const auto i : rows) EXPECT_GE(rest.index_of(st.particles.id[i]), 0);
  EXPECT_TRUE(bytes(c.model, rest) == bytes(c.model, st));
}

}  // namespace
}  // namespace fracdem::domain
