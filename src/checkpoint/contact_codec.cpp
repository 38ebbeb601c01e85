// One contact's state as bytes (checkpoint/contact_codec.hpp).
#include "checkpoint/contact_codec.hpp"

#include <array>
#include <cmath>

#include "contact/memory.hpp"
#include "contact/table.hpp"
#include "fmt/core.h"
#include "io/diagnostic.hpp"

namespace fracdem::io {

void ByteReader::fail(const std::string& what) const {
  throw input_error({path, 0, 0}, fmt::format("corrupt {}: {} (at byte {})", kind, what, pos));
}

namespace {

// a contact's fractional history: young (a slot of the direct sum) or old (packed where it fits),
// one per component of the vector overlap, on one time grid
void read_history(ByteReader& r, const Model& m, Contacts& ct, std::int32_t k, std::int16_t law) {
  const auto history_kind = r.get<std::uint8_t>();
  const Interaction& in = m.interactions[law];
  const bool fractional = laws::traits(in.kind).memory;
  const std::size_t stride = fractional ? in.caputo->young_stride() : 0;
  if ((history_kind != 0) != fractional || history_kind > 2 || (history_kind == 2 && stride == 0))
    r.fail("a contact's history is missing or out of place");
  if (history_kind == 2) {
    double* y0 = contact::Table(ct).attach_young(k);
    for (int c = 0; c < in.components; ++c) {
      double* y = y0 + c * stride;
      y[0] = r.get<double>(), y[1] = r.get<double>(), y[2] = r.get<double>();
      if (!(y[0] >= 0.0 && y[0] == std::floor(y[0])) || (c > 0 && (y[0] != y0[0] || y[1] != y0[1])))
        r.fail("a young history's length is out of range");
      if (y[0] + 3.0 > static_cast<double>(stride))  // (the window follows the fracdem that wrote it)
        r.fail(
            fmt::format("a young history of {} intervals does not fit this model's window of {} (written by a "
                        "fracdem whose window differs: resume with that version)",
                        y[0], stride - 3));
      for (std::size_t s = 0; s < static_cast<std::size_t>(y[0]); ++s) y[3 + s] = r.get<double>();
    }
  } else if (history_kind == 1) {
    const fractional::Caputo& op = *in.caputo;
    contact::Table(ct).attach_history(k);
    for (int c = 0; c < in.components; ++c) {
      fractional::History& h = ct.history_of(static_cast<std::size_t>(k), c);
      h.f0 = r.get<double>(), h.h = r.vec<double>(), h.f = r.vec<double>(), h.compressed = r.get<std::uint8_t>() != 0;
      h.irregular = r.get<std::uint8_t>() != 0;
      h.merged = r.get<std::int64_t>(), h.f_merged = r.get<double>(), h.soe = r.vec<double>();
      if (h.h.size() != h.f.size()) r.fail("a history's intervals and values differ in number");
      if (h.compressed && !op.kernel()) r.fail("a fast history does not fit this model's kernel");
      // (a kernel's nodes follow the model and the fracdem that built it: one whose kernel had
      // another count of nodes wrote it)
      if (h.compressed && h.soe.size() != op.kernel()->size())
        r.fail(
            fmt::format("a fast history of {} exponentials does not fit this model's kernel of {} (written by a "
                        "fracdem whose kernel differs: resume with that version)",
                        h.soe.size(), op.kernel()->size()));
      const fractional::History& h0 = ct.history_of(static_cast<std::size_t>(k), 0);
      if (c > 0 &&
          (h.h != h0.h || h.merged != h0.merged || h.compressed != h0.compressed || h.irregular != h0.irregular))
        r.fail("a contact's history components lie on different time grids");
    }
    if (op.packable(ct.history_of(static_cast<std::size_t>(k), 0))) {  // where the engine keeps it (the same sums)
      std::array<fractional::History, contact::kMaxComponents> hs;
      for (int c = 0; c < in.components; ++c) hs[c] = ct.history_of(static_cast<std::size_t>(k), c);
      double* v = contact::Table(ct).exchange_history_for_old(k);
      double* y = ct.old_head_of(static_cast<std::size_t>(k));
      for (int c = 0; c < in.components; ++c) op.old_pack(hs[c], y + c * op.kOldHead, v + c * op.old_states());
    }
  }
}

// everything of a contact after its status and law, into slot k
void read_contact_body(ByteReader& r, const Model& m, Contacts& ct, std::int32_t k, std::int16_t law,
                       ContactStatus status) {
  ct.rec[k].status = status;
  // (where the pair does not change them they are its law's, as the model's fingerprint has checked)
  const double c0 = r.get<double>(), c1 = r.get<double>();
  if (ct.has_pair_coefficients()) {
    double* coef = ct.pair_coefficients(static_cast<std::size_t>(k));
    coef[0] = c0, coef[1] = c1;
  }
  ct.rec[k].no_tension = m.interactions[law].no_tension;
  ct.rec[k].overlap[ct.parity] = r.get<double>(), ct.rec[k].force[ct.parity] = r.get<double>();
  ct.t_begin[k] = r.get<double>(), ct.t_end[k] = r.get<double>(), ct.rec[k].max_overlap = r.get<double>();
  // friction's committed half (written first) into the half this table commits at its parity
  const int halves = m.rotation ? m.friction_offset + laws::friction::kHalves : ct.state_size;
  double* state = ct.state(k);
  for (int q = 0; q < ct.state_size; ++q) {
    const double v = r.get<double>();
    if (q < halves)
      state[q] = v;
    else if (q < halves + m.friction_half)
      state[q + m.friction_half * ct.parity] = v;
    else
      state[q - m.friction_half * ct.parity] = 0.0;
  }
  read_history(r, m, ct, k, law);
}

}  // namespace

std::int32_t get_contact(ByteReader& r, const Model& m, Contacts& ct, std::int32_t i, std::int32_t j, bool partners_ok,
                         std::uint64_t index) {
  const auto status = r.get<ContactStatus>();
  const auto law = r.get<std::int16_t>();
  if (!partners_ok || law < 0 || static_cast<std::size_t>(law) >= m.interactions.size() ||
      static_cast<int>(status) > static_cast<int>(ContactStatus::Tension))
    r.fail(fmt::format("contact {} refers to particles, walls or laws that do not exist", index));
  const std::int32_t k = contact::Table(ct).allocate(i, j, law);
  try {
    read_contact_body(r, m, ct, k, law, status);
  } catch (...) {  // (bytes that end early leave no half-read contact behind)
    contact::Table(ct).release(k);
    throw;
  }
  return k;
}

}  // namespace fracdem::io
