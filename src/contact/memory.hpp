#pragma once
// A fractional contact's memory, component by component: the normal overlap keeps one history
// (of delta), the vector overlap one per component of zeta = delta e (the paper's eqs. 4-5), side
// by side in the contact's young or old slot, or in its group of Histories. The components share
// one time grid, so whether a commit fits the slot, and whether a History packs into an old one,
// is the same for all of them: a contact's memory moves between the pools whole.
#include <array>

#include "contact/table.hpp"
#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"
#include "fractional/caputo.hpp"

namespace fracdem::contact {

/// The most components a contact's memory has (the vector overlap in 3-D).
constexpr int kMaxComponents = 3;

/// D^a of component c of contact k's memory at h after its newest committed sample, the trial value f.
inline double memory_evaluate(const fractional::Caputo& op, const Contacts& ct, std::size_t k, int c, double h,
                              double f) {
  switch (ct.memory_kind(k)) {
    case Memory::Young:
      return op.young_evaluate(ct.young_of(k) + c * op.young_stride(), h, f);
    case Memory::Old:
      return op.old_evaluate(ct.old_head_of(k) + c * op.kOldHead, ct.old_of(k) + c * op.old_states(), h, f);
    default:
      return op.evaluate(ct.history_of(k, c), h, f);
  }
}

/// A fresh contact's memory: each component starts at zero (delta(t*) = 0).
inline void memory_begin(const Interaction& in, Contacts& ct, std::int32_t k) {
  const fractional::Caputo& op = *in.caputo;
  if (op.young_stride() > 0) {
    double* y = Table(ct).attach_young(k);
    for (int c = 0; c < in.components; ++c) op.young_begin(y + c * op.young_stride(), 0.0);
  } else {
    Table(ct).attach_history(k);
    for (int c = 0; c < in.components; ++c) op.begin(ct.history_of(static_cast<std::size_t>(k), c), 0.0);
  }
}

/// Append the samples f[c] at h after the newest committed one. False (nothing appended) when a
/// young or old slot cannot take them: then memory_promote.
inline bool memory_commit(const Interaction& in, Contacts& ct, std::size_t k, double h, const double* f) {
  const fractional::Caputo& op = *in.caputo;
  switch (ct.memory_kind(k)) {
    case Memory::Young: {
      double* y = ct.young_of(k);
      if (!op.young_commit(y, h, f[0])) return false;
      for (int c = 1; c < in.components; ++c) op.young_commit(y + c * op.young_stride(), h, f[c]);
      return true;
    }
    case Memory::Old: {
      double *y = ct.old_head_of(k), *v = ct.old_of(k);
      if (!op.old_commit(y, v, h, f[0])) return false;
      for (int c = 1; c < in.components; ++c) op.old_commit(y + c * op.kOldHead, v + c * op.old_states(), h, f[c]);
      return true;
    }
    default:
      for (int c = 0; c < in.components; ++c) op.commit(ct.history_of(k, c), h, f[c]);
      return true;
  }
}

/// Contact k's young or old memory, which cannot take the samples f[c] at h, moved with them into
/// an old slot (compressed and regular) or Histories. `scratch` holds one History per component.
inline void memory_promote(const Interaction& in, Contacts& ct, std::int32_t k, double h, const double* f,
                           std::array<fractional::History, kMaxComponents>& scratch) {
  const fractional::Caputo& op = *in.caputo;
  const auto kk = static_cast<std::size_t>(k);
  for (int c = 0; c < in.components; ++c) {
    if (ct.has_young(kk)) {
      op.young_promote(ct.young_of(kk) + c * op.young_stride(), h, f[c], scratch[c]);
    } else {
      op.old_unpack(ct.old_head_of(kk) + c * op.kOldHead, ct.old_of(kk) + c * op.old_states(), scratch[c]);
      op.commit(scratch[c], h, f[c]);
    }
  }
  Table(ct).detach_memory(k);
  if (op.packable(scratch[0])) {
    double* v = Table(ct).attach_old(k);
    double* y = ct.old_head_of(kk);
    for (int c = 0; c < in.components; ++c) op.old_pack(scratch[c], y + c * op.kOldHead, v + c * op.old_states());
  } else {
    Table(ct).attach_history(k);
    for (int c = 0; c < in.components; ++c) std::swap(ct.history_of(kk, c), scratch[c]);
  }
}

}  // namespace fracdem::contact
