// The world and its time step. step() is the table of contents of the engine:
//
//   integrate.before_forces   predictor / half kick + drift           (integrate.cpp)
//   bunker bookkeeping        open the lid, park and re-inject        (bunker.cpp)
//   1. neighbours             Verlet list from a cell grid            (neighbours.cpp)
//                             (and, with contact.sort_every, the bodies renumbered by cell first)
//   2. contacts               narrow phase + contact law, Eqs. (4)-(6) (contacts*.cpp, laws/)
//   3. forces at a distance   social repulsion, ... (only if named)   (distance_forces.cpp)
//   4. driving                Eq. (3), pedestrian torque, random force (driving.cpp)
//   5. integrate.after_forces corrector / half kick                   (integrate.cpp)
//   6. measure                exits, clogging, sanity checks          (measure.cpp)
//   (between steps, when the run loop finds a clog: break_clog         (bunker.cpp))
//
// Each stage is timed into StageTimes, which the benchmark and summary.json report.
#pragma once

#include <array>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "exitflow/bunker.hpp"
#include "exitflow/contacts.hpp"
#include "exitflow/distance_forces.hpp"
#include "exitflow/driving.hpp"
#include "exitflow/engine.hpp"
#include "exitflow/integrate.hpp"
#include "exitflow/measure.hpp"
#include "exitflow/neighbours.hpp"
#include "exitflow/params.hpp"

namespace exitflow {

struct StageTimes {
  double neighbours = 0, contacts = 0, distance = 0, driving = 0, integrate = 0, measure = 0;  // s, wall clock
};

// Time step limits of a scene, from its stiffest and lightest contact.
struct TimeStepInfo {
  double omega_max;    // 1/s, largest natural frequency of a contact (normal or tangential)
  double t_c;          // s, contact duration of that contact (damped)
  double dt_auto;      // s, t_c / steps_per_tc, at most 0.4 dt_limit
  double dt_limit;     // s, stability limit of the scheme for the stiffest spring with its dashpot
  double m_pair;       // kg, reduced mass of the lightest pair (head-on, through the centres)
  double restitution;  // -, normal restitution of that pair (the law's closed form, with the scene's clamp)
};

// The head-on contacts over a scene's masses (exitflow show), each a [lo, hi]: of particle pairs, the
// lightest two, the heaviest two and the lightest with the heaviest (so m_ij from half the lightest
// mass to half the heaviest); of a particle against a wall, the lightest and the heaviest. With the
// scene's clamp and dashpot mass (contact.clamp_normal, contact.damping_mass).
struct CollisionSpread {
  std::array<double, 2> m_ij, gamma_n, restitution;           // pairs: kg, Collision::gamma_n (1/s), -
  std::array<double, 2> wall_m, wall_gamma_n, wall_restitution;  // against a wall: the particle's mass, ...
};

class World final : public Engine {
 public:
  explicit World(const Params& p);

  void step() override;
  // The same step, also recording every contact (used at force/snapshot/energy times only).
  void step_recording(std::vector<ContactRecord>& contacts) override;
  bool records_contacts() const override { return true; }
  bool has_energy() const override { return true; }
  // summary.json's keys of this engine: t_c, dt_limit, restitution, m_pair, contact_law, stage times, ...
  void describe(nlohmann::json& summary) const override;
  bool has_checkpoints() const override { return true; }
  void save(CheckpointOut& out) const override;
  void load(CheckpointIn& in) override;

  bool breaks_clogs() const override { return true; }
  void break_clog(double start) override;
  const std::vector<Clog>& clogs() const override { return clogs_; }

  const Params& params() const { return p_; }
  Bodies& bodies() { return scene_.bodies; }
  const Bodies& bodies() const { return scene_.bodies; }
  const std::vector<Wall>& walls() const { return scene_.walls; }
  const Scene& scene() const override { return scene_; }
  const std::vector<ExitEvent>& exits() const override { return exits_; }
  const TimeStepInfo& timestep() const { return ts_; }
  const StageTimes& stage_times() const { return times_; }
  double dt() const override { return dt_; }
  double time() const override { return t_; }
  long steps() const override { return steps_; }
  double exit_open_time() const override { return scene_.lid >= 0 ? p_.bunker.settle_time : 0.0; }
  bool exit_open() const override { return scene_.lid < 0 || !scene_.walls[scene_.lid].enabled; }
  long neighbour_rebuilds() const { return neighbours_.rebuilds(); }
  const Neighbours& neighbours() const { return neighbours_; }
  const ContactLaw& contact_law() const { return contacts_.law(); }
  const char* contact_path() const { return contacts_.path(); }  // Contacts::path(): scalar, vector, polygons
  // Kinetic + elastic energy of the current state (does not disturb the run).
  Energy energy() override;
  // The contacts of the current state (does not disturb the run).
  std::vector<ContactRecord> contacts_now();
  // Stores the bodies in another order (the body at order[k] moves to index k, as contact.sort_every does
  // by cell) and rebuilds the list. Ids, and so every output, stay; the run goes on as before up to
  // round-off. The benchmark's *_shuffled cases use it for the storage order of a long discharge.
  void reorder(const std::vector<int>& order);

 private:
  void advance(std::vector<ContactRecord>* record);
  void neighbour_search(bool force);              // stage 1, with the renumbering of contact.sort_every
  void renumber(const std::vector<int>& order);   // the body at order[k] moves to index k
  bool bookkeeping();
  void check(long step);

  Params p_;
  std::mt19937_64 rng_;
  Scene scene_;
  TimeStepInfo ts_{};
  double dt_ = 0, t_ = 0;
  long steps_ = 0;
  Contacts contacts_;
  Neighbours neighbours_;
  Drive drive_;
  Model model_;
  std::unique_ptr<Integrator> integrator_;
  std::vector<ExitEvent> exits_;
  std::vector<int> parked_;
  bool parked_now_ = false;  // a body was parked in the last step: rebuild the list
  std::vector<Clog> clogs_;  // broken by break_clog
  // check()'s pass, per thread's block of bodies: the active ones below the exit line, and whether a
  // state was not finite (a cache line each: the threads write them at once).
  struct alignas(64) Scan {
    std::vector<int> below;
    bool bad = false;
  };
  std::vector<Scan> scan_;
  StageTimes times_;
  // Last, out of the way of the members every step reads (measured: 2.5 kB of generator state between
  // them cost the disk silo 10-15 %): the stages a scene may not use.
  DistanceForces distance_;
  Noise noise_;
};

// From the law's closed forms (contact_law.hpp) for the stiffest, lightest contact of the scene.
TimeStepInfo timestep_info(const Params& p, const ContactLaw& law, const Bodies& b, const Integrator& scheme);
CollisionSpread collision_spread(const Params& p, const ContactLaw& law, const Bodies& b);

}  // namespace exitflow
