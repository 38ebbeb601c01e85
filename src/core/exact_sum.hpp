#pragma once
// A sum of doubles without rounding (a fixed-point accumulator over every double's range, as
// Kulisch's long accumulator): the total is exact, so it does not depend on the order of the
// terms, and the value read back is the same bits however the terms were grouped. Sums over
// particles or contacts use it where their order follows the particles' place in memory (or the
// process that owns them), which must not change results.
//
// Each term m 2^e (m < 2^53) lands in 32-bit digits held in signed 64-bit words, so 2^29 terms
// add before the carries must be propagated (done then, and before a read).
#include <array>
#include <cstdint>
#include <cstring>

namespace fracdem::core {

class ExactSum {
 public:
  // (branch-free but for infinities and NaN: the terms' signs are random; zero adds zeros)
  [[gnu::always_inline]] void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, 8);
    const auto field = static_cast<int>((bits >> 52) & 0x7ff);
    if (field == 0x7ff) [[unlikely]] {  // infinite or NaN: the sum is too
      special_ += x;
      return;
    }
    // x = m 2^(p - 1074), m < 2^53
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (static_cast<std::uint64_t>(field != 0) << 52);
    const int p = field - (field != 0);
    const int w = p >> 5, s = p & 31;
    const std::uint64_t lo = (m & kDigit) << s, hi = (m >> 32) << s;  // < 2^64, < 2^53
    const auto d0 = static_cast<std::int64_t>(lo & kDigit), d1 = static_cast<std::int64_t>((lo >> 32) + (hi & kDigit)),
               d2 = static_cast<std::int64_t>(hi >> 32);
    const std::int64_t neg = -static_cast<std::int64_t>(bits >> 63);  // 0, or all ones: d -> (d ^ neg) - neg = -d
    words_[w] += (d0 ^ neg) - neg;
    words_[w + 1] += (d1 ^ neg) - neg;
    words_[w + 2] += (d2 ^ neg) - neg;
    if (++terms_ >= kTermsBeforeCarry) [[unlikely]]
      carry();
  }
  [[gnu::always_inline]] ExactSum& operator+=(double x) {
    add(x);
    return *this;
  }
  ExactSum& operator+=(const ExactSum& o);
  /// The sum rounded to a double (within one unit in the last place; the same bits for the same sum).
  double value() const;
  void clear() { *this = ExactSum{}; }
  bool empty() const;

  /// The sum as words of 32-bit digits (every one in [0, 2^32) but the top, which is signed), for
  /// adding sums of other processes as integers; of_words makes the sum such words hold.
  static constexpr int kWords = 68;  // 32 bits each: 2^-1074 up to beyond 2^1024, with room to carry
  using Words = std::array<std::int64_t, kWords>;
  Words carried_words() const {
    ExactSum s = *this;
    s.carry();
    return s.words_;
  }
  static ExactSum of_words(const Words& w, double special) {
    ExactSum s;
    s.words_ = w, s.special_ = special, s.terms_ = kTermsBeforeCarry / 2;  // (carried before any more terms)
    return s;
  }
  double special() const { return special_; }

 private:
  static constexpr std::uint64_t kDigit = 0xffffffffu;
  static constexpr std::int64_t kTermsBeforeCarry = std::int64_t{1} << 29;
  void carry();  // every word but the top into [0, 2^32)

  std::array<std::int64_t, kWords> words_{};
  std::int64_t terms_ = 0;  // added since the carries were last propagated
  double special_ = 0.0;    // the sum of the infinite and NaN terms
};

}  // namespace fracdem::core
