#pragma once
// The one list of the contact laws. Everything that depends on a law's kind (the engine's force
// loop, the scenario's law names and keys, the checks, `fracdem check`, the checkpoint's law state)
// goes through it, so that a new law is its own file (laws/law.hpp says what it holds) and one line
// below; its name in laws::Kind (include/fracdem/laws.hpp) is checked against its place here.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laws/fractional.hpp"
#include "laws/friction.hpp"
#include "laws/hertz.hpp"
#include "laws/hertz_mindlin.hpp"
#include "laws/spring_dashpot.hpp"
#include "laws/walton_braun.hpp"

namespace fracdem::laws {

template <class... L>
struct List {};

/// Every law, in the order of laws::Kind.
using All = List<Fractional, SpringDashpot, Hertz, WaltonBraun, HertzMindlin>;

/// What a law type must declare (laws/law.hpp); the rest has defaults (below).
template <class L>
concept Law = requires(const L& law, const ForceInput& input, const Interaction& in, Interaction& out,
                       const LawSpec& ls, core::Checker& ck, const std::string& where, const double* coef) {
  { L::kKind } -> std::convertible_to<Kind>;
  { L::kName } -> std::convertible_to<const char*>;
  { L::kKeys } -> std::convertible_to<unsigned>;
  { L::kStateSize } -> std::convertible_to<int>;
  { L::kMemory } -> std::convertible_to<bool>;
  { L::kPeak } -> std::convertible_to<bool>;
  { L::of(coef) } -> std::same_as<L>;
  { law.force(input) } -> std::same_as<double>;
  { L::coefficients(in, 1.0) } -> std::same_as<Coefficients>;
  { L::implied_contact_time(in, 1.0, 1.0) } -> std::same_as<double>;
  { L::binary_contact(in, 1.0, 1.0) } -> std::same_as<std::optional<BinaryContact>>;
  L::check(ck, where, ls, out, true);
};

template <class... L>
constexpr bool well_formed(List<L...>) {
  int index = 0;
  return ((Law<L> && static_cast<int>(L::kKind) == index++) && ...);
}
static_assert(well_formed(All{}), "each law declares what laws/law.hpp asks, in the order of laws::Kind");

/// f.template operator()<L>() for the law L of kind k.
template <class F, class First, class... Rest>
constexpr decltype(auto) visit(List<First, Rest...>, Kind k, F&& f) {
  if constexpr (sizeof...(Rest) == 0)
    return f.template operator()<First>();
  else if (k == First::kKind)
    return f.template operator()<First>();
  else
    return visit(List<Rest...>{}, k, std::forward<F>(f));
}
template <class F>
constexpr decltype(auto) visit(Kind k, F&& f) {
  return visit(All{}, k, std::forward<F>(f));
}
/// f.template operator()<L>() for every law, in order.
template <class F, class... L>
constexpr void for_each(List<L...>, F&& f) {
  (f.template operator()<L>(), ...);
}
template <class F>
constexpr void for_each(F&& f) {
  for_each(All{}, std::forward<F>(f));
}

/// What a law is, without its type: read per contact where a loop does not know the law.
struct Traits {
  const char* name;   // as the scenario spells it
  unsigned keys;      // the keys it takes (key::)
  int state_size;     // doubles of per-contact state
  bool memory, peak;  // what its force needs (ForceInput)
  bool stiffening;    // its friction springs grow as sqrt(delta) (their coefficients given)
  bool speed_dependent;
  double tangential_ratio;  // the default k_t / k_n
  bool per_pair;            // its coefficients follow from each pair's materials and radii (hertz-mindlin)
};
template <class L>
constexpr Traits traits_of() {
  Traits t{L::kName, L::kKeys, L::kStateSize, L::kMemory, L::kPeak, false, false, 2.0 / 7.0, false};
  if constexpr (requires { L::kStiffening; }) t.stiffening = L::kStiffening;
  if constexpr (requires { L::kSpeedDependent; }) t.speed_dependent = L::kSpeedDependent;
  if constexpr (requires { L::kTangentialRatio; }) t.tangential_ratio = L::kTangentialRatio;
  if constexpr (requires { L::kPerPair; }) t.per_pair = L::kPerPair;
  return t;
}
template <class... L>
constexpr std::array<Traits, sizeof...(L)> table(List<L...>) {
  return {traits_of<L>()...};
}
inline constexpr auto kTraits = table(All{});
constexpr const Traits& traits(Kind k) { return kTraits[static_cast<std::size_t>(k)]; }
constexpr const char* name(Kind k) { return traits(k).name; }
constexpr unsigned keys(Kind k) { return traits(k).keys; }
constexpr int state_size(Kind k) { return traits(k).state_size; }

/// The most per-contact state any law may declare, with friction, in doubles (the contact table
/// moves states of this size without allocating).
constexpr int kMaxStateSize = 32;
static_assert(std::ranges::all_of(kTraits, [](const Traits& t) {
  return t.state_size + friction::state_size(friction::kRollingHalf) <= kMaxStateSize;
}));

/// Every law's name and kind, in order (the scenario's `law` key).
inline std::vector<std::pair<std::string, Kind>> named() {
  std::vector<std::pair<std::string, Kind>> out;
  for (const auto& t : kTraits) out.emplace_back(t.name, static_cast<Kind>(&t - kTraits.data()));
  return out;
}
/// "fractional, spring-dashpot, hertz, walton-braun or hertz-mindlin".
inline std::string names_or() {
  std::string s;
  for (std::size_t i = 0; i < kTraits.size(); ++i)
    s += std::string(i == 0 ? "" : i + 1 == kTraits.size() ? " or " : ", ") + kTraits[i].name;
  return s;
}

// the optional members' defaults
/// Whether the law's force depends on the overlap's rate for these coefficients (a dashpot).
inline bool damped(Kind k, const Coefficients& co) {
  return visit(k, [&]<class L>() {
    if constexpr (requires { L::damped(co); })
      return L::damped(co);
    else
      return false;
  });
}
/// Whether double precision holds the pair's coefficients (the first one positive).
inline bool usable(Kind k, const Coefficients& co) {
  return visit(k, [&]<class L>() {
    if constexpr (requires { L::usable(co); })
      return L::usable(co);
    else
      return core::usable(co[0]) && co[1] >= 0.0 && std::isfinite(co[1]);
  });
}
/// What a binary contact under `in` gives, from the law's exact solution; nullopt where none is
/// known in closed form (damped Hertz, a no-tension fractional contact).
inline std::optional<BinaryContact> binary_contact(const Interaction& in, double m_eff, double speed) {
  return visit(in.kind, [&]<class L>() { return L::binary_contact(in, m_eff, speed); });
}
/// What `fracdem check` adds about how the law's coefficients came about.
inline std::string describe(const Interaction& in) {
  return visit(in.kind, [&]<class L>() -> std::string {
    if constexpr (requires { L::describe(in); })
      return L::describe(in);
    else
      return "";
  });
}
/// The law's own checks of the keys it takes (`ls` holds only those).
inline void check(core::Checker& ck, const std::string& where, const LawSpec& ls, Interaction& in, bool hard) {
  visit(in.kind, [&]<class L>() { L::check(ck, where, ls, in, hard); });
}
/// What the interaction needs built once its checks passed (the fractional law's operator).
inline void prepare(Interaction& in, const LawSpec& ls, double dt) {
  visit(in.kind, [&]<class L>() {
    if constexpr (requires { L::prepare(in, ls, dt); }) L::prepare(in, ls, dt);
  });
}
/// Fold a committed overlap into a lagged law state (a law with kPeak).
inline void fold(Kind k, double* state, double committed_overlap) {
  visit(k, [&]<class L>() {
    if constexpr (L::kPeak) L::fold(state, committed_overlap);
  });
}

}  // namespace fracdem::laws
