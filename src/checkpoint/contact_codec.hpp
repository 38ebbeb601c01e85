#pragma once
// One contact's state as bytes, as checkpoints write it and as a particle moving to another process
// carries it: its status, law, coefficients, overlap and force, times, largest overlap, the law's
// state (friction's committed half) and its fractional history however long (a young slot as its
// values, an old one as the History it packs). Its partners are the caller's to write (by index
// in a checkpoint, by id when migrating). Readers check what they read: bad bytes throw.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "fracdem/contacts.hpp"
#include "fracdem/model.hpp"
#include "fractional/caputo.hpp"
#include "laws/list.hpp"

namespace fracdem::io {

/// Bytes read in order; a read past the end, or bytes that make no sense, call fail (which throws).
struct ByteReader {
  const std::string& in;
  std::size_t pos = 0, end = 0;
  const std::string& path;          // where the bytes are from, for the message
  const char* kind = "checkpoint";  // what they are
  [[noreturn]] void fail(const std::string& what) const;
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (end - pos < sizeof(T)) fail("truncated");
    T v;
    std::memcpy(&v, in.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = get<std::uint64_t>();
    if (n > (end - pos) / sizeof(T)) fail("a length runs past the end");
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), in.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
    return v;
  }
};

/// Contact k's state after its partners (W: a core::ByteWriter or an io::BufferedWriter).
template <class W>
void put_contact(const Model& m, const Contacts& ct, std::size_t k, W& w) {
  const double* coef = ct.coefficients(k);
  w.put(ct.rec[k].status), w.put(ct.rec[k].law), w.put(coef[0]), w.put(coef[1]);
  // the lagged maxima as they mean (the largest committed overlap), whether or not a step folded
  // the last one in already
  w.put(ct.overlap(k)), w.put(ct.force(k)), w.put(ct.t_begin[k]), w.put(ct.t_end[k]), w.put(ct.largest_overlap(k));
  // the law's lagged state likewise (Walton-Braun's peak: the last committed overlap folded in)
  double state[laws::kMaxStateSize];
  std::copy_n(ct.state(k), ct.state_size, state);
  laws::fold(m.interactions[ct.rec[k].law].kind, state, ct.overlap(k));
  // friction's two halves as the committed one first and zeros, whatever the parity now
  const int halves = m.rotation ? m.friction_offset + laws::friction::kHalves : ct.state_size;
  for (int q = 0; q < ct.state_size; ++q) {
    const int from = q < halves ? q : q + m.friction_half * ct.parity;
    w.put(q >= halves + m.friction_half ? 0.0 : state[from]);
  }
  // the history: 0 none, 1 a History (an old slot is written as the History it packs), 2 a young
  // slot (its intervals, first length, f0 and values); the vector overlap's components in turn
  const Memory where = ct.memory_kind(k);
  w.template put<std::uint8_t>(where == Memory::Young ? 2 : where == Memory::None ? 0 : 1);
  const Interaction& in = m.interactions[ct.rec[k].law];
  fractional::History unpacked;
  for (int c = 0; where != Memory::None && c < in.components; ++c) {
    if (where == Memory::Young) {
      const double* y = ct.young_of(k) + c * in.caputo->young_stride();
      const auto mi = static_cast<std::size_t>(y[0]);
      for (std::size_t q = 0; q < 3 + mi; ++q) w.put(y[q]);
      continue;
    }
    if (where == Memory::Old)
      in.caputo->old_unpack(ct.old_head_of(k) + c * in.caputo->kOldHead, ct.old_of(k) + c * in.caputo->old_states(),
                            unpacked);
    const auto& h = where == Memory::Old ? unpacked : ct.history_of(k, c);
    w.put(h.f0), w.vec(h.h), w.vec(h.f), w.template put<std::uint8_t>(h.compressed),
        w.template put<std::uint8_t>(h.irregular), w.put(h.merged), w.put(h.f_merged), w.vec(h.soe);
  }
}

/// A contact between particles i and j (j: a wall as -1 - w) from what put_contact wrote, into a
/// new slot of the table (at its parity, whatever the writer's); returns the slot. `partners_ok`
/// says whether i and j exist (the caller checks them): if not, fail is called.
std::int32_t get_contact(ByteReader& r, const Model& m, Contacts& ct, std::int32_t i, std::int32_t j, bool partners_ok,
                         std::uint64_t index);

}  // namespace fracdem::io
