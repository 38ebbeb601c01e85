#pragma once
// Where a run starts: the compiled State, or a checkpoint's with the outputs it recorded.
#include <cmath>
#include <string>

#include "fracdem/state.hpp"
#include "output/output.hpp"
#include "run/run.hpp"

namespace fracdem::io {

struct Start {
  State state;
  OutputRecord record;
  double next_checkpoint = INFINITY;  // s
  // resumed into a directory holding the outputs the checkpoint recorded, the run continues them;
  // into one holding none of them, it branches: fresh files there from the checkpoint's time on
  bool continuing = false;
};

/// The State a run starts from (the compiled one is moved out of l), checked against the scenario
/// and the output directory. Throws InputError.
Start starting_state(const RunOptions& opt, Loaded& l, const std::string& directory);

/// The output directory into result.directory (checked), then starting_state there; the scenario's
/// particle list is freed (the State holds the particles now).
Start start_run(const RunOptions& opt, Loaded& l, RunResult& result);

/// A warning for each inserter that could not place all the particles due by the end of the run
/// (summary.json has the figures too).
void shortfall_warnings(const RunOptions& opt, const Scenario& sc, const Model& m, const State& st,
                        const RunResult& result);

}  // namespace fracdem::io
