#include "run/driver.hpp"

#include <stdexcept>

#include "checkpoint/checkpoint.hpp"
#include "core/capacity.hpp"

namespace fracdem::io {

Driver::Driver(Loaded loaded, const RunOptions& opt, bool write) : l_(std::move(loaded)) {
  if (write) {
    start_ = start_run(opt, l_, result_);
    rec_.emplace(l_.scenario, model(), result_.directory, start_.continuing ? &start_.record : nullptr, start_.state,
                 opt.resume, start_.next_checkpoint);
  } else {
    start_ = starting_state(opt, l_, std::string());  // no directory: nothing to continue or check
    std::vector<ParticleSpec>().swap(l_.scenario.spec.particles);
  }
}

void Driver::step(std::vector<ContactEvent>* events) {
  if (finished_) throw std::logic_error("the run is finished: it takes no more steps");
  State& st = start_.state;
  // (the files take the log's ends only: begins are logged for a caller who reads them)
  st.log_begins = events != nullptr;
  try {
    fracdem::step(model(), st);
  } catch (const UnstableError& e) {
    result_.status = RunStatus::Unstable, result_.message = e.what();
    throw;
  } catch (const LeftDomainError& e) {
    ++result_.steps;  // the step it left in is whole (and in the last checkpoint)
    result_.particle_steps += static_cast<double>(st.particles.size());
    result_.status = RunStatus::LeftDomain, result_.message = e.what();
    throw;
  }
  ++result_.steps;
  result_.particle_steps += static_cast<double>(st.particles.size());
  if (events) events->insert(events->end(), st.events.begin(), st.events.end());
  if (rec_) {
    try {
      rec_->after_step(st);
    } catch (const std::runtime_error& e) {
      throw rec_->failure(e);
    }
  } else {
    core::drain(st.events, core::spike_above(st.particles.size()));  // (what a spike left it given back)
    // the checkpoints' schedule goes on as the files' would, for a checkpoint saved from here
    if (st.time >= start_.next_checkpoint - 0.5 * model().dt)
      start_.next_checkpoint += scenario().output.checkpoint_every;
  }
}

void Driver::finish() {
  if (finished_) return;
  finished_ = true;
  // the steps' scratch given back before the last checkpoint's buffers are taken, so that they do
  // not add to it; the State alone is written
  start_.state.cache.renew();
  // (a particle that left the domain stopped its step before that step's insertions)
  const State& st = start_.state;
  result_.inserted_by = result_.status == RunStatus::LeftDomain ? st.time - model().dt : st.time;
  if (!rec_) return;
  try {
    rec_->finish(st, result_);
  } catch (const std::runtime_error& e) {
    throw rec_->failure(e);
  }
}

void Driver::save(const std::string& path) {
  if (rec_)
    rec_->save(path, start_.state);
  else
    write_checkpoint(path, model(), start_.state, {}, start_.next_checkpoint);
}

}  // namespace fracdem::io
