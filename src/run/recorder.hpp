#pragma once
// The run's files as the driver sees them: one object that makes and locks the output directory,
// opens the outputs (fresh, or continuing those a checkpoint recorded), keeps them up after each
// step (ended contacts, frames, checkpoints when due) and finishes them (the last checkpoint, the
// open contacts, summary.json).
#include <optional>
#include <stdexcept>
#include <string>

#include "checkpoint/checkpoint.hpp"
#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "io/files.hpp"
#include "output/output.hpp"
#include "run/run.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::io {

class Recorder {
 public:
  /// Throws InputError when the directory cannot be made or another run holds it. `continued`: the
  /// record of the outputs to go on with, or null for fresh files (with the first frame written).
  /// `resumed_from`: the checkpoint the run goes on from, if any; `next_checkpoint`: when the next is due (s).
  Recorder(const Scenario& sc, const Model& m, const std::string& directory, const OutputRecord* continued,
           const State& st, std::optional<std::string> resumed_from, double next_checkpoint);

  /// After a step: its ended contacts, then a frame and a checkpoint where due.
  void after_step(State& st);
  /// Whether after_step would write a frame or a checkpoint at the State's time.
  bool due(const State& st) const;
  /// The State's logged begins and ends into contacts.csv (the log drained), nothing else.
  void write_events(State& st) { out_.write_events(m_, st); }
  /// The end of the run: the checkpoint first (it records the outputs before the open contacts'
  /// rows), the open contacts of a completed run, then summary.json.
  void finish(const State& st, const RunResult& r);
  /// A write that failed (a full disk) leaves every file whole: the error, saying what the user still has.
  std::runtime_error failure(const std::runtime_error& e) const;
  const std::string& checkpoint_path() const { return ck_path_; }
  /// A checkpoint at `path` besides the run's own (the outputs' record in it, the collection
  /// rewritten first so that a run resumed from it continues the files).
  void save(const std::string& path, const State& st);

 private:
  void checkpoint(const State& st);

  const Scenario& sc_;
  const Model& m_;
  std::string dir_, ck_path_;
  double next_checkpoint_;
  // the last checkpoint the run can go on from: the one it was resumed from, then its own
  std::string last_ck_;
  double last_ck_time_;
  DirectoryLock lock_;
  Outputs out_;
};

}  // namespace fracdem::io
