#include "io/checkpoint.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "fmt/core.h"
#include "io/diagnostic.hpp"
#include "io/files.hpp"

namespace fracdem::io {
namespace {

constexpr char kMagic[8] = {'F', 'R', 'A', 'C', 'D', 'E', 'M', 'C'};

// FNV-1a, 64 bit
std::uint64_t fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

struct Writer {
  std::string out;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    for (const auto& x : v) put(x);
  }
  void str(const std::string& s) {
    put<std::uint64_t>(s.size());
    out += s;
  }
};

struct Reader {
  const std::string& in;
  std::size_t pos = 0, end = 0;
  const std::string& path;
  [[noreturn]] void fail(const std::string& what) const {
    throw input_error({path, 0, 0}, fmt::format("corrupt checkpoint: {} (at byte {})", what, pos));
  }
  template <class T>
  T get() {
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
    for (auto& x : v) x = get<T>();
    return v;
  }
};

void put_vec3s(Writer& w, const std::vector<Vec3>& v) {
  w.put<std::uint64_t>(v.size());
  for (const auto& x : v) w.put(x.x), w.put(x.y), w.put(x.z);
}
std::vector<Vec3> get_vec3s(Reader& r) {
  const auto n = r.get<std::uint64_t>();
  if (n > (r.end - r.pos) / 24) r.fail("a length runs past the end");
  std::vector<Vec3> v(n);
  for (auto& x : v) x.x = r.get<double>(), x.y = r.get<double>(), x.z = r.get<double>();
  return v;
}

}  // namespace

std::uint64_t model_fingerprint(const Model& m) {
  Writer w;
  w.put(m.dim), w.put(m.dt), w.put(m.eps), w.put(m.start_time), w.put(static_cast<int>(m.integrator));
  w.vec(m.radius), w.vec(m.mass), w.vec(m.material);
  w.put(m.gravity);
  for (const auto& in : m.interactions) {
    w.put(static_cast<int>(in.kind)), w.put(in.alpha), w.put(in.by_contact_time), w.put(in.stiffness),
        w.put(in.damping);
    w.put(in.unloading_stiffness), w.put(in.contact_time), w.put(in.restitution), w.put(in.no_tension);
    if (in.caputo) {
      w.put(static_cast<int>(in.caputo->scheme()));
      if (const auto* k = in.caputo->kernel()) w.put(k->tolerance()), w.put(k->horizon_steps());
    }
  }
  w.vec(m.pair_law), w.vec(m.wall_law);
  for (const auto& wl : m.walls)
    w.str(wl.name), w.put(wl.point), w.put(wl.normal), w.put(wl.amplitude), w.put(wl.omega), w.put(wl.phase),
        w.put(wl.direction);
  for (const auto& b : m.body_forces)
    w.put(b.constant), w.put(b.amplitude), w.put(b.omega), w.put(b.phase), w.vec(b.particles);
  w.put(m.domain.bounded), w.put(m.domain.lower), w.put(m.domain.upper), w.put(m.domain.periodic);
  return fnv1a(w.out.data(), w.out.size());
}

std::string encode_checkpoint(const Model& m, const Checkpoint& ck) {
  const State& st = ck.state;
  Writer w;
  w.put(model_fingerprint(m));
  w.put(st.step), w.put(st.time);
  put_vec3s(w, st.x), put_vec3s(w, st.v), put_vec3s(w, st.f);
  w.put(st.contact_work), w.put(st.external_work), w.put(st.initial_kinetic), w.put(st.contacts_begun),
      w.put(st.contacts_ended);
  w.put<std::uint64_t>(st.contacts.contacts.size());
  for (const auto& c : st.contacts.contacts) {
    w.put(c.i), w.put(c.j), w.put(c.law), w.put(c.history), w.put(c.coef[0]), w.put(c.coef[1]), w.put(c.t_begin);
    w.put(c.t_end), w.put(c.max_overlap), w.put(c.overlap), w.put(c.force), w.put(c.peak), w.put(c.released);
  }
  w.put<std::uint64_t>(st.contacts.histories.size());
  for (const auto& h : st.contacts.histories) {
    w.put(h.f0), w.vec(h.h), w.vec(h.f), w.put(h.compressed), w.put(h.merged), w.put(h.f_merged), w.vec(h.soe);
  }
  w.vec(st.contacts.free_histories);
  w.put<std::uint64_t>(st.events.size());
  for (const auto& e : st.events)
    w.put(e.type), w.put(e.i), w.put(e.j), w.put(e.time), w.put(e.max_overlap), w.put(e.begin);
  const auto& o = ck.output;
  w.put(o.frames), w.vec(o.frame_times), w.put(o.trajectory), w.put(o.energy), w.put(o.clusters), w.put(o.contacts);
  w.put(ck.next_checkpoint);

  Writer file;
  file.out.append(kMagic, 8);
  file.put(kCheckpointVersion);
  file.put<std::uint32_t>(0);
  file.put<std::uint64_t>(w.out.size());
  file.out += w.out;
  file.put(fnv1a(w.out.data(), w.out.size()));
  return file.out;
}

void write_checkpoint(const std::string& path, const Model& m, const Checkpoint& ck) {
  replace_file(path, encode_checkpoint(m, ck));
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path, const Model& m) {
  const auto bad = [&](const std::string& what) { return input_error({path, 0, 0}, what); };
  if (bytes.size() < 24 || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw bad("not a fracdem checkpoint (wrong magic bytes)");
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  if (version != kCheckpointVersion)
    throw bad(fmt::format("checkpoint format version {}, this fracdem reads version {}", version, kCheckpointVersion));
  std::uint64_t size;
  std::memcpy(&size, bytes.data() + 16, 8);
  if (bytes.size() != 24 + size + 8)
    throw bad(
        fmt::format("truncated or padded checkpoint: {} bytes, the header promises {}", bytes.size(), 24 + size + 8));
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + 24 + size, 8);
  if (sum != fnv1a(bytes.data() + 24, size)) throw bad("checksum mismatch: the checkpoint is corrupt");

  Reader r{bytes, 24, 24 + size, path};
  if (r.get<std::uint64_t>() != model_fingerprint(m))
    throw bad(
        "the checkpoint was written for another model (particles, laws, walls or step differ from this scenario)");
  Checkpoint ck;
  State& st = ck.state;
  st.step = r.get<std::int64_t>();
  st.time = r.get<double>();
  st.x = get_vec3s(r), st.v = get_vec3s(r), st.f = get_vec3s(r);
  if (st.x.size() != m.size() || st.v.size() != m.size() || st.f.size() != m.size()) r.fail("particle count");
  st.contact_work = r.get<double>(), st.external_work = r.get<double>(), st.initial_kinetic = r.get<double>();
  st.contacts_begun = r.get<std::int64_t>(), st.contacts_ended = r.get<std::int64_t>();
  const auto nc = r.get<std::uint64_t>();
  if (nc > (r.end - r.pos) / 16) r.fail("contact count");
  for (std::uint64_t k = 0; k < nc; ++k) {
    Contact c;
    c.i = r.get<std::int32_t>(), c.j = r.get<std::int32_t>(), c.law = r.get<std::int32_t>(),
    c.history = r.get<std::int32_t>();
    c.coef[0] = r.get<double>(), c.coef[1] = r.get<double>(), c.t_begin = r.get<double>(), c.t_end = r.get<double>();
    c.max_overlap = r.get<double>(), c.overlap = r.get<double>(), c.force = r.get<double>(), c.peak = r.get<double>();
    c.released = r.get<std::uint8_t>();
    const bool ok =
        c.i >= 0 && static_cast<std::size_t>(c.i) < m.size() &&
        (c.j >= 0 ? static_cast<std::size_t>(c.j) < m.size() : static_cast<std::size_t>(-1 - c.j) < m.walls.size()) &&
        c.law >= 0 && static_cast<std::size_t>(c.law) < m.interactions.size() && c.released <= Contact::kTension;
    if (!ok) r.fail(fmt::format("contact {} refers to particles, walls or laws that do not exist", k));
    st.contacts.contacts.push_back(c);
  }
  const auto nh = r.get<std::uint64_t>();
  if (nh > (r.end - r.pos) / 8) r.fail("history count");
  for (std::uint64_t k = 0; k < nh; ++k) {
    fractional::History h;
    h.f0 = r.get<double>(), h.h = r.vec<double>(), h.f = r.vec<double>(), h.compressed = r.get<std::uint8_t>() != 0;
    h.merged = r.get<std::int64_t>(), h.f_merged = r.get<double>(), h.soe = r.vec<double>();
    if (h.h.size() != h.f.size()) r.fail("a history's intervals and values differ in number");
    st.contacts.histories.push_back(std::move(h));
  }
  st.contacts.free_histories = r.vec<std::int32_t>();
  for (const auto& c : st.contacts.contacts) {
    const bool frac = m.interactions[c.law].kind == laws::Kind::Fractional;
    if (frac != (c.history >= 0) || (c.history >= 0 && static_cast<std::uint64_t>(c.history) >= nh))
      r.fail("a contact's history slot is missing or out of range");
    if (c.history >= 0) {
      const auto& h = st.contacts.histories[c.history];
      const auto* kernel = m.interactions[c.law].caputo->kernel();
      if (h.compressed && (!kernel || h.soe.size() != kernel->size()))
        r.fail("a fast history does not fit this model's kernel");
    }
  }
  const auto ne = r.get<std::uint64_t>();
  if (ne > (r.end - r.pos) / 8) r.fail("event count");
  for (std::uint64_t k = 0; k < ne; ++k) {
    ContactEvent e;
    const auto type = r.get<std::uint8_t>();
    if (type > 1) r.fail("an event of unknown type");
    e.type = static_cast<ContactEvent::Type>(type), e.i = r.get<std::int32_t>(), e.j = r.get<std::int32_t>();
    e.time = r.get<double>(), e.max_overlap = r.get<double>(), e.begin = r.get<double>();
    st.events.push_back(e);
  }
  auto& o = ck.output;
  o.frames = r.get<std::int64_t>(), o.frame_times = r.vec<double>();
  o.trajectory = r.get<std::uint64_t>(), o.energy = r.get<std::uint64_t>(), o.clusters = r.get<std::uint64_t>();
  o.contacts = r.get<std::uint64_t>();
  ck.next_checkpoint = r.get<double>();
  if (r.pos != r.end) r.fail("unexpected bytes at the end");
  st.contacts.reindex();
  return ck;
}

Checkpoint read_checkpoint(const std::string& path, const Model& m) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error({path, 0, 0}, "cannot read the checkpoint (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return decode_checkpoint(ss.str(), path, m);
}

}  // namespace fracdem::io
