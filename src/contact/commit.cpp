// The commit of a step (contact/commit.hpp), stage by stage: the events' new states, the
// fractional histories, the confirmed ends, the particles.
#include "contact/commit.hpp"

#include <algorithm>
#include <utility>

#include "contact/law.hpp"
#include "contact/memory.hpp"
#include "contact/rebuild.hpp"
#include "contact/state_geometry.hpp"
#include "contact/table.hpp"
#include "core/capacity.hpp"
#include "core/parallel.hpp"
#include "fractional/caputo.hpp"

namespace fracdem::contact {
namespace {

// the pair of ids of contact k, the smaller first (a wall's code second)
std::pair<std::int64_t, std::int64_t> ids(const State& st, std::size_t k) {
  const Contacts& ct = st.contacts;
  const Particles& ps = st.particles;
  const std::int64_t a = ps.id[ct.i[k]];
  if (ct.j[k] < 0) return std::pair<std::int64_t, std::int64_t>{a, ct.j[k]};
  const std::int64_t b = ps.id[ct.j[k]];
  return std::pair<std::int64_t, std::int64_t>{std::min(a, b), std::max(a, b)};
}

void log_begin(State& st, std::size_t k) {
  const Contacts& ct = st.contacts;
  if (!st.owns(ct.i[k])) return;  // (a pair split between processes: its lower id's logs it)
  ++st.contacts_begun;
  if (!st.log_begins) return;
  const auto [a, b] = ids(st, k);
  st.events.push_back({ContactEvent::Type::Begin, a, b, ct.t_begin[k], 0.0, ct.t_begin[k]});
}

// the events' new states (each its own contact's, in parallel), then in order the begin log and
// the transits that did not touch on the path, released
void commit_events(const Model& m, State& st, Workspace& c) {
  Contacts& ct = st.contacts;
  const Scratch& sc = c.pass;
  const double dt = m.dt, t0 = st.time;
  const auto missed = [](const detail::Event& e) { return e.kind == detail::Event::Transit && !(e.to > e.from); };
  core::parallel_for(sc.events.size(), m.threads, [&](std::size_t q) {
    const detail::Event& e = sc.events[q];
    const std::size_t k = static_cast<std::size_t>(e.k);
    switch (e.kind) {
      case detail::Event::Begin:
        ct.t_begin[k] = t0 + e.h0();
        break;
      case detail::Event::Transit:
        if (missed(e)) break;  // the chord touched, the path did not: no contact
        ct.t_begin[k] = t0 + e.from;
        ct.rec[k].status = ContactStatus::Overlap;  // released: its end is confirmed once the pair is apart by eps
        ct.t_end[k] = t0 + e.to;
        ct.rec[k].max_overlap = e.peak;
        break;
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
    if (e.cut && !missed(e)) {  // released by the no-tension rule at the step's end
      ct.rec[k].status = ContactStatus::Tension;
      ct.t_end[k] = t0 + dt;
    }
  });
  for (const auto& e : sc.events) {
    if (!e.fresh()) continue;
    if (missed(e)) {
      point_slots(m, st, c, e.k, -1);
      Table(ct).release(e.k);
    } else {
      log_begin(st, static_cast<std::size_t>(e.k));
    }
  }
}

// the interval contact k's history takes: a fresh contact's from its begin
double history_step(const Scratch& sc, std::size_t k, double dt) {
  return sc.in_event[k] == 2 ? dt - sc.events[sc.event_of[k]].h0() : dt;
}

// the samples contact k's memory takes at the step's end: the overlap, or (the vector overlap) the
// components of zeta = delta e, e its normal at the end positions
void samples(const Interaction& in, double d, const Vec3& e, double* f) {
  if (in.overlap == Overlap::Normal) {
    f[0] = d;
    return;
  }
  for (int q = 0; q < in.components; ++q) f[q] = d * e[q];
}
Vec3 end_normal(const Model& m, const State& st, const Workspace& c, const Interaction& in, std::size_t k) {
  if (in.overlap == Overlap::Normal) return Vec3{};
  return state_geometry(m, st, c, c.end.x1, c.end.v1, st.time + m.dt, k).e;
}

// the histories that outgrew their pool (pass.promote), moved to another, in slot order
void promote_histories(const Model& m, State& st, const Workspace& c, Scratch& sc, std::size_t nb) {
  Contacts& ct = st.contacts;
  for (std::size_t b = 0; b < nb; ++b)
    for (const auto k : sc.promote[b]) {
      const Interaction& in = m.interactions[ct.rec[k].law];
      double f[kMaxComponents];
      samples(in, ct.rec[k].overlap[next(ct)], end_normal(m, st, c, in, k), f);
      memory_promote(in, ct, k, history_step(sc, k, m.dt), f, sc.promoted);
    }
}

// every fractional history takes the overlap at t0 + dt (each its own; a fresh contact's first
// interval is [t*, t0 + dt]). A young one that outgrows its slot is compressed into an old slot
// (or a History, if irregular), an old one given an irregular interval becomes a History: in a
// serial pass after (the pools are shared), in slot order. A vector-overlap contact also keeps the
// force vector it ends the step with.
void commit_histories(const Model& m, State& st, Workspace& c) {
  Contacts& ct = st.contacts;
  Scratch& sc = c.pass;
  if (Table(ct).no_memory()) return;
  const double dt = m.dt;
  constexpr std::size_t kSlots = 4096;
  const std::size_t nb = (ct.capacity() + kSlots - 1) / kSlots;
  if (sc.promote.size() < nb) sc.promote.resize(nb);
  core::parallel_for_blocks(nb, m.threads, [&](std::size_t b) {
    sc.promote[b].clear();
    const std::size_t end = std::min(ct.capacity(), (b + 1) * kSlots);
    for (std::size_t k = b * kSlots; k < end; ++k) {
      if (k + kAhead < end) prefetch_commit(ct, k + kAhead);
      if (ct.memory_kind(k) == Memory::None || !ct.is_live(k)) continue;
      const Interaction& in = m.interactions[ct.rec[k].law];
      const Vec3 e = end_normal(m, st, c, in, k);
      if (in.overlap == Overlap::Vector)
        put3(ct.state(k) + m.vector_offset, sc.F[k]), put3(ct.state(k) + m.vector_offset + 3, e);
      const double h = history_step(sc, k, dt);
      if (!(h > 0.0)) continue;
      double f[kMaxComponents];
      samples(in, ct.rec[k].overlap[next(ct)], e, f);
      if (!memory_commit(in, ct, k, h, f)) sc.promote[b].push_back(static_cast<std::int32_t>(k));
    }
  });
  promote_histories(m, st, c, sc, nb);
}

// confirmed ends, in row order (their list slots cleared in parallel: each has its own)
void commit_ends(const Model& m, State& st, Workspace& c) {
  Contacts& ct = st.contacts;
  const Scratch& sc = c.pass;
  core::parallel_for_events(sc.removals.size(), m.threads,
                            [&](std::size_t r) { point_slots(m, st, c, sc.removals[r], -1); });
  for (const auto k : sc.removals) {
    if (st.owns(ct.i[k])) {  // (a pair split between processes: its lower id's logs it)
      const auto [a, b] = ids(st, k);
      st.events.push_back({ContactEvent::Type::End, a, b, ct.t_end[k], ct.largest_overlap(k), ct.t_begin[k]});
      ++st.contacts_ended;
    }
    Table(ct).release(k);
  }
}

// the particles (end.x1 wrapped into the box already), their shares of the work, the step count
// and time
void commit_particles(const Model& m, State& st, StepEnd& end, const Scratch& sc) {
  Particles& ps = st.particles;
  core::parallel_for(ps.size(), m.threads, [&](std::size_t i) {
    ps.contact_work[i] += sc.row_work[i];
    ps.external_work[i] += sc.row_external[i];
  });
  ps.x.swap(end.x1);
  ps.v.swap(end.v1);
  ps.f.swap(end.f1);
  if (ps.rotating) ps.w.swap(end.w1), ps.torque.swap(end.t1);
  ++st.step;
  st.time = m.start_time + static_cast<double>(st.step) * m.dt;
}

}  // namespace

void commit(const Model& m, State& st, Workspace& c) {
  // (the log grows by what this step begins and ends: room for it, without doubling)
  core::reserve_more(st.events, (st.log_begins ? c.pass.events.size() : 0) + c.pass.removals.size());
  commit_events(m, st, c);
  commit_histories(m, st, c);
  core::parallel_for(c.pass.events.size(), m.threads, [&](std::size_t q) { c.pass.in_event[c.pass.events[q].k] = 0; });
  st.contacts.parity = next(st.contacts);
  commit_ends(m, st, c);
  c.pass.created.clear();
  commit_particles(m, st, c.end, c.pass);
}

}  // namespace fracdem::contact
