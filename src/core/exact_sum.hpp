#pragma once
// A sum of doubles without rounding (a fixed-point accumulator over every double's range, as
// Kulisch's long accumulator): the total is exact, so it does not depend on the order of the
// terms, and the value read back is the same bits however the terms were grouped. Sums over
// particles or contacts use it where their order follows the particles' place in memory (or the
// process that owns them), which must not change results.
//
// Each term m 2^e (m < 2^53) lands in 32-bit digits held in signed 64-bit words, so 2^30 terms
// add before the carries must be propagated (done then, and before a read).
#include <array>
#include <cstdint>
#include <cstring>

namespace fracdem::core {

class ExactSum {
 public:
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, 8);
    const auto field = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
    if (field == 0x7ff) {  // infinite or NaN: the sum is too
      special_ += x;
      return;
    }
    if (field == 0 && m == 0) return;
    int p = 0;  // x = m 2^(p - 1074)
    if (field != 0) m |= std::uint64_t{1} << 52, p = field - 1;
    const int w = p >> 5, s = p & 31;
    const std::uint64_t lo = (m & kDigit) << s, hi = (m >> 32) << s;  // < 2^64, < 2^53
    const std::uint64_t d0 = lo & kDigit, d1 = (lo >> 32) + (hi & kDigit), d2 = hi >> 32;
    if (bits >> 63) {
      words_[w] -= static_cast<std::int64_t>(d0), words_[w + 1] -= static_cast<std::int64_t>(d1);
      words_[w + 2] -= static_cast<std::int64_t>(d2);
    } else {
      words_[w] += static_cast<std::int64_t>(d0), words_[w + 1] += static_cast<std::int64_t>(d1);
      words_[w + 2] += static_cast<std::int64_t>(d2);
    }
    if (++terms_ == kTermsBeforeCarry) carry();
  }
  ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  ExactSum& operator+=(const ExactSum& o);
  /// The sum rounded to a double (within one unit in the last place; the same bits for the same sum).
  double value() const;
  void clear() { *this = ExactSum{}; }
  bool empty() const;

  /// The words, for sending the sum to another process and adding it there (ExactSum::from_words).
  static constexpr int kWords = 68;  // 32 bits each: 2^-1074 up to beyond 2^1024, with room to carry
  const std::array<std::int64_t, kWords>& words() const { return words_; }
  double special() const { return special_; }

 private:
  static constexpr std::uint64_t kDigit = 0xffffffffu;
  static constexpr std::int64_t kTermsBeforeCarry = std::int64_t{1} << 29;
  void carry();  // every word but the top into [0, 2^32)

  std::array<std::int64_t, kWords> words_{};
  std::int64_t terms_ = 0;
  double special_ = 0.0;  // the sum of the infinite and NaN terms
};

}  // namespace fracdem::core
