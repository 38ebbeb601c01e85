#pragma once
// The output directory (docs/scenario.md): trajectory.csv, contacts.csv, energy.csv, clusters.csv,
// frames.pvd + vtk/frame_NNNNNN.vtp; with `forces`, forces.csv and chains.pvd + vtk/chains_NNNNNN.vtp. Every file is
// complete and parseable at any moment: CSV records go out a frame at a time in one write, VTK frames and the
// collection by rename.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "fracdem/model.hpp"
#include "fracdem/state.hpp"
#include "io/files.hpp"
#include "io/scenario.hpp"

namespace fracdem::io {

/// What a checkpoint keeps of the outputs so that a resumed run continues them byte for byte.
struct OutputRecord {
  std::int64_t frames = 0;          // frames written
  std::vector<double> frame_times;  // of the VTK frames written, for the collection
  std::uint64_t trajectory = 0, energy = 0, clusters = 0, contacts = 0, forces = 0;  // bytes of each CSV
};

class Outputs {
 public:
  /// Create (or, with `resume`, reopen and cut back to the record) the files in `directory`.
  /// `rotation`: the particles rotate (Model::rotation), and trajectory.csv carries their spin.
  Outputs(const Scenario& sc, const std::string& directory, const OutputRecord* resume, bool rotation = false);

  /// The next frame's time: start + frames * every.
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
  OutputRecord record() const;
  const std::string& directory() const { return dir_; }

 private:
  const Scenario& sc_;
  std::string dir_;
  OutputRecord rec_;
  AppendFile trajectory_, energy_, clusters_, contacts_, forces_;
  std::chrono::steady_clock::time_point collection_written_{};
  std::size_t collection_frames_ = 0;
};

}  // namespace fracdem::io
