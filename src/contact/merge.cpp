// The blocks' findings merged, new contacts made, and undone (contact/merge.hpp).
#include "contact/merge.hpp"

#include <algorithm>
#include <utility>

#include "contact/friction.hpp"
#include "contact/memory.hpp"
#include "contact/rebuild.hpp"
#include "contact/table.hpp"
#include "core/capacity.hpp"
#include "core/parallel.hpp"
#include "core/permute.hpp"
#include "fractional/caputo.hpp"

namespace fracdem::contact {
namespace {

// Rows looked back over for the contact visited before a new one.
constexpr int kLookBack = 8;

// the slot of the contact the passes visit just before a new one (the pair at list slot `at` of
// row i, or i's wall w when at < 0), looking back over a few rows; -1 if there is none
std::int32_t visited_before(const Workspace& c, std::size_t nw, std::int32_t i, std::int32_t at, std::size_t w) {
  const auto& list = c.list;
  auto row = static_cast<std::size_t>(i);
  std::int32_t s = at;
  if (at < 0) {  // a wall: i's walls before it, then its pairs
    for (std::size_t v = w; v-- > 0;)
      if (const auto k = c.wall_contact[row * nw + v]; k >= 0) return k;
    s = list.row_end(row);
  }
  for (int back = 0;; ++back) {
    for (std::int32_t q = s; q-- > list.row_upper(row);)
      if (const auto k = list.contact(q); k >= 0) return k;
    if (row == 0 || back == kLookBack) return -1;
    --row;
    for (std::size_t v = nw; v-- > 0;)
      if (const auto k = c.wall_contact[row * nw + v]; k >= 0) return k;
    s = list.row_end(row);
  }
}

// new contacts (the paper's eq. 12, 14), in row order: each particle's pairs, then its walls. Their slots are
// taken at once, each next to the contact the passes visit before it where there is room (slot
// numbers never change results: this keeps the passes streaming through the slab between
// renumberings), then each is set up on its own,
// its event (a Begin or a Transit) in the room merge_blocks left for it at the end of the step's events
void make_contacts(const Model& m, State& st, Workspace& c, std::size_t nb) {
  Contacts& ct = st.contacts;
  const Particles& ps = st.particles;
  Scratch& sc = c.pass;
  const std::size_t nw = m.walls.size();
  const std::size_t fresh = sc.offsets[nb], first = sc.events.size() - fresh;  // (their events: the last)
  sc.created.resize(fresh);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    const auto& begins = sc.blocks[b].begins;
    for (std::size_t q = 0; q < begins.size(); ++q) {
      const detail::Candidate& a = begins[q];
      sc.created[sc.offsets[b] + q] = visited_before(c, nw, a.i, a.j < 0 ? -1 : a.at, a.j < 0 ? wall_of(a.j) : 0);
    }
  });
  Table(ct).take(sc.created);
  if (sc.F.size() < ct.capacity()) core::grow(sc.F, ct.capacity());
  if (m.rotation && sc.tangent.size() < ct.capacity()) core::grow(sc.tangent, ct.capacity());
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    const auto& begins = sc.blocks[b].begins;
    for (std::size_t q = 0; q < begins.size(); ++q) {
      const std::int32_t i = begins[q].i, j = begins[q].j, k = sc.created[sc.offsets[b] + q];
      const std::int32_t law =
          j >= 0 ? m.law_between(ps.material[i], ps.material[j]) : m.law_with_wall(ps.material[i], wall_of(j));
      Table(ct).init(k, i, j, static_cast<std::int16_t>(law));
      const Interaction& in = m.interactions[law];
      const double r_eff = j >= 0 ? effective_radius(ps.radius[i], ps.radius[j]) : ps.radius[i];
      const double m_eff = effective_mass(ps.inv_mass[i], j >= 0 ? ps.inv_mass[j] : 0.0);
      if (ct.has_pair_coefficients()) {
        const auto coef = in.coefficients(m_eff, r_eff);
        std::copy(coef.begin(), coef.end(), ct.pair_coefficients(static_cast<std::size_t>(k)));
      }
      ct.rec[k].no_tension = in.no_tension;
      if (m.rotation) tangent_begin(m, ct, k, m_eff, r_eff);
      if (j >= 0 && begins[q].at >= 0) {  // (its slot in row i is known: the partner's is looked up)
        c.list.point(i, j, k, begins[q].at);
      } else {
        point_slots(m, st, c, k, k);
      }
      detail::Event& e = sc.events[first + sc.offsets[b] + q];
      e = detail::Event{};
      e.k = k, e.kind = begins[q].transit ? detail::Event::Transit : detail::Event::Begin, e.active0 = false;
    }
  });
}

}  // namespace

void merge_blocks(const Model& m, State& st, Workspace& c, double /*t0*/) {
  Contacts& ct = st.contacts;
  Scratch& sc = c.pass;
  const std::size_t nb = block_count(st.particles.size());
  // the blocks' findings in block order, each block's copied on its own
  sc.created.clear();
  core::trim(sc.created);  // (what a spike left it given back: below)
  auto &eo = sc.event_offsets, &ro = sc.removal_offsets, &bo = sc.offsets;
  eo.resize(nb + 1), ro.resize(nb + 1), bo.resize(nb + 1);
  eo[0] = ro[0] = bo[0] = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    eo[b + 1] = eo[b] + sc.blocks[b].events.size();
    ro[b + 1] = ro[b] + sc.blocks[b].removals.size();
    bo[b + 1] = bo[b] + sc.blocks[b].begins.size();
  }
  // (the events' array sized once, with room for the new contacts' events: grown after the copy,
  // it would hold both its old and its new memory at the moment the slab may have grown)
  core::fit(sc.events, eo[nb] + bo[nb]), core::fit(sc.removals, ro[nb]);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    const auto& blk = sc.blocks[b];
    std::copy(blk.events.begin(), blk.events.end(), sc.events.begin() + static_cast<std::ptrdiff_t>(eo[b]));
    std::copy(blk.removals.begin(), blk.removals.end(), sc.removals.begin() + static_cast<std::ptrdiff_t>(ro[b]));
  });
  // A spike of findings, as in a lattice's first step, which begins 1.5 contacts per particle,
  // gives back the blocks' memory as soon as it is consumed (their events and ends before the
  // slab grows for the new contacts, their begins after), and the step's own arrays' at the next
  // step (core::fit): kept, they would add to the run's peak, in the step that grows the slab
  const bool spike = sc.events.size() + sc.removals.size() > core::spike_above(st.particles.size());
  if (spike)
    for (auto& b : sc.blocks) std::vector<detail::Event>().swap(b.events), std::vector<std::int32_t>().swap(b.removals);
  make_contacts(m, st, c, nb);
  if (spike)
    for (auto& b : sc.blocks) b = detail::Block{};
  // the fractional ones' histories (a pool shared by all: in order)
  for (const auto k : sc.created) {
    const Interaction& in = m.interactions[ct.rec[k].law];
    if (laws::traits(in.kind).memory) memory_begin(in, ct, k);  // (the fractional law's history)
  }
  // events and ends by their pairs' ids: what they push onto each particle, and the log, in an
  // order that does not depend on where the particles are in memory
  // (each key read once: a comparison that looked them up cost 1.5% of a gas's step, on one thread)
  const auto key = [&](std::int32_t k) {
    const std::int64_t a = st.particles.id[ct.i[k]];
    return core::PairKey{a, ct.j[k] < 0 ? ct.j[k] : st.particles.id[ct.j[k]], 0};
  };
  // (keys for a usual step's findings; a spike's would add 36 bytes per particle to the peak)
  const std::size_t most = core::spike_above(st.particles.size());
  core::sort_by_key(sc.events, sc.sorting, most, m.threads, [&](const detail::Event& e) { return key(e.k); });
  core::sort_by_key(sc.removals, sc.sorting, most, m.threads, key);
  if (sc.in_event.size() < ct.capacity()) core::grow(sc.in_event, ct.capacity(), std::uint8_t{0});
  if (sc.event_of.size() < ct.capacity()) core::grow(sc.event_of, ct.capacity(), std::int32_t{0});
  core::parallel_for(sc.events.size(), m.threads, [&](std::size_t q) {  // (one event per contact)
    const auto& e = sc.events[q];
    sc.in_event[e.k] = e.fresh() ? 2 : 1;
    sc.event_of[e.k] = static_cast<std::int32_t>(q);
  });
}

void rollback(State& st, Workspace& c) {
  Scratch& sc = c.pass;
  for (const auto& e : sc.events) sc.in_event[e.k] = 0;
  // (the slots only: the list is kept, valid for the State's positions, or rebuilt)
  const std::size_t walls = c.wall_contact.size() / std::max<std::size_t>(1, st.particles.size());
  for (auto k : sc.created) {
    point_slots(st.contacts, walls, c, k, -1);
    Table(st.contacts).release(k);
  }
  sc.created.clear();
  sc.events.clear();
}

}  // namespace fracdem::contact
