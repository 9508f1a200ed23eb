// Stage 4, time integration. One scheme per scene (integration.scheme), each split into the part
// before the force evaluation (`before_forces`) and the part after it (`after_forces`):
//
// verlet (default), velocity Verlet / leapfrog-kick-drift-kick:
//     v += dt/2 a(n);  x += dt v;  [forces at x(n+1) with the half-step v];  v += dt/2 a(n+1)
//   Second order for position-dependent forces. The dashpots and the drag see the half-step velocity,
//   which makes the damping term first-order accurate in dt (exact for gamma = 0); the tangential
//   spring grows by v_t(n+1/2) dt, the exact tangential displacement of the step.
// euler, semi-implicit (symplectic) Euler:
//     [forces at x(n), v(n)];  v += dt a(n);  x += dt v(n+1)
//   First order; same stability limit as Verlet for an undamped spring (omega dt < 2).
// gear5, Gear predictor-corrector with 6 values (x, dt v, dt^2 a/2, ... up to the 5th derivative):
//     predict by Taylor (Pascal triangle); [forces at the predicted x, v]; correct every value by
//     alpha_k (dt^2/2 a_forces - predicted dt^2/2 a). alpha = (3/20, 251/360, 1, 11/18, 1/6, 1/60):
//     Gear's coefficients for second-order equations whose forces depend on velocity (3/16 -> 3/20).
//     High order for smooth forces; contact onset/offset is not smooth, so its observed order in a
//     collision is lower (see the numerics study), and its stability limit is smaller than Verlet's.
// Parked bodies (active = 0) are not moved.
#pragma once

#include <memory>
#include <string>

#include "exitflow/bodies.hpp"

namespace exitflow {

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void before_forces(Bodies& b, double dt) = 0;
  virtual void after_forces(Bodies& b, double dt) = 0;
  // Re-initialise the scheme's private state of body i after it was placed by hand (re-injection).
  virtual void reset_body(const Bodies& b, int i) { (void)b; (void)i; }
  // Largest stable dt * omega0 for an undamped linear spring (omega0 = sqrt(k/m)).
  virtual double stability_omega_dt() const = 0;
  // Order of the scheme for smooth forces (for documentation and tests).
  virtual int order() const = 0;
};

std::unique_ptr<Integrator> make_integrator(const std::string& scheme, const Bodies& b);

}  // namespace exitflow
