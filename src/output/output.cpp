#include "output/output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/capacity.hpp"
#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "output/forces.hpp"
#include "output/vtk.hpp"
#include "output/walls.hpp"

namespace fracdem::io {
namespace {
std::string frame_name(std::int64_t k) { return fmt::format("vtk/frame_{:06d}.vtp", k); }
std::string chain_name(std::int64_t k) { return fmt::format("vtk/chains_{:06d}.vtp", k); }
// the walls' surfaces: the still ones' in one file for the run, each moving wall's (by its index
// in the scenario) in one per frame
constexpr const char* kStillWalls = "vtk/walls.vtp";
std::string wall_name(std::int32_t wall, std::int64_t k) { return fmt::format("vtk/wall{}_{:06d}.vtp", wall, k); }

bool digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
// the frame number of a file this class writes in vtk/ (frame_, chains_, wallW_NNNNNN.vtp; walls_
// NNNNNN.vtp of earlier versions), -1 for walls.vtp, -2 for any other
std::int64_t frame_of(const std::string& name) {
  if (name == "walls.vtp") return -1;
  if (name.size() < 11 || name.compare(name.size() - 4, 4, ".vtp") != 0 || name[name.size() - 11] != '_') return -2;
  const std::string number = name.substr(name.size() - 10, 6), prefix = name.substr(0, name.size() - 11);
  const bool wall = prefix.rfind("wall", 0) == 0 && prefix.size() > 4 && digits(prefix.substr(4));
  if (!digits(number) || !(prefix == "frame" || prefix == "chains" || prefix == "walls" || wall)) return -2;
  return std::stoll(number);
}

// A fresh run into a directory an earlier run wrote: that run's frames (a shorter run would leave
// some that frames.pvd does not list) and the files of formats this run does not write go.
void clear_earlier(const Scenario& sc, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (fs::directory_iterator it(dir / "vtk", ec), end; !ec && it != end; it.increment(ec))
    if (frame_of(it->path().filename().string()) > -2) fs::remove(it->path(), ec);
  std::vector<const char*> stale;
  if (!sc.output.csv)
    stale.insert(stale.end(), {"trajectory.csv", "energy.csv", "clusters.csv", "contacts.csv", "walls.csv"});
  if (sc.spec.walls.empty()) stale.push_back("walls.csv");
  if (!sc.output.vtk) stale.push_back("frames.pvd");
  if (!sc.output.forces) stale.insert(stale.end(), {"forces.csv", "chains.pvd"});
  for (const char* name : stale) fs::remove(dir / name, ec);
}
}  // namespace

Holds holds_outputs(const Scenario& sc, const std::string& directory, const OutputRecord& rec, std::string& why) {
  namespace fs = std::filesystem;
  const fs::path dir(directory);
  int present = 0, expected = 0;
  const auto probe = [&](const std::string& name, std::uint64_t keep) {
    if (keep == 0) return;
    ++expected;
    std::error_code ec;
    const fs::path p = dir / name;
    if (!fs::exists(p, ec)) {
      why += fmt::format("{}{} is missing", why.empty() ? "" : "; ", name);
      return;
    }
    ++present;
    const auto size = fs::file_size(p, ec);
    // as long as the record, and its last recorded byte ends a line
    bool whole = false;
    if (std::FILE* f = ec || size < keep ? nullptr : std::fopen(p.string().c_str(), "rb")) {
      char last = 0;
      whole =
          std::fseek(f, static_cast<long>(keep - 1), SEEK_SET) == 0 && std::fread(&last, 1, 1, f) == 1 && last == '\n';
      std::fclose(f);
    }
    if (!whole)
      why += fmt::format("{}{} has {} bytes, not the {} (ending a record) that the checkpoint recorded",
                         why.empty() ? "" : "; ", name, ec ? 0 : size, keep);
  };
  if (sc.output.csv) {
    probe("trajectory.csv", rec.trajectory), probe("energy.csv", rec.energy);
    probe("clusters.csv", rec.clusters), probe("contacts.csv", rec.contacts), probe("walls.csv", rec.walls);
  }
  if (sc.output.forces) probe("forces.csv", rec.forces);
  if ((sc.output.vtk || sc.output.forces) && rec.frames > 0) {
    ++expected;
    std::error_code ec;
    const std::string last = sc.output.vtk ? frame_name(rec.frames - 1) : chain_name(rec.frames - 1);
    if (fs::exists(dir / last, ec))
      ++present;
    else
      why += fmt::format("{}{} is missing", why.empty() ? "" : "; ", last);
  }
  if (present == 0) return expected == 0 ? Holds::All : Holds::None;
  return present == expected && why.empty() ? Holds::All : Holds::Mismatch;
}

Outputs::Outputs(const Scenario& sc, const std::string& directory, const OutputRecord* resume, bool rotation,
                 double time, double dt)
    : sc_(sc), dir_(directory), has_walls_(!sc.spec.walls.empty()) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir_) / "vtk", ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create the output directory {}: {}", dir_, ec.message()));
  if (resume) {
    rec_ = *resume;
    // every frame due by the checkpoint's time was written before it
    if (rec_.frames > 0) advance_grid(time, dt);
  } else {
    clear_earlier(sc, dir_);
  }
  const auto path = [&](const char* name) { return (fs::path(dir_) / name).string(); };
  if (sc.output.csv) {
    trajectory_.open(path("trajectory.csv"), rec_.trajectory);
    energy_.open(path("energy.csv"), rec_.energy);
    clusters_.open(path("clusters.csv"), rec_.clusters);
    contacts_.open(path("contacts.csv"), rec_.contacts);
    if (!resume) {
      trajectory_.append(rotation ? "t,id,x,y,z,vx,vy,vz,wx,wy,wz\n" : "t,id,x,y,z,vx,vy,vz\n");
      std::string head = "t,kinetic,contact_work,external_work,contacts,clusters";
      if (sc.spec.domain) head += ",sxx,syy,szz,syz,sxz,sxy";
      if (sc.spec.domain && sc.spec.domain->shear) head += ",kxx,kyy,kzz,kyz,kxz,kxy";
      energy_.append(head + "\n");
      clusters_.append("t,cluster,members\n");
      contacts_.append("i,j,begin,end,max_overlap\n");
    }
    if (has_walls_) {
      walls_.open(path("walls.csv"), rec_.walls);
      if (!resume) walls_.append(kWallsHeader);
    }
  }
  if (sc.output.forces) {
    forces_.open(path("forces.csv"), rec_.forces);
    if (!resume) forces_.append(kForcesHeader);
  }
  if (resume && (sc.output.vtk || sc.output.forces)) {
    // frames written after the checkpoint belong to the abandoned future: drop them
    std::vector<fs::path> later;
    for (fs::directory_iterator it(fs::path(dir_) / "vtk", ec), end; !ec && it != end; it.increment(ec))
      if (frame_of(it->path().filename().string()) >= rec_.frames) later.push_back(it->path());
    for (const auto& p : later) fs::remove(p, ec);
    write_collection(true);
  }
}

double Outputs::next_frame_time() const { return sc_.spec.start_time + static_cast<double>(next_) * sc_.output.every; }

void Outputs::advance_grid(double t, double dt) {
  const double n = std::floor((t + 0.5 * dt - sc_.spec.start_time) / sc_.output.every) + 1.0;
  next_ = std::max(next_ + 1, n < 9e18 ? static_cast<std::int64_t>(n) : std::numeric_limits<std::int64_t>::max());
}

void Outputs::write_frame(const Model& m, const State& st) {
  if (sc_.output.csv) {
    // the particles alive now, by id
    std::string rows;
    const Particles& P = st.particles;
    for (const std::int32_t i : st.index_of_id) {
      if (i < 0) continue;
      const Vec3 &x = P.x[i], &v = P.v[i];
      fmt::format_to(std::back_inserter(rows), "{:.15g},{},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g},{:.15g}", st.time,
                     P.id[i], x.x, x.y, x.z, v.x, v.y, v.z);
      if (P.rotating)
        fmt::format_to(std::back_inserter(rows), ",{:.15g},{:.15g},{:.15g}", P.w[i].x, P.w[i].y, P.w[i].z);
      rows += '\n';
    }
    trajectory_.append(rows);
    const Diagnostics d = diagnostics(m, st);
    std::string row = fmt::format("{:.15g},{:.15g},{:.15g},{:.15g},{},{}", st.time, d.kinetic, d.contact_work,
                                  d.external_work, d.contacts, d.clusters);
    if (m.domain.bounded) row += fmt::format(",{:.15g}", fmt::join(d.stress, ","));
    if (m.domain.shear.on()) row += fmt::format(",{:.15g}", fmt::join(d.kinetic_stress, ","));
    energy_.append(row + "\n");
    std::string groups;
    const auto cl = clusters(m, st);
    for (std::size_t g = 0; g < cl.size(); ++g)
      fmt::format_to(std::back_inserter(groups), "{:.15g},{},{}\n", st.time, g, fmt::join(cl[g], " "));
    clusters_.append(groups);
    rec_.trajectory = trajectory_.size(), rec_.energy = energy_.size(), rec_.clusters = clusters_.size();
    if (has_walls_) walls_.append(walls_rows(m, st)), rec_.walls = walls_.size();
  }
  if (sc_.output.forces) {
    forces_.append(forces_rows(m, st));
    rec_.forces = forces_.size();
  }
  if (sc_.output.vtk || sc_.output.forces) {
    namespace fs = std::filesystem;
    if (sc_.output.vtk) replace_file((fs::path(dir_) / frame_name(rec_.frames)).string(), vtp_frame(m, st));
    if (sc_.output.forces) replace_file((fs::path(dir_) / chain_name(rec_.frames)).string(), chains_vtp(m, st));
    if (sc_.output.vtk && walls_drawn(m)) {
      still_walls_ = still_walls(m);
      moving_walls_ = moving_walls(m);
      // (the still walls' file is written once; a resumed run finds it there)
      std::error_code ec;
      if (still_walls_ && !fs::exists(fs::path(dir_) / kStillWalls, ec))
        replace_file((fs::path(dir_) / kStillWalls).string(), walls_vtp(m, st, -1));
      for (const std::int32_t w : moving_walls_)
        replace_file((fs::path(dir_) / wall_name(w, rec_.frames)).string(), walls_vtp(m, st, w));
    }
    rec_.frame_times.push_back(st.time);
  }
  ++rec_.frames;
  advance_grid(st.time, m.dt);
  write_collection(false);
}

void Outputs::write_collection(bool force) {
  if (!(sc_.output.vtk || sc_.output.forces) || (!force && collection_frames_ == rec_.frame_times.size())) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && collection_frames_ > 0 && now - collection_written_ < std::chrono::seconds(1)) return;
  // part 0 the particles, then the still walls (where there are some), then each moving wall
  std::vector<std::vector<std::pair<double, std::string>>> parts(1 + (still_walls_ ? 1 : 0) + moving_walls_.size());
  std::vector<std::pair<double, std::string>> chains;
  for (std::size_t k = 0; k < rec_.frame_times.size(); ++k) {
    const double t = rec_.frame_times[k];
    const auto frame = static_cast<std::int64_t>(k);
    parts[0].emplace_back(t, frame_name(frame));
    chains.emplace_back(t, chain_name(frame));
    if (still_walls_) parts[1].emplace_back(t, kStillWalls);
    for (std::size_t w = 0; w < moving_walls_.size(); ++w)
      parts[1 + (still_walls_ ? 1 : 0) + w].emplace_back(t, wall_name(moving_walls_[w], frame));
  }
  if (sc_.output.vtk) replace_file((std::filesystem::path(dir_) / "frames.pvd").string(), pvd_collection(parts));
  if (sc_.output.forces) replace_file((std::filesystem::path(dir_) / "chains.pvd").string(), pvd_collection(chains));
  collection_written_ = now;
  collection_frames_ = rec_.frame_times.size();
}

void Outputs::write_events(const Model& m, State& st) {
  if (sc_.output.csv) {
    std::string rows;
    for (const auto& ev : st.events)
      if (ev.type == ContactEvent::Type::End)
        fmt::format_to(std::back_inserter(rows), "{},{},{:.15g},{:.15g},{:.15g}\n", ev.i, partner_name(m, ev.j),
                       ev.begin, ev.time, ev.max_overlap);
    contacts_.append(rows);
    rec_.contacts = contacts_.size();
  }
  core::drain(st.events, core::spike_above(st.particles.size()));  // (what a spike left it given back)
}

void Outputs::write_open_contacts(const Model& m, const State& st) {
  if (!sc_.output.csv) return;
  // by particle ids; a released contact (its end located, the pair not yet eps apart) has its end,
  // a touching one none
  const Contacts& ct = st.contacts;
  const Particles& P = st.particles;
  struct Row {
    std::int64_t i, j;
    std::int32_t k;
  };
  std::vector<Row> open;
  for (std::size_t k = 0; k < ct.capacity(); ++k) {
    if (!ct.is_live(k)) continue;
    std::int64_t a = P.id[ct.i[k]], b = ct.j[k] >= 0 ? P.id[ct.j[k]] : ct.j[k];
    if (b >= 0 && b < a) std::swap(a, b);
    open.push_back({a, b, static_cast<std::int32_t>(k)});
  }
  // pairs by (i, j), then each particle's walls
  std::sort(open.begin(), open.end(), [](const Row& x, const Row& y) {
    const bool wx = x.j < 0, wy = y.j < 0;
    if (wx != wy) return wy;
    return x.i != y.i ? x.i < y.i : (wx ? x.j > y.j : x.j < y.j);
  });
  std::string rows;
  for (const auto& r : open)
    fmt::format_to(std::back_inserter(rows), "{},{},{:.15g},{},{:.15g}\n", r.i, partner_name(m, r.j), ct.t_begin[r.k],
                   ct.touching(r.k) ? std::string() : fmt::format("{:.15g}", ct.t_end[r.k]), ct.largest_overlap(r.k));
  contacts_.append(rows);
}

OutputRecord Outputs::record() const { return rec_; }

}  // namespace fracdem::io
