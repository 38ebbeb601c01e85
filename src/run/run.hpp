#pragma once
// A whole run from a scenario file: load, compile, step to time.end writing the outputs and
// checkpoints, resume from a checkpoint, stop cleanly when asked (Ctrl-C). The CLI is a thin
// layer over this.
#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "comm/comm.hpp"
#include "fracdem/simulation.hpp"
#include "io/diagnostic.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::io {

struct Progress {
  double time = 0.0, start = 0.0, end = 0.0;  // s (simulated)
  double loop_seconds = 0.0;                  // wall time in the stepping loop so far
  std::int64_t steps = 0;                     // steps taken in this run
  std::size_t particles = 0;
  std::int64_t contacts = 0;            // touching now
  double particle_steps = 0.0;          // particles in the run summed over the steps so far
  double particle_steps_to_come = 0.0;  // the same to come (particles still to be inserted included)
};

struct RunOptions {
  std::string scenario;
  std::optional<std::string> output_directory;  // overrides output.directory
  std::optional<std::string> resume;            // a checkpoint to continue
  int threads = 1;
  std::function<void(const Progress&)> progress;   // called every few hundred steps
  std::function<void(const Diagnostic&)> warning;  // compile warnings
  const std::atomic<bool>* interrupt = nullptr;    // set asynchronously: checkpoint and stop
  // the processes to run on (every one calls run with the same options; the root writes the
  // files and calls progress); null: this one alone
  const comm::Comm* comm = nullptr;
};

enum class RunStatus { Completed, Interrupted, Unstable, LeftDomain };

struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;    // why it stopped, for Unstable and LeftDomain
  std::string directory;  // the outputs
  std::int64_t steps = 0;
  double particle_steps = 0.0;  // particles in the run, summed over the steps
  double loop_seconds = 0.0;
  double inserted_by = 0.0;  // s: the inserters have placed what they could of the particles due by then
  int ranks = 1;             // the processes it ran on
  // on several: how often the split was made; the root's seconds in the steps' exchanges and
  // agreements (waiting for the others included) and in making the split; bytes all sent
  std::int64_t splits = 0;
  double step_communication_seconds = 0.0, split_seconds = 0.0;
  double communication_bytes = 0.0;
  // the most loaded process's load over the mean, averaged over the splits; how often the bricks
  // were re-cut (rebalance)
  double load_imbalance = 1.0;
  std::int64_t rebalances = 0;
};

struct Loaded {
  Scenario scenario;
  Compiled compiled;
};
/// Load and compile a scenario; throws InputError with every problem located in the file (at most
/// kMaxProblems of them, then a count of the rest).
Loaded load_and_compile(const std::string& path, const std::function<void(const Diagnostic&)>& warning = {});
/// The same from a scenario already parsed (from text: parse_scenario_partial), `path` naming it.
Loaded compile_parsed(Parsed parsed, const std::string& path, const std::function<void(const Diagnostic&)>& warning = {});

/// How many of an inserter's particles are due by time t (placed, or waiting for room).
std::int64_t due_by(const Model& m, const Inserter& in, double t);

/// The particle-steps still to come from the State to time `end`: the particles in the run now and
/// those the inserters add as they fall due (removals cannot be foreseen), over the steps left.
double work_to_come(const Model& m, const State& st, double end);

/// Run it. Throws InputError for bad input (scenario, checkpoint), std::runtime_error for I/O.
RunResult run(const RunOptions& options);

}  // namespace fracdem::io
