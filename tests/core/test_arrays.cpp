// The array primitives the step's memory and order rest on: a permutation in place against a
// gathered copy, the keyed sort against std::sort on both of its paths, a sink's drain and a
// refill's fit giving a spike's memory back (and nothing else), updates applied by ranges of
// threads in a list's order giving the serial loop's bits, the blocks' schedule running each block
// once (a slow thread's blocks taken by the others), and the threads' any against a serial scan.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <numeric>
#include <random>
#include <thread>
#include <vector>

#include "core/capacity.hpp"
#include "core/parallel.hpp"
#include "core/permute.hpp"

namespace fracdem::core {
namespace {

TEST(Arrays, PermutationInPlaceMatchesAGatheredCopy) {
  std::mt19937_64 rng(3);
  for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
    std::vector<std::int32_t> from(n);
    std::iota(from.begin(), from.end(), 0);
    std::shuffle(from.begin(), from.end(), rng);
    std::vector<double> v(n);
    for (auto& x : v) x = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    std::vector<double> gathered(n);
    for (std::size_t q = 0; q < n; ++q) gathered[q] = v[from[q]];
    std::vector<std::uint8_t> done;
    double aside = 0.0;
    permute(from, done, n,
            [&](std::size_t to, std::size_t src) { (to == n ? aside : v[to]) = src == n ? aside : v[src]; });
    EXPECT_EQ(v, gathered) << n;
  }
}

// what the step sorts: records whose key (a pair of ids) is read through other arrays
struct Item {
  std::int32_t k;
  double payload;
};

TEST(Arrays, KeyedSortOrdersAsStdSortOnBothPaths) {
  std::mt19937_64 rng(11);
  const std::size_t n = 5000;
  std::vector<std::int64_t> a(n), b(n);  // the pairs' ids, distinct pairs
  for (std::size_t k = 0; k < n; ++k) a[k] = static_cast<std::int64_t>(rng() % 97), b[k] = static_cast<std::int64_t>(k);
  std::vector<Item> items(n);
  for (std::size_t q = 0; q < n; ++q) items[q] = {static_cast<std::int32_t>(q), static_cast<double>(rng() % 1000)};
  std::shuffle(items.begin(), items.end(), rng);
  const auto key = [&](const Item& x) { return PairKey{a[x.k], b[x.k], 0}; };
  std::vector<Item> expected = items;
  std::sort(expected.begin(), expected.end(), [&](const Item& x, const Item& y) { return key(x) < key(y); });
  for (const std::size_t most : {n, std::size_t{0}})  // the keys sorted; a spike's, in place
    for (int threads : {1, 2}) {
      std::vector<Item> v = items;
      SortScratch s;
      sort_by_key(v, s, most, threads, key);
      ASSERT_EQ(v.size(), n);
      for (std::size_t q = 0; q < n; ++q) {
        EXPECT_EQ(v[q].k, expected[q].k) << "most " << most << ", " << threads << " threads, place " << q;
        EXPECT_EQ(v[q].payload, expected[q].payload);
      }
      EXPECT_EQ(s.keys.size(), most == 0 ? 0u : n);  // a spike leaves no keys behind
    }
}

TEST(Arrays, DrainGivesBackOnlyWhatASpikeLeft) {
  std::vector<double> usual(100);
  const double* kept = usual.data();
  drain(usual, 1000);
  EXPECT_TRUE(usual.empty());
  EXPECT_EQ(usual.capacity(), 100u);  // under `most`: kept for the next step, no allocation
  usual.resize(100);
  EXPECT_EQ(usual.data(), kept);
  std::vector<double> spike(5000);
  drain(spike, 1000);
  EXPECT_TRUE(spike.empty());
  EXPECT_EQ(spike.capacity(), 0u);
}

TEST(Arrays, FitReplacesOnlyAnOversizedArray) {
  std::vector<double> v(1 << 18);  // 2 MiB
  fit(v, 1 << 16);                 // a quarter of it: kept
  EXPECT_EQ(v.size(), std::size_t{1} << 16);
  EXPECT_EQ(v.capacity(), std::size_t{1} << 18);
  fit(v, 100);  // far below: a fresh array of what is asked
  EXPECT_EQ(v.size(), 100u);
  EXPECT_EQ(v.capacity(), 100u);
  std::vector<double> small(1000);  // under a mebibyte: never given back
  fit(small, 1);
  EXPECT_EQ(small.capacity(), 1000u);
}

// many updates to few elements, in an order that matters to the bits (floating-point additions
// of very different sizes): each thread's range takes its own in the list's order
TEST(Arrays, UpdatesByRangesKeepEachElementsOrder) {
  std::mt19937_64 rng(5);
  const std::size_t n = 64, m = 20000;
  std::vector<std::pair<std::size_t, double>> updates(m);
  for (auto& [i, d] : updates)
    i = rng() % n,
    d = std::ldexp(std::uniform_real_distribution<double>(-1, 1)(rng), static_cast<int>(rng() % 80) - 40);
  std::vector<double> serial(n, 0.0);
  for (const auto& [i, d] : updates) serial[i] += d;
  for (int threads : {1, 2, 3}) {
    std::vector<double> ranged(n, 0.0);
    parallel_ranges(n, m, threads, [&](std::size_t lo, std::size_t hi) {
      for (const auto& [i, d] : updates)
        if (i >= lo && i < hi) ranged[i] += d;
    });
    EXPECT_EQ(0, std::memcmp(serial.data(), ranged.data(), n * sizeof(double))) << threads << " threads";
  }
}

// every block runs exactly once, whatever the thread count, and a thread held up in its own run
// has blocks taken from it by the others (the schedule's stealing), which never changes an output
TEST(Arrays, EveryBlockRunsOnceAndASlowRunIsShared) {
  for (int threads : {1, 2, 3, 4, 7}) {
    for (std::size_t blocks : {0, 1, 2, 3, 5, 64, 1000}) {
      std::vector<int> runs(blocks, 0), by(blocks, -1);
      parallel_for_blocks(blocks, threads, [&](std::size_t b) {
        // (the first run's blocks are slow: its thread is overtaken by the others)
        if (threads > 1 && blocks <= 64 && b < blocks / static_cast<std::size_t>(threads))
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++runs[b];
        by[b] = omp_get_thread_num();
      });
      for (std::size_t b = 0; b < blocks; ++b) ASSERT_EQ(1, runs[b]) << blocks << " blocks, " << threads << " threads";
      // the first run's last block, slow, was taken by another thread where there were others
      if (threads > 1 && blocks == 64) {
        const std::size_t first_run = blocks / static_cast<std::size_t>(threads);
        int stolen = 0;
        for (std::size_t b = 0; b < first_run; ++b) stolen += by[b] != 0;
        EXPECT_GT(stolen, 0) << blocks << " blocks, " << threads << " threads";
      }
    }
  }
}

TEST(Arrays, AnyAgreesWithASerialScan) {
  std::mt19937_64 rng(11);
  for (std::size_t n : {0, 1, 255, 256, 10000}) {
    for (int where : {-1, 0, 1, 2}) {  // none, the first, the last, somewhere
      std::vector<int> flag(n, 0);
      if (n > 0 && where == 0) flag[0] = 1;
      if (n > 0 && where == 1) flag[n - 1] = 1;
      if (n > 0 && where == 2) flag[rng() % n] = 1;
      const bool serial = std::find(flag.begin(), flag.end(), 1) != flag.end();
      for (int threads : {1, 2, 3})
        EXPECT_EQ(serial, parallel_any(n, threads, [&](std::size_t i) { return flag[i]; }))
            << n << " elements, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace fracdem::core
