// Stage 4, time integration. One scheme per scene (integration.scheme), each split into the part
// before the force evaluation (`before_forces`) and the part after it (`after_forces`):
//
// verlet (default), velocity Verlet / leapfrog-kick-drift-kick:
//     v += dt/2 a(n);  x += dt v;  [forces at x(n+1) with the half-step v];  v += dt/2 a(n+1)
//   Second order for position-dependent forces. The dashpots and the drag see the half-step velocity
//   v(n+1/2) (the only velocity there is at force time), so the damping force is first-order accurate
//   in dt; the tangential spring grows by v_t(n+1/2) dt, the exact tangential displacement of the
//   step, so the Cundall-Strack spring is a position-dependent (second-order) force like k_n delta.
// euler, semi-implicit (symplectic) Euler:
//     [forces at x(n), v(n)];  v += dt a(n);  x += dt v(n+1)
//   First order. Dashpots see v(n); the tangential spring grows by v_t(n) dt, which is the
//   displacement of the previous drift, so xi stays consistent with the positions.
// gear5, Gear predictor-corrector with 6 values (x, dt v, dt^2 a/2, ... up to the 5th derivative):
//     predict by Taylor (Pascal triangle); [forces at the predicted x, v]; correct every value by
//     alpha_k (dt^2/2 a_forces - predicted dt^2/2 a). alpha = (3/20, 251/360, 1, 11/18, 1/6, 1/60):
//     Gear's coefficients for second-order equations whose forces depend on velocity (3/16 -> 3/20).
//   Dashpots see the predicted velocity; the tangential spring grows by the predicted v_t dt and is
//   not corrected. High order for smooth forces; contact onset (force kink, dashpot jump) is not
//   smooth, so in a collision every scheme drops to a low order (measured in study/, tested in
//   tests/test_integrators.cpp), and its stability limit is much smaller than Verlet's.
//
// Stability. For one contact, the relative coordinate obeys q'' = -omega0^2 q - gamma q' (omega0^2 =
// k/m_ij, gamma = gamma_n or gamma_t). One step of each scheme is a linear map of its state; the
// largest dt with spectral radius <= 1 is computed from that map, built by running the scheme's own
// code (`stable_dt`), so the limit includes the damping exactly where the scheme evaluates it.
// Undamped: verlet and euler omega0 dt < 2; gear5 0.186 (kGearStability; weakly unstable beyond).
// Verlet and Euler have the same limits with damping too (their steps are conjugate: the Verlet
// half-step velocity is the Euler velocity); gear5's limit falls steeply with damping (zeta = 0.14:
// omega0 dt < 0.43; zeta = 1: < 0.081). Measured by study/stability_map, tested by test_stability.
// Parked bodies (active = 0) are not moved.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/checkpoint.hpp"
#include "exitflow/registry.hpp"

namespace exitflow {

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void before_forces(Bodies& b, double dt) = 0;
  virtual void after_forces(Bodies& b, double dt) = 0;
  // Re-initialise the scheme's private state of body i after it was placed by hand (re-injection).
  virtual void reset_body(const Bodies& b, int i) { (void)b; (void)i; }
  // The bodies were renumbered (Bodies' permute with the same `order`): move the private state along.
  virtual void permute(const std::vector<int>& order) { (void)order; }
  // Checkpoints: the scheme's private state beyond the bodies (none for Verlet and Euler).
  virtual void save(CheckpointOut& out) const { (void)out; }
  virtual void load(CheckpointIn& in) { (void)in; }
  // Largest stable dt * omega0 for an undamped linear spring (omega0 = sqrt(k/m)).
  virtual double stability_omega_dt() const = 0;
  // Largest stable dt (s) for the damped spring q'' = -omega0^2 q - gamma q' (1/s, 1/s).
  double stable_dt(double omega0, double gamma) const;
  // Order of the scheme for smooth forces (for documentation and tests).
  virtual int order() const = 0;
  virtual const char* name() const = 0;
  // Threads of the per-particle loops (contact.threads; Verlet only). Each body is updated on its own,
  // so the result does not depend on it.
  int threads = 1;
};

// A scheme of the registry: its factory and the spectral radius of its step (below).
struct Scheme {
  std::unique_ptr<Integrator> (*make)(const Bodies& b);
  double (*radius)(double omega_dt, double gamma_dt);
};
const Registry<Scheme>& schemes();  // verlet, euler, gear5 (integrate.cpp)
// Throws std::invalid_argument naming the allowed schemes for an unknown name.
std::unique_ptr<Integrator> make_integrator(const std::string& scheme, const Bodies& b);

// Spectral radius of one step of `scheme` applied to q'' = -omega0^2 q - gamma q', as a function of
// omega0 dt and gamma dt (<= 1 + 1e-7: stable). Built by running the scheme's own step on unit states.
double amplification_radius(const std::string& scheme, double omega_dt, double gamma_dt);
// Largest omega0 dt that is stable for the damping ratio zeta = gamma / (2 omega0) (first loss of
// stability on a scan in omega0 dt, refined by bisection).
double stable_omega_dt(const std::string& scheme, double zeta);

}  // namespace exitflow
