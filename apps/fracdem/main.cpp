// fracdem: the command-line interface (docs/scenario.md). Exit codes: 0 ok, 1 anything else, 2 bad
// input (scenario, checkpoint or arguments), 3 the simulation became unstable or a particle left the
// domain, 128 + the signal when stopped by SIGINT (130), SIGTERM (143) or SIGHUP (129).
#include <unistd.h>

#include <fmt/core.h>
#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

#include "comm/comm.hpp"
#include "fracdem/version.hpp"
#include "fractional/calibrate.hpp"
#include "io/files.hpp"
#include "io/json.hpp"
#include "laws/list.hpp"
#include "run/run.hpp"

namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;

// the run checkpoints and stops at the end of the step in progress; a second signal does not wait
// (and takes the file it interrupts the writing of with it: the one before stays whole)
extern "C" void on_signal(int s) {
  if (g_interrupt.exchange(true)) {
    fracdem::io::remove_temporary_file();
    _exit(128 + s);
  }
  g_signal = s;
}

void print_error(const std::string& text) { fmt::print(stderr, "fracdem: error: {}\n", text); }

int input_failure(const fracdem::io::InputError& e) {
  for (const auto& d : e.diagnostics) print_error(fracdem::io::format(d));
  return 2;
}

std::string human_time(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  if (s < 60) return fmt::format("{:.0f}s", s);
  if (s < 3600) return fmt::format("{:.0f}m{:02.0f}s", std::floor(s / 60), std::fmod(s, 60));
  return fmt::format("{:.0f}h{:02.0f}m", std::floor(s / 3600), std::fmod(s / 60, 60));
}

// a live bar on a terminal, plain lines otherwise
struct ProgressPrinter {
  bool tty = false;
  std::chrono::steady_clock::time_point last{};
  double last_fraction = -1.0;
  void operator()(const fracdem::io::Progress& p) {
    const auto now = std::chrono::steady_clock::now();
    const double fraction = std::clamp((p.time - p.start) / (p.end - p.start), 0.0, 1.0);
    const double rate =
        p.loop_seconds > 0 ? static_cast<double>(p.steps) * static_cast<double>(p.particles) / p.loop_seconds : 0.0;
    // the time per particle-step so far, for the particle-steps to come (a pour's grow as it fills)
    const double eta = p.particle_steps > 0 ? p.loop_seconds * p.particle_steps_to_come / p.particle_steps : INFINITY;
    const bool done = fraction >= 1.0 - 1e-12;
    if (tty) {
      if (!done && now - last < std::chrono::milliseconds(100)) return;
      constexpr int width = 30;
      const int filled = static_cast<int>(fraction * width);
      fmt::print(stderr, "\r[{}{}] {:5.1f}%  t = {:.4g}/{:.4g} s  ETA {:>6}  {:.3g} particle-steps/s  {} contacts   ",
                 std::string(filled, '#'), std::string(width - filled, '.'), 100 * fraction, p.time, p.end,
                 human_time(eta), rate, p.contacts);
      if (done) fmt::print(stderr, "\n");
    } else {
      if (!done && now - last < std::chrono::seconds(10) && fraction - last_fraction < 0.1) return;
      if (done && last_fraction >= 1.0) return;
      fmt::print(stderr, "fracdem: {:5.1f}%  t = {:.6g} s of {:.6g}  ETA {}  {:.3g} particle-steps/s  {} contacts\n",
                 100 * fraction, p.time, p.end, human_time(eta), rate, p.contacts);
      last_fraction = done ? 1.0 : fraction;
    }
    last = now;
  }
};

int cmd_run(const std::string& scenario, const std::optional<std::string>& outdir, const std::string& resume,
            int threads, bool quiet, const fracdem::comm::Comm& comm) {
  // (on several processes the root alone speaks)
  quiet = quiet || !comm.root();
  fracdem::io::RunOptions opt;
  opt.comm = &comm;
  opt.scenario = scenario;
  opt.output_directory = outdir;
  if (!resume.empty()) opt.resume = resume;
  opt.threads = threads;
  opt.interrupt = &g_interrupt;
  if (comm.root())
    opt.warning = [](const fracdem::io::Diagnostic& d) {
      fmt::print(stderr, "fracdem: warning: {}\n", fracdem::io::format(d));
    };
  ProgressPrinter printer;
  printer.tty = isatty(fileno(stderr)) != 0;
  if (!quiet) opt.progress = [&printer](const fracdem::io::Progress& p) { printer(p); };
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, on_signal);
  const auto r = fracdem::io::run(opt);
  if (!comm.root())
    return r.status == fracdem::io::RunStatus::Completed     ? 0
           : r.status == fracdem::io::RunStatus::Interrupted ? 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT)
                                                             : 3;
  switch (r.status) {
    case fracdem::io::RunStatus::Completed:
      if (!quiet)
        fmt::print("fracdem: {} steps; outputs in {}/ (open frames.pvd in ParaView; summary.json, checkpoint.fdc)\n",
                   r.steps, r.directory);
      return 0;
    case fracdem::io::RunStatus::Interrupted:
      fmt::print(stderr, "fracdem: {}\n", r.message);
      return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT);
    case fracdem::io::RunStatus::LeftDomain:
      print_error(r.message);
      fmt::print(stderr, "fracdem: the outputs up to that step are in {}/ (checkpoint.fdc holds it)\n", r.directory);
      return 3;
    case fracdem::io::RunStatus::Unstable:
      print_error("the simulation became unstable: " + r.message);
      fmt::print(stderr, "fracdem: outputs up to the last frame are in {}/\n", r.directory);
      return 3;
  }
  return 1;
}

// One interaction's line: its binary contact, or its collision rule for hard spheres.
void print_interaction(const std::string& who, const fracdem::Interaction& in, double m_eff, double r_eff, bool hard) {
  if (hard) {
    fmt::print("  {:<24} restitution {:.4f}, elastic within {:.4e} s of a particle's last collision (the TC rule)\n",
               who, in.restitution, in.contact_time);
    return;
  }
  std::string what;
  const bool any_mass = in.by_contact_time;
  if (!any_mass && !(m_eff > 0.0)) {
    what = "no particles of these materials at the start";
  } else if (fracdem::laws::traits(in.kind).per_pair) {
    what = fmt::format("contact time {:.4e} s at 1 m/s (elastic Hertz, for R* = {:.4g} m)",
                       in.implied_contact_time(m_eff, 1.0, r_eff), r_eff);
  } else if (const auto b = fracdem::laws::binary_contact(in, any_mass ? 1.0 : m_eff, 1.0);
             !b || fracdem::laws::traits(in.kind).speed_dependent) {
    what = fracdem::laws::traits(in.kind).speed_dependent ? "restitution and contact time depend on the impact speed"
                                                          : "ends where its force vanishes (no_tension)";
  } else if (!b->contact_time) {
    what = "never ends (permanent cohesion)";
  } else {
    what = fmt::format("restitution {:.4f}, contact time {:.4e} s", b->restitution, *b->contact_time);
  }
  std::string how = fracdem::laws::describe(in);
  if (!any_mass && m_eff > 0.0) how += fmt::format(" for m_eff = {:.4g} kg", m_eff);
  fmt::print("  {:<24} {:<15} {}{}\n", who, fracdem::laws::name(in.kind), what, how);
}

// Each interaction's binary contact, as this run will have it: the restitution and contact time of
// two particles (or a particle and a wall) meeting head-on, from the law's exact solution.
void print_interactions(const fracdem::Model& m, const fracdem::State& st) {
  const std::size_t nm = m.material_names.size();
  // the laws that go by (t_c, e) scale with m_eff and give the same contact for any mass; the
  // others are shown for the mean masses of the particles present at the start
  std::vector<double> mass_sum(nm, 0.0);
  std::vector<int> count(nm, 0);
  for (std::size_t i = 0; i < st.particles.size(); ++i)
    mass_sum[st.particles.material[i]] += st.particles.mass[i], ++count[st.particles.material[i]];
  std::vector<double> radius_sum(nm, 0.0);
  for (std::size_t i = 0; i < st.particles.size(); ++i) radius_sum[st.particles.material[i]] += st.particles.radius[i];
  const auto mean = [&](std::size_t a) { return count[a] ? mass_sum[a] / count[a] : 0.0; };
  const auto mean_r = [&](std::size_t a) { return count[a] ? radius_sum[a] / count[a] : 0.0; };
  const bool hard = m.integrator == fracdem::IntegratorKind::EventDriven;
  fmt::print("{}\n", hard ? "collisions (hard spheres, instantaneous):"
                          : "binary contacts (head-on, from the laws' exact solutions):");
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = a; b < nm; ++b) {
      const double ma = mean(a), mb = mean(b), ra = mean_r(a), rb = mean_r(b);
      print_interaction(m.material_names[a] + "-" + m.material_names[b], m.interactions[m.pair_law[a * nm + b]],
                        ma > 0 && mb > 0 ? ma * mb / (ma + mb) : 0.0, ra > 0 && rb > 0 ? ra * rb / (ra + rb) : 0.0,
                        hard);
    }
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t w = 0; w < m.walls.size(); ++w)
      print_interaction(m.material_names[a] + "-wall:" + m.walls[w].name,
                        m.interactions[m.wall_law[a * m.walls.size() + w]], mean(a), mean_r(a), hard);
  // Hertz-Mindlin's other time scale: the Rayleigh time of each material's mean particle
  for (std::size_t a = 0; a < nm; ++a) {
    const auto& ms = m.material_props[a];
    if (!ms.young || !ms.poisson || !count[a]) continue;
    const double r = mean_r(a), rho = mean(a) / (4.0 / 3.0 * std::numbers::pi * r * r * r);
    fmt::print("  {:<24} Rayleigh time {:.4e} s (radius {:.4g} m, E {:.4g} Pa, nu {:.4g})\n", m.material_names[a],
               fracdem::rayleigh_time(r, rho, *ms.young, *ms.poisson), r, *ms.young, *ms.poisson);
  }
}

int cmd_check(const std::string& scenario) {
  const auto l = fracdem::io::load_and_compile(scenario, [](const fracdem::io::Diagnostic& d) {
    fmt::print(stderr, "fracdem: warning: {}\n", fracdem::io::format(d));
  });
  const auto& m = l.compiled.model;
  const auto plural = [](std::size_t n, const char* what) {
    return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s");
  };
  std::int64_t poured = 0;
  for (const auto& in : m.inserters) poured += fracdem::io::due_by(m, in, l.scenario.end_time);
  const std::size_t start = l.compiled.state.particles.size();
  fmt::print("{}: ok: {}{}, {}, dimension {}, step {} s to {} s ({} steps), {} integrator\n", scenario,
             plural(start, "particle"),
             m.inserters.empty() ? "" : fmt::format(" at the start, {} to be inserted", poured),
             plural(m.walls.size(), "wall"), m.dim, m.dt, l.scenario.end_time,
             static_cast<long long>(std::llround((l.scenario.end_time - m.start_time) / m.dt)),
             m.integrator == fracdem::IntegratorKind::Verlet ? "verlet"
             : m.integrator == fracdem::IntegratorKind::RK4  ? "rk4"
                                                             : "event-driven");
  print_interactions(m, l.compiled.state);
  return 0;
}

std::string json_number(const std::optional<double>& v) { return v ? fracdem::io::json_number(*v) : "null"; }

// the calibrate command's options: the request and the output's form
struct CalibrateArgs {
  fracdem::fractional::CalibrationRequest r;
  bool json = false;
};

void print_calibration_json(const fracdem::fractional::FractionalParameters& p) {
  // a contact that never ends has no restitution nor duration: null both, and "ends": false
  fmt::print(
      "{{\"alpha\": {:.17g}, \"K\": {:.17g}, \"stiffness\": {:.17g}, \"damping\": {:.17g}, \"restitution\": {}, "
      "\"contact_time\": {}, \"ends\": {}}}\n",
      p.alpha, p.K, p.stiffness, p.damping, p.contact_time ? json_number(p.restitution) : "null",
      json_number(p.contact_time), p.contact_time ? "true" : "false");
}

void print_calibration(const fracdem::fractional::FractionalParameters& p, double m_eff, bool pair) {
  fmt::print("fractional law for a {} contact, m_eff = {:.6g} kg\n", pair ? "particle-particle" : "particle-wall",
             m_eff);
  fmt::print("  alpha        {:.6f}\n  K            {:.6g}  (= c^alpha k^(1-alpha), N s^alpha / m)\n", p.alpha, p.K);
  fmt::print("  stiffness    {:.6g} N/m\n  damping      {:.6g} N s/m  (one pair giving K)\n", p.stiffness, p.damping);
  if (p.contact_time)
    fmt::print("  restitution  {:.6f}\n  contact time {:.6g} s\n", p.restitution, *p.contact_time);
  else
    fmt::print("  the overlap never returns to zero: the contact never ends (permanent cohesion)\n");
}

int cmd_calibrate(const CalibrateArgs& a) {
  fracdem::fractional::FractionalParameters p;
  try {
    p = fracdem::fractional::calibrate(a.r, {"--restitution", "--contact-time", "--alpha", "--stiffness", "--damping"});
  } catch (const std::invalid_argument& ex) {
    print_error(ex.what());
    return 2;
  }
  if (a.json)
    print_calibration_json(p);
  else
    print_calibration(p, a.r.effective_mass(), a.r.mass2.has_value());
  return 0;
}

// the run command's options
struct RunArgs {
  std::string scenario, outdir, resume;
  int threads = 1;
  bool quiet = false;
  CLI::Option* output = nullptr;  // given: outdir overrides output.directory
};

CLI::App* add_run(CLI::App& app, RunArgs& a) {
  auto* run = app.add_subcommand("run", "run a scenario, writing its outputs");
  run->add_option("scenario", a.scenario, "the scenario file (YAML)")->required();
  a.output = run->add_option("-o,--output", a.outdir, "output directory (overrides output.directory)");
  run->add_option("--threads", a.threads, "worker threads")
      ->check(CLI::Validator(
          [](const std::string& s) {
            int v = 0;
            const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
            return r.ec == std::errc() && r.ptr == s.data() + s.size() && v >= 1 && v <= 4096
                       ? std::string()
                       : fmt::format("must be a whole number from 1 to 4096, got '{}'", s);
          },
          "N"));
  run->add_option("--resume", a.resume, "continue from this checkpoint to the scenario's time.end");
  run->add_flag("--quiet", a.quiet, "no progress output");
  return run;
}

CLI::App* add_calibrate(CLI::App& app, CalibrateArgs& a) {
  auto* cal = app.add_subcommand("calibrate", "fractional-law parameters from restitution and contact time, or back");
  cal->add_option("--restitution", a.r.restitution, "target restitution, (0, 1]");
  cal->add_option("--contact-time", a.r.contact_time, "target contact time, s");
  cal->add_option("--alpha", a.r.alpha, "fractional order, [0, 1]");
  cal->add_option("--stiffness", a.r.stiffness, "k, N/m");
  cal->add_option("--damping", a.r.damping, "c, N s/m");
  cal->add_option("--mass", a.r.mass, "mass of the particle, kg (particle-wall contact)")->required();
  cal->add_option("--mass2", a.r.mass2, "mass of the second particle, kg (particle-particle contact)");
  cal->add_flag("--json", a.json, "print JSON");
  return cal;
}

}  // namespace

// Launched on several processes (mpirun -np N) that this build cannot join (built without MPI, or
// another MPI's launcher): N copies of one run would write the same files at once. Refused before
// anything is read or written, the message printed once.
int several_processes(const fracdem::comm::Session& session) {
  const int n = fracdem::comm::Session::launched();
  if (session.world().root() && fracdem::comm::Session::launched_rank() == 0)
    print_error(fmt::format(
        "launched on {} processes, which this fracdem cannot join{} (N processes would each run the scenario "
        "and write the same files); run it without mpirun, the machine's cores through --threads",
        n, fracdem::comm::Session::built_with_mpi() ? " (another MPI's launcher?)" : " (it was built without MPI)"));
  return 2;
}

int main(int argc, char** argv) {
  const fracdem::comm::Session session(argc, argv);
  const fracdem::comm::Comm& world = session.world();
  if (fracdem::comm::Session::launched() > 1 && world.size() == 1) return several_processes(session);
  CLI::App app{"fracdem: granular dynamics (soft-sphere DEM) with the fractional interaction law", "fracdem"};
  app.set_version_flag("--version", std::string("fracdem ") + fracdem::kVersion);
  app.require_subcommand(0, 1);
  RunArgs ra;
  auto* run = add_run(app, ra);
  auto* check = app.add_subcommand("check", "validate a scenario: exit 0, or every problem and exit 2");
  std::string check_path;
  check->add_option("scenario", check_path, "the scenario file (YAML)")->required();
  CalibrateArgs ca;
  auto* cal = add_calibrate(app, ca);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    if (err.get_exit_code() == 0) return app.exit(err);  // --help, --version
    // one line in fracdem's own words, then where to look
    std::string what = err.what();
    const bool command = !run->parsed() && !check->parsed() && !cal->parsed();
    if (dynamic_cast<const CLI::ExtrasError*>(&err) && command && argc > 1)
      what = fmt::format("unknown command '{}' (the commands are run, check and calibrate)", argv[1]);
    print_error(what + " (fracdem --help, or fracdem COMMAND --help)");
    return 2;
  }
  if (world.size() > 1 && !run->parsed()) {
    if (world.root())
      print_error(
          fmt::format("launched on {} processes: only `fracdem run` runs on several; run `fracdem {}` without "
                      "mpirun",
                      world.size(),
                      check->parsed() ? "check"
                      : cal->parsed() ? "calibrate"
                                      : "--help"));
    return 2;
  }
  try {
    if (run->parsed())
      return cmd_run(ra.scenario, ra.output->count() ? std::optional(ra.outdir) : std::nullopt, ra.resume, ra.threads,
                     ra.quiet, world);
    if (check->parsed()) return cmd_check(check_path);
    if (cal->parsed()) return cmd_calibrate(ca);
  } catch (const fracdem::io::InputError& err) {
    return world.root() ? input_failure(err) : 2;
  } catch (const std::bad_alloc&) {
    if (world.root())
      print_error(
          "out of memory: this run needs more memory than the machine could give (fewer particles, or a "
          "machine with more memory)");
    return 1;
  } catch (const std::exception& err) {
    if (world.root()) print_error(err.what());
    return 1;
  }
  fmt::print("{}", app.help());
  return 0;
}
