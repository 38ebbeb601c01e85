// Particles and their contacts as bytes (domain/migrate.hpp).
#include "domain/migrate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>
#include <utility>

#include "checkpoint/contact_codec.hpp"
#include "contact/table.hpp"
#include "core/hash.hpp"
#include "io/diagnostic.hpp"
#include "simulation/cache.hpp"
#include "simulation/population.hpp"

namespace fracdem::domain {
namespace {

template <class T>
void put_row(core::ByteWriter& w, const std::vector<T>& a, std::int32_t i) {
  w.put(a[static_cast<std::size_t>(i)]);
}

// a pair of ids (a wall's code negative) hashed
struct PairHash {
  std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& p) const {
    return static_cast<std::uint64_t>(p.first) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(p.second);
  }
};

}  // namespace

std::string pack_particles(const Model& m, const State& st, const std::vector<std::int32_t>& rows, bool with_contacts) {
  const Particles& P = st.particles;
  const Contacts& ct = st.contacts;
  // each row's contacts, found in one pass over the table
  std::vector<std::int32_t> place(P.size(), -1);
  for (std::size_t q = 0; q < rows.size(); ++q) place[static_cast<std::size_t>(rows[q])] = static_cast<std::int32_t>(q);
  std::vector<std::vector<std::int32_t>> theirs(rows.size());
  for (std::size_t k = 0; k < (with_contacts ? ct.capacity() : 0); ++k) {
    if (!ct.is_live(k)) continue;
    if (const auto q = place[static_cast<std::size_t>(ct.i[k])]; q >= 0)
      theirs[q].push_back(static_cast<std::int32_t>(k));
    if (ct.j[k] >= 0)
      if (const auto q = place[static_cast<std::size_t>(ct.j[k])]; q >= 0)
        theirs[q].push_back(static_cast<std::int32_t>(k));
  }
  core::ByteWriter w;
  w.put<std::uint64_t>(rows.size());
  for (std::size_t q = 0; q < rows.size(); ++q) {
    const std::int32_t i = rows[q];
    put_row(w, P.x, i), put_row(w, P.v, i), put_row(w, P.f, i), put_row(w, P.radius, i), put_row(w, P.mass, i);
    put_row(w, P.inv_mass, i), put_row(w, P.material, i), put_row(w, P.id, i);
    put_row(w, P.contact_work, i), put_row(w, P.external_work, i);
    if (P.rotating) put_row(w, P.w, i), put_row(w, P.torque, i), put_row(w, P.inv_inertia, i);
    if (P.hard) put_row(w, P.collided, i);
    w.put<std::uint64_t>(theirs[q].size());
    for (const auto k : theirs[q]) {
      w.put(P.id[static_cast<std::size_t>(ct.i[k])]);
      w.put(ct.j[k] >= 0 ? P.id[static_cast<std::size_t>(ct.j[k])] : std::int64_t{ct.j[k]});
      io::put_contact(m, ct, static_cast<std::size_t>(k), w);
    }
  }
  return w.out;
}

namespace {

enum class Mode { Particles, Ghosts, Contacts };

std::size_t unpack(const Model& m, State& st, const std::string& bytes, Mode mode) {
  const bool as_ghosts = mode == Mode::Ghosts, only_contacts = mode == Mode::Contacts;
  static const std::string what = "particles moving between processes";
  io::ByteReader r{bytes, 0, bytes.size(), what, "bytes"};
  Particles& P = st.particles;
  Contacts& ct = st.contacts;
  const std::size_t before = P.size(), owned = st.owned();
  // (bytes that fail to decode leave st as it was: the particles added so far go again)
  const auto undo = [&] {
    std::vector<std::uint8_t> added(P.size(), 0);
    std::fill(added.begin() + static_cast<std::ptrdiff_t>(before), added.end(), 1);
    drop_particles(st, added);
  };
  try {
    const auto n = r.get<std::uint64_t>();
    // the pairs st holds now (by ids), so that a contact both partners carry is taken once
    std::unordered_set<std::pair<std::int64_t, std::int64_t>, PairHash> held;
    for (std::size_t k = 0; k < ct.capacity(); ++k)
      if (ct.is_live(k))
        held.insert({P.id[static_cast<std::size_t>(ct.i[k])],
                     ct.j[k] >= 0 ? P.id[static_cast<std::size_t>(ct.j[k])] : std::int64_t{ct.j[k]}});
    struct Carried {
      std::int64_t a, b;
      std::size_t at;  // where its state begins in the bytes
    };
    std::vector<Carried> carried;
    std::size_t added = 0;  // contacts
    for (std::uint64_t q = 0; q < n; ++q) {
      const auto x = r.get<Vec3>(), v = r.get<Vec3>(), f = r.get<Vec3>();
      const auto radius = r.get<double>(), mass = r.get<double>(), inv_mass = r.get<double>();
      const auto material = r.get<std::int32_t>();
      const auto id = r.get<std::int64_t>();
      const auto contact_work = r.get<double>(), external_work = r.get<double>();
      if (only_contacts) {
        if (st.index_of(id) < 0) r.fail("particle " + std::to_string(id) + " is not here");
      } else if (id < 0 || id >= st.next_id || st.index_of(id) >= 0) {
        r.fail("particle " + std::to_string(id) + " is already here, or was never given out");
      }
      const auto finite = [](const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); };
      if (material < 0 || static_cast<std::size_t>(material) >= m.material_names.size() || !(radius > 0.0) ||
          !(mass > 0.0) || !(inv_mass > 0.0) || !finite(x) || !finite(v) || !finite(f) ||
          !std::isfinite(contact_work + external_work))
        r.fail("particle " + std::to_string(id) + " has an unusable radius, mass, material, position or velocity");
      if (only_contacts) {
        if (P.rotating) r.get<Vec3>(), r.get<Vec3>(), r.get<double>();
        if (P.hard) r.get<double>();
      } else {
        const std::int32_t i = P.push_back(x, v, radius, mass, material, id);
        P.f[static_cast<std::size_t>(i)] = f, P.inv_mass[static_cast<std::size_t>(i)] = inv_mass;
        P.contact_work[static_cast<std::size_t>(i)] = contact_work;
        P.external_work[static_cast<std::size_t>(i)] = external_work;
        if (P.rotating) P.w[i] = r.get<Vec3>(), P.torque[i] = r.get<Vec3>(), P.inv_inertia[i] = r.get<double>();
        if (P.hard) P.collided[i] = r.get<double>();
        if (st.index_of_id.size() <= static_cast<std::size_t>(id))
          st.index_of_id.resize(static_cast<std::size_t>(id) + 1, -1);
        st.index_of_id[static_cast<std::size_t>(id)] = i;
      }
      const auto nc = r.get<std::uint64_t>();
      for (std::uint64_t c = 0; c < nc; ++c) {
        const auto a = r.get<std::int64_t>(), b = r.get<std::int64_t>();
        // a contact of this particle, oriented by id (a wall's code negative, a wall there is)
        if ((a != id && b != id) || (b >= 0 ? !(a < b) : static_cast<std::size_t>(-1 - b) >= m.walls.size()))
          r.fail("a contact of particle " + std::to_string(id) + " names other partners");
        carried.push_back({a, b, r.pos});
        const std::int32_t k = io::get_contact(r, m, ct, 0, -1, true, c);  // (parsed past; placed below)
        contact::Table(ct).release(k);
      }
    }
    if (r.pos != r.end) r.fail("bytes beyond the particles");
    // the contacts whose partners are both here, each once
    for (const Carried& c : carried) {
      const std::int32_t ia = st.index_of(c.a), ib = c.b >= 0 ? st.index_of(c.b) : static_cast<std::int32_t>(c.b);
      if (ia < 0 || (c.b >= 0 && ib < 0)) continue;
      const auto mine = [&](std::int32_t q) { return q >= 0 && static_cast<std::size_t>(q) < owned; };
      if (mode != Mode::Particles && !(mine(ia) || mine(ib))) continue;  // (between two ghosts, or a ghost's wall)
      if (!held.insert({c.a, c.b}).second) continue;
      io::ByteReader again{bytes, c.at, bytes.size(), what, "bytes"};
      io::get_contact(again, m, ct, ia, ib, true, 0);
      ++added;
    }
    if (as_ghosts) st.ghosts += n;
    if (st.cache) st.cache.renew();
    return only_contacts ? added : n;
  } catch (const io::InputError& e) {
    undo();
    throw std::invalid_argument(e.diagnostics.empty() ? what + ": bad bytes" : io::format(e.diagnostics[0]));
  } catch (...) {
    undo();
    throw;
  }
}

}  // namespace

std::size_t unpack_particles(const Model& m, State& st, const std::string& bytes, bool as_ghosts) {
  return unpack(m, st, bytes, as_ghosts ? Mode::Ghosts : Mode::Particles);
}

std::size_t unpack_contacts(const Model& m, State& st, const std::string& bytes) {
  return unpack(m, st, bytes, Mode::Contacts);
}

void drop_particles(State& st, const std::vector<std::uint8_t>& flag) {
  if (!st.cache) st.cache.renew();
  population::take_out(st, *st.cache, flag);
}

}  // namespace fracdem::domain
