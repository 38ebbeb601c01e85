#pragma once
// The normal force P of one contact from its law (include/fracdem/laws.hpp), reading the law's
// committed per-contact state. Templated on the law's kind so that a loop over contacts that all
// follow one law dispatches once (HOOMD's evaluator habit); AnyLaw switches per contact.
#include <algorithm>

#include "contact/geometry.hpp"
#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"
#include "fractional/caputo.hpp"

namespace fracdem::contact {

/// P for contact k in trial geometry g, `h` after its newest committed history sample (used by
/// the fractional law: at h = 0 the force is the committed one).
template <laws::Kind K>
struct Law;

template <>
struct Law<laws::Kind::SpringDashpot> {
  static constexpr bool kPeak = false;    // no Walton-Braun peak to keep
  static constexpr bool kMemory = false;  // no history in a pool (prefetch_memory)
  static double force(const Model&, const Contacts& c, std::size_t k, const Geometry& g, double) {
    return laws::SpringDashpot{c.rec[k].coef[0], c.rec[k].coef[1]}.force(g.overlap, g.rate);
  }
};

template <>
struct Law<laws::Kind::Hertz> {
  static constexpr bool kPeak = false;
  static constexpr bool kMemory = false;
  static double force(const Model&, const Contacts& c, std::size_t k, const Geometry& g, double) {
    return laws::Hertz{c.rec[k].coef[0], c.rec[k].coef[1]}.force(std::max(g.overlap, 0.0), g.rate);
  }
};

template <>
struct Law<laws::Kind::WaltonBraun> {
  static constexpr bool kPeak = true;
  static constexpr bool kMemory = false;
  // the peak of the load cycle: the stored one (committed overlaps before the last step), the
  // last committed overlap, and the trial one
  static double force(const Model&, const Contacts& c, std::size_t k, const Geometry& g, double) {
    const double peak = std::max({c.state(k)[0], c.overlap(k), g.overlap});
    return laws::WaltonBraun{c.rec[k].coef[0], c.rec[k].coef[1]}.force(g.overlap, peak);
  }
};

template <>
struct Law<laws::Kind::Fractional> {
  static constexpr bool kPeak = false;
  static constexpr bool kMemory = true;
  static double force(const Model& m, const Contacts& c, std::size_t k, const Geometry& g, double h) {
    if (!(h > 0.0)) return c.force(k);
    const Interaction& in = m.interactions[c.rec[k].law];
    const Memory where = c.memory_kind(k);
    const double d = where == Memory::Young ? in.caputo->young_evaluate(c.young_of(k), h, g.overlap)
                     : where == Memory::Old ? in.caputo->old_evaluate(c.old_of(k), h, g.overlap)
                                            : in.caputo->evaluate(c.history_of(k), h, g.overlap);
    return laws::Fractional{c.rec[k].coef[0]}.force(d);
  }
};

struct AnyLaw {
  static constexpr bool kPeak = true;
  static constexpr bool kMemory = true;
  static double force(const Model& m, const Contacts& c, std::size_t k, const Geometry& g, double h) {
    switch (m.interactions[c.rec[k].law].kind) {
      case laws::Kind::Fractional:
        return Law<laws::Kind::Fractional>::force(m, c, k, g, h);
      case laws::Kind::SpringDashpot:
        return Law<laws::Kind::SpringDashpot>::force(m, c, k, g, h);
      case laws::Kind::Hertz:
        return Law<laws::Kind::Hertz>::force(m, c, k, g, h);
      case laws::Kind::WaltonBraun:
        return Law<laws::Kind::WaltonBraun>::force(m, c, k, g, h);
    }
    return 0.0;
  }
};

/// How many contact slots ahead a pass over contacts in slot order asks for a history.
constexpr std::size_t kAhead = 4;

/// Ask the cache for the head of contact k's young or old slot (an old slot whole: its commit
/// streams it). The pools are not in contact order, so the hardware cannot guess the next slot.
inline void prefetch_memory(const Contacts& ct, std::size_t k) {
  switch (ct.memory_kind(k)) {
    case Memory::Young:
      __builtin_prefetch(ct.young_of(k));
      break;
    case Memory::Old: {
      const char* p = reinterpret_cast<const char*>(ct.old_of(k));
      for (std::size_t b = 0; b < ct.old_stride * sizeof(double); b += 64) __builtin_prefetch(p + b);
      break;
    }
    default:
      break;
  }
}

/// Call f.template operator()<L>() with L the law every interaction of the model follows, or AnyLaw.
template <class F>
decltype(auto) with_law(const Model& m, F&& f) {
  bool same = !m.interactions.empty();
  for (const auto& in : m.interactions) same = same && in.kind == m.interactions.front().kind;
  if (same) switch (m.interactions.front().kind) {
      case laws::Kind::Fractional:
        return f.template operator()<Law<laws::Kind::Fractional>>();
      case laws::Kind::SpringDashpot:
        return f.template operator()<Law<laws::Kind::SpringDashpot>>();
      case laws::Kind::Hertz:
        return f.template operator()<Law<laws::Kind::Hertz>>();
      case laws::Kind::WaltonBraun:
        return f.template operator()<Law<laws::Kind::WaltonBraun>>();
    }
  return f.template operator()<AnyLaw>();
}

}  // namespace fracdem::contact
