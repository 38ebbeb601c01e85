#pragma once
// The force of a pair contact on its second partner, as the outputs and the stress see it.
#include "contact/friction.hpp"
#include "fracdem/model.hpp"

namespace fracdem::detail {

/// The force of pair contact k on j: P along the branch vector l from i to j, friction's, and the
/// vector overlap's part off the normal.
inline Vec3 force_on_j(const Model& m, const Contacts& ct, std::size_t k, const Vec3& l) {
  const double len = norm(l);
  Vec3 f = len > 0.0 ? l * (ct.force(k) / len) : Vec3{};
  if (m.rotation) f += contact::at3(contact::friction_half(m, ct, k, ct.parity) + laws::friction::kFt);
  if (m.vector_offset >= 0) f += contact::committed_off_normal(m, ct, k);
  return f;
}

}  // namespace fracdem::detail
