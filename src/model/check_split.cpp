// The keys of a run on several processes: decomposition and rebalance (docs/scenario.md, "Several
// processes").
#include "fmt/core.h"
#include "model/checker.hpp"

#include <cmath>

namespace fracdem::model {

void check_split(Checker& ck, const Spec& spec, Model& m) {
  if (const auto& d = spec.decomposition) {
    for (int a = 0; a < 3; ++a)
      if ((*d)[a] < 1 || (a >= spec.dimension && (*d)[a] != 1)) {
        ck.bad("decomposition", fmt::format("decomposition gives {} bricks along {}: each count must be a whole "
                                            "number from 1 (and 1 along an axis the model does not have)",
                                            (*d)[a], "xyz"[a]));
        break;
      }
    m.decomposition = spec.decomposition;
  }
  if (const auto& r = spec.rebalance) {
    if (!(*r > 1.0 && std::isfinite(*r)))
      ck.bad("rebalance.imbalance",
             fmt::format("imbalance must be above 1 (the most loaded process's load over the mean), got {}", *r));
    else if (spec.decomposition)
      ck.bad("rebalance", "rebalance re-cuts the bricks that decomposition gives: give one of them");
    else
      m.rebalance = *r;
  }
}

}  // namespace fracdem::model
