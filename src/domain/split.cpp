// A run split between processes (domain/split.hpp).
#include "domain/split.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "contact/merge.hpp"
#include "contact/table.hpp"
#include "core/exact_sum.hpp"
#include "domain/balance.hpp"
#include "domain/migrate.hpp"
#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "neighbor/box.hpp"
#include "simulation/cache.hpp"
#include "simulation/population.hpp"
#include "simulation/shear.hpp"
#include "simulation/step.hpp"

namespace fracdem::domain {
namespace {

using Clock = std::chrono::steady_clock;

// adds the time from its making to its end to `into`
struct Clocked {
  double& into;
  Clock::time_point from = Clock::now();
  ~Clocked() { into += std::chrono::duration<double>(Clock::now() - from).count(); }
};

// another process failed its step: this one rolled its own back
struct Elsewhere {};

enum class Failure : std::uint8_t { None, Elsewhere, Unstable, LeftDomain, Other };

// what one process's step ended with, as bytes
struct Outcome {
  Failure kind = Failure::None;
  std::int64_t particle = -1;  // LeftDomain: the one that left
  std::string what;
};

std::string bytes_of(const Outcome& o) {
  std::string b(1 + sizeof(std::int64_t), '\0');
  b[0] = static_cast<char>(o.kind);
  std::memcpy(b.data() + 1, &o.particle, sizeof(std::int64_t));
  return b + o.what;
}

Outcome outcome_of(const std::string& b) {
  Outcome o;
  o.kind = static_cast<Failure>(b.at(0));
  std::memcpy(&o.particle, b.data() + 1, sizeof(std::int64_t));
  o.what = b.substr(1 + sizeof(std::int64_t));
  return o;
}

template <class T>
void append(std::string& out, const T* rows, std::size_t n) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (n > 0) out.append(reinterpret_cast<const char*>(rows), n * sizeof(T));
}

// the squared distance from the box [lo, hi] (a point: lo = hi) to a rank's brick through the
// periodic images; under Lees-Edwards shear the images through the gradient faces are displaced
// along flow by the box's offset
double distance2(const Bricks& b, int rank, const Vec3& lo, const Vec3& hi, const neighbor::Box& box) {
  const auto gap = [&](int a, double shift) {
    return std::max({b.from(rank, a) - (hi[a] + shift), (lo[a] + shift) - b.to(rank, a), 0.0});
  };
  const auto d2_of = [&](const Vec3& shift, int skip) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      double d = gap(a, shift[a]);
      if (b.periodic[a] && a != skip) {
        const double len = b.upper[a] - b.lower[a];
        d = std::min({d, gap(a, shift[a] + len), gap(a, shift[a] - len)});
      }
      d2 += d * d;
    }
    return d2;
  };
  if (!box.sheared()) return d2_of(Vec3{}, -1);
  double best = std::numeric_limits<double>::infinity();
  for (const int n : {-1, 0, 1}) {
    Vec3 shift;
    shift[box.gradient] = n * box.len[box.gradient], shift[box.flow] = n * box.offset;
    best = std::min(best, d2_of(shift, box.gradient));
  }
  return best;
}

// whether rank r's brick comes within `reach` of rank q's: the ranks q's particles can be ghosts of
bool near(const Bricks& b, int q, int r, double reach, const neighbor::Box& box) {
  Vec3 lo, hi;
  for (int a = 0; a < 3; ++a) lo[a] = b.from(q, a), hi[a] = b.to(q, a);
  return distance2(b, r, lo, hi, box) <= reach * reach;
}

// every process's outcome of its step: if one failed, the failure each throws (the lowest rank's;
// a particle that left: the smallest id). `passed`: the meeting points inside the step it reached.
void agree(const comm::Comm& comm, const Outcome& o, int passed, double& seconds) {
  const bool failed = o.kind != Failure::None;
  if (failed && o.kind != Failure::Elsewhere && o.kind != Failure::LeftDomain && passed < 2) comm.any(true);
  bool any_failed = false;
  {
    const Clocked clock{seconds};
    any_failed = comm.any(failed);
  }
  if (!any_failed) return;
  // the lowest rank's failure (a particle that left: the smallest id; the step is whole everywhere)
  const std::vector<std::string> all = comm.gather(bytes_of(o));
  Outcome pick;
  for (const std::string& b : all) {
    const Outcome q = outcome_of(b);
    if (q.kind == Failure::None || q.kind == Failure::Elsewhere) continue;
    const bool left = pick.kind == Failure::LeftDomain && q.kind == Failure::LeftDomain;
    if (pick.kind == Failure::None || (left && q.particle < pick.particle) ||
        (pick.kind == Failure::LeftDomain && q.kind != Failure::LeftDomain))
      pick = q;
  }
  const Outcome agreed = outcome_of(comm.broadcast(bytes_of(pick)));
  if (agreed.kind == Failure::LeftDomain) throw LeftDomainError(agreed.what, agreed.particle);
  if (agreed.kind == Failure::Unstable) throw UnstableError(agreed.what);
  throw std::runtime_error(agreed.what);
}

}  // namespace

std::optional<Problem> split_refusal(const Model& m) {
  const auto no = [](const std::string& where, const std::string& what) {
    return Problem{where, what + " in this version: run it on one process (without mpirun)"};
  };
  if (m.integrator == IntegratorKind::EventDriven)
    return no("integrator", "the event-driven integrator runs on one process (a run on several takes verlet or rk4)");
  return std::nullopt;
}

void Split::start(const Model& m, State& st) {
  // the run's counters and integrals are the root's; each process's grow from zero
  if (!comm_.root()) {
    st.contact_work = st.external_work = st.removed_kinetic = st.inserted_kinetic = 0.0;
    st.contacts_begun = st.contacts_ended = st.particles_removed = 0;
    st.events.clear();
  }
  resplit(m, st, true);
}

void Split::resplit(const Model& m, State& st, bool first) {
  const Clocked clock{traffic_.split_seconds};
  if (!st.cache) st.cache.renew();
  Particles& P = st.particles;
  const int me = comm_.rank(), n_ranks = comm_.size();
  // the particles that left this brick go to their new owners with every contact they are in; the
  // contacts of those that stay are kept aside, to be put back once the new ghosts are here (a
  // contact a process needs after the split is either one it had or one a newcomer brings)
  std::vector<std::vector<std::int32_t>> leaving(static_cast<std::size_t>(n_ranks));
  std::vector<std::int32_t> staying;
  std::vector<std::uint8_t> flag(P.size(), 1);  // (the ghosts go too)
  for (std::size_t i = 0; i < st.owned(); ++i) {
    const int r = bricks_.rank_of(P.x[i]);
    (r == me ? staying : leaving[r]).push_back(static_cast<std::int32_t>(i));
    flag[i] = r != me;
  }
  const std::string kept = pack_particles(m, st, staying);
  std::vector<std::string> out(static_cast<std::size_t>(n_ranks)), in;
  if (!first)  // (the first time every process has them all)
    for (int r = 0; r < n_ranks; ++r)
      if (r != me) out[r] = pack_particles(m, st, leaving[r]);
  st.ghosts = 0;
  population::take_out(st, *st.cache, flag);  // (unpacking renews the cache: it is looked up each time)
  if (!first) {
    for (const std::string& b : out) traffic_.split_bytes += static_cast<std::int64_t>(b.size());
    in = comm_.exchange(std::move(out));
    for (int r = 0; r < n_ranks; ++r)
      if (r != me) unpack_particles(m, st, in[r]);
  }
  population::sort(m, st, *st.cache);  // (the pair passes stream through memory; results do not change)
  at_split_ = P.x;
  ghosts(m, st);
  unpack_contacts(m, st, kept);
  for (int r = 0; r < static_cast<int>(in.size()); ++r)
    if (r != me) unpack_contacts(m, st, in[r]);
  due_ = false;
  ++traffic_.splits;
  balance(m, st);
}

void Split::balance(const Model& m, State& st) {
  const std::vector<std::int64_t> load = loads(m, st);
  const double now = imbalance(comm_, load);
  traffic_.imbalance += now, ++traffic_.measured;
  if (rebalancing_) {
    balanced_ = now;
    return;
  }
  // (not again until the load drifted 5% beyond what the last cut achieved: some loads cannot be even)
  if (!(m.rebalance > 0.0 && now > std::max(m.rebalance, 1.05 * balanced_))) return;
  bricks_ = bisect(comm_, m, st, load, bricks_);
  ++traffic_.rebalances;
  rebalancing_ = true;
  resplit(m, st, false);
  rebalancing_ = false;
}

void Split::ghosts(const Model& m, State& st) {
  const Particles& P = st.particles;
  const int me = comm_.rank(), n_ranks = comm_.size();
  double rmax = 0.0;
  for (const double r : P.radius) rmax = std::max(rmax, r);
  rmax = comm_.max(rmax);
  // until the split is made again no particle ends a step more than half the skin from where it
  // is now (halo): a pair that can touch then is within 2 rmax + skin now (the path inside a step
  // is judged by its ends, as the neighbour list judges it; 1% of the skin spare for the events'
  // corrections)
  reach_ = 2.0 * rmax + 1.01 * m.skin;
  // (Lees-Edwards: the images through the gradient faces where they are now; their slide until
  // the next split is counted against the skin with the particles' own motion)
  const neighbor::Box box = neighbor::Box::of(m).at(st.time);
  split_time_ = st.time;
  send_.assign(static_cast<std::size_t>(n_ranks), {});
  // (only the bricks within reach of this one's can take its particles: every one is in it now)
  std::vector<int> neighbours;
  for (int r = 0; r < n_ranks; ++r)
    if (r != me && near(bricks_, me, r, reach_, box)) neighbours.push_back(r);
  for (std::size_t i = 0; i < P.size(); ++i)
    for (const int r : neighbours)
      if (distance2(bricks_, r, P.x[i], P.x[i], box) <= reach_ * reach_)
        send_[r].push_back(static_cast<std::int32_t>(i));
  std::vector<std::string> out(static_cast<std::size_t>(n_ranks));
  for (int r = 0; r < n_ranks; ++r)
    if (r != me) out[r] = pack_particles(m, st, send_[r], false);
  for (const std::string& b : out) traffic_.split_bytes += static_cast<std::int64_t>(b.size());
  const std::vector<std::string> in = comm_.exchange(std::move(out));
  from_.assign(static_cast<std::size_t>(n_ranks) + 1, 0);
  for (int r = 0; r < n_ranks; ++r) {
    from_[r] = st.particles.size();
    if (r != me) unpack_particles(m, st, in[r], true);
  }
  from_[n_ranks] = st.particles.size();
}

void Split::send_ghosts(std::initializer_list<std::vector<Vec3>*> arrays) const {
  const int me = comm_.rank(), n_ranks = comm_.size();
  out_.resize(static_cast<std::size_t>(n_ranks));
  sizes_.assign(static_cast<std::size_t>(n_ranks), 0);
  for (int r = 0; r < n_ranks; ++r) {
    std::string& b = out_[r];
    b.clear();
    if (r == me) continue;
    const std::vector<std::int32_t>& rows = send_[r];
    b.resize(rows.size() * sizeof(Vec3) * arrays.size());
    char* at = b.data();
    for (const std::vector<Vec3>* a : arrays)
      for (const std::int32_t i : rows) {
        std::memcpy(at, &(*a)[static_cast<std::size_t>(i)], sizeof(Vec3));
        at += sizeof(Vec3);
      }
    sizes_[r] = (from_[r + 1] - from_[r]) * sizeof(Vec3) * arrays.size();
    traffic_.step_bytes += static_cast<std::int64_t>(b.size());
  }
  comm_.exchange(out_, in_, sizes_);
  for (int r = 0; r < n_ranks; ++r) {
    if (r == me) continue;
    const std::size_t n = from_[r + 1] - from_[r];
    std::size_t at = 0;
    for (std::vector<Vec3>* a : arrays) {
      if (n > 0) std::memcpy(a->data() + from_[r], in_[r].data() + at, n * sizeof(Vec3));
      at += n * sizeof(Vec3);
    }
  }
}

void Split::corrected(const State& st, const contact::Workspace& c, std::vector<Vec3>& x1) const {
  // only the positions an event moved differ from what the ghosts' copies computed themselves
  const int me = comm_.rank(), n_ranks = comm_.size();
  pushed_.assign(st.owned(), 0);
  for (const detail::Event& e : c.pass.events) {
    if (e.kind == detail::Event::Tension) continue;  // (a release changes velocities only)
    for (const std::int32_t p : {st.contacts.i[e.k], st.contacts.j[e.k]})
      if (p >= 0 && st.owns(p)) pushed_[static_cast<std::size_t>(p)] = 1;
  }
  struct Moved {
    std::uint32_t q;  // its place among the ghosts sent to that process
    Vec3 x;
  };
  out_.resize(static_cast<std::size_t>(n_ranks));
  for (int r = 0; r < n_ranks; ++r) {
    std::string& b = out_[r];
    b.clear();
    if (r == me) continue;
    for (std::size_t q = 0; q < send_[r].size(); ++q)
      if (const auto i = static_cast<std::size_t>(send_[r][q]); pushed_[i]) {
        const Moved mv{static_cast<std::uint32_t>(q), x1[i]};
        append(b, &mv, 1);
      }
    traffic_.step_bytes += static_cast<std::int64_t>(b.size());
  }
  const std::vector<std::string> in = comm_.exchange(out_);
  for (int r = 0; r < n_ranks; ++r) {
    if (r == me) continue;
    for (std::size_t at = 0; at + sizeof(Moved) <= in[r].size(); at += sizeof(Moved)) {
      Moved mv;
      std::memcpy(&mv, in[r].data() + at, sizeof(Moved));
      x1[from_[r] + mv.q] = mv.x;
    }
  }
}

void Split::halo(State& st, bool moved) {
  const Clocked clock{traffic_.step_seconds};
  Particles& P = st.particles;
  if (P.rotating)
    send_ghosts({&P.x, &P.v, &P.f, &P.w, &P.torque});
  else
    send_ghosts({&P.x, &P.v, &P.f});
  // the split is made again before the next step if some particle would end it more than half the
  // skin from where it was at the split (`moved`: the closing kick judged it)
  due_ = comm_.any(moved);
}

void Split::step(const Model& m, State& st) {
  if (due_) resplit(m, st, false);
  if (!st.cache) st.cache.renew();
  contact::Workspace& c = st.cache->contact;
  // the points inside the step where the processes meet: the events' corrected positions, and
  // before the commit; a process that failed before one says so there, and every other one
  // rolls its step back
  int passed = 0;
  c.split.corrected = [&](std::vector<Vec3>& x1) {
    passed = 1;
    const Clocked clock{traffic_.step_seconds};
    if (comm_.any(false)) contact::rollback(st, c), throw Elsewhere{};
    corrected(st, c, x1);
  };
  c.split.stage = [&](std::vector<Vec3>& a, std::vector<Vec3>* aw) {
    const Clocked clock{traffic_.step_seconds};
    if (aw)
      send_ghosts({&a, aw});
    else
      send_ghosts({&a});
  };
  // (Lees-Edwards: the images' slide since the split, to the next step's end, spends the skin too)
  const double slide = std::abs(neighbor::Box::of(m).speed) * (st.time + 2.0 * m.dt - split_time_);
  c.split.from = &at_split_, c.split.reach = std::max(0.0, 0.5 * m.skin - slide);
  const bool slid_out = !(slide < 0.5 * m.skin);
  const bool sheared = m.domain.shear.on();
  if (sheared && !shear_power_) shear_power_ = shear_power(m, st);
  c.split.reduce_walls = [&](std::vector<core::ExactSum>& sums) {
    const Clocked clock{traffic_.step_seconds};
    comm_.sum(sums);
  };
  c.split.before_commit = [&] {
    passed = 2;
    const Clocked clock{traffic_.step_seconds};
    if (comm_.any(false)) contact::rollback(st, c), throw Elsewhere{};
  };
  Outcome o;
  const std::size_t held = st.particles.size();
  const std::int64_t next_id = st.next_id;
  try {
    detail::advance(m, st);
    // the particle set's changes: removal (its ends logged after the step's), then insertion
    own_events_ = st.events.size();
    population::remove_due(m, st, *st.cache);
    population::check_outside(m, st);
  } catch (const Elsewhere&) {
    o.kind = Failure::Elsewhere;
  } catch (const UnstableError& e) {
    o = {Failure::Unstable, -1, e.what()};
  } catch (const LeftDomainError& e) {
    o = {Failure::LeftDomain, e.id, e.what()};
  } catch (const std::exception& e) {
    o = {Failure::Other, -1, e.what()};
  }
  const bool moved = c.split.moved || slid_out;
  c.split = {};
  const bool reshapes = !m.inserters.empty() || !m.removers.empty() || m.domain.outside == Outside::Remove;
  if (reshapes) settle(st);
  agree(comm_, o, passed, traffic_.step_seconds);
  keep_events(st);
  if (!reshapes) return end_step(m, st, moved);
  population::SplitHooks& hooks = st.cache->population.split;
  hooks.any = [&](std::vector<std::uint8_t>& hit) {
    const Clocked clock{traffic_.step_seconds};
    traffic_.step_bytes += static_cast<std::int64_t>(hit.size());
    comm_.any(hit);
  };
  hooks.keeps = [&](const Vec3& x) { return bricks_.rank_of(x) == comm_.rank(); };
  population::insert_due(m, st, *st.cache);
  hooks = {};
  settle(st);
  // a particle came or went: its ghosts, and the rows the ghosts are sent from, are chosen anew
  end_step(m, st, moved, st.next_id != next_id || comm_.any(st.particles.size() != held));
}

void Split::end_step(const Model& m, State& st, bool moved, bool changed) {
  if (m.domain.shear.on()) {
    // the shear's work over the step, the trapezoid of the power through the gradient faces (the
    // run's integrals are the root's)
    const double p0 = *shear_power_, p1 = shear_power(m, st);
    if (comm_.root()) st.external_work += 0.5 * m.dt * (p0 + p1);
    shear_power_ = p1;
  }
  if (changed)
    resplit(m, st, false);
  else
    halo(st, moved);
}

double Split::shear_power(const Model& m, const State& st) const {
  const Clocked clock{traffic_.step_seconds};
  return comm_.sum(shear::power_terms(m, st)).value();
}

void Split::settle(State& st) const {
  // (the run's integrals are the root's: the others' shares of a change are summed into it)
  const Clocked clock{traffic_.step_seconds};
  population::Carried& carried = st.cache->population.carried;
  std::vector<core::ExactSum> sums{carried.removed_kinetic, carried.contact_work, carried.external_work,
                                   carried.inserted_kinetic};
  comm_.sum(sums);
  carried = {sums[0], sums[1], sums[2], sums[3]};
  if (comm_.root())
    population::settle(st, carried);
  else
    carried = {};
}

void Split::keep_events(State& st) {
  // (the ends only: contacts.csv is written from them, and a begin is in its end's record)
  for (std::size_t q = 0; q < st.events.size(); ++q)
    if (st.events[q].type == ContactEvent::Type::End) log_.push_back({st.step, q < own_events_ ? 0 : 1, st.events[q]});
  st.events.clear();
  own_events_ = std::numeric_limits<std::size_t>::max();
}

State Split::gather(const Model& m, State& st) {
  // this process's particles with their contacts, then its events: [bytes][particles][count][events]
  std::vector<std::int32_t> rows(st.owned());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<std::int32_t>(i);
  const std::string packed = pack_particles(m, st, rows);
  std::string mine;
  const std::uint64_t n_packed = packed.size();
  append(mine, &n_packed, 1);
  mine += packed;
  const std::vector<std::string> all = comm_.gather(mine);
  mine.clear();
  // (the work integrals and counters each process holds a share of)
  const auto exact = [&](double x) {
    core::ExactSum s;
    s.add(x);
    return comm_.sum(s).value();
  };
  State whole;
  const double contact_work = exact(st.contact_work), external_work = exact(st.external_work);
  const double removed_kinetic = exact(st.removed_kinetic), inserted_kinetic = exact(st.inserted_kinetic);
  const std::int64_t begun = comm_.sum(st.contacts_begun), ended = comm_.sum(st.contacts_ended);
  const std::int64_t removed = comm_.sum(st.particles_removed);
  std::vector<ContactEvent> events = gather_events();
  if (!comm_.root()) return whole;
  whole.step = st.step, whole.time = st.time, whole.next_id = st.next_id;
  whole.contact_work = contact_work, whole.external_work = external_work;
  whole.initial_kinetic = st.initial_kinetic;
  whole.removed_kinetic = removed_kinetic, whole.inserted_kinetic = inserted_kinetic;
  whole.contacts_begun = begun, whole.contacts_ended = ended, whole.particles_removed = removed;
  whole.inserted = st.inserted, whole.walls = st.walls;
  whole.particles.rotating = st.particles.rotating, whole.particles.hard = st.particles.hard;
  contact::Table(whole.contacts).lay_out(m);
  whole.contacts.parity = st.contacts.parity;
  for (const std::string& b : all) {
    std::uint64_t n = 0;
    std::memcpy(&n, b.data(), 8);
    unpack_particles(m, whole, b.substr(8, n));
  }
  whole.events = std::move(events);
  return whole;
}

std::vector<ContactEvent> Split::gather_events() {
  std::string& mine = events_out_;  // (storage kept: a log can be megabytes)
  mine.clear();
  append(mine, log_.data(), log_.size());
  log_.clear();
  const std::vector<std::string> all = comm_.gather(mine);
  std::vector<Logged>& events = events_in_;
  events.clear();
  for (const std::string& b : all) {
    const std::size_t at = events.size(), k = b.size() / sizeof(Logged);
    events.resize(at + k);
    if (k > 0) std::memcpy(static_cast<void*>(events.data() + at), b.data(), k * sizeof(Logged));
  }
  // in the order one process logs them: by step, a step's begins before its ends, each by pair,
  // then the ends of the particles removed after it (each process's log is in that order: the logs
  // are merged)
  const auto key = [](const Logged& l) {
    return std::tuple{l.step, l.phase, l.e.type == ContactEvent::Type::End, l.e.i, l.e.j};
  };
  const auto before = [&](const Logged& a, const Logged& b) { return key(a) < key(b); };
  std::size_t merged = 0;
  for (const std::string& b : all) {
    const auto mid = events.begin() + static_cast<std::ptrdiff_t>(merged);
    merged += b.size() / sizeof(Logged);
    std::inplace_merge(events.begin(), mid, events.begin() + static_cast<std::ptrdiff_t>(merged), before);
  }
  std::vector<ContactEvent> out(events.size());
  for (std::size_t q = 0; q < events.size(); ++q) out[q] = events[q].e;
  return out;
}

std::int64_t Split::particles(const State& st) const { return comm_.sum(static_cast<std::int64_t>(st.owned())); }

std::int64_t Split::touching(const State& st) const {
  const Contacts& ct = st.contacts;
  std::int64_t n = 0;
  for (std::size_t k = 0; k < ct.capacity(); ++k) n += ct.is_live(k) && ct.touching(k) && st.owns(ct.i[k]);
  return comm_.sum(n);
}

}  // namespace fracdem::domain
