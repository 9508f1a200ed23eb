// contact.law: spring_dashpot, the paper's Eqs. (4)-(6) (the default).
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
// contact.clamp_normal = true also clamps F_n itself.
//
// Closed forms of the linear spring-dashpot m_ij delta'' + m_ij gamma_n delta' + k_n delta = 0:
// omega0 = sqrt(k_n/m_ij), omega_d = sqrt(omega0^2 - gamma_n^2/4), t_c = pi/omega_d,
// e = exp(-pi gamma_n / (2 omega_d)); clamped, the contact ends when F_n = 0, before delta = 0.
// contact.damping_mass: particle puts the mass m_d = (m_i + m_j)/2 in the dashpots (params.hpp): then
// gamma_n m_d / m_ij takes the place of gamma_n in these.
//
// contact.restitution (e, instead of gamma_n; MercuryDPM's and LAMMPS's damping coeff_restitution
// route): e depends on gamma_n / omega0 only, so each pair gets the gamma_n of its own m_ij,
//   gamma_n = g omega0 = g sqrt(k_n/m_ij),   g = 2 L / sqrt(pi^2 + L^2),  L = -ln e
// (the inverse of e above); the force's m_ij gamma_n is then g sqrt(k_n) sqrt(m_ij). e = 1 gives g = 0
// (no damping), e = 0 g = 2 (critical damping: the pair never separates, e = 0 in the closed form).
// With contact.clamp_normal the target is the clamped law's e: g solved from the clamped closed form
// (bisection, once); it falls from 1 at g = 0 to e^-2 = 0.1353 at critical damping, so clamped targets
// must be above e^-2 (scene.cpp says so). Only with damping_mass: reduced (scene.cpp).
// Tested against simulated collisions in tests/test_dynamics.cpp (Collision.*, Restitution.*).
#pragma once

#include <cmath>

#include "exitflow/contact_law.hpp"
#include "exitflow/law_math.hpp"

namespace exitflow {

// Its keys (contact.k_n, ...): the coefficients of Eqs. (4)-(6), with their defaults.
struct SpringDashpotCoefficients {
  double k_n = 1.0e6;
  double k_t = 1.0e5;
  double gamma_n = 40.0;
  double gamma_t = 0.0;
  double restitution = NAN;  // not given: gamma_n is used

  void keys(KeyTable& t) {
    t.add({"k_n", "N/m", &k_n, positive(), {}, "normal stiffness k_n, Eq. (5)"});
    t.add({"k_t", "N/m", &k_t, nonnegative(), {}, "tangential stiffness k_t, Eq. (5)"});
    t.add({"gamma_n", "1/s", &gamma_n, nonnegative(), {}, "normal viscous coefficient gamma_n, Eq. (6)"});
    t.add({"gamma_t", "1/s", &gamma_t, nonnegative(), {}, "tangential viscous coefficient gamma_t, Eq. (6)"});
    t.add({"restitution", "(null: gamma_n is used)", &restitution, closed(0, 1), {},
           "normal restitution e_n of a head-on contact, instead of gamma_n: each pair gets gamma_n = 2 L omega0 / "
           "sqrt(pi^2 + L^2), L = -ln e, omega0 = sqrt(k_n/m_ij) (1: no damping; 0: critical; with clamp_normal the "
           "clamped law's e, above e^-2); law spring_dashpot, damping_mass reduced",
           Registered::none, "gamma_n"});
  }
};

class SpringDashpot final : public ContactLaw, public SpringDashpotCoefficients {
 public:
  using Coefficients = SpringDashpotCoefficients;
  static constexpr const char* kName = "spring_dashpot";
  static constexpr const char* kDoc = "paper Eqs. (4)-(6): linear spring-dashpot, Cundall-Strack friction";
  bool clamp_normal;
  // contact.restitution given: g = gamma_n / omega0, the same for every pair, and eta = g sqrt(k_n), so
  // that a pair's m_ij gamma_n is eta sqrt(m_ij).
  bool by_restitution;
  double g, eta;

  explicit SpringDashpot(const ContactParams& p)
      : Coefficients(coefficients<Coefficients>(p)), clamp_normal(p.clamp_normal),
        by_restitution(!std::isnan(restitution)), g(by_restitution ? damping_for(restitution, clamp_normal) : 0.0),
        eta(g * std::sqrt(k_n)) {}

  // The lowest restitution of the clamped law (at critical damping): clamped targets must be above it.
  static constexpr double kClampedRestitutionMin = 0.1353352832366127;  // e^-2

  // The force (contact_law.hpp) on every path: V is a double or a vector of them (law_math.hpp).
  template <bool Friction, class D, class V>
  [[gnu::always_inline]] inline void force(D d, V delta, V vn, V vt, V m_ij, double mu, double dt, V& xi, V& fn,
                                           V& ft) const {
    const V damping = by_restitution ? Set(d, eta) * Sqrt(m_ij) : m_ij * Set(d, gamma_n);  // m_ij gamma_n
    fn = Set(d, k_n) * delta - damping * vn;
    const V fcap = Max0(d, fn);
    if (clamp_normal) fn = fcap;
    if constexpr (Friction) {
      ft = CoulombSpring(d, Set(d, k_t), vt, dt, Set(d, mu) * fcap, xi) - m_ij * Set(d, gamma_t) * vt;
    } else {
      ft = Neg(m_ij) * Set(d, gamma_t) * vt;
    }
  }

  const char* name() const override { return kName; }
  bool tangential_spring() const override { return k_t > 0; }
  double energy(double delta, double xi) const override { return 0.5 * k_n * delta * delta + 0.5 * k_t * xi * xi; }
  double omega_normal(double inv_m) const override { return std::sqrt(k_n * inv_m); }
  double omega_tangential(double inv_m) const override { return std::sqrt(k_t * inv_m); }
  // 1/s, gamma_n of a pair of reduced mass m_ij (each its own with contact.restitution).
  double gamma_n_of(double m_ij) const { return by_restitution ? g * std::sqrt(k_n / m_ij) : gamma_n; }
  double damping_normal(double inv_m, double) const override {
    return by_restitution ? g * std::sqrt(k_n * inv_m) : gamma_n;
  }
  double damping_tangential(double, double) const override { return gamma_t; }
  double contact_time(double omega) const override {
    const double gamma = by_restitution ? g * omega : gamma_n;
    const double wd2 = omega * omega - 0.25 * gamma * gamma;
    return M_PI / std::sqrt(wd2 > 0 ? wd2 : omega * omega);
  }
  bool clamped() const override { return clamp_normal; }
  using ContactLaw::collision;
  Collision collision(double m_ij, double m_d, bool clamped) const override {
    Collision c = linear(k_n / m_ij, gamma_n_of(m_ij) * (m_d / m_ij), clamped);
    c.gamma_n = gamma_n_of(m_ij);
    return c;
  }
  // The head-on contact delta'' + gamma delta' + omega0^2 delta = 0 (omega0^2 = w02, 1/s^2).
  static Collision linear(double w02, double gamma, bool clamped) {
    Collision c{};
    c.omega0 = std::sqrt(w02);
    const double wd2 = w02 - 0.25 * gamma * gamma;
    c.omega_d = wd2 > 0 ? std::sqrt(wd2) : 0.0;
    c.t_c = M_PI / (c.omega_d > 0 ? c.omega_d : c.omega0);
    c.restitution = c.omega_d > 0 ? std::exp(-0.5 * gamma * M_PI / c.omega_d) : 0.0;
    if (!clamped || c.omega_d <= 0) return c;
    // delta(t) = (v/w_d) e^{-b t} sin(w_d t), b = gamma/2. F_n = 0 when
    // sin(phi) (w0^2 - 2 b^2)/w_d + 2 b cos(phi) = 0, phi = w_d t in (0, pi).
    const double b = 0.5 * gamma;
    const double A = (c.omega0 * c.omega0 - 2 * b * b) / c.omega_d, B = 2 * b;
    const double phi = std::atan2(B, -A);
    c.t_c = phi / c.omega_d;
    c.restitution = -std::exp(-b * c.t_c) * (std::cos(phi) - (b / c.omega_d) * std::sin(phi));
    return c;
  }
  // g = gamma_n / omega0 that gives restitution e (in [0, 1]; clamped: in (e^-2, 1]). Unclamped the
  // inverse of e = exp(-pi gamma / (2 omega_d)), written so that e = 0 (L = inf) gives 2 and e = 1
  // gives 0; clamped by bisection of the clamped closed form over g in [0, 2), where it decreases.
  static double damping_for(double e, bool clamped) {
    const double L = -std::log(e);
    if (!clamped) return 2 / std::sqrt(1 + M_PI * M_PI / (L * L));
    double lo = 0, hi = 2;
    for (int k = 0; k < 200 && lo < hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (linear(1.0, mid, true).restitution > e ? lo : hi) = mid;
    }
    return lo;
  }
};

// The law with k_n and gamma_n, every other key at its default: closed forms for tests and studies.
inline SpringDashpot spring_dashpot(double k_n, double gamma_n) {
  ContactParams p;
  p.coefficients = {{"k_n", k_n}, {"gamma_n", gamma_n}};
  return SpringDashpot(p);
}

}  // namespace exitflow
