#pragma once
// The processes of a run: MPI's, where fracdem was built with MPI and launched by mpirun, or this
// process alone. A Session starts MPI (and ends it); a Comm is the group a run's collective
// operations go over, a value passed to what needs it (no global state beyond MPI's own).
// Every operation is collective: every process of the group calls it, in the same order.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/exact_sum.hpp"

namespace fracdem::comm {

class Comm {
 public:
  Comm();  // this process alone
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  /// The sum over processes of each one's exact sum, on every process: exact (the accumulators'
  /// words add as integers), so the same bits however the terms were shared out.
  core::ExactSum sum(const core::ExactSum& mine) const;
  /// The same for several sums at once (in one round), in place.
  void sum(std::vector<core::ExactSum>& mine) const;
  std::int64_t sum(std::int64_t mine) const;
  void sum(std::vector<std::int64_t>& mine) const;  // each element's, in place
  double max(double mine) const;
  void max(std::vector<double>& mine) const;  // each element's, in place
  /// Whether any process says true (an error on one stops all).
  bool any(bool mine) const;
  /// Each flag made nonzero where any process's is (every process gives as many).
  void any(std::vector<std::uint8_t>& flags) const;
  /// Each process's bytes, at the root in rank order (elsewhere: empty).
  std::vector<std::string> gather(const std::string& mine) const;
  /// Each process's bytes for each other (to[r]: for rank r), exchanged: what each sent to this
  /// one, by sender's rank (its own to[rank()] comes back as it was).
  std::vector<std::string> exchange(std::vector<std::string> to) const;
  /// The same where each process knows how many bytes each other sends it (sizes[r], from rank
  /// r): no round to tell them; into `in` (its strings' storage reused), to[rank()] not copied.
  void exchange(const std::vector<std::string>& to, std::vector<std::string>& in,
                const std::vector<std::size_t>& sizes) const;
  /// The root's bytes, on every process.
  std::string broadcast(const std::string& from_root) const;
  void barrier() const;

  struct Handle;  // the MPI communicator (comm.cpp)

 private:
  friend class Session;
  std::shared_ptr<const Handle> handle_;
  int rank_ = 0, size_ = 1;
};

/// MPI for the life of the object, where this process was launched by mpirun (or an equivalent
/// launcher) and fracdem was built with MPI; otherwise nothing, and world() is this process alone.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  const Comm& world() const { return world_; }
  /// The number of processes a launcher started, from its environment (1 if none), whether or not
  /// this build can join them.
  static int launched();
  /// This process's rank among them, from the launcher's environment (0 if none).
  static int launched_rank();
  static bool built_with_mpi();

 private:
  Comm world_;
  [[maybe_unused]] bool started_ = false;  // (MPI's: without it, never set)
};

}  // namespace fracdem::comm
