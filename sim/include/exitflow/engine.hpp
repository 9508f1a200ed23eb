// What the run loop (run.hpp) and the writers (output.hpp) need of an engine: exitflow's World, or
// the Box2D twin of the cross-check (crosscheck/). Both step the same Scene (bunker.hpp) and count
// exits with the same count_exit (measure.hpp), so one loop, one clog rule and one set of writers
// serve both.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exitflow/bunker.hpp"
#include "exitflow/checkpoint.hpp"
#include "exitflow/contact_record.hpp"
#include "exitflow/measure.hpp"

namespace exitflow {

// A run that went wrong: non-finite state or an overlap beyond measure.max_overlap.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(const std::string& what, int particle, long step, double time)
      : std::runtime_error(what), particle(particle), step(step), time(time) {}
  int particle;
  long step;
  double time;
};

class Engine {
 public:
  virtual ~Engine() = default;
  // One time step; throws InstabilityError.
  virtual void step() = 0;
  // The same step, also recording every touching contact (only engines with records_contacts()).
  virtual void step_recording(std::vector<ContactRecord>& contacts) {
    contacts.clear();
    step();
  }
  virtual bool records_contacts() const { return false; }
  // Kinetic + elastic energy of the current state, without disturbing the run (has_energy() only).
  virtual bool has_energy() const { return false; }
  virtual Energy energy() { return {kinetic_energy(bodies()), 0.0}; }
  // Keys of summary.json that only this engine has (time step data, stage times, settings).
  virtual void describe(nlohmann::json& summary) const = 0;
  // Checkpoints (checkpoint.hpp): the engine's complete state, written and read in the same order.
  // An engine without them (the Box2D twin) is stopped by a signal without one.
  virtual bool has_checkpoints() const { return false; }
  virtual void save(CheckpointOut& out) const { (void)out; }
  virtual void load(CheckpointIn& in) { (void)in; }

  // The clog breaker (measure.clog_break): break_clog removes the bodies that block the exit
  // (bunker.hpp, break_clog) and records the clog [start, now]; clogs() lists those broken so far.
  // Only engines with breaks_clogs() (the run loop refuses measure.clog_break > 0 for the others).
  virtual bool breaks_clogs() const { return false; }
  virtual void break_clog(double start) { (void)start; }
  virtual const std::vector<Clog>& clogs() const {
    static const std::vector<Clog> none;
    return none;
  }

  virtual const Scene& scene() const = 0;  // walls (the lid disabled once open), has_exit, bodies
  virtual const std::vector<ExitEvent>& exits() const = 0;
  virtual double dt() const = 0;
  virtual double time() const = 0;
  virtual long steps() const = 0;
  virtual double exit_open_time() const = 0;  // s, when the lid opens (0 without a lid)
  virtual bool exit_open() const = 0;

  const Bodies& bodies() const { return scene().bodies; }
  double last_exit_time() const { return exits().empty() ? exit_open_time() : exits().back().t; }
};

}  // namespace exitflow
