// Stage 5, measurement: exit crossings, flow rate with block-average errors, clogging, energies.
#pragma once

#include <cstdint>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/contact_record.hpp"

namespace exitflow {

class ContactLaw;  // contact_law.hpp

struct ExitEvent {
  double t;  // s
  int id;    // particle (its id, Bodies)
  double x;  // m, where it crossed y = 0
};

// Q = exits in [t0, t1) / (t1 - t0). The window is cut into `blocks` equal blocks; the standard
// error is the standard deviation of the block rates / sqrt(blocks) (blocks longer than the
// correlation time of the discharge are independent; the numerics study checks the block count).
struct FlowRate {
  double q = 0, stderr_ = 0;
  int exits = 0;
  std::vector<double> block_rates;
};
FlowRate flow_rate(const std::vector<ExitEvent>& exits, double t0, double t1, int blocks);

// A clog that the clog breaker (measure.clog_break) broke: no exit from `start` (the last exit, the
// previous break or the exit's opening) to `end`, when the bodies blocking the exit were removed.
struct Clog {
  double start;  // s
  double end;    // s, the break
  int removed;   // bodies removed by the break
};
// The arrests of the flow that the flowing state leaves out: each clog from its start to the first exit
// after its break (`restart`: the wait for the flow to start again from rest is the breaker's, not the
// flow's), clogs broken one after another without an exit between them merged into one arrest; a
// restart that has not come by t_end is t_end. As the experiments' flow rate of avalanches, which runs
// from the first to the last exit of an avalanche.
struct Arrest {
  double start, restart;  // s
};
std::vector<Arrest> arrests(const std::vector<ExitEvent>& exits, const std::vector<Clog>& clogs, double t_end);
// Seconds of [t0, t1] inside the arrests (they do not overlap).
double arrested_time(const std::vector<Arrest>& arrests, double t0, double t1);
// Q of the flowing state: the exits in [t0, t1) but those that end an arrest (its lapse is left out, so is
// the exit that closes it), over the flowing time t1 - t0 - arrested_time. The blocks cut the flowing time
// (a clock that stops during arrests) into `blocks` equal parts; the error is flow_rate's. Without an
// arrest in [t0, t1] it is flow_rate(exits, t0, t1, blocks), bit for bit.
FlowRate flow_rate_flowing(const std::vector<ExitEvent>& exits, const std::vector<Arrest>& arrests, double t0,
                           double t1, int blocks);

// The exit line y = 0, for body i at time t: its first crossing is counted in `exits`; once it is
// below -remove_depth it is parked (active = 0) and, with re-injection on, queued in `parked`.
// Returns true when the body was parked. Both engines (exitflow, exitflow-box2d) count exits here.
bool count_exit(Bodies& b, int i, double t, double remove_depth, bool reinject, std::vector<ExitEvent>& exits,
                std::vector<int>& parked);

struct Energy {
  double kinetic = 0, elastic = 0;  // J
  double total() const { return kinetic + elastic; }
};
double kinetic_energy(const Bodies& b);
// FNV-1a hash of every bit of the state: x, y, theta, v_x, v_y, omega and the active flag of every body
// (the pinned-trajectory test, tests/test_pinned.cpp; equal hashes = bit-identical states).
std::uint64_t state_hash(const Bodies& b);

// Sum of the law's contact energies (contact_law.hpp) over the recorded contacts.
double elastic_energy(const std::vector<ContactRecord>& contacts, const ContactLaw& law);

}  // namespace exitflow
