#pragma once
// The output directory (docs/scenario.md): trajectory.csv, contacts.csv, energy.csv, clusters.csv,
// walls.csv, frames.pvd + vtk/frame_NNNNNN.vtp (+ the walls' vtk/walls[_NNNNNN].vtp); with `forces`, forces.csv and
// chains.pvd + vtk/chains_NNNNNN.vtp. Every file is complete and parseable at any moment: CSV records go out a frame at
// a time in one write, VTK frames and the collection by rename.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "io/files.hpp"
#include "scenario/scenario.hpp"

namespace fracdem::io {

/// What a checkpoint keeps of the outputs so that a resumed run continues them byte for byte.
struct OutputRecord {
  std::int64_t frames = 0;          // frames written
  std::vector<double> frame_times;  // of the VTK frames written, for the collection
  std::uint64_t trajectory = 0, energy = 0, clusters = 0, contacts = 0, forces = 0, walls = 0;  // bytes of each CSV
};

/// Whether a directory holds the outputs a checkpoint's record describes: None of them (a resumed
/// run there branches: fresh files), All (it continues them), or some not (`why` says which).
enum class Holds { None, All, Mismatch };
Holds holds_outputs(const Scenario& sc, const std::string& directory, const OutputRecord& record, std::string& why);

class Outputs {
 public:
  /// Create the files in `directory` (a fresh run: the frames and files of an earlier run there that
  /// this one would not overwrite are removed), or with `resume` reopen them, cut back to the record.
  /// `rotation`: the particles rotate (Model::rotation), and trajectory.csv carries their spin.
  /// `time`, `dt`: where the run starts (a resumed run's frames go on from there at the scenario's
  /// output.every, whatever interval wrote the earlier ones).
  Outputs(const Scenario& sc, const std::string& directory, const OutputRecord* resume, bool rotation, double time,
          double dt);

  /// The next frame's time: the first of start + n every after the last frame (within half a step).
  double next_frame_time() const;
  bool frame_due(const Model& m, const State& st) const { return st.time >= next_frame_time() - 0.5 * m.dt; }
  void write_frame(const Model& m, const State& st);
  /// Ended contacts into contacts.csv; drains the event log.
  void write_events(const Model& m, State& st);
  /// The contacts still open at the end, with an empty end.
  void write_open_contacts(const Model& m, const State& st);
  /// Rewrite frames.pvd (atomically). Frames call this at most once a second of wall time, so
  /// that long runs do not rewrite a growing file per frame; checkpoints and the end force it.
  void write_collection(bool force);
  /// After a frame at time t, the next is the first grid point beyond t + dt / 2.
  void advance_grid(double t, double dt);
  OutputRecord record() const;
  const std::string& directory() const { return dir_; }

 private:
  const Scenario& sc_;
  std::string dir_;
  OutputRecord rec_;
  AppendFile trajectory_, energy_, clusters_, contacts_, forces_, walls_;
  bool has_walls_ = false;                  // walls.csv (the scenario has walls)
  bool still_walls_ = false;                // vtk/walls.vtp: the still walls' surfaces (once drawn)
  std::vector<std::int32_t> moving_walls_;  // the walls drawn per frame (once drawn)
  std::int64_t next_ = 0;                   // the next frame's n on the grid start + n every
  std::chrono::steady_clock::time_point collection_written_{};
  std::size_t collection_frames_ = 0;
};

}  // namespace fracdem::io
