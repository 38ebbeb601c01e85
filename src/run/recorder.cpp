#include "run/recorder.hpp"

#include <filesystem>
#include <system_error>

#include "fmt/format.h"
#include "io/diagnostic.hpp"
#include "run/summary.hpp"

namespace fracdem::io {

namespace {

namespace fs = std::filesystem;

// nothing is written before the input is known good; then the directory, made here
const std::string& made(const std::string& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec)
    throw input_error({directory, 0, 0},
                      fmt::format("cannot create the output directory: {} (choose another with -o)", ec.message()));
  return directory;
}

}  // namespace

Recorder::Recorder(const Scenario& sc, const Model& m, const std::string& directory, const OutputRecord* continued,
                   const State& st, std::optional<std::string> resumed_from, double next_checkpoint)
    : sc_(sc),
      m_(m),
      dir_(directory),
      ck_path_((fs::path(directory) / "checkpoint.fdc").string()),
      next_checkpoint_(next_checkpoint),
      last_ck_(resumed_from.value_or(std::string())),
      last_ck_time_(st.time),
      lock_(made(directory)),  // one run at a time per directory
      out_(sc, directory, continued, m.rotation, st.time, m.dt) {
  if (!continued) out_.write_frame(m, st);
}

void Recorder::checkpoint(const State& st) {
  out_.write_collection(true);
  write_checkpoint(ck_path_, m_, st, out_.record(), next_checkpoint_);
  last_ck_ = ck_path_, last_ck_time_ = st.time;
}

void Recorder::save(const std::string& path, const State& st) {
  out_.write_collection(true);
  write_checkpoint(path, m_, st, out_.record(), next_checkpoint_);
}

void Recorder::after_step(State& st) {
  out_.write_events(m_, st);
  if (out_.frame_due(m_, st)) out_.write_frame(m_, st);
  if (st.time >= next_checkpoint_ - 0.5 * m_.dt) {
    next_checkpoint_ += sc_.output.checkpoint_every;
    checkpoint(st);
  }
}

bool Recorder::due(const State& st) const {
  return out_.frame_due(m_, st) || st.time >= next_checkpoint_ - 0.5 * m_.dt;
}

void Recorder::finish(const State& st, const RunResult& r) {
  // after an unstable step the State is the last good one (the failed step left it as it was)
  checkpoint(st);
  if (r.status == RunStatus::Completed) out_.write_open_contacts(m_, st);
  write_summary((fs::path(dir_) / "summary.json").string(), sc_, m_, st, r);
}

std::runtime_error Recorder::failure(const std::runtime_error& e) const {
  return std::runtime_error(
      last_ck_.empty()
          ? fmt::format("{} (every output file holds whole records; no checkpoint was written yet)", e.what())
          : fmt::format("{} (every output file holds whole records; once there is room, --resume {} continues "
                        "from t = {} s)",
                        e.what(), last_ck_, last_ck_time_));
}

}  // namespace fracdem::io
