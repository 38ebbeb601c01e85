#pragma once
// A run on several processes (domain/split.hpp): the same files, the same bytes, as on one.
#include "comm/comm.hpp"
#include "run/run.hpp"

namespace fracdem::io {

/// run() on every process of comm (size > 1); the root writes the files. Throws as run() does, the
/// same on every process.
RunResult run_split(const RunOptions& opt, Loaded& l, const comm::Comm& comm);

}  // namespace fracdem::io
