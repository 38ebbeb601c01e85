#include "simulation.hpp"

#include <Python.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "fmt/format.h"

namespace fracdem::python {

namespace {

// every field a view can show, moved out of or back into the State's particles
template <class F>
void each_field(Particles& p, Layout& l, F&& f) {
  f(p.x, l.x), f(p.v, l.v), f(p.f, l.f), f(p.radius, l.radius), f(p.mass, l.mass), f(p.id, l.id);
  f(p.material, l.material);
  if (p.rotating) f(p.w, l.w);
}

template <class T>
void poison(std::vector<T>& a) noexcept {
  if constexpr (std::is_same_v<T, Vec3>)
    std::fill(a.begin(), a.end(), Vec3{NAN, NAN, NAN});
  else if constexpr (std::is_floating_point_v<T>)
    std::fill(a.begin(), a.end(), NAN);
  else
    std::fill(a.begin(), a.end(), T{-1});
}

void poison_all(Layout& l) noexcept {
  for (auto* a : {&l.x, &l.v, &l.f, &l.w}) poison(*a);
  poison(l.radius), poison(l.mass), poison(l.id), poison(l.material);
}

// the stepping's wall time between two looks at Python's signals (Ctrl-C), s
constexpr double kSignalSeconds = 0.02;

}  // namespace

Simulation::Simulation(io::Loaded loaded, bool write, std::optional<std::string> output,
                       std::optional<std::string> resume, int threads, bool keep_events)
    : layout_(std::make_shared<Layout>()), keep_events_(keep_events) {
  io::RunOptions opt;
  opt.output_directory = std::move(output);
  opt.resume = std::move(resume);
  opt.threads = std::max(1, threads);
  loaded.compiled.model.threads = opt.threads;
  d_ = std::make_unique<io::Driver>(std::move(loaded), opt, write);
}

Simulation::~Simulation() {
  // views that outlive the simulation keep their storage, invalid
  if (layout_.use_count() > 1) {
    detach();
    poison_all(*layout_);
  }
}

void Simulation::check_idle() const {
  if (depth_ > 0 && std::this_thread::get_id() != owner_)
    throw std::runtime_error("the simulation is stepping in another thread: wait for it");
}

Simulation::Hold::Hold(Simulation& s) : s_(s) {
  s.check_idle();
  if (s.depth_++ == 0) s.owner_ = std::this_thread::get_id();
}
Simulation::Hold::~Hold() { --s_.depth_; }

void Simulation::detach() {
  Layout& l = *layout_;
  if (l.detached || layout_.use_count() == 1) return;  // no view alive: nothing to keep
  // what may fail first (the copies, the next generation's layout), then swaps that cannot
  auto next = std::make_shared<Layout>();
  Layout copies;
  Particles& p = d_->state().particles;
  each_field(p, copies, [](auto& in_state, auto& copy) { copy = in_state; });
  each_field(p, l, [](auto& in_state, auto& kept) { kept.swap(in_state); });       // the views' buffers, theirs now
  each_field(p, copies, [](auto& in_state, auto& copy) { in_state.swap(copy); });  // the State goes on with copies
  next_ = std::move(next);
  l.detached = true;
}

void Simulation::reattach() noexcept {
  Layout& l = *layout_;
  if (!l.detached) return;
  Particles& p = d_->state().particles;
  if (p.id == l.id) {
    // the same rows: the views' buffers hold the State's values again, and the State holds them
    each_field(p, l, [](auto& in_state, auto& kept) {
      std::copy(in_state.begin(), in_state.end(), kept.begin());
      in_state.swap(kept);
      std::remove_reference_t<decltype(kept)>().swap(kept);
    });
    l.detached = false;
    return;
  }
  poison_all(l);
  layout_ = std::move(next_);  // made by detach(): nothing here can fail
  ++generation_;
}

template <class T>
py::array Simulation::make_view(const T* data, std::size_t rows, std::size_t cols) {
  static const T none{};
  auto* keep = new std::shared_ptr<Layout>(layout_);
  py::capsule owner(keep, [](void* p) { delete static_cast<std::shared_ptr<Layout>*>(p); });
  using E = std::conditional_t<std::is_same_v<T, Vec3>, double, T>;
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)}, strides{static_cast<py::ssize_t>(sizeof(T))};
  if (cols > 1) shape.push_back(static_cast<py::ssize_t>(cols)), strides.push_back(sizeof(double));
  py::array a(py::dtype::of<E>(), shape, strides, reinterpret_cast<const E*>(rows ? data : &none), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// the State's array behind a field, and its columns
template <class F>
decltype(auto) with_field(const Particles& p, Field f, F&& use) {
  switch (f) {
    case Field::Position:
      return use(p.x, 3);
    case Field::Velocity:
      return use(p.v, 3);
    case Field::Force:
      return use(p.f, 3);
    case Field::Spin:
      return use(p.w, 3);
    case Field::Radius:
      return use(p.radius, 1);
    case Field::Mass:
      return use(p.mass, 1);
    case Field::Id:
      return use(p.id, 1);
    case Field::Material:
      break;
  }
  return use(p.material, 1);
}

py::object Simulation::view(Field f) {
  check_idle();
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three doubles");
  const Particles& p = d_->state().particles;
  if (f == Field::Spin && !p.rotating) return py::none();
  const std::size_t n = d_->state().owned();
  return with_field(p, f, [&](const auto& a, std::size_t cols) -> py::object { return make_view(a.data(), n, cols); });
}

std::uintptr_t Simulation::address(Field f) const {
  check_idle();
  return with_field(d_->state().particles, f,
                    [](const auto& a, std::size_t) { return reinterpret_cast<std::uintptr_t>(a.data()); });
}

template <class F>
auto Simulation::changing(F&& change) {
  const Hold hold(*this);
  detach();
  try {
    auto result = change();
    reattach();
    return result;
  } catch (...) {
    reattach();
    throw;
  }
}

std::int64_t Simulation::advance(std::int64_t n, double until, const py::object& callback, std::int64_t every) {
  if (every < 1) throw std::invalid_argument(fmt::format("every must be a positive number of steps, got {}", every));
  io::Driver& d = *d_;
  const double half = 0.5 * d.model().dt;
  const auto more = [&](std::int64_t done) { return n >= 0 ? done < n : d.state().time < until - half; };
  std::int64_t done = 0;
  changing([&] {
    if (d.result().status == io::RunStatus::Interrupted) d.result().status = io::RunStatus::Completed;
    while (more(done)) {
      {
        py::gil_scoped_release release;
        using Clock = std::chrono::steady_clock;
        const auto t0 = Clock::now();
        const auto lap = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
        // the time goes into the summary's, however the stepping ends
        struct Tally {
          double& seconds;
          const decltype(lap)& elapsed;
          ~Tally() { seconds += elapsed(); }
        } tally{d.result().loop_seconds, lap};
        // to the next callback, or the next look at the signals
        while (more(done)) {
          d.step(keep_events_ ? &events_ : nullptr);
          ++done;
          if ((!callback.is_none() && done % every == 0) || lap() > kSignalSeconds) break;
        }
      }
      if (PyErr_CheckSignals() != 0) {
        d.result().status = io::RunStatus::Interrupted;
        d.result().message = fmt::format("interrupted at t = {} s", d.state().time);
        throw py::error_already_set();
      }
      if (!callback.is_none() && done % every == 0) {
        // the views alias the State while it runs; this thread alone may use the simulation
        reattach();
        callback();
        detach();
      }
    }
    return 0;
  });
  return done;
}

std::vector<ContactEvent> Simulation::take_events() {
  check_idle();
  std::vector<ContactEvent> out;
  out.swap(events_);
  return out;
}

void Simulation::set(const std::vector<std::int64_t>& ids, const std::vector<Vec3>* x, const std::vector<Vec3>* v) {
  // (set_particles swaps whole arrays in: the views' buffers kept, the rows the same)
  changing([&] { return set_particles(d_->model(), d_->state(), ids, x, v), 0; });
}

std::int64_t Simulation::insert(const NewParticle& np) {
  return changing([&] { return insert_particle(d_->model(), d_->state(), np); });
}

bool Simulation::remove(std::int64_t id) {
  return changing([&] { return remove_particle(d_->model(), d_->state(), id); });
}

void Simulation::save(const std::string& path) {
  const Hold hold(*this);
  d_->save(path);
}

void Simulation::finish() {
  const Hold hold(*this);
  d_->finish();
}

}  // namespace fracdem::python
