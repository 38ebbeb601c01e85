// A run on several processes (run/split_run.hpp). Every process reads the scenario (and the
// checkpoint) and compiles the whole State, keeps its share of it, and steps; at a frame, a
// checkpoint and the end the root gathers the whole State and writes it with the same writers as
// a run on one process. What the root alone can fail at (the directory, a write) is said to all.
#include "run/split_run.hpp"

#include <chrono>
#include <optional>

#include "domain/bricks.hpp"
#include "domain/split.hpp"
#include "fmt/format.h"
#include "run/recorder.hpp"
#include "run/start.hpp"

namespace fracdem::io {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::int64_t kEventsEvery = 64;  // steps between two writes of contacts.csv

// what the root did, said to every process: nothing, or the error it threw (an InputError's first
// diagnostic, located, or another's message), thrown again on each
template <class F>
void on_root(const comm::Comm& comm, F&& f) {
  std::string said;
  if (comm.root()) {
    try {
      f();
    } catch (const InputError& e) {
      const Diagnostic d = e.diagnostics.empty() ? Diagnostic{{}, "bad input"} : e.diagnostics[0];
      said = fmt::format("I{}\n{}\n{}\n{}", d.where.file, d.where.line, d.where.column, d.message);
    } catch (const std::exception& e) {
      said = std::string("R") + e.what();
    }
  }
  said = comm.broadcast(said);
  if (said.empty()) return;
  if (said[0] == 'R') throw std::runtime_error(said.substr(1));
  std::vector<std::string> part(4);
  std::size_t at = 1;
  for (int q = 0; q < 3; ++q) {
    const std::size_t nl = said.find('\n', at);
    part[q] = said.substr(at, nl - at), at = nl + 1;
  }
  part[3] = said.substr(at);
  throw input_error({part[0], std::stoi(part[1]), std::stoi(part[2])}, part[3]);
}

}  // namespace

RunResult run_split(const RunOptions& opt, Loaded& l, const comm::Comm& comm) {
  const Scenario& sc = l.scenario;
  const Model& m = l.compiled.model;
  if (const auto why = domain::split_refusal(m)) throw input_error(sc.locate(why->where), why->what);
  RunResult result;
  result.ranks = comm.size();
  Start start = start_run(opt, l, result);
  State& st = start.state;
  std::string why;
  const auto bricks = domain::bricks_for(m, st.particles.x, comm.size(), m.decomposition, why);
  if (!bricks)
    throw input_error(sc.locate("decomposition"), why + ": give counts whose product is the number of processes");
  std::optional<Recorder> rec;
  on_root(comm, [&] {
    rec.emplace(sc, m, result.directory, start.continuing ? &start.record : nullptr, st, opt.resume,
                start.next_checkpoint);
  });
  domain::Split split(comm, *bricks);
  split.start(m, st);
  const auto particles = static_cast<double>(split.particles(st));
  const bool progress = comm.broadcast(comm.root() && opt.progress ? "1" : "") == "1";
  Progress pr{st.time, m.start_time, sc.end_time, 0.0, 0, static_cast<std::size_t>(particles), 0};
  const auto t_begin = Clock::now();
  const auto report = [&](bool done) {
    pr.time = st.time, pr.steps = result.steps;
    pr.loop_seconds = std::chrono::duration<double>(Clock::now() - t_begin).count();
    pr.contacts = split.touching(st);
    pr.particle_steps = result.particle_steps;
    pr.particle_steps_to_come = done ? 0.0 : particles * std::max(0.0, (sc.end_time - st.time) / m.dt);
    if (comm.root() && opt.progress) opt.progress(pr);
  };
  const auto failure = [&](const std::runtime_error& e) {
    return rec ? rec->failure(e) : std::runtime_error(e.what());
  };
  try {
    while (st.time < sc.end_time - 0.5 * m.dt) {
      split.step(m, st);
      ++result.steps;
      result.particle_steps += particles;
      // the root's word: a frame or checkpoint is due (1), an interrupt came (2)
      char word = 0;
      if (comm.root())
        word = static_cast<char>((rec->due(st) ? 1 : 0) | (opt.interrupt && opt.interrupt->load() ? 2 : 0));
      word = comm.broadcast(std::string(1, word))[0];
      if (word & 1) {
        State whole = split.gather(m, st);
        try {
          on_root(comm, [&] { rec->after_step(whole); });
        } catch (const std::runtime_error& e) {
          throw failure(e);
        }
      }
      if (!(word & 1) && result.steps % kEventsEvery == 0) {
        // the ended contacts so far into contacts.csv (the processes keep no long log)
        State events;
        events.events = split.gather_events();
        try {
          on_root(comm, [&] { rec->write_events(events); });
        } catch (const std::runtime_error& e) {
          throw failure(e);
        }
      }
      if (progress && result.steps % 256 == 0) report(false);
      if (word & 2) {
        result.status = RunStatus::Interrupted;
        result.message = fmt::format("interrupted at t = {} s; resume with --resume {}", st.time,
                                     rec ? rec->checkpoint_path() : std::string("checkpoint.fdc"));
        break;
      }
    }
  } catch (const UnstableError& e) {
    result.status = RunStatus::Unstable;
    result.message = e.what();
  } catch (const LeftDomainError& e) {
    ++result.steps;
    result.particle_steps += particles;
    result.status = RunStatus::LeftDomain;
    result.message = e.what();
  }
  result.loop_seconds = std::chrono::duration<double>(Clock::now() - t_begin).count();
  const domain::Split::Traffic traffic = split.traffic(st);
  result.splits = traffic.splits;
  result.load_imbalance = traffic.measured > 0 ? traffic.imbalance / static_cast<double>(traffic.measured) : 1.0;
  result.rebalances = traffic.rebalances;
  result.step_communication_seconds = traffic.step_seconds, result.split_seconds = traffic.split_seconds;
  result.communication_bytes = static_cast<double>(comm.sum(traffic.step_bytes + traffic.split_bytes));
  result.inserted_by = result.status == RunStatus::LeftDomain ? st.time - m.dt : st.time;
  // the events of the steps gone, then the State with those a step that stopped the run logged
  State whole = split.gather(m, st);
  split.keep_events(st);
  try {
    on_root(comm, [&] { rec->write_events(whole); });
    whole = split.gather(m, st);
    on_root(comm, [&] { rec->finish(whole, result); });
  } catch (const std::runtime_error& e) {
    throw failure(e);
  }
  if (progress) report(true);
  shortfall_warnings(opt, sc, m, st, result);
  return result;
}

}  // namespace fracdem::io
