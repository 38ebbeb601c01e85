#pragma once
// The contact laws a Spec can ask for (docs/scenario.md, "Contact laws"). What each law is (its
// force, parameters, checks and exact binary contact) lives in the library, one unit a law, in
// this order.
#include <cstdint>

namespace fracdem::laws {

enum class Kind : std::uint8_t {
  Fractional,     // P = c^a k^(1-a) D^a delta (the paper's eq. 5)
  SpringDashpot,  // P = k delta + c delta'
  Hertz,          // P = k delta^1.5 + c delta^0.5 delta' (Kuwabara-Kono)
  WaltonBraun,    // hysteretic: k1 delta loading, k2 (delta - delta0) unloading
  HertzMindlin,   // P = k delta^1.5 + c delta^0.25 delta', k and c from the materials (Tsuji et al.)
};

}  // namespace fracdem::laws
