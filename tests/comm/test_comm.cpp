// The processes' collective operations, run under mpirun on 1 to 4 processes (and alone): the
// exact sum over processes is the same bits as one process's sum of all the terms, however they
// were shared out; gathers come in rank order.
#include "comm/comm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace fracdem::comm {
namespace {

const Comm* world = nullptr;  // (the test's main sets it: the Session outlives every test)

std::vector<double> terms() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  std::vector<double> t(20000);
  for (double& x : t) x = std::ldexp(unit(rng), exponent(rng));
  return t;
}

TEST(Comm, ExactSumOverProcessesIsOneProcesssSum) {
  const Comm& c = *world;
  const std::vector<double> t = terms();
  core::ExactSum all;
  for (double x : t) all.add(x);
  // dealt round-robin, and in contiguous chunks of unequal size
  core::ExactSum dealt, chunk;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (static_cast<int>(k % static_cast<std::size_t>(c.size())) == c.rank()) dealt.add(t[k]);
  const std::size_t per = t.size() / static_cast<std::size_t>(c.size()) + 7;
  for (std::size_t k = per * static_cast<std::size_t>(c.rank()); k < std::min(t.size(), per * (c.rank() + 1)); ++k)
    chunk.add(t[k]);
  EXPECT_EQ(c.sum(dealt).value(), all.value());
  EXPECT_EQ(c.sum(chunk).value(), all.value());
  // (and a naive sum would not have been the same bits for every split)
  double naive = 0.0;
  for (double x : t) naive += x;
  EXPECT_NE(naive, all.value());
}

TEST(Comm, GatherComesInRankOrderAndBroadcastReachesAll) {
  const Comm& c = *world;
  const auto got = c.gather(std::string(static_cast<std::size_t>(c.rank()) + 1, static_cast<char>('a' + c.rank())));
  if (c.root()) {
    ASSERT_EQ(got.size(), static_cast<std::size_t>(c.size()));
    for (int r = 0; r < c.size(); ++r) EXPECT_EQ(got[r], std::string(r + 1, static_cast<char>('a' + r)));
  } else {
    EXPECT_TRUE(got.empty());
  }
  EXPECT_EQ(c.broadcast(c.root() ? "from the root" : ""), "from the root");
  EXPECT_EQ(c.sum(std::int64_t{c.rank()}), std::int64_t{c.size()} * (c.size() - 1) / 2);
  EXPECT_EQ(c.max(static_cast<double>(c.rank())), c.size() - 1.0);
  EXPECT_EQ(c.any(c.rank() == c.size() - 1), true);
  EXPECT_EQ(c.any(false), false);
}

TEST(Comm, TheLaunchersProcessCountIsTheWorlds) {
  EXPECT_EQ(Session::launched(), world->size());
  if (!Session::built_with_mpi()) {
    EXPECT_EQ(world->size(), 1);
  }
}

}  // namespace
}  // namespace fracdem::comm

int main(int argc, char** argv) {
  const fracdem::comm::Session session(argc, argv);
  fracdem::comm::world = &session.world();
  ::testing::InitGoogleTest(&argc, argv);
  // only the root prints (every process runs every test; any failing fails mpirun)
  auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
  if (!session.world().root()) delete listeners.Release(listeners.default_result_printer());
  return RUN_ALL_TESTS();
}
