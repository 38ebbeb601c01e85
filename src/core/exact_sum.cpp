#include "core/exact_sum.hpp"

#include <cmath>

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
  // each side's words are below 2^62 in magnitude once carried: the sum cannot overflow
  ExactSum b = o;
  b.carry();
  carry();
  for (int w = 0; w < kWords; ++w) words_[w] += b.words_[w];
  special_ += o.special_;
  terms_ = 1;
  return *this;
}

bool ExactSum::empty() const {
  for (const auto w : words_)
    if (w != 0) return false;
  return special_ == 0.0;
}

double ExactSum::value() const {
  if (special_ != 0.0) return special_;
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
