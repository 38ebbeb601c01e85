#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "checkpoint/checkpoint.hpp"
#include "fmt/format.h"
#include "output/output.hpp"
#include "run/driver.hpp"
#include "run/split_run.hpp"
#include "run/start.hpp"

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

Start starting_state(const RunOptions& opt, Loaded& l, const std::string& directory) {
  const Scenario& sc = l.scenario;
  const Model& m = l.compiled.model;
  Start s;
  s.next_checkpoint = sc.output.checkpoint_every > 0 ? m.start_time + sc.output.checkpoint_every : INFINITY;
  if (!opt.resume) {
    s.state = std::move(l.compiled.state);
    return s;
  }
  Checkpoint ck = read_checkpoint(*opt.resume, m);
  s.state = std::move(ck.state);
  s.record = ck.output;
  const State& st = s.state;
  if (sc.output.checkpoint_every > 0) s.next_checkpoint = ck.next_checkpoint;
  if (sc.end_time < st.time - 0.5 * m.dt)
    throw input_error(sc.locate("time.end"),
                      fmt::format("time.end is {} s, before the time of the checkpoint {} ({} s): a resumed run goes "
                                  "forward from it; give a time.end after {} s",
                                  sc.end_time, *opt.resume, st.time, st.time));
  if (directory.empty()) return s;  // a run that writes no files: nothing to continue
  std::string why;
  const Holds h = holds_outputs(sc, directory, s.record, why);
  if (h == Holds::Mismatch)
    throw input_error({directory, 0, 0},
                      fmt::format("these are not the outputs the checkpoint {} continues ({}): resume into the "
                                  "directory of the run that wrote it, or into a new one to branch from it",
                                  *opt.resume, why));
  s.continuing = h == Holds::All;
  return s;
}

Start start_run(const RunOptions& opt, Loaded& l, RunResult& result) {
  result.directory = opt.output_directory.value_or(l.scenario.output.directory);
  if (result.directory.empty())
    throw input_error({"-o", 0, 0}, "the output directory is empty: give a directory (out/run1, say)");
  Start start = starting_state(opt, l, result.directory);
  // the scenario's particle list has done its work (the State holds the particles now)
  std::vector<ParticleSpec>().swap(l.scenario.spec.particles);
  return start;
}

namespace {

using Clock = std::chrono::steady_clock;

void report(const RunOptions& opt, Progress& pr, const Model& m, const State& st, const RunResult& result,
            Clock::time_point t_begin, double end) {
  pr.time = st.time, pr.steps = result.steps;
  pr.loop_seconds = std::chrono::duration<double>(Clock::now() - t_begin).count();
  pr.contacts = touching(st);
  pr.particles = st.particles.size();
  pr.particle_steps = result.particle_steps;
  pr.particle_steps_to_come = work_to_come(m, st, end);
  opt.progress(pr);
}

// Step to time.end, or until interrupted or stopped by an unstable step or a particle that left the
// domain; the files kept up after each step. The status and the counts go into the driver's result.
void step_to_end(const RunOptions& opt, Driver& d, Progress& pr) {
  const auto t_begin = Clock::now();
  RunResult& result = d.result();
  const double end = d.scenario().end_time;
  try {
    while (!d.ended()) {
      d.step();
      if (opt.progress && result.steps % 256 == 0) report(opt, pr, d.model(), d.state(), result, t_begin, end);
      if (opt.interrupt && opt.interrupt->load()) {
        result.status = RunStatus::Interrupted;
        result.message =
            fmt::format("interrupted at t = {} s; resume with --resume {}", d.state().time, d.checkpoint_path());
        break;
      }
    }
  } catch (const UnstableError&) {
  } catch (const LeftDomainError&) {
  }
  result.loop_seconds = std::chrono::duration<double>(Clock::now() - t_begin).count();
}

// the progress line's last word: the whole run
void report_end(const RunOptions& opt, Progress& pr, const State& st, const RunResult& result) {
  if (!opt.progress) return;
  pr.time = st.time, pr.steps = result.steps, pr.loop_seconds = result.loop_seconds;
  pr.contacts = touching(st);
  pr.particle_steps = result.particle_steps, pr.particle_steps_to_come = 0.0;
  opt.progress(pr);
}

}  // namespace

void shortfall_warnings(const RunOptions& opt, const Scenario& sc, const Model& m, const State& st,
                        const RunResult& result) {
  for (std::size_t k = 0; k < m.inserters.size() && opt.warning; ++k)
    if (const std::int64_t due = due_by(m, m.inserters[k], result.inserted_by); st.inserted[k] < due)
      opt.warning({sc.locate(fmt::format("insert[{}]", k)),
                   fmt::format("insert[{}] placed {} of the {} particles due by t = {} s: its region had no free "
                               "place for the rest (a larger region, a lower rate, or more attempts)",
                               k, st.inserted[k], due, result.inserted_by)});
}

Loaded load_and_compile(const std::string& path, const std::function<void(const Diagnostic&)>& warning) {
  return compile_parsed(load_scenario_partial(path), path, warning);
}

Loaded compile_parsed(Parsed parsed, const std::string& path, const std::function<void(const Diagnostic&)>& warning) {
  // one pass: the reader's problems, then those the Spec's checks find in the fields the reader
  // did not already flag (a field it could not read would only be reported again, worse)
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
      if (!flagged(p.where)) e.diagnostics.push_back({l.scenario.locate(p.where), p.what, p.where});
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
  if (opt.comm && opt.comm->size() > 1) return run_split(opt, l, *opt.comm);
  Driver d(std::move(l), opt, true);
  const State& st = d.state();
  Progress pr{st.time, d.model().start_time, d.scenario().end_time, 0.0, 0, st.particles.size(), 0};
  step_to_end(opt, d, pr);
  d.finish();
  report_end(opt, pr, st, d.result());
  shortfall_warnings(opt, d.scenario(), d.model(), st, d.result());
  return d.result();
}

}  // namespace fracdem::io
