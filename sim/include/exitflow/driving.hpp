// Stage 3, driving forces: the paper's Eq. (3), F0 = m (v0 e - v) / tau = m g e - m gamma v, with
// g = v0/tau and gamma = 1/tau = g/v0 (so a free particle reaches the terminal speed v0).
//
// granular:   e = -y (gravity), rotation free (contacts alone make torques).
// pedestrian: e points at a target behind the exit (params.hpp, PedestrianParams), plus the
//             orientation torque T = I (-omega_rot^2 wrap(theta - theta_e) - 2 zeta omega_rot omega),
//             theta_e = angle(e) + pi/2: the shoulder line (long axis) perpendicular to e.
// The choice is made once per scene (models(), a function pointer), so granular scenes never run the
// torque. A new model: its functions in driving.cpp and one line in models().
#pragma once

#include <cstdint>
#include <random>

#include "exitflow/bodies.hpp"
#include "exitflow/checkpoint.hpp"
#include "exitflow/params.hpp"
#include "exitflow/registry.hpp"

namespace exitflow {

struct Drive {
  double g = 1;       // m/s^2
  double gamma = 0;   // 1/s, drag g/v0 (0 when v0 is infinite)
  double half_exit = 0;  // m, half the exit width D/2 (pedestrian targets)
  PedestrianParams ped;
  int threads = 1;    // contact.threads: the per-particle loop (results independent of it)
};

// A model of the registry: its driving force (and torque), and the desired direction e of a body (a
// unit vector; forces at a distance with anisotropy read it).
struct Model {
  void (*drive)(const Drive&, Bodies&);
  Vec2 (*direction)(const Drive&, const Bodies&, int i);
};
const Registry<Model>& models();  // granular, pedestrian (driving.cpp)

// The random force (params.hpp, DrivingParams::noise): F = sigma sqrt(noise_time / dt) (xi_x, xi_y) on
// every active body, added after the drive. Its own random stream (seeded from the scene's seed), so
// the filling and re-injection draw the same numbers with and without it; Gaussians by Box-Muller from
// 53-bit uniforms, the same on every standard library; drawn serially, so any thread count gives the
// same run. A scene with noise = 0 never calls it.
class Noise {
 public:
  Noise(const DrivingParams& d, std::uint64_t seed);
  bool active() const { return sigma_ > 0; }
  void apply(Bodies& b, double dt);
  void save(CheckpointOut& out) const { out.put(rng_); }
  void load(CheckpointIn& in) { in.get(rng_); }

 private:
  double sigma_, time_;
  std::mt19937_64 rng_;
};

// The desired direction of body i in the pedestrian model (unit vector).
Vec2 pedestrian_direction(const Drive& d, const Bodies& b, int i);
// wrap(a) into [-pi/2, pi/2): orientations of a stadium modulo a half turn.
double wrap_half_turn(double a);

}  // namespace exitflow
