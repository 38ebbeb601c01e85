#include "fractional/caputo.hpp"

#include <cmath>
#include <stdexcept>

#include "fractional/mittag_leffler.hpp"

#include <algorithm>

namespace fracdem::fractional {
namespace {
// intervals up to which the direct phase's weights are tabulated (a longer direct phase, asked for
// by switch_after, sums with computed weights beyond)
constexpr std::int64_t kMaxTabulated = 4096;
}  // namespace

std::string_view to_string(Scheme s) {
  switch (s) {
    case Scheme::DirectL1:
      return "direct-l1";
    case Scheme::DirectLinear:
      return "direct-linear";
    case Scheme::Fast:
      return "fast";
  }
  return "?";
}

std::optional<Scheme> parse_scheme(std::string_view name) {
  for (Scheme s : {Scheme::DirectL1, Scheme::DirectLinear, Scheme::Fast})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

Caputo::Caputo(double alpha, Scheme scheme, const FastOptions& fast)
    : alpha_(alpha), scheme_(scheme), rg2_(rgamma(2.0 - alpha)), rg1_((1.0 - alpha) * rgamma(2.0 - alpha)) {
  if (!(alpha >= 0.0 && alpha <= 1.0)) throw std::invalid_argument("Caputo: alpha must be in [0, 1]");
  if (scheme == Scheme::Fast) {
    kernel_ = std::make_shared<const SoeKernel>(alpha, fast.step, fast.tolerance, fast.horizon_steps);
    switch_after_ = fast.switch_after >= 0 ? fast.switch_after : detail::default_switch_after(kernel_->size());
    young_ = UniformWeights(alpha, fast.step, std::min<std::int64_t>(switch_after_, kMaxTabulated));
  }
}

void Caputo::begin(History& hist, double f0) const {
  hist.f0 = f0;
  hist.h.clear();
  hist.f.clear();
  // the direct phase's room at once: a recycled history never grows again
  if (scheme_ == Scheme::Fast && switch_after_ < 4096) {
    hist.h.reserve(static_cast<std::size_t>(switch_after_) + 2);
    hist.f.reserve(static_cast<std::size_t>(switch_after_) + 2);
  }
  hist.compressed = false;
  hist.irregular = false;
  hist.merged = 0;
  hist.f_merged = f0;
  hist.soe.clear();
}

double Caputo::evaluate(const History& hist, double h, double f) const {
  switch (scheme_) {
    case Scheme::DirectL1:
      return rg2_ * detail::l1_sum(1.0 - alpha_, hist.f0, hist.h, hist.f, h, f);
    case Scheme::DirectLinear:
      return rg2_ * detail::linear_sum(alpha_, hist.f0, hist.h, hist.f, h, f);
    case Scheme::Fast:
      return evaluate_fast(hist, h, f);
  }
  return 0.0;
}

void Caputo::commit(History& hist, double h, double f) const {
  if (scheme_ == Scheme::Fast) {
    commit_fast(hist, h, f);
    return;
  }
  hist.h.push_back(h);
  hist.f.push_back(f);
}

std::size_t Caputo::bytes(const History& hist) {
  return sizeof(History) + sizeof(double) * (hist.h.size() + hist.f.size() + hist.soe.size());
}

}  // namespace fracdem::fractional
