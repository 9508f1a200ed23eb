// The contact law, paper Eqs. (4)-(6): one small unit, as a LAMMPS pair style.
//
//   F_n = k_n delta - m_ij gamma_n v_n                       (normal, along n from B to A; > 0 repels)
//   F_t = -k_t xi   - m_ij gamma_t v_t,  |k_t xi| <= mu max(0, F_n)   (Cundall-Strack spring)
//
// delta: overlap (m); v_n, v_t: normal and tangential components of the contact velocity of A relative
// to B (m/s); m_ij = m_i m_j / (m_i + m_j), or m_i against a wall. The tangential spring xi (m) is
// kept per contact; in 2D it is a scalar along t = (-n_y, n_x), so it turns with the contact frame.
// xi grows by v_t dt at each force evaluation (with Verlet, v is the half-step velocity, so the sum is
// exactly the tangential displacement of the contact point); when |k_t xi| exceeds the Coulomb limit
// it is cut back to the limit (sliding). The limit uses the normal force clamped at zero: the dashpot
// makes F_n negative just before separation and a negative cap would flip the friction force.
#pragma once

#include <algorithm>
#include <cmath>

#include "exitflow/params.hpp"

namespace exitflow {

struct ContactLaw {
  double k_n, k_t, gamma_n, gamma_t;  // N/m, N/m, 1/s, 1/s
  bool clamp_normal;

  explicit ContactLaw(const ContactParams& p)
      : k_n(p.k_n), k_t(p.k_t), gamma_n(p.gamma_n), gamma_t(p.gamma_t), clamp_normal(p.clamp_normal) {}

  template <bool Friction>
  void force(double delta, double vn, double vt, double m_ij, double mu, double dt, double& xi,
             double& fn, double& ft) const {
    fn = k_n * delta - m_ij * gamma_n * vn;
    const double fcap = std::max(0.0, fn);
    if (clamp_normal) fn = fcap;
    if constexpr (Friction) {
      xi += vt * dt;
      double fe = -k_t * xi;
      const double limit = mu * fcap;
      if (std::abs(fe) > limit) {
        fe = std::copysign(limit, fe);
        xi = -fe / k_t;
      }
      ft = fe - m_ij * gamma_t * vt;
    } else {
      ft = -m_ij * gamma_t * vt;
    }
  }
};

// Closed forms of the linear spring-dashpot: m_ij delta'' + m_ij gamma_n delta' + k_n delta = 0.
struct Collision {
  double omega0;      // 1/s, sqrt(k_n/m_ij)
  double omega_d;     // 1/s, sqrt(k_n/m_ij - gamma_n^2/4); 0 when overdamped
  double t_c;         // s, contact duration pi/omega_d (pi/omega0 when overdamped)
  double restitution; // e = exp(-pi gamma_n / sqrt(4 k_n/m_ij - gamma_n^2)) (0 when overdamped)
};
Collision collision_closed_form(double k_n, double gamma_n, double m_ij);
// The same when F_n is clamped at zero: the contact ends when F_n = 0, before delta = 0.
Collision collision_closed_form_clamped(double k_n, double gamma_n, double m_ij);

}  // namespace exitflow
