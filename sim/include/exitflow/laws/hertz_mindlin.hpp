// contact.law: hertz_mindlin, a Hertzian normal force with a Mindlin-like tangential spring (LAMMPS's
// pair gran/hertz/history, its sqrt(delta R_eff) folded into the coefficients):
//
//   F_n = sqrt(delta) (k_n delta - m_ij gamma_n v_n)                       (Hertz: k_n delta^(3/2))
//   F_t = sqrt(delta) (-k_t xi - m_ij gamma_t v_t),  |k_t sqrt(delta) xi| <= mu max(0, F_n)
//
// delta, v_n, v_t, m_ij (the dashpots' mass: contact.damping_mass) and the spring xi (Cundall-Strack:
// advanced by v_t dt, cut back to the Coulomb limit when it slides) as in laws/spring_dashpot.hpp;
// contact.clamp_normal clamps F_n at zero as there. The stiffnesses grow as sqrt(delta), the width of a
// Hertz contact, so the contact stiffens as it is pressed: a collision is shorter and shallower at higher speed. k_n = (4/3) E* sqrt(R*) for
// spheres of effective modulus E* and radius R*; the defaults give the stiffness and damping of the
// paper's spring_dashpot (k_n = 1e6 N/m, gamma_n = 40 1/s, k_t = 1e5 N/m) at an overlap of 1 mm.
//
// Closed forms, undamped (m_ij delta'' = -k_n delta^(3/2), from delta = 0 at speed v): the largest
// overlap delta* = (5 m_ij v^2 / (4 k_n))^(2/5), the duration t_c = 2 I delta* / v with
// I = int_0^1 (1 - x^(5/2))^(-1/2) dx = (2/5) B(2/5, 1/2) = 1.4716, and e = 1. With damping, e falls
// with the speed (the dashpot's share of F_n grows as v^(1/5)), and collision() solves the head-on
// contact numerically. The time step's contact (contact_time, omega_normal) is the head-on one at
// contact.hertz_v_ref; faster impacts are shorter, as t_c ~ v^(-1/5).
// Tested in tests/test_dynamics.cpp (HertzMindlin.*): overlap, duration and restitution of simulated
// head-on collisions against these, at two speeds; the force and its Coulomb cut.
#pragma once

#include <cmath>

#include "exitflow/contact_law.hpp"
#include "exitflow/law_math.hpp"

namespace exitflow {

// Its keys (contact.hertz_*), with their defaults.
struct HertzMindlinCoefficients {
  double hertz_k_n = 3.0e7;
  double hertz_k_t = 3.0e6;
  double hertz_gamma_n = 1.25e3;
  double hertz_gamma_t = 0.0;
  double hertz_v_ref = 1.0;

  void keys(KeyTable& t) {
    t.add({"hertz_k_n", "N/m^(3/2) (law: hertz_mindlin)", &hertz_k_n, positive(), {}, "normal stiffness k_n: F_n = k_n delta^(3/2)"});
    t.add({"hertz_k_t", "N/m^(3/2) (law: hertz_mindlin)", &hertz_k_t, nonnegative(), {}, "tangential stiffness: the spring's k_t sqrt(delta)"});
    t.add({"hertz_gamma_n", "1/(s m^(1/2)) (law: hertz_mindlin)", &hertz_gamma_n, nonnegative(), {}, "normal damping: F_n = sqrt(delta) (k_n delta - m_ij gamma_n v_n)"});
    t.add({"hertz_gamma_t", "1/(s m^(1/2)) (law: hertz_mindlin)", &hertz_gamma_t, nonnegative(), {}, "tangential damping: sqrt(delta) m_ij gamma_t v_t"});
    t.add({"hertz_v_ref", "m/s (law: hertz_mindlin)", &hertz_v_ref, positive(), {}, "impact speed of the head-on contact that sets the time step and the restitution reported"});
  }
};

class HertzMindlin final : public ContactLaw {
 public:
  using Coefficients = HertzMindlinCoefficients;
  static constexpr const char* kName = "hertz_mindlin";
  static constexpr const char* kDoc =
      "Hertz normal force k_n delta^(3/2) with damping, tangential spring k_t sqrt(delta) capped by Coulomb "
      "(LAMMPS gran/hertz/history)";
  double k_n, k_t, gamma_n, gamma_t, v_ref;  // N/m^(3/2), N/m^(3/2), 1/(s m^(1/2)), 1/(s m^(1/2)), m/s
  bool clamp_normal;

  explicit HertzMindlin(const ContactParams& p) : HertzMindlin(coefficients<Coefficients>(p), p.clamp_normal) {}
  HertzMindlin(const Coefficients& c, bool clamp)
      : k_n(c.hertz_k_n), k_t(c.hertz_k_t), gamma_n(c.hertz_gamma_n), gamma_t(c.hertz_gamma_t), v_ref(c.hertz_v_ref),
        clamp_normal(clamp) {}

  // The force (contact_law.hpp) on every path: V is a double or a vector of them (law_math.hpp).
  template <bool Friction, class D, class V>
  [[gnu::always_inline]] inline void force(D d, V delta, V vn, V vt, V m_ij, double mu, double dt, V& xi, V& fn,
                                           V& ft) const {
    const V root = Sqrt(delta);
    fn = root * (Set(d, k_n) * delta - m_ij * Set(d, gamma_n) * vn);
    const V fcap = Max0(d, fn);
    if (clamp_normal) fn = fcap;
    if constexpr (Friction) {
      ft = CoulombSpring(d, Set(d, k_t) * root, vt, dt, Set(d, mu) * fcap, xi) - root * m_ij * Set(d, gamma_t) * vt;
    } else {
      ft = Neg(root * m_ij) * Set(d, gamma_t) * vt;
    }
  }

  // I = int_0^1 (1 - x^(5/2))^(-1/2) dx: t_c = 2 I delta* / v undamped.
  static double duration_integral() { return 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9); }
  // m, the largest overlap of an undamped head-on contact of reduced mass m_ij at speed v.
  double largest_overlap(double m_ij, double v) const { return std::pow(1.25 * m_ij * v * v / k_n, 0.4); }

  const char* name() const override { return kName; }
  bool tangential_spring() const override { return k_t > 0; }
  double energy(double delta, double xi) const override {
    return 0.4 * k_n * delta * delta * std::sqrt(delta) + 0.5 * k_t * std::sqrt(delta) * xi * xi;
  }
  // The springs' frequencies at their stiffest in the head-on contact at v_ref of mass 1 / inv_m: the
  // normal stiffness dF_n/d delta = 1.5 k_n sqrt(delta*), the tangential k_t sqrt(delta*).
  double omega_normal(double inv_m) const override {
    return inv_m > 0 ? std::sqrt(1.5 * k_n * std::sqrt(largest_overlap(1 / inv_m, v_ref)) * inv_m) : 0.0;
  }
  double omega_tangential(double inv_m) const override {
    return inv_m > 0 ? std::sqrt(k_t * std::sqrt(largest_overlap(1 / inv_m, v_ref)) * inv_m) : 0.0;
  }
  double damping_normal(double, double delta_max) const override { return gamma_n * std::sqrt(delta_max); }
  double damping_tangential(double, double delta_max) const override { return gamma_t * std::sqrt(delta_max); }
  // Undamped: omega_normal = sqrt(15/8) v / delta*, so t_c = 2 I sqrt(15/8) / omega whatever the mass
  // and speed (the dashpot lengthens it a little: collision()).
  double contact_time(double omega) const override { return 2 * duration_integral() * std::sqrt(15.0 / 8.0) / omega; }
  bool clamped() const override { return clamp_normal; }
  using ContactLaw::collision;
  // The head-on contact at v_ref: m_ij delta'' = -F_n(delta, delta') from delta = 0, the dashpot's
  // mass m_d (contact.damping_mass), by fourth-order Runge-Kutta in steps of 1/4000 of the undamped
  // duration, until delta = 0 (clamped: until F_n = 0), the end found by linear interpolation within
  // the last step. omega_d: pi / t_c.
  Collision collision(double m_ij, double m_d, bool clamped) const override {
    Collision c{};
    c.gamma_n = gamma_n;
    c.omega0 = omega_normal(1 / m_ij);
    const double t0 = 2 * duration_integral() * largest_overlap(m_ij, v_ref) / v_ref;
    c.t_c = t0;
    c.restitution = 1.0;
    if (gamma_n > 0) {
      // delta' = u, m_ij u' = -F_n; F_n = sqrt(delta) (k_n delta + m_d gamma_n u), v_n = -u.
      const auto force_n = [&](double x, double u) { return x > 0 ? std::sqrt(x) * (k_n * x + m_d * gamma_n * u) : 0.0; };
      const auto ended = [&](double x, double u) { return x <= 0 || (clamped && force_n(x, u) <= 0); };
      const double h = t0 / 4000;
      double x = 0, u = v_ref, t = 0;
      for (int s = 0; s < 400000; ++s) {  // at most 100 undamped durations
        const double k1x = u, k1u = -force_n(x, u) / m_ij;
        const double k2x = u + 0.5 * h * k1u, k2u = -force_n(x + 0.5 * h * k1x, k2x) / m_ij;
        const double k3x = u + 0.5 * h * k2u, k3u = -force_n(x + 0.5 * h * k2x, k3x) / m_ij;
        const double k4x = u + h * k3u, k4u = -force_n(x + h * k3x, k4x) / m_ij;
        const double x1 = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), u1 = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (ended(x1, u1)) {  // the fraction of the step at which delta (clamped: F_n) reaches zero
          const bool by_force = clamped && x1 > 0;
          const double a = by_force ? force_n(x, u) : x, b = by_force ? force_n(x1, u1) : x1;
          const double f = a / (a - b);
          t += f * h;
          u += f * (u1 - u);
          break;
        }
        x = x1, u = u1, t += h;
      }
      c.t_c = t;
      c.restitution = -u / v_ref;
    }
    c.omega_d = M_PI / c.t_c;
    return c;
  }
};

}  // namespace exitflow
