// The non-templated passes of a step (contact/pass.hpp): the cache, new contacts, the gather of
// forces, and the commit.
#include "contact/pass.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "fmt/core.h"
#include "fracdem/simulation.hpp"
#include "fractional/caputo.hpp"

namespace fracdem::contact {
namespace {

double skin_of(const Model& m) { return m.skin; }

// the two list slots (or the wall slot) of contact k: set to `value`
void point_slots(const Model& m, const State& st, detail::Cache& c, std::int32_t k, std::int32_t value) {
  const Contacts& ct = st.contacts;
  const std::int32_t i = ct.i[k], j = ct.j[k];
  if (j < 0) {
    c.wall_contact[static_cast<std::size_t>(i) * m.walls.size() + wall_of(j)] = value;
    return;
  }
  const std::int32_t a = c.list.slot(i, j), b = c.list.slot(j, i);
  if (a >= 0) c.list.contact[a] = value;
  if (b >= 0) c.list.contact[b] = value;
}

}  // namespace

void rebuild(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x) {
  Contacts& ct = st.contacts;
  c.list.build(c.box, x, st.particles.radius, skin_of(m), m.threads);
  c.list.attach(ct);
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  c.wall_contact.assign(n * nw, -1);
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k) && ct.j[k] < 0)
      c.wall_contact[static_cast<std::size_t>(ct.i[k]) * nw + wall_of(ct.j[k])] = static_cast<std::int32_t>(k);
  renumber(m, st, c);
}

void renumber(const Model& m, State& st, detail::Cache& c) {
  Contacts& ct = st.contacts;
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  // the order the passes visit the contacts in: each row's pairs, then its walls
  c.order.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t s = c.list.row_upper(i); s < c.list.row_end(i); ++s)
      if (c.list.contact[s] >= 0) c.order.push_back(c.list.contact[s]);
    for (std::size_t w = 0; w < nw; ++w)
      if (c.wall_contact[i * nw + w] >= 0) c.order.push_back(c.wall_contact[i * nw + w]);
  }
  if (c.order.size() != ct.size()) throw std::logic_error("neighbour list: a contact's pair is not listed");
  ct.compact(c.order, c.renamed, c.compact_from, c.compact_done, c.compact_aside);
  core::parallel_for(c.list.contact.size(), m.threads, [&](std::size_t s) {
    if (const auto k = c.list.contact[s]; k >= 0) c.list.contact[s] = c.renamed[k];
  });
  for (auto& k : c.wall_contact)
    if (k >= 0) k = c.renamed[k];
}

void prepare(const Model& m, State& st, detail::Cache& c) {
  if (c.ready) return;
  c.box = neighbor::Box::of(m);
  // positions in the box (the minimum image assumes it): a no-op for a State the engine wrote
  for (auto& x : st.particles.x) x = c.box.wrap(x);
  rebuild(m, st, c, st.particles.x);
  c.in_event.assign(st.contacts.capacity(), 0);
  c.ready = true;
}

void merge_blocks(const Model& m, State& st, detail::Cache& c, double /*t0*/) {
  Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const std::size_t nb = block_count(P.size());
  c.events.clear(), c.removals.clear(), c.created.clear();
  for (std::size_t b = 0; b < nb; ++b) {
    const auto& blk = c.blocks[b];
    c.events.insert(c.events.end(), blk.events.begin(), blk.events.end());
    c.removals.insert(c.removals.end(), blk.removals.begin(), blk.removals.end());
  }
  // new contacts (eq. 12, 14), in row order: each particle's pairs, then its walls. Their slots are
  // taken at once, block by block (slot numbers never change results), then each is set up on its own
  c.offsets.resize(nb + 1);
  c.offsets[0] = 0;
  for (std::size_t b = 0; b < nb; ++b) c.offsets[b + 1] = c.offsets[b] + c.blocks[b].begins.size();
  const std::size_t fresh = c.offsets[nb], first = c.events.size();
  ct.take(fresh, c.created);
  if (c.F.size() < ct.capacity()) c.F.resize(ct.capacity());
  if (m.rotation && c.tangent.size() < ct.capacity()) c.tangent.resize(ct.capacity());
  c.events.resize(first + fresh);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    const auto& begins = c.blocks[b].begins;
    for (std::size_t q = 0; q < begins.size(); ++q) {
      const std::int32_t i = begins[q].i, j = begins[q].j, k = c.created[c.offsets[b] + q];
      const std::int32_t law =
          j >= 0 ? m.law_between(P.material[i], P.material[j]) : m.law_with_wall(P.material[i], wall_of(j));
      ct.init(k, i, j, static_cast<std::int16_t>(law));
      const Interaction& in = m.interactions[law];
      const auto coef = in.coefficients(effective_mass(P.inv_mass[i], j >= 0 ? P.inv_mass[j] : 0.0));
      ct.rec[k].coef[0] = coef[0], ct.rec[k].coef[1] = coef[1];
      ct.rec[k].no_tension = in.no_tension;
      if (m.rotation)
        tangent_begin(m, ct, k, effective_mass(P.inv_mass[i], j >= 0 ? P.inv_mass[j] : 0.0),
                      j >= 0 ? effective_radius(P.radius[i], P.radius[j]) : P.radius[i]);
      point_slots(m, st, c, k, k);
      detail::Event& e = c.events[first + c.offsets[b] + q];
      e = detail::Event{};
      e.k = k, e.kind = begins[q].transit ? detail::Event::Transit : detail::Event::Begin, e.active0 = false;
    }
  });
  // the fractional ones' histories (a pool shared by all: in order)
  for (const auto k : c.created) {
    const Interaction& in = m.interactions[ct.rec[k].law];
    if (in.kind != laws::Kind::Fractional) continue;
    if (in.caputo->young_stride() > 0)
      in.caputo->young_begin(ct.attach_young(k), 0.0);  // delta(t*) = 0
    else
      in.caputo->begin(ct.attach_history(k), 0.0);
  }
  if (c.in_event.size() < ct.capacity()) c.in_event.resize(ct.capacity(), 0);
  if (c.event_of.size() < ct.capacity()) c.event_of.resize(ct.capacity(), 0);
  for (std::size_t q = 0; q < c.events.size(); ++q) {
    const auto& e = c.events[q];
    c.in_event[e.k] = e.fresh() ? 2 : 1;
    c.event_of[e.k] = static_cast<std::int32_t>(q);
  }
}

void rollback(State& st, detail::Cache& c) {
  for (const auto& e : c.events) c.in_event[e.k] = 0;
  for (auto k : c.created) {
    // the slots only: the list is kept (it is valid for the State's positions, or rebuilt)
    const Contacts& ct = st.contacts;
    const std::int32_t i = ct.i[k], j = ct.j[k];
    if (j < 0) {
      const std::size_t nw = c.wall_contact.size() / std::max<std::size_t>(1, st.particles.size());
      c.wall_contact[static_cast<std::size_t>(i) * nw + wall_of(j)] = -1;
    } else {
      const std::int32_t a = c.list.slot(i, j), b = c.list.slot(j, i);
      if (a >= 0) c.list.contact[a] = -1;
      if (b >= 0) c.list.contact[b] = -1;
    }
    st.contacts.release(k);
  }
  c.created.clear();
  c.events.clear();
}

void external_forces(const Model& m, const State& st, double t, std::vector<Vec3>& f) {
  const Particles& P = st.particles;
  const std::size_t n = P.size();
  f.resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) { f[i] = m.gravity * P.mass[i]; });
  for (const auto& b : m.body_forces) {
    const Vec3 F = b.at(t);
    if (b.particles.empty()) {
      core::parallel_for(n, m.threads, [&](std::size_t i) { f[i] += F; });
    } else {
      for (auto id : b.particles)
        if (const std::int32_t i = st.index_of(id); i >= 0) f[i] += F;
    }
  }
}

External::External(const Model& m, const State& st, double t, std::vector<Vec3>& listed) : gravity_(m.gravity) {
  bool inline_ok = m.body_forces.size() <= static_cast<std::size_t>(kInline);
  for (const auto& b : m.body_forces) inline_ok = inline_ok && b.particles.empty();
  if (!inline_ok) {
    external_forces(m, st, t, listed);
    listed_ = &listed;
    return;
  }
  for (const auto& b : m.body_forces) all_[count_++] = b.at(t);
}

void gather(const Model& m, const State& st, const detail::Cache& c, const std::vector<Vec3>& external,
            std::vector<Vec3>& f, std::vector<Vec3>* torque) {
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  const neighbor::List& list = c.list;
  f.resize(n);
  const bool rot = torque != nullptr;
  if (rot) torque->resize(n);
  core::parallel_for(n, m.threads, [&](std::size_t i) {
    Vec3 sum = external[i], tq;
    // partners below i: i is the contact's j (+P e); above: its i (-P e); walls: -P e
    for (std::int32_t s = list.row_begin(i); s < list.row_upper(i); ++s)
      if (const std::int32_t k = list.contact[s]; k >= 0) {
        sum += c.F[k];
        if (rot) sum += c.tangent[k].F, tq += c.tangent[k].Tj;
      }
    const auto own = [&](std::int32_t k) {
      sum -= c.F[k];
      if (rot) sum -= c.tangent[k].F, tq += c.tangent[k].Ti;
    };
    for (std::int32_t s = list.row_upper(i); s < list.row_end(i); ++s)
      if (const std::int32_t k = list.contact[s]; k >= 0) own(k);
    for (std::size_t w = 0; w < nw; ++w)
      if (const std::int32_t k = c.wall_contact[i * nw + w]; k >= 0) own(k);
    f[i] = sum;
    if (rot) (*torque)[i] = tq;
  });
}

void resum_own(const Model& m, State& st, detail::Cache& c) {
  const Contacts& ct = st.contacts;
  const neighbor::List& list = c.list;
  const std::size_t n = st.particles.size(), nw = m.walls.size();
  c.row_mark.resize(n, 0);
  c.rows.clear();
  const auto mark = [&](std::int32_t i) {
    if (!c.row_mark[i]) c.row_mark[i] = 1, c.rows.push_back(i);
  };
  for (const auto& e : c.events) mark(ct.i[e.k]);
  core::parallel_for(c.rows.size(), m.threads, [&](std::size_t q) {
    const std::int32_t i = c.rows[q];
    Vec3 own, own_t;
    const auto add = [&](std::int32_t k) {
      own -= c.F[k];
      if (m.rotation) own -= c.tangent[k].F, own_t += c.tangent[k].Ti;
    };
    for (std::int32_t s = list.row_upper(i); s < list.row_end(i); ++s)
      if (const std::int32_t k = list.contact[s]; k >= 0) add(k);
    for (std::size_t w = 0; w < nw; ++w)
      if (const std::int32_t k = c.wall_contact[static_cast<std::size_t>(i) * nw + w]; k >= 0) add(k);
    c.own[i] = own;
    if (m.rotation) c.own_t[i] = own_t;
  });
  for (const auto i : c.rows) c.row_mark[i] = 0;
}

void commit(const Model& m, State& st, detail::Cache& c) {
  Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const double dt = m.dt, t0 = st.time;
  const int q = next(ct);
  const auto ids = [&](std::size_t k) {
    const std::int64_t a = P.id[ct.i[k]];
    if (ct.j[k] < 0) return std::pair<std::int64_t, std::int64_t>{a, ct.j[k]};
    const std::int64_t b = P.id[ct.j[k]];
    return std::pair<std::int64_t, std::int64_t>{std::min(a, b), std::max(a, b)};
  };
  // the events' new states, and the begin log
  for (const auto& e : c.events) {
    const std::size_t k = static_cast<std::size_t>(e.k);
    switch (e.kind) {
      case detail::Event::Begin: {
        ct.t_begin[k] = t0 + e.h0();
        const auto [a, b] = ids(k);
        st.events.push_back({ContactEvent::Type::Begin, a, b, ct.t_begin[k], 0.0, ct.t_begin[k]});
        ++st.contacts_begun;
        break;
      }
      case detail::Event::Transit: {
        if (!(e.to > e.from)) {  // the chord touched, the path did not: no contact
          point_slots(m, st, c, static_cast<std::int32_t>(k), -1);
          ct.release(static_cast<std::int32_t>(k));
          break;
        }
        ct.t_begin[k] = t0 + e.from;
        const auto [a, b] = ids(k);
        st.events.push_back({ContactEvent::Type::Begin, a, b, ct.t_begin[k], 0.0, ct.t_begin[k]});
        ++st.contacts_begun;
        ct.rec[k].status = ContactStatus::Overlap;  // released: its end is confirmed once the pair is apart by eps
        ct.t_end[k] = t0 + e.to;
        ct.rec[k].max_overlap = e.peak;
        break;
      }
      case detail::Event::End:
        ct.rec[k].status = ContactStatus::Overlap;
        ct.t_end[k] = t0 + e.to;
        break;
      case detail::Event::Retouch:
      case detail::Event::Engage:
        ct.rec[k].status = ContactStatus::Touching;
        break;
      case detail::Event::Tension:
        ct.rec[k].status = ContactStatus::Tension;
        ct.t_end[k] = t0 + e.to;
        break;
    }
    if (e.cut) {  // released by the no-tension rule at the step's end
      ct.rec[k].status = ContactStatus::Tension;
      ct.t_end[k] = t0 + dt;
    }
  }
  // every fractional history takes the overlap at t0 + dt (each its own; a fresh contact's first
  // interval is [t*, t0 + dt]). A young one that outgrows its slot is compressed into an old slot
  // (or a History, if irregular), an old one given an irregular interval becomes a History: in a
  // serial pass after (the pools are shared), in slot order.
  if (!ct.histories.empty() || !ct.young.empty() || !ct.old.empty()) {
    constexpr std::size_t kSlots = 4096;
    const std::size_t nb = (ct.capacity() + kSlots - 1) / kSlots;
    if (c.promote.size() < nb) c.promote.resize(nb);
    core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
      c.promote[b].clear();
      const std::size_t end = std::min(ct.capacity(), (b + 1) * kSlots);
      for (std::size_t k = b * kSlots; k < end; ++k) {
        if (k + kAhead < end) prefetch_memory(ct, k + kAhead);
        const Memory where = ct.memory_kind(k);
        if (where == Memory::None || !ct.is_live(k)) continue;
        const double h = c.in_event[k] == 2 ? dt - c.events[c.event_of[k]].h0() : dt;
        if (!(h > 0.0)) continue;
        const fractional::Caputo& op = *m.interactions[ct.rec[k].law].caputo;
        const double f = ct.rec[k].overlap[q];
        if (where == Memory::Young) {
          if (!op.young_commit(ct.young_of(k), h, f)) c.promote[b].push_back(static_cast<std::int32_t>(k));
        } else if (where == Memory::Old) {
          if (!op.old_commit(ct.old_of(k), h, f)) c.promote[b].push_back(static_cast<std::int32_t>(k));
        } else {
          op.commit(ct.history_of(k), h, f);
        }
      }
    });
    for (std::size_t b = 0; b < nb; ++b)
      for (const auto k : c.promote[b]) {
        const double h = c.in_event[k] == 2 ? dt - c.events[c.event_of[k]].h0() : dt;
        const fractional::Caputo& op = *m.interactions[ct.rec[k].law].caputo;
        fractional::History& hist = c.promoted;
        if (ct.has_young(k)) {
          op.young_promote(ct.young_of(k), h, ct.rec[k].overlap[q], hist);
        } else {
          op.old_unpack(ct.old_of(k), hist);
          op.commit(hist, h, ct.rec[k].overlap[q]);
        }
        ct.detach_memory(k);
        if (op.packable(hist))
          op.old_pack(hist, ct.attach_old(k));
        else
          std::swap(ct.attach_history(k), hist);
      }
  }
  for (const auto& e : c.events) c.in_event[e.k] = 0;
  ct.parity = q;
  // confirmed ends, in row order (their list slots cleared in parallel: each has its own)
  core::parallel_for(c.removals.size(), m.threads, [&](std::size_t r) { point_slots(m, st, c, c.removals[r], -1); });
  for (const auto k : c.removals) {
    const auto [a, b] = ids(k);
    st.events.push_back({ContactEvent::Type::End, a, b, ct.t_end[k], ct.largest_overlap(k), ct.t_begin[k]});
    ++st.contacts_ended;
    ct.release(k);
  }
  c.created.clear();
  // the particles (c.x1 wrapped into the box already)
  Particles& Pm = st.particles;
  Pm.x.swap(c.x1);
  Pm.v.swap(c.v1);
  Pm.f.swap(c.f1);
  if (Pm.rotating) Pm.w.swap(c.w1), Pm.torque.swap(c.t1);
  ++st.step;
  st.time = m.start_time + static_cast<double>(st.step) * dt;
}

[[noreturn]] void fail_overlap(const Model& m, State& st, detail::Cache& c, std::int32_t k, double overlap, double t1) {
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  const std::string partner = ct.j[k] < 0 ? "wall:" + m.walls[wall_of(ct.j[k])].name : std::to_string(P.id[ct.j[k]]);
  const std::string what = fmt::format(
      "contact {}-{} overlaps by {} m at t = {} s, more than {} of the radius {} m "
      "(step too large, or the law too soft for the load)",
      P.id[ct.i[k]], partner, overlap, t1, m.max_overlap_fraction, smaller_radius(st, k));
  rollback(st, c);
  throw UnstableError(what);
}

[[noreturn]] void fail_nonfinite(const Model&, State& st, detail::Cache& c, std::int32_t i, double t1) {
  const std::string what = fmt::format(
      "particle {} has a non-finite position or velocity at t = {} s (step too large?)", st.particles.id[i], t1);
  rollback(st, c);
  throw UnstableError(what);
}

[[noreturn]] void fail_travel(const Model& m, State& st, detail::Cache& c, const std::vector<Vec3>& x1,
                              const std::vector<Vec3>& v1, double t1) {
  if (const auto i = first_nonfinite(x1, v1); i >= 0) fail_nonfinite(m, st, c, i, t1);
  const Particles& P = st.particles;
  std::size_t far = 0;
  double d2 = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec3 d = x1[i] - P.x[i];
    if (dot(d, d) > d2) d2 = dot(d, d), far = i;
  }
  const std::string what = fmt::format(
      "particle {} moves {:.4g} m in the step to t = {} s, more than half the neighbour skin ({:.4g} m): contacts "
      "could be missed (a smaller time.step, or a larger neighbor.skin)",
      P.id[far], std::sqrt(d2), t1, 0.5 * m.skin);
  rollback(st, c);
  throw UnstableError(what);
}

std::int32_t first_nonfinite(const std::vector<Vec3>& x, const std::vector<Vec3>& v) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 &a = x[i], &b = v[i];
    if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) return static_cast<std::int32_t>(i);
  }
  return -1;
}

bool all_finite(const Model& m, const std::vector<Vec3>& x, const std::vector<Vec3>& v) {
  const double s = core::parallel_sum(x.size(), m.threads, [&](std::size_t i) {
    const Vec3 &a = x[i], &b = v[i];
    return std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z) ? 0.0 : 1.0;
  });
  return s == 0.0;
}

std::int32_t refreshed_unstable(const Model& m, const State& st, const detail::Cache& c, double& overlap) {
  const Contacts& ct = st.contacts;
  const int q = next(ct);
  for (const auto& e : c.events) {
    const double d = ct.rec[e.k].overlap[q];
    if (d > m.max_overlap_fraction * smaller_radius(st, e.k)) {
      overlap = d;
      return e.k;
    }
  }
  return -1;
}

}  // namespace fracdem::contact
