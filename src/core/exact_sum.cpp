#include "core/exact_sum.hpp"

#include <cmath>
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
