// contact.law: helbing, the contact terms of Helbing, Farkas & Vicsek, Nature 407, 487 (2000):
//
//   F_n = k delta                       (body force; delta = -s > 0 the overlap, k = contact.k_body)
//   F_t = -kappa delta v_t              (sliding friction; kappa = contact.kappa, v_t the tangential
//                                        contact velocity of A relative to B)
//
// No normal damping and no tangential spring: a head-on collision is elastic (e = 1) and lasts half a
// period of the body-force spring, t_c = pi / sqrt(k / m_ij). The friction is a dashpot whose rate
// kappa delta / m_ij grows with the overlap; the time step's stability limit takes it at the largest
// overlap a run allows (measure.max_overlap times the smallest radius: World passes it in).
// Their social repulsion A exp(-s/B) is a force at a distance (distance_forces.hpp, forces: [social]).
// Tested in tests/test_dynamics.cpp (HelbingLaw.*): head-on restitution and contact time, the
// friction force of a sliding contact.
#pragma once

#include <cmath>

#include "exitflow/contact_law.hpp"
#include "exitflow/law_math.hpp"

namespace exitflow {

// Its keys (contact.k_body, contact.kappa), with their defaults: Helbing, Farkas & Vicsek's values.
struct HelbingCoefficients {
  double k_body = 1.2e5;
  double kappa = 2.4e5;

  void keys(KeyTable& t) {
    t.add({"k_body", "N/m (law: helbing)", &k_body, positive(), {}, "body force k delta"});
    t.add({"kappa", "kg/(m s) (law: helbing)", &kappa, nonnegative(), {}, "sliding friction kappa delta v_t"});
  }
};

class HelbingContact final : public ContactLaw {
 public:
  using Coefficients = HelbingCoefficients;
  static constexpr const char* kName = "helbing";
  static constexpr const char* kDoc = "Helbing et al. (2000): body force k delta, sliding friction kappa delta v_t";
  double k, kappa;  // N/m (kg/s^2), kg/(m s)

  explicit HelbingContact(const ContactParams& p) : HelbingContact(coefficients<Coefficients>(p)) {}
  explicit HelbingContact(const Coefficients& c) : k(c.k_body), kappa(c.kappa) {}

  // The force (contact_law.hpp) on every path: V is a double or a vector of them (law_math.hpp).
  template <bool Friction, class D, class V>
  [[gnu::always_inline]] inline void force(D d, V delta, V vn, V vt, V m_ij, double mu, double dt, V& xi, V& fn,
                                           V& ft) const {
    (void)vn, (void)m_ij, (void)mu, (void)dt, (void)xi;
    fn = Set(d, k) * delta;
    ft = Set(d, -kappa) * delta * vt;  // Helbing's friction does not depend on the Coulomb mu
  }

  const char* name() const override { return kName; }
  bool tangential_spring() const override { return false; }  // a dashpot: no spring to keep
  double energy(double delta, double) const override { return 0.5 * k * delta * delta; }
  double omega_normal(double inv_m) const override { return std::sqrt(k * inv_m); }
  double omega_tangential(double) const override { return 0.0; }
  double damping_normal(double, double) const override { return 0.0; }
  double damping_tangential(double inv_m, double delta_max) const override { return kappa * delta_max * inv_m; }
  double contact_time(double omega) const override { return M_PI / omega; }
  bool clamped() const override { return false; }
  using ContactLaw::collision;
  Collision collision(double m_ij, double, bool) const override {
    Collision c{};
    c.omega0 = c.omega_d = std::sqrt(k / m_ij);
    c.t_c = M_PI / c.omega0;
    c.restitution = 1.0;
    return c;
  }
};

}  // namespace exitflow
