#pragma once
// The force of one contact from its law (laws/list.hpp), reading the law's committed
// per-contact state. Templated on the law's kind so that a loop over contacts that all
// follow one law dispatches once (HOOMD's evaluator habit); AnyLaw switches per contact.
#include <algorithm>

#include "contact/geometry.hpp"
#include "contact/memory.hpp"
#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"
#include "fractional/caputo.hpp"
#include "laws/list.hpp"

namespace fracdem::contact {

/// A contact's force: F on the partner (on i, -F), and P, its component along the normal e (what the
/// no-tension rule, friction's Coulomb bound and the outputs read). A central law gives F = P e; the
/// vector overlap (the paper's eq. 5 for zeta = delta e) a force off the normal where e has turned.
struct Force {
  double P = 0.0;
  Vec3 F;
};

/// The vector overlap's force: K D^a zeta, component by component (`of` the law's value type).
template <class Of>
Force vector_force(const Model& m, const Interaction& it, const Contacts& c, std::size_t k, const Geometry& g, double h,
                   const Of& law) {
  if (!(h > 0.0)) {
    const double* s = c.state(k) + m.vector_offset;
    return {c.force(k), Vec3{s[0], s[1], s[2]}};
  }
  const fractional::Caputo& op = *it.caputo;
  const Vec3 zeta = g.e * g.overlap;
  Vec3 F;
  for (int q = 0; q < it.components; ++q)
    F[q] = law.force(laws::ForceInput{.caputo = memory_evaluate(op, c, k, q, h, zeta[q])});
  return {dot(F, g.e), F};
}

/// The force of contact k in trial geometry g, `h` after its newest committed history sample (used
/// by a law with memory: at h = 0 the force is the committed one), for contacts that all follow law L.
/// `fixed`: the law's coefficients where the caller holds them for every contact (a model of one
/// interaction whose coefficients do not depend on the pair), else null: the table's.
template <class L>
struct Law {
  static constexpr bool kPeak = L::kPeak;      // a peak of the load cycle to keep (fold_maxima)
  static constexpr bool kMemory = L::kMemory;  // a history in a pool (prefetch_memory)
  static Force force(const Model& m, const Contacts& c, std::size_t k, const Geometry& g, double h,
                     const double* fixed = nullptr) {
    laws::ForceInput in{.overlap = g.overlap, .rate = g.rate};
    if constexpr (L::kMemory) {
      const Interaction& it = m.interactions[c.rec[k].law];
      if (it.overlap == Overlap::Vector) [[unlikely]]
        return vector_force(m, it, c, k, g, h, L::of(c.coefficients(k)));
      if (!(h > 0.0)) return {c.force(k), g.e * c.force(k)};
      in.caputo = memory_evaluate(*it.caputo, c, k, 0, h, g.overlap);
    }
    // the peak: the stored one (committed overlaps before the last step), the last committed
    // overlap, and the trial one
    if constexpr (L::kPeak) in.peak = std::max({c.state(k)[0], c.overlap(k), g.overlap});
    const double P = L::of(fixed ? fixed : c.coefficients(k)).force(in);
    return {P, g.e * P};
  }
  /// Fold the committed overlap d into the law's lagged state (a law with kPeak).
  static void fold(const Model&, const ContactRecord&, double* state, double d) {
    if constexpr (L::kPeak) L::fold(state, d);
  }
};

/// Contacts of any law: the law looked up per contact.
struct AnyLaw {
  static constexpr bool kPeak = true;
  static constexpr bool kMemory = true;
  static Force force(const Model& m, const Contacts& c, std::size_t k, const Geometry& g, double h,
                     const double* = nullptr) {
    return laws::visit(m.interactions[c.rec[k].law].kind, [&]<class L>() { return Law<L>::force(m, c, k, g, h); });
  }
  static void fold(const Model& m, const ContactRecord& r, double* state, double d) {
    laws::fold(m.interactions[r.law].kind, state, d);
  }
};

/// How many contact slots ahead a pass over contacts in slot order asks for a history.
constexpr std::size_t kAhead = 4;

/// Ask the cache for the head of contact k's young or old slot: what the evaluation of its force
/// reads. The pools are not in contact order between renumberings, so the hardware cannot always
/// guess the next slot.
inline void prefetch_memory(const Contacts& ct, std::size_t k) {
  switch (ct.memory_kind(k)) {
    case Memory::Young:
      __builtin_prefetch(ct.young_of(k));
      break;
    case Memory::Old: {
      const double* y = ct.old_head_of(k);
      __builtin_prefetch(y), __builtin_prefetch(y + ct.old_head_stride() - 1);
      break;
    }
    default:
      break;
  }
}

/// Ask the cache for what the commit of contact k's memory streams: an old slot's states besides.
inline void prefetch_commit(const Contacts& ct, std::size_t k) {
  prefetch_memory(ct, k);
  const std::size_t bytes = ct.old_stride() * sizeof(double);  // (none where the kernel has no exponentials)
  if (ct.memory_kind(k) != Memory::Old || bytes == 0) return;
  const char* p = reinterpret_cast<const char*>(ct.old_of(k));
  for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(p + b);
  __builtin_prefetch(p + bytes - 1);
}

/// Call f.template operator()<L>() with L = Law<the law every interaction of the model follows>, or AnyLaw.
template <class F>
decltype(auto) with_law(const Model& m, F&& f) {
  bool same = !m.interactions.empty();
  for (const auto& in : m.interactions) same = same && in.kind == m.interactions.front().kind;
  if (!same) return f.template operator()<AnyLaw>();
  return laws::visit(m.interactions.front().kind, [&]<class L>() { return f.template operator()<Law<L>>(); });
}

}  // namespace fracdem::contact
