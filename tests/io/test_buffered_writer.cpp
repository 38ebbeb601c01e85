// The checkpoint's writer: whatever the sizes of the pieces, the file holds their plain
// concatenation, and the checksum and count are those of that concatenation.
#include "io/buffered_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hash.hpp"

namespace fracdem::io {
namespace {

std::string file_bytes(std::FILE* f) {
  std::string out;
  std::rewind(f);
  char chunk[4096];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, f)) > 0;) out.append(chunk, n);
  return out;
}

// pieces of the sizes given, each filled with its own bytes, through a writer of `capacity`
void expect_concatenation(const std::vector<std::size_t>& sizes, std::size_t capacity) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  std::string expected;
  BufferedWriter w(f, capacity);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    std::string piece(sizes[k], '\0');
    for (std::size_t q = 0; q < piece.size(); ++q) piece[q] = static_cast<char>((k * 131 + q * 7) & 0xff);
    w.raw(piece.data(), piece.size());
    expected += piece;
  }
  ASSERT_TRUE(w.flush());
  const std::string got = file_bytes(f);
  std::fclose(f);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_TRUE(got == expected) << "the bytes differ from the concatenation (capacity " << capacity << ", "
                               << sizes.size() << " pieces)";
  EXPECT_EQ(w.size(), expected.size());
  EXPECT_EQ(w.checksum(), core::fnv1a(expected.data(), expected.size()));
}

TEST(BufferedWriter, PiecesAroundTheCapacityLandInOrder) {
  // every size near the thresholds, after every amount already held
  for (const std::size_t cap : {1u, 2u, 7u, 64u, 1000u}) {
    const std::vector<std::size_t> sizes{0, 1, cap / 2, cap / 2 + 1, cap - 1, cap, cap + 1, 2 * cap, 3 * cap + 1};
    for (const std::size_t a : sizes)
      for (const std::size_t b : sizes)
        for (const std::size_t c : sizes) expect_concatenation({a, b, c, a}, cap);
  }
}

TEST(BufferedWriter, RandomPiecesMatchTheirConcatenation) {
  std::mt19937_64 rng(2026);
  for (int round = 0; round < 200; ++round) {
    const std::size_t cap = std::size_t{1} << std::uniform_int_distribution<int>(0, 14)(rng);
    std::vector<std::size_t> sizes(std::uniform_int_distribution<int>(1, 60)(rng));
    // log-uniform sizes from 0 to 4 x the capacity: small values, headers, and arrays
    for (auto& s : sizes)
      s = static_cast<std::size_t>(
          std::exp(std::uniform_real_distribution<double>(0, std::log(4.0 * static_cast<double>(cap) + 1.0))(rng)) - 1);
    expect_concatenation(sizes, cap);
  }
}

TEST(BufferedWriter, TheCheckpointsCapacityWithArraysOfRealSizes) {
  // the checkpoint's capacity and the pieces a checkpoint writes: eight-byte values between
  // arrays of 24, 8 and 4 bytes a particle, for particle counts on both sides of each threshold
  const std::size_t cap = BufferedWriter::kCapacity;
  for (const std::size_t n : {cap / 24, cap / 24 + 1, cap / 8, cap / 8 + 1, cap / 4, cap / 4 + 1, cap, cap + 1}) {
    std::vector<std::size_t> sizes;
    for (std::size_t bytes : {24 * n, 24 * n, 8 * n, 4 * n, 8 * n}) sizes.insert(sizes.end(), {8, 8, bytes});
    expect_concatenation(sizes, cap);
  }
}

TEST(BufferedWriter, AFailedWriteIsReported) {
  std::FILE* f = std::fopen("/dev/full", "wb");
  if (!f) GTEST_SKIP() << "no /dev/full";
  BufferedWriter w(f, 16);
  const std::string big(1 << 16, 'x');
  w.raw(big.data(), big.size());
  EXPECT_FALSE(w.flush());  // (the piece is longer than the capacity: written at once, and refused)
  EXPECT_FALSE(w.ok());
  std::fclose(f);
}

}  // namespace
}  // namespace fracdem::io
