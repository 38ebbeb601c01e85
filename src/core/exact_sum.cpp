#include "core/exact_sum.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace fracdem::core {

void ExactSum::carry() {
  for (int w = 0; w + 1 < kWords; ++w) {
    const std::int64_t c = words_[w] >> 32;  // floor division: the digit left is in [0, 2^32)
    words_[w] -= c * (std::int64_t{1} << 32);
    words_[w + 1] += c;
  }
  terms_ = 0;
}

ExactSum& ExactSum::operator+=(const ExactSum& o) {
  // each word of either grows by less than 2^33 a term: while the terms together stay below the
  // bound, the words add as they are (a sum of blocks that saw few terms costs one pass)
  special_ += o.special_;
  if (o.terms_ == 0) {
    bool zero = true;
    for (const auto w : o.words_) zero = zero && w == 0;
    if (zero) return *this;
  }
  if (terms_ + o.terms_ + 2 >= kTermsBeforeCarry) {
    ExactSum b = o;
    b.carry();
    carry();
    for (int w = 0; w < kWords; ++w) words_[w] += b.words_[w];
    terms_ = 2;
    return *this;
  }
  for (int w = 0; w < kWords; ++w) words_[w] += o.words_[w];
  terms_ += o.terms_ + 1;  // (+1: o's carried words, below 2^32 each, count as a term)
  return *this;
}

namespace {
__extension__ typedef __int128 Int128;
__extension__ typedef unsigned __int128 Uint128;
}  // namespace

void ExactSum::add(const double* x, std::size_t n) {
  constexpr std::size_t kBatch = 256;  // 2^53 2^66 2^8 < 2^127: a batch cannot overflow
  constexpr int kSpan = 66;
  for (std::size_t first = 0; first < n; first += kBatch) {
    const std::size_t last = std::min(n, first + kBatch);
    int top = 0;  // the largest exponent field
    for (std::size_t i = first; i < last; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, x + i, 8);
      top = std::max(top, static_cast<int>((bits >> 52) & 0x7ff));
    }
    if (top == 0x7ff) {  // an infinity or a NaN: one by one
      for (std::size_t i = first; i < last; ++i) add(x[i]);
      continue;
    }
    const int anchor = std::max(top - 1 - kSpan, 0);  // bit places from 2^-1074
    Int128 acc = 0;
    for (std::size_t i = first; i < last; ++i) {
      std::uint64_t bits;
      std::memcpy(&bits, x + i, 8);
      const auto field = static_cast<int>((bits >> 52) & 0x7ff);
      const int p = field - (field != 0);
      if (p < anchor) [[unlikely]] {
        add(x[i]);
        continue;
      }
      const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (static_cast<std::uint64_t>(field != 0) << 52);
      const Int128 v = static_cast<Int128>(static_cast<Uint128>(m) << (p - anchor));
      acc += (bits >> 63) ? -v : v;
    }
    // acc 2^anchor into the words: its magnitude's four 32-bit digits, each shifted into two words
    const bool negative = acc < 0;
    Uint128 a = negative ? static_cast<Uint128>(-acc) : static_cast<Uint128>(acc);
    const int w = anchor >> 5, s = anchor & 31;
    for (int k = 0; k < 4; ++k, a >>= 32) {
      const std::uint64_t d = static_cast<std::uint64_t>(a) & kDigit, shifted = d << s;  // < 2^63
      const auto lo = static_cast<std::int64_t>(shifted & kDigit), hi = static_cast<std::int64_t>(shifted >> 32);
      words_[w + k] += negative ? -lo : lo;
      words_[w + k + 1] += negative ? -hi : hi;
    }
    terms_ += 2;
    if (terms_ >= kTermsBeforeCarry) carry();
  }
}

bool ExactSum::empty() const {
  ExactSum s = *this;
  s.carry();  // (the same sum can be held in words that are not all zero)
  for (const auto w : s.words_)
    if (w != 0) return false;
  return special_ == 0.0;
}

double ExactSum::value() const {
  if (special_ != 0.0) return std::isnan(special_) ? std::numeric_limits<double>::quiet_NaN() : special_;  // (one NaN)
  ExactSum s = *this;
  s.carry();
  // the digits are canonical now (every one in [0, 2^32), the top signed): the rounding below
  // sees the same digits for the same sum. From the top down, three digits past the first
  // nonzero one hold 64 bits and more: the double they give is within an ulp of the sum.
  int top = kWords - 1;
  while (top > 0 && s.words_[top] == 0) --top;
  if (s.words_[top] < 0) {  // negative: round its magnitude, then negate (symmetric rounding)
    ExactSum neg;
    for (int w = 0; w < kWords; ++w) neg.words_[w] = -s.words_[w];
    return -neg.value();
  }
  double v = 0.0;
  for (int w = top; w >= 0 && w >= top - 3; --w) v += std::ldexp(static_cast<double>(s.words_[w]), 32 * w - 1074);
  return v;
}

}  // namespace fracdem::core
