#include "run/summary.hpp"

#include <cmath>
#include <vector>

#include "fmt/format.h"
#include "fracdem/simulation.hpp"
#include "fracdem/version.hpp"
#include "io/files.hpp"
#include "io/json.hpp"

namespace fracdem::io {

namespace {

// numbers for JSON, the names of those that are not finite (null) noted
struct JsonNumbers {
  std::vector<std::string> nonfinite;
  std::string operator()(const char* name, double v, int digits = 17) {
    if (!std::isfinite(v)) nonfinite.emplace_back(name);
    return json_number(v, digits);
  }
};

}  // namespace

void write_summary(const std::string& path, const Scenario& sc, const Model& m, const State& st, const RunResult& r) {
  const Diagnostics d = diagnostics(m, st);
  std::int64_t inserted = 0;
  for (auto k : st.inserted) inserted += k;
  std::string inserts;
  for (std::size_t k = 0; k < m.inserters.size(); ++k)
    inserts += fmt::format("{}{{\"due\": {}, \"placed\": {}}}", k ? ", " : "", due_by(m, m.inserters[k], r.inserted_by),
                           st.inserted[k]);
  const double psps = r.loop_seconds > 0 ? r.particle_steps / r.loop_seconds : 0.0;
  const char* status = r.status == RunStatus::Completed     ? "completed"
                       : r.status == RunStatus::Interrupted ? "interrupted"
                       : r.status == RunStatus::LeftDomain  ? "left_domain"
                                                            : "unstable";
  JsonNumbers num;
  const std::string kinetic = num("kinetic_energy", d.kinetic), error = num("energy_balance_error", d.energy_error),
                    relative = num("energy_balance_error_relative",
                                   d.energy_scale > 0.0 ? d.energy_error / d.energy_scale : 0.0, 6);
  std::string message = r.message;
  if (!num.nonfinite.empty())
    message += fmt::format("{}{} not finite (null here): the run's values overflowed", message.empty() ? "" : "; ",
                           fmt::join(num.nonfinite, ", "));
  const std::string json = fmt::format(
      "{{\n"
      "  \"name\": {},\n"
      "  \"fracdem_version\": \"{}\",\n"
      "  \"status\": \"{}\",\n"
      "  \"message\": {},\n"
      "  \"particles\": {},\n"
      "  \"particles_inserted\": {},\n"
      "  \"particles_removed\": {},\n"
      "  \"inserts\": [{}],\n"
      "  \"dimension\": {},\n"
      "  \"time\": {:.17g},\n"
      "  \"steps\": {},\n"
      "  \"steps_this_run\": {},\n"
      "  \"wall_seconds\": {:.6f},\n"
      "  \"particle_steps_per_second\": {:.6g},\n"
      "  \"ranks\": {},\n"
      "  \"splits\": {},\n"
      "  \"communication_seconds\": {:.6f},\n"
      "  \"split_seconds\": {:.6f},\n"
      "  \"communication_bytes\": {:.6g},\n"
      "  \"load_imbalance\": {:.4f},\n"
      "  \"rebalances\": {},\n"
      "  \"contacts_begun\": {},\n"
      "  \"contacts_ended\": {},\n"
      "  \"contacts_open\": {},\n"
      "  \"kinetic_energy\": {},\n"
      "  \"energy_balance_error\": {},\n"
      "  \"energy_balance_error_relative\": {}\n"
      "}}\n",
      json_string(sc.name), kVersion, status, json_string(message), st.particles.size(), inserted, st.particles_removed,
      inserts, m.dim, st.time, st.step, r.steps, r.loop_seconds, psps, r.ranks, r.splits, r.step_communication_seconds,
      r.split_seconds, r.communication_bytes, r.load_imbalance, r.rebalances, st.contacts_begun, st.contacts_ended,
      st.contacts.size(), kinetic, error, relative);
  replace_file(path, json);
}

}  // namespace fracdem::io
