#include "checkpoint/checkpoint.hpp"
#include "walls/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "checkpoint/contact_codec.hpp"
#include "contact/memory.hpp"
#include "contact/table.hpp"
#include "core/hash.hpp"
#include "fmt/core.h"
#include "fracdem/simulation.hpp"
#include "fractional/caputo.hpp"
#include "io/buffered_writer.hpp"
#include "io/diagnostic.hpp"
#include "io/files.hpp"
#include "laws/list.hpp"

namespace fracdem::io {
namespace {

constexpr char kMagic[8] = {'F', 'R', 'A', 'C', 'D', 'E', 'M', 'C'};

}  // namespace

std::uint64_t model_fingerprint(const Model& m) {
  core::ByteWriter w;
  w.put(m.dim), w.put(m.dt), w.put(m.eps), w.put(m.start_time), w.put(static_cast<int>(m.integrator));
  for (const auto& name : m.material_names) w.str(name);
  w.vec(m.material_density);
  w.put(m.gravity);
  for (const auto& in : m.interactions) {
    w.put(static_cast<int>(in.kind)), w.put(in.alpha), w.put(in.by_contact_time), w.put(in.stiffness),
        w.put(in.damping);
    w.put(in.unloading_stiffness), w.put(in.contact_time), w.put(in.restitution), w.put(in.no_tension);
    if (in.calibrated) w.put(std::uint8_t{1});  // (the models before calibration hash as they did)
    if (laws::traits(in.kind).per_pair) w.put(in.young_eff), w.put(in.shear_eff);
    if (m.rotation)  // (frictionless models keep the fingerprint they had before friction existed)
      w.put(in.friction), w.put(in.rolling_friction), w.put(in.tangential_stiffness), w.put(in.tangential_damping);
    if (in.caputo) {
      w.put(static_cast<int>(in.caputo->scheme()));
      if (const auto* k = in.caputo->kernel()) w.put(k->tolerance()), w.put(k->horizon_steps());
      if (in.overlap == Overlap::Vector) w.put(std::uint8_t{2});  // (the normal form hashes as before)
    }
  }
  w.vec(m.pair_law), w.vec(m.wall_law);
  for (const auto& wl : m.walls) {
    w.str(wl.name), w.put(wl.point), w.put(wl.normal), w.put(wl.amplitude), w.put(wl.omega), w.put(wl.phase),
        w.put(wl.direction);
    // (a still or vibrating plane hashes as before shapes and motions existed)
    if (wl.kind != WallKind::Plane)
      w.put(static_cast<int>(wl.kind)), w.put(static_cast<int>(wl.side)), w.put(wl.u), w.put(wl.v), w.put(wl.half[0]),
          w.put(wl.half[1]), w.put(wl.radius), w.put(wl.axis), w.put(wl.s0), w.put(wl.r0), w.put(wl.s1), w.put(wl.r1),
          w.put(wl.bounded), w.put(wl.inner_radius);
    if (wl.mesh) w.vec(wl.mesh->vertices()), w.vec(wl.mesh->triangles()), w.put(wl.facet), w.put(wl.reach);
    if (!wl.velocities.empty()) w.vec(wl.times), w.vec(wl.velocities), w.put(wl.start_time);
    if (wl.rotates) w.put(wl.axis_point), w.put(wl.spin_axis), w.put(wl.rate), w.put(wl.start_time);
    if (wl.servo) w.put(wl.target), w.put(wl.gain), w.put(wl.max_speed), w.put(wl.area);
  }
  for (const auto& b : m.body_forces)
    w.put(b.constant), w.put(b.amplitude), w.put(b.omega), w.put(b.phase), w.vec(b.particles);
  w.put(m.domain.bounded), w.put(m.domain.lower), w.put(m.domain.upper), w.put(m.domain.periodic);
  if (m.domain.outside == Outside::Remove) w.put(std::uint8_t{1});  // (the default hashes as before)
  if (m.domain.shear.on()) w.put(m.domain.shear.flow), w.put(m.domain.shear.gradient), w.put(m.domain.shear.rate);
  for (const auto& in : m.inserters)
    w.put(in.lower), w.put(in.upper), w.put(in.material), w.put(in.radius_min), w.put(in.radius_max), w.put(in.mass),
        w.put(in.density), w.put(in.velocity), w.put(in.rate), w.put(in.start), w.put(in.count), w.put(in.seed),
        w.put(in.attempts);
  for (const auto& r : m.removers) w.put(r.point), w.put(r.normal);
  w.put(m.particles_digest);
  return w.digest();
}

namespace {

// whether the State's wall offsets are part of the run (a servo wall's are)
bool servo_walls(const Model& m) {
  return std::ranges::any_of(m.walls, [](const Wall& w) { return w.servo; });
}

// The particles in the order of their ids: by_id[q] is the index of the q-th, rank[i] the place of
// index i among them.
struct IdOrder {
  std::vector<std::int32_t> by_id, rank;
  explicit IdOrder(const Particles& P) : by_id(P.size()), rank(P.size()) {
    std::iota(by_id.begin(), by_id.end(), 0);
    std::sort(by_id.begin(), by_id.end(), [&](std::int32_t a, std::int32_t b) { return P.id[a] < P.id[b]; });
    for (std::size_t q = 0; q < by_id.size(); ++q) rank[by_id[q]] = static_cast<std::int32_t>(q);
  }
  /// Per-particle array a in id order, as W::vec writes an array (its length, then its elements),
  /// without a copy of it.
  template <class T, class W>
  void put(W& w, const std::vector<T>& a) const {
    w.template put<std::uint64_t>(by_id.size());
    for (const std::int32_t i : by_id) w.put(a[i]);
  }
};

// (particles by id, contacts by their pairs' ids: the same bytes wherever the particles are in
// memory)
template <class W>
void encode_body(const Model& m, const State& st, const OutputRecord& o, double next_checkpoint, W& w) {
  const Particles& P = st.particles;
  const Contacts& ct = st.contacts;
  const IdOrder ids(P);
  w.put(model_fingerprint(m));
  w.put(st.step), w.put(st.time), w.put(st.next_id);
  ids.put(w, P.x), ids.put(w, P.v), ids.put(w, P.f), ids.put(w, P.radius), ids.put(w, P.mass);
  ids.put(w, P.inv_mass), ids.put(w, P.material), ids.put(w, P.id);
  ids.put(w, P.contact_work), ids.put(w, P.external_work);
  if (m.rotation) ids.put(w, P.w), ids.put(w, P.torque), ids.put(w, P.inv_inertia);
  if (m.integrator == IntegratorKind::EventDriven) ids.put(w, P.collided);
  w.put(st.contact_work), w.put(st.external_work), w.put(st.initial_kinetic), w.put(st.removed_kinetic),
      w.put(st.inserted_kinetic);
  w.put(st.contacts_begun), w.put(st.contacts_ended), w.put(st.particles_removed);
  w.vec(st.inserted);
  if (servo_walls(m)) w.vec(st.walls);
  // contacts by particle pair (each oriented by id: rank i < rank j), whatever their slots
  std::vector<std::int32_t> order;
  for (std::size_t k = 0; k < ct.capacity(); ++k)
    if (ct.is_live(k)) order.push_back(static_cast<std::int32_t>(k));
  const auto pair_of = [&](std::int32_t k) {
    return std::pair(ids.rank[ct.i[k]], ct.j[k] < 0 ? ct.j[k] : ids.rank[ct.j[k]]);
  };
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return pair_of(a) < pair_of(b); });
  w.template put<std::uint64_t>(order.size());
  for (const auto k : order) {
    w.put(pair_of(k).first), w.put(pair_of(k).second);
    put_contact(m, ct, k, w);
  }
  w.template put<std::uint64_t>(st.events.size());
  for (const auto& e : st.events)
    w.put(e.type), w.put(e.i), w.put(e.j), w.put(e.time), w.put(e.max_overlap), w.put(e.begin);
  w.put(o.frames), w.vec(o.frame_times), w.put(o.trajectory), w.put(o.energy), w.put(o.clusters), w.put(o.contacts);
  w.put(o.forces), w.put(o.walls);
  w.put(next_checkpoint);
}

}  // namespace

std::string encode_checkpoint(const Model& m, const State& st, const OutputRecord& output, double next_checkpoint) {
  core::ByteWriter w;
  encode_body(m, st, output, next_checkpoint, w);
  core::ByteWriter file;
  file.out.append(kMagic, 8);
  file.put(kCheckpointVersion);
  file.put<std::uint32_t>(0);
  file.put<std::uint64_t>(w.out.size());
  file.out += w.out;
  file.put(core::fnv1a(w.out.data(), w.out.size()));
  return file.out;
}

std::string encode_checkpoint(const Model& m, const Checkpoint& ck) {
  return encode_checkpoint(m, ck.state, ck.output, ck.next_checkpoint);
}

void write_checkpoint(const std::string& path, const Model& m, const State& st, const OutputRecord& output,
                      double next_checkpoint) {
  replace_file_with(path, [&](std::FILE* f) {
    // the header with the body's length to come, the body, its checksum, then the length
    std::uint64_t zero = 0;
    bool ok = std::fwrite(kMagic, 1, 8, f) == 8 && std::fwrite(&kCheckpointVersion, 4, 1, f) == 1 &&
              std::fwrite(&zero, 4, 1, f) == 1 && std::fwrite(&zero, 8, 1, f) == 1;
    BufferedWriter w(f);
    encode_body(m, st, output, next_checkpoint, w);
    const std::uint64_t sum = w.checksum(), size = w.size();
    ok = w.flush() && ok && std::fwrite(&sum, 8, 1, f) == 1 && std::fseek(f, 16, SEEK_SET) == 0 &&
         std::fwrite(&size, 8, 1, f) == 1;
    return ok;
  });
}

namespace {

// what the header says: the format's version and the body's length
struct Envelope {
  std::uint32_t version = 0;
  std::uint64_t size = 0;
};
// the magic, the version, the length and the body's checksum
Envelope check_envelope(const std::string& bytes, const std::string& path) {
  const auto bad = [&](const std::string& what) { return input_error({path, 0, 0}, what); };
  if (bytes.size() < 24 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw bad("not a fracdem checkpoint (wrong magic bytes)");
  Envelope e;
  std::memcpy(&e.version, bytes.data() + 8, 4);
  // 2: the same without forces.csv's length, 3 without walls.csv's
  if (e.version > kCheckpointVersion || e.version < 2)
    throw bad(fmt::format("checkpoint format version {}, this fracdem reads versions 2 to {}", e.version,
                          kCheckpointVersion));
  std::memcpy(&e.size, bytes.data() + 16, 8);
  if (bytes.size() != 24 + e.size + 8)
    throw bad(
        fmt::format("truncated or padded checkpoint: {} bytes, the header promises {}", bytes.size(), 24 + e.size + 8));
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + 24 + e.size, 8);
  if (sum != core::fnv1a(bytes.data() + 24, e.size)) throw bad("checksum mismatch: the checkpoint is corrupt");
  return e;
}

// the particle arrays, checked: lengths, ids, materials and finite values
// (format 5 on: each particle's shares of the work integrals; before: none, all in the State's)
void read_particles(ByteReader& r, std::uint32_t version, const Model& m, State& st) {
  Particles& P = st.particles;
  P.x = r.vec<Vec3>(), P.v = r.vec<Vec3>(), P.f = r.vec<Vec3>();
  P.radius = r.vec<double>(), P.mass = r.vec<double>(), P.inv_mass = r.vec<double>();
  P.material = r.vec<std::int32_t>(), P.id = r.vec<std::int64_t>();
  const std::size_t n = P.x.size();
  if (version >= 5) {
    P.contact_work = r.vec<double>(), P.external_work = r.vec<double>();
  } else {
    P.contact_work.assign(n, 0.0), P.external_work.assign(n, 0.0);
  }
  if (P.v.size() != n || P.f.size() != n || P.radius.size() != n || P.mass.size() != n || P.inv_mass.size() != n ||
      P.material.size() != n || P.id.size() != n || P.contact_work.size() != n || P.external_work.size() != n)
    r.fail("the particle arrays differ in length");
  if (m.rotation) {
    P.rotating = true;
    P.w = r.vec<Vec3>(), P.torque = r.vec<Vec3>(), P.inv_inertia = r.vec<double>();
    if (P.w.size() != n || P.torque.size() != n || P.inv_inertia.size() != n)
      r.fail("the particle arrays differ in length");
  }
  if (m.integrator == IntegratorKind::EventDriven) {
    P.hard = true;
    P.collided = r.vec<double>();
    if (P.collided.size() != n) r.fail("the particle arrays differ in length");
    for (std::size_t i = 0; i < n; ++i)
      if (std::isnan(P.collided[i]) || P.collided[i] == std::numeric_limits<double>::infinity())
        r.fail(fmt::format("particle {} has an unusable time of its last collision", P.id[i]));
  }
  if (st.next_id < 0 || st.next_id > (std::int64_t{1} << 40)) r.fail("the next particle id is out of range");
  // ids unique and below the next one (sorted, not a table of next_id flags: that could be huge)
  std::vector<std::int64_t> ids = P.id;
  std::sort(ids.begin(), ids.end());
  for (std::size_t q = 0; q < n; ++q)
    if (ids[q] < 0 || ids[q] >= st.next_id || (q > 0 && ids[q] == ids[q - 1]))
      r.fail(fmt::format("particle id {} is out of range or repeated", ids[q]));
  for (std::size_t i = 0; i < n; ++i) {
    if (P.material[i] < 0 || static_cast<std::size_t>(P.material[i]) >= m.material_names.size() ||
        !(P.radius[i] > 0.0) || !(P.mass[i] > 0.0) || (P.rotating && !(P.inv_inertia[i] > 0.0)))
      r.fail(fmt::format("particle {} has an unusable radius, mass or material", P.id[i]));
    const auto finite = [](const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); };
    if (!finite(P.x[i]) || !finite(P.v[i]) || !finite(P.f[i]) || (P.rotating && !finite(P.w[i])) ||
        !std::isfinite(P.contact_work[i] + P.external_work[i]))
      r.fail(fmt::format("particle {} has a position, velocity or force that is not finite", P.id[i]));
  }
}

// the work integrals, the counters and the inserters' counts
void read_counters(ByteReader& r, const Model& m, State& st) {
  const std::size_t n = st.particles.size();
  st.contact_work = r.get<double>(), st.external_work = r.get<double>(), st.initial_kinetic = r.get<double>();
  st.removed_kinetic = r.get<double>(), st.inserted_kinetic = r.get<double>();
  st.contacts_begun = r.get<std::int64_t>(), st.contacts_ended = r.get<std::int64_t>();
  st.particles_removed = r.get<std::int64_t>();
  // ids go out in order and are never reused: those alive and those removed are all there were
  if (st.particles_removed < 0 || static_cast<std::int64_t>(n) + st.particles_removed != st.next_id)
    r.fail("the particles alive and removed do not add up to the ids given out");
  st.inserted = r.vec<std::int64_t>();
  if (st.inserted.size() != m.inserters.size()) r.fail("the inserters differ");
  st.walls.assign(m.walls.size(), WallState{});
  if (servo_walls(m)) {
    st.walls = r.vec<WallState>();
    if (st.walls.size() != m.walls.size()) r.fail("the walls differ");
  }
}

// contacts, into fresh slots in the order written. Format 5 orients each pair by id; earlier ones
// by the particles' places in memory, which a pair without a direction in its state (no friction's
// springs, no vector overlap) takes in either order.
void read_contacts(ByteReader& r, std::uint32_t version, const Model& m, State& st) {
  const std::size_t n = st.particles.size();
  Contacts& ct = st.contacts;
  contact::Table(ct).lay_out(m);
  const auto nc = r.get<std::uint64_t>();
  if (nc > (r.end - r.pos) / 16) r.fail("contact count");
  contact::Table(ct).reserve(nc);
  for (std::uint64_t q = 0; q < nc; ++q) {
    auto i = r.get<std::int32_t>(), j = r.get<std::int32_t>();
    const bool ok =
        i >= 0 && static_cast<std::size_t>(i) < n &&
        (j >= 0 ? static_cast<std::size_t>(j) < n && j != i : static_cast<std::size_t>(-1 - j) < m.walls.size());
    if (ok && j >= 0 && st.particles.id[j] < st.particles.id[i]) {
      if (version >= 5 || m.rotation || m.vector_offset >= 0)
        r.fail(fmt::format("the contact of particles {} and {} is not oriented by id{}", st.particles.id[i],
                           st.particles.id[j],
                           version >= 5 ? ""
                                        : " (an earlier fracdem wrote its friction or vector overlap in another "
                                          "direction: resume it with that version)"));
      std::swap(i, j);
    }
    get_contact(r, m, ct, i, j, ok, q);
  }
}

void read_events(ByteReader& r, State& st) {
  const auto ne = r.get<std::uint64_t>();
  if (ne > (r.end - r.pos) / 8) r.fail("event count");
  for (std::uint64_t k = 0; k < ne; ++k) {
    ContactEvent e;
    const auto type = r.get<std::uint8_t>();
    if (type > 1) r.fail("an event of unknown type");
    e.type = static_cast<ContactEvent::Type>(type), e.i = r.get<std::int64_t>(), e.j = r.get<std::int64_t>();
    e.time = r.get<double>(), e.max_overlap = r.get<double>(), e.begin = r.get<double>();
    st.events.push_back(e);
  }
}

void read_output_record(ByteReader& r, std::uint32_t version, OutputRecord& o) {
  o.frames = r.get<std::int64_t>(), o.frame_times = r.vec<double>();
  o.trajectory = r.get<std::uint64_t>(), o.energy = r.get<std::uint64_t>(), o.clusters = r.get<std::uint64_t>();
  o.contacts = r.get<std::uint64_t>();
  if (version >= 3) o.forces = r.get<std::uint64_t>();
  if (version >= 4) o.walls = r.get<std::uint64_t>();
}

}  // namespace

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path, const Model& m) {
  const Envelope e = check_envelope(bytes, path);
  ByteReader r{bytes, 24, 24 + e.size, path};
  if (r.get<std::uint64_t>() != model_fingerprint(m))
    throw input_error(
        {path, 0, 0},
        "the checkpoint was written for another model (particles, laws, walls or step differ from this scenario)");
  Checkpoint ck;
  State& st = ck.state;
  st.step = r.get<std::int64_t>();
  st.time = r.get<double>();
  st.next_id = r.get<std::int64_t>();
  read_particles(r, e.version, m, st);
  read_counters(r, m, st);
  read_contacts(r, e.version, m, st);
  read_events(r, st);
  read_output_record(r, e.version, ck.output);
  ck.next_checkpoint = r.get<double>();
  if (r.pos != r.end) r.fail("unexpected bytes at the end");
  st.reindex();
  if (const std::string why = inconsistency(m, st); !why.empty()) r.fail(why);
  return ck;
}

Checkpoint read_checkpoint(const std::string& path, const Model& m) {
  // a pipe or a device would block or never end: a checkpoint is a file fracdem wrote
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::not_found || ec)
    throw input_error({path, 0, 0}, "cannot read the checkpoint (does it exist?)");
  if (type != std::filesystem::file_type::regular)
    throw input_error({path, 0, 0},
                      fmt::format("this is {}, not a checkpoint file (give the checkpoint.fdc a run wrote)",
                                  type == std::filesystem::file_type::directory ? "a directory"
                                  : type == std::filesystem::file_type::fifo    ? "a named pipe"
                                                                                : "a device or another special file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error({path, 0, 0}, "cannot read the checkpoint (is it readable?)");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw input_error({path, 0, 0}, fmt::format("cannot read the checkpoint: {}", ec.message()));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.gcount() != static_cast<std::streamsize>(bytes.size()) || in.peek() != EOF)
    throw input_error({path, 0, 0}, "the checkpoint changed while it was read (is a run writing it?)");
  return decode_checkpoint(bytes, path, m);
}

}  // namespace fracdem::io
