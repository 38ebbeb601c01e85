#pragma once
// The Python module's Simulation: a run (io::Driver) stepped from Python, with read-only numpy
// views of the particles' arrays that never dangle (docs/python.md, "Views").
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "run/driver.hpp"

namespace fracdem::python {

namespace py = pybind11;

/// The storage a generation of views points at. While `detached` is false the State owns it (the
/// views alias the State's arrays); detached, the views' owners hold it here. Rows that moved in
/// memory (a sort, an insertion, a removal) make the generation invalid: its arrays are filled
/// with NaN (ids with -1) and a new generation begins.
struct Layout {
  std::vector<Vec3> x, v, f, w;
  std::vector<double> radius, mass;
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> material;
  bool detached = false;
};

enum class Field { Position, Velocity, Force, Spin, Radius, Mass, Id, Material };

class Simulation {
 public:
  /// `output`: the directory to write the CLI's files in (the scenario's own where `write` and no
  /// directory); `resume`: a checkpoint to go on from.
  Simulation(io::Loaded loaded, bool write, std::optional<std::string> output, std::optional<std::string> resume,
             int threads, bool keep_events);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// The run, for a reader (refused while another thread steps it).
  io::Driver& driver() {
    check_idle();
    return *d_;
  }
  const Model& model() const { return d_->model(); }
  /// The State, for a reader (refused while another thread steps it).
  const State& state() const {
    check_idle();
    return d_->state();
  }

  /// A read-only view of one of the particles' arrays (None for spins where nothing rotates).
  py::object view(Field f);
  /// The address of the State's array behind a field (the tests' zero-copy check).
  std::uintptr_t address(Field f) const;
  /// The generation views taken now belong to (a view of an older one is invalid).
  std::int64_t generation() const { return generation_; }

  /// Steps: `n` of them, or (n < 0) until the time reaches `until` (within half a step); `callback`
  /// (if not None) called with no argument every `every` steps. The GIL is released while stepping;
  /// Ctrl-C (and any signal Python handles) is honoured between steps. Returns the steps taken.
  std::int64_t advance(std::int64_t n, double until, const py::object& callback, std::int64_t every);

  /// The events since the last call (drained).
  std::vector<ContactEvent> take_events();
  bool keeps_events() const { return keep_events_; }

  void set(const std::vector<std::int64_t>& ids, const std::vector<Vec3>* x, const std::vector<Vec3>* v);
  std::int64_t insert(const NewParticle& p);
  bool remove(std::int64_t id);
  void save(const std::string& path);
  void finish();

  /// Refuses a call from another thread while one steps this simulation or runs its callback
  /// (RuntimeError); the stepping thread's own calls (from its callback) are let through.
  void check_idle() const;

 private:
  // the simulation used by this thread (check_idle first): every member runs with the GIL held,
  // so the owner and the depth need no atomics
  class Hold {
   public:
    explicit Hold(Simulation& s);
    ~Hold();
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;

   private:
    Simulation& s_;
  };
  // before anything that may move rows or free the State's arrays while views are alive: the
  // views' storage taken out of the State (which goes on with copies); all or nothing
  void detach();
  // after: the views alias the State again where no row moved, else their generation is invalid
  void reattach() noexcept;
  // `change` (returning its result) with this thread holding the simulation, the views' storage
  // kept out of the State's way; reattached after it, whether it returns or throws
  template <class F>
  auto changing(F&& change);
  template <class T>
  py::array make_view(const T* data, std::size_t rows, std::size_t cols);

  std::unique_ptr<io::Driver> d_;
  std::shared_ptr<Layout> layout_;
  std::shared_ptr<Layout> next_;  // the next generation's, made before it is needed
  std::int64_t generation_ = 0;
  std::vector<ContactEvent> events_;
  bool keep_events_ = true;
  std::thread::id owner_{};  // the thread that holds it, while depth_ > 0
  int depth_ = 0;
};

}  // namespace fracdem::python
