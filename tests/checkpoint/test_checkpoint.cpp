// Checkpoints: an exact round trip, and every kind of damage refused with a clear message.
#include "checkpoint/checkpoint.hpp"

#include <gtest/gtest.h>

#include "fracdem/simulation.hpp"
#include "io/diagnostic.hpp"

namespace fracdem::io {
namespace {

Compiled cohesive_pair(Overlap form = Overlap::Normal, fractional::Scheme scheme = fractional::Scheme::Fast) {
  Spec s;
  s.dimension = 2;
  s.step = 1e-6;
  s.contact.kind = laws::Kind::Fractional;
  s.contact.alpha = 0.6;
  s.contact.contact_time = 1e-4;
  s.contact.restitution = 0.9;
  s.contact.history = scheme;
  s.contact.overlap = form;
  s.walls.push_back({"floor", {0, 0, 0}, {0, 1, 0}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "g", {0, 1.001e-3, 0}, {0.02, -0.1, 0}, {}, std::nullopt});
  s.particles.push_back({1e-3, 1e-5, "g", {0.3e-3, 3.2e-3, 0}, {0, -0.2, 0}, {}, std::nullopt});
  return compile(s);
}

std::string message(const std::string& bytes, const Model& m) {
  try {
    decode_checkpoint(bytes, "ck.fdc", m);
  } catch (const InputError& e) {
    return format(e.diagnostics.at(0));
  }
  return "accepted";
}

// both continue identically from the checkpoint of `a`
void expect_exact_round_trip(const Compiled& c, State& a) {
  Checkpoint ck{a, {}, 0.0};
  ck.output.frames = 3, ck.output.frame_times = {0.0, 1e-3, 2e-3}, ck.output.contacts = 123;
  const std::string bytes = encode_checkpoint(c.model, ck);
  Checkpoint back = decode_checkpoint(bytes, "ck.fdc", c.model);
  EXPECT_TRUE(encode_checkpoint(c.model, back) == bytes);
  EXPECT_EQ(back.output.frame_times, ck.output.frame_times);
  State b = back.state;
  for (int n = 0; n < 3000; ++n) step(c.model, a), step(c.model, b);
  EXPECT_TRUE(encode_checkpoint(c.model, {a, {}, 0.0}) == encode_checkpoint(c.model, {b, {}, 0.0}));
}

TEST(Checkpoint, RoundTripIsExactAndResumesBitForBit) {
  const Compiled c = cohesive_pair();
  ASSERT_TRUE(c.ok());
  State a = c.state;
  for (int n = 0; n < 3000; ++n) step(c.model, a);
  ASSERT_EQ(a.contacts.size(), 2u);
  for (const auto k : a.contacts.ordered())  // both fast histories compressed, in old slots
    ASSERT_TRUE(a.contacts.has_old(k));
  expect_exact_round_trip(c, a);
}

TEST(Checkpoint, VectorOverlapHistoriesResumeBitForBit) {
  // one history per component of zeta, in each of the three places a history lives (the floor
  // contact begins in step 11: at step 13 it is young, inside the fast scheme's window of 4)
  struct Case {
    fractional::Scheme scheme;
    int steps;
    Memory where;
  };
  for (const Case& cs :
       {Case{fractional::Scheme::Fast, 3000, Memory::Old}, Case{fractional::Scheme::Fast, 13, Memory::Young},
        Case{fractional::Scheme::DirectL1, 300, Memory::General}}) {
    const Compiled c = cohesive_pair(Overlap::Vector, cs.scheme);
    ASSERT_TRUE(c.ok());
    State a = c.state;
    for (int n = 0; n < cs.steps; ++n) step(c.model, a);
    ASSERT_GE(a.contacts.size(), 1u);
    for (const auto k : a.contacts.ordered()) ASSERT_EQ(a.contacts.memory_kind(k), cs.where);
    expect_exact_round_trip(c, a);
    // and a model of the normal form does not take it
    const Compiled n = cohesive_pair(Overlap::Normal, cs.scheme);
    EXPECT_THROW(decode_checkpoint(encode_checkpoint(c.model, {a, {}, 0.0}), "ck.fdc", n.model), InputError);
  }
}

TEST(Checkpoint, RefusesDamage) {
  const Compiled c = cohesive_pair();
  State a = c.state;
  for (int n = 0; n < 500; ++n) step(c.model, a);
  const std::string good = encode_checkpoint(c.model, {a, {}, 0.0});
  std::string bytes = good;
  bytes[bytes.size() / 2] ^= 0x20;
  EXPECT_EQ(message(bytes, c.model), "ck.fdc: checksum mismatch: the checkpoint is corrupt");
  EXPECT_NE(message(good.substr(0, good.size() - 9), c.model).find("truncated"), std::string::npos);
  bytes = good;
  bytes[8] = 7;
  EXPECT_EQ(message(bytes, c.model), "ck.fdc: checkpoint format version 7, this fracdem reads versions 2 to 5");
  EXPECT_EQ(message("not a checkpoint at all, but long enough", c.model),
            "ck.fdc: not a fracdem checkpoint (wrong magic bytes)");
  Spec other;
  other.dimension = 2;
  other.step = 1e-6;
  other.contact.kind = laws::Kind::SpringDashpot;
  other.contact.contact_time = 1e-4;
  other.contact.restitution = 0.9;
  other.particles.push_back({1e-3, 1e-5, "g", {0, 0, 0}, {0, 0, 0}, {}, std::nullopt});
  other.particles.push_back({1e-3, 1e-5, "g", {0, 0.01, 0}, {0, 0, 0}, {}, std::nullopt});
  EXPECT_NE(message(good, compile(other).model).find("another model"), std::string::npos);
}

}  // namespace
}  // namespace fracdem::io
