#pragma once
// One run on one process, stepped on demand: the State, the files kept up after each step (where
// the run writes them) and the counts its summary reports. run() and the Python module both drive
// a run through this, so a run from either writes the same bytes.
#include <optional>
#include <string>
#include <vector>

#include "run/recorder.hpp"
#include "run/run.hpp"
#include "run/start.hpp"

namespace fracdem::io {

class Driver {
 public:
  /// The run from `loaded` (moved in), or from opt.resume. `write`: make the output directory
  /// (opt.output_directory, else the scenario's) and keep the CLI's files there; false: no files.
  /// Throws InputError (the directory, the checkpoint).
  Driver(Loaded loaded, const RunOptions& opt, bool write);
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;

  const Scenario& scenario() const { return l_.scenario; }
  const Model& model() const { return l_.compiled.model; }
  State& state() { return start_.state; }
  const State& state() const { return start_.state; }
  RunResult& result() { return result_; }
  const RunResult& result() const { return result_; }
  bool writes() const { return rec_.has_value(); }
  /// The run's own checkpoint, where it writes files.
  const std::string& checkpoint_path() const { return rec_->checkpoint_path(); }
  /// Where the scenario's run ends: time.end reached (within half a step).
  bool ended() const { return start_.state.time >= l_.scenario.end_time - 0.5 * model().dt; }

  /// One step, then the files. The step's begin and end events are appended to `events` first,
  /// where given (the files then drain the State's log; without files it is cleared). Throws
  /// UnstableError (the State as it was) or LeftDomainError (the step whole) with result() saying
  /// so, and std::runtime_error for a write that failed (saying what the user still has). The
  /// caller times its loop (result().loop_seconds: the summary's wall time).
  void step(std::vector<ContactEvent>* events = nullptr);
  /// The end of the run: its last checkpoint, the open contacts of a completed run and
  /// summary.json, where it writes files. Once; stepping after it is refused (std::logic_error).
  void finish();
  bool finished() const { return finished_; }
  /// A checkpoint at `path` the run can go on from (with the outputs' record, where it writes them).
  void save(const std::string& path);

 private:
  Loaded l_;
  RunResult result_;
  Start start_;
  std::optional<Recorder> rec_;
  bool finished_ = false;
};

}  // namespace fracdem::io
