#include "io/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "fmt/format.h"
#include "fracdem/version.hpp"
#include "io/checkpoint.hpp"
#include "io/files.hpp"
#include "io/json.hpp"
#include "io/output.hpp"

namespace fracdem::io {

std::int64_t due_by(const Model& m, const Inserter& in, double t) {
  const double tol = 1e-9 * m.dt, ahead = t + tol - in.start;
  if (ahead < 0.0) return 0;
  // a first guess from the rate, then the inserter's own test (due(k) <= t + tol) decides
  auto n = static_cast<std::int64_t>(std::min(std::floor(ahead * in.rate) + 1.0, static_cast<double>(in.count)));
  while (n > 0 && in.due(n - 1) > t + tol) --n;
  while (n < in.count && in.due(n) <= t + tol) ++n;
  return n;
}

double work_to_come(const Model& m, const State& st, double end) {
  const double steps = std::max(0.0, (end - st.time) / m.dt), now = static_cast<double>(st.particles.size());
  if (m.inserters.empty()) return steps * now;
  constexpr int kSamples = 32;
  double sum = 0.0;
  for (int q = 0; q < kSamples; ++q) {
    const double t = st.time + (q + 0.5) / kSamples * (end - st.time);
    double n = now;
    for (std::size_t k = 0; k < m.inserters.size(); ++k)
      n += static_cast<double>(std::max<std::int64_t>(0, due_by(m, m.inserters[k], t) - st.inserted[k]));
    sum += n;
  }
  return steps * sum / kSamples;
}

namespace {

// numbers for JSON, the names of those that are not finite (null) noted
struct JsonNumbers {
  std::vector<std::string> nonfinite;
  std::string operator()(const char* name, double v, int digits = 17) {
    if (!std::isfinite(v)) nonfinite.emplace_back(name);
    return json_number(v, digits);
  }
};

void write_summary(const std::string& path, const Scenario& sc, const Model& m, const State& st, const RunResult& r) {
  const Diagnostics d = diagnostics(m, st);
  std::int64_t inserted = 0;
  for (auto k : st.inserted) inserted += k;
  std::string inserts;
  for (std::size_t k = 0; k < m.inserters.size(); ++k)
    inserts += fmt::format("{}{{\"due\": {}, \"placed\": {}}}", k ? ", " : "", due_by(m, m.inserters[k], r.inserted_by),
                           st.inserted[k]);
  const double psps = r.loop_seconds > 0 ? r.particle_steps / r.loop_seconds : 0.0;
  const char* status = r.status == RunStatus::Completed     ? "completed"
                       : r.status == RunStatus::Interrupted ? "interrupted"
                       : r.status == RunStatus::LeftDomain  ? "left_domain"
                                                            : "unstable";
  JsonNumbers num;
  const std::string kinetic = num("kinetic_energy", d.kinetic), error = num("energy_balance_error", d.energy_error),
                    relative = num("energy_balance_error_relative",
                                   d.energy_scale > 0.0 ? d.energy_error / d.energy_scale : 0.0, 6);
  std::string message = r.message;
  if (!num.nonfinite.empty())
    message += fmt::format("{}{} not finite (null here): the run's values overflowed", message.empty() ? "" : "; ",
                           fmt::join(num.nonfinite, ", "));
  const std::string json = fmt::format(
      "{{\n"
      "  \"name\": {},\n"
      "  \"fracdem_version\": \"{}\",\n"
      "  \"status\": \"{}\",\n"
      "  \"message\": {},\n"
      "  \"particles\": {},\n"
      "  \"particles_inserted\": {},\n"
      "  \"particles_removed\": {},\n"
      "  \"inserts\": [{}],\n"
      "  \"dimension\": {},\n"
      "  \"time\": {:.17g},\n"
      "  \"steps\": {},\n"
      "  \"steps_this_run\": {},\n"
      "  \"wall_seconds\": {:.6f},\n"
      "  \"particle_steps_per_second\": {:.6g},\n"
      "  \"contacts_begun\": {},\n"
      "  \"contacts_ended\": {},\n"
      "  \"contacts_open\": {},\n"
      "  \"kinetic_energy\": {},\n"
      "  \"energy_balance_error\": {},\n"
      "  \"energy_balance_error_relative\": {}\n"
      "}}\n",
      json_string(sc.name), kVersion, status, json_string(message), st.particles.size(), inserted, st.particles_removed,
      inserts, m.dim, st.time, st.step, r.steps, r.loop_seconds, psps, st.contacts_begun, st.contacts_ended,
      st.contacts.size(), kinetic, error, relative);
  replace_file(path, json);
}

// contacts touching now (the progress line: no need for the full diagnostics' clusters)
std::int64_t touching(const State& st) {
  std::int64_t n = 0;
  const Contacts& ct = st.contacts;
  for (std::size_t k = 0; k < ct.capacity(); ++k) n += ct.is_live(k) && ct.touching(k);
  return n;
}

// What an inserter will do, where the scenario tells: particles due after time.end, or a region
// with no free place at the start (full, or behind a wall), would place fewer than asked.
void insert_warnings(const Scenario& sc, const Compiled& c, std::vector<Problem>& out) {
  const Model& m = c.model;
  const State& st = c.state;
  for (std::size_t k = 0; k < m.inserters.size(); ++k) {
    const Inserter& in = m.inserters[k];
    const std::string where = fmt::format("insert[{}]", k);
    const std::int64_t due = due_by(m, in, sc.end_time);
    if (due == 0)
      out.push_back({where + ".start", fmt::format("{} starts at {} s, after time.end ({} s): it places nothing", where,
                                                   in.start, sc.end_time)});
    else if (due < in.count)
      out.push_back({where + ".count", fmt::format("{} of {}'s {} particles are due by time.end ({} s, at {} per "
                                                   "second from {} s)",
                                                   due, where, in.count, sc.end_time, in.rate, in.start)});
    // a free place for its smallest particle among the particles there at the start
    const int tries = static_cast<int>(std::min<std::int64_t>(10 * std::int64_t{in.attempts}, 100000));
    const bool free = insertion_room(m, st, k, tries);
    if (!free && due > 0)
      out.push_back({where + ".region", fmt::format("{}'s region has no free place at the start ({} random places "
                                                    "tried: it is full of particles, or behind a wall); it places "
                                                    "particles only once room appears",
                                                    where, tries)});
  }
}

}  // namespace

Loaded load_and_compile(const std::string& path, const std::function<void(const Diagnostic&)>& warning) {
  // one pass: the reader's problems, then those the Spec's checks find in the fields the reader
  // did not already flag (a field it could not read would only be reported again, worse)
  Parsed parsed = load_scenario_partial(path);
  InputError e{parsed.errors};
  Loaded l{std::move(parsed.scenario), {}};
  if (!parsed.fatal) {
    l.compiled = compile(l.scenario.spec);
    const auto flagged = [&](const std::string& where) {
      for (const auto& f : parsed.flagged)
        if (where.compare(0, f.size(), f) == 0 &&
            (where.size() == f.size() || where[f.size()] == '.' || where[f.size()] == '['))
          return true;
      return false;
    };
    for (const auto& p : l.compiled.problems)
      if (!flagged(p.where)) e.diagnostics.push_back({l.scenario.locate(p.where), p.what});
  }
  if (e.diagnostics.size() > kMaxProblems + 1) {
    // a file wrong throughout: the first few say it (a particle file's own count of the rest is the 21st)
    const std::size_t all = e.diagnostics.size();
    e.diagnostics.resize(kMaxProblems);
    e.diagnostics.push_back({{path, 0, 0},
                             fmt::format("{} more problem{} ({} in all); the first {} are listed", all - kMaxProblems,
                                         all - kMaxProblems == 1 ? "" : "s", all, kMaxProblems)});
  }
  if (!e.diagnostics.empty()) throw e;
  insert_warnings(l.scenario, l.compiled, l.compiled.warnings);
  if (warning)
    for (const auto& w : l.compiled.warnings) warning({l.scenario.locate(w.where), w.what});
  return l;
}

RunResult run(const RunOptions& opt) {
  Loaded l = load_and_compile(opt.scenario, opt.warning);
  l.compiled.model.threads = std::max(1, opt.threads);
  const Scenario& sc = l.scenario;
  const Model& m = l.compiled.model;
  RunResult result;
  result.directory = opt.output_directory.value_or(sc.output.directory);
  if (result.directory.empty())
    throw input_error({"-o", 0, 0}, "the output directory is empty: give a directory (out/run1, say)");
  namespace fs = std::filesystem;
  const std::string ck_path = (fs::path(result.directory) / "checkpoint.fdc").string();

  // the state: fresh, or from the checkpoint
  State st;
  OutputRecord record;
  double next_checkpoint = sc.output.checkpoint_every > 0 ? m.start_time + sc.output.checkpoint_every : INFINITY;
  const bool resuming = opt.resume.has_value();
  // resumed into a directory holding the outputs the checkpoint recorded, the run continues them;
  // into one holding none of them, it branches: fresh files there from the checkpoint's time on
  bool continuing = false;
  if (resuming) {
    Checkpoint ck = read_checkpoint(*opt.resume, m);
    st = std::move(ck.state);
    record = ck.output;
    if (sc.output.checkpoint_every > 0) next_checkpoint = ck.next_checkpoint;
    if (sc.end_time < st.time - 0.5 * m.dt)
      throw input_error(sc.locate("time.end"),
                        fmt::format("time.end is {} s, before the time of the checkpoint {} ({} s): a resumed run goes "
                                    "forward from it; give a time.end after {} s",
                                    sc.end_time, *opt.resume, st.time, st.time));
    std::string why;
    const Holds h = holds_outputs(sc, result.directory, record, why);
    if (h == Holds::Mismatch)
      throw input_error({result.directory, 0, 0},
                        fmt::format("these are not the outputs the checkpoint {} continues ({}): resume into the "
                                    "directory of the run that wrote it, or into a new one to branch from it",
                                    *opt.resume, why));
    continuing = h == Holds::All;
  } else {
    st = std::move(l.compiled.state);
  }
  // the scenario's particle list has done its work (the State holds the particles now)
  std::vector<ParticleSpec>().swap(l.scenario.spec.particles);
  // nothing is written before the input is known good; then one run at a time per directory
  std::error_code ec;
  fs::create_directories(result.directory, ec);
  if (ec)
    throw input_error({result.directory, 0, 0},
                      fmt::format("cannot create the output directory: {} (choose another with -o)", ec.message()));
  const DirectoryLock lock(result.directory);
  Outputs out(sc, result.directory, continuing ? &record : nullptr, m.rotation, st.time, m.dt);
  if (!continuing) out.write_frame(m, st);

  // the last checkpoint the run can go on from: the one it was resumed from, then its own
  std::string last_ck = resuming ? *opt.resume : std::string();
  double last_ck_time = st.time;
  const auto checkpoint = [&]() {
    out.write_collection(true);
    write_checkpoint(ck_path, m, st, out.record(), next_checkpoint);
    last_ck = ck_path, last_ck_time = st.time;
  };
  // a write that fails (a full disk) leaves every file whole: say what the user still has
  const auto write_failure = [&](const std::runtime_error& e) {
    return std::runtime_error(
        last_ck.empty()
            ? fmt::format("{} (every output file holds whole records; no checkpoint was written yet)", e.what())
            : fmt::format("{} (every output file holds whole records; once there is room, --resume {} continues "
                          "from t = {} s)",
                          e.what(), last_ck, last_ck_time));
  };
  const double end = sc.end_time;
  const auto t_begin = std::chrono::steady_clock::now();
  Progress pr{st.time, m.start_time, end, 0.0, 0, st.particles.size(), 0};
  try {
    // the last step ends within half a step of time.end
    while (st.time < end - 0.5 * m.dt) {
      step(m, st);
      ++result.steps;
      result.particle_steps += static_cast<double>(st.particles.size());
      out.write_events(m, st);
      if (out.frame_due(m, st)) out.write_frame(m, st);
      if (st.time >= next_checkpoint - 0.5 * m.dt) {
        next_checkpoint += sc.output.checkpoint_every;
        checkpoint();
      }
      if (opt.progress && result.steps % 256 == 0) {
        pr.time = st.time, pr.steps = result.steps;
        pr.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
        pr.contacts = touching(st);
        pr.particles = st.particles.size();
        pr.particle_steps = result.particle_steps;
        pr.particle_steps_to_come = work_to_come(m, st, end);
        opt.progress(pr);
      }
      if (opt.interrupt && opt.interrupt->load()) {
        result.status = RunStatus::Interrupted;
        result.message = fmt::format("interrupted at t = {} s; resume with --resume {}", st.time, ck_path);
        break;
      }
    }
  } catch (const UnstableError& e) {
    result.status = RunStatus::Unstable;
    result.message = e.what();
  } catch (const LeftDomainError& e) {
    ++result.steps;  // the step it left in is whole (and in the checkpoint)
    result.particle_steps += static_cast<double>(st.particles.size());
    result.status = RunStatus::LeftDomain;
    result.message = e.what();
  } catch (const std::runtime_error& e) {
    throw write_failure(e);
  }
  result.loop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
  // (a particle that left the domain stopped its step before that step's insertions)
  result.inserted_by = result.status == RunStatus::LeftDomain ? st.time - m.dt : st.time;
  try {
    // the checkpoint first: it records the outputs before the open contacts' rows. After an
    // unstable step the State is the last good one (the failed step left it as it was)
    checkpoint();
    if (result.status == RunStatus::Completed) out.write_open_contacts(m, st);
    write_summary((fs::path(result.directory) / "summary.json").string(), sc, m, st, result);
  } catch (const std::runtime_error& e) {
    throw write_failure(e);
  }
  if (opt.progress) {
    pr.time = st.time, pr.steps = result.steps, pr.loop_seconds = result.loop_seconds;
    pr.contacts = touching(st);
    pr.particle_steps = result.particle_steps, pr.particle_steps_to_come = 0.0;
    opt.progress(pr);
  }
  // inserters that could not place all that was due (summary.json has the figures too)
  for (std::size_t k = 0; k < m.inserters.size() && opt.warning; ++k)
    if (const std::int64_t due = due_by(m, m.inserters[k], result.inserted_by); st.inserted[k] < due)
      opt.warning({sc.locate(fmt::format("insert[{}]", k)),
                   fmt::format("insert[{}] placed {} of the {} particles due by t = {} s: its region had no free "
                               "place for the rest (a larger region, a lower rate, or more attempts)",
                               k, st.inserted[k], due, result.inserted_by)});
  return result;
}

}  // namespace fracdem::io
