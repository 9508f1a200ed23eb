// A contact law is one unit (LAMMPS's pair style habit): one class owns the force of a touching pair,
// the energy stored in a contact, and the closed forms of an isolated contact (natural frequency,
// contact duration, restitution for a reduced mass, with and without the normal clamp). The time step
// (world.cpp), the energy output (measure.cpp), the Box2D cross-check and the simple cases read the
// closed forms from it, through this interface; the pair loops (contacts_*.cpp) and the vector
// kernels (contacts_simd.cpp) are templated on the concrete law and call its force() directly, so the
// interface costs nothing per pair.
//
// The laws: laws/*.hpp, listed in ContactLaws (contact_laws.hpp) under the name `contact.law` takes
// (Law::kName). Adding a law = one header in laws/ (a final class deriving from ContactLaw with kName,
// kDoc and a force() of the signature below), its line in contact_laws.hpp, and tests of its closed
// forms against a simulated collision (tests/test_dynamics.cpp).
//
// The force, called for every touching pair of every step, written once for every path over the value
// type V (law_math.hpp: a double, or a vector of doubles with one pair per lane):
//   template <bool Friction, class D, class V>
//   [[gnu::always_inline]] inline void force(D d, V delta, V vn, V vt, V m_ij, double mu, double dt,
//                                            V& xi, V& fn, V& ft) const;
// d: the tag of V (Set(d, x): the constant x); delta: overlap (m, > 0); vn, vt: normal and tangential
// contact velocity of A relative to B (m/s); m_ij: the dashpots' mass (kg; the neighbour list's
// dashpot_mass, neighbours.hpp): the reduced mass, or with contact.damping_mass: particle the pair's
// mean mass; mu: Coulomb coefficient of the pair; dt: increment of the tangential spring xi (m, kept
// per contact; 0: evaluate without advancing it); out: fn (N, along n from B to A, > 0 repels) and ft (N, along t = (-n_y, n_x)).
// Friction = false: the scene has no friction (xi unused). Branches on V are IfThenElse, so that every
// lane takes its own (each path gets the same bits: tests/test_simd.cpp).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>

#include "exitflow/keys.hpp"
#include "exitflow/params.hpp"

namespace exitflow {

// An isolated head-on contact of reduced mass m_ij.
struct Collision {
  double omega0;       // 1/s, natural frequency of the undamped normal spring
  double omega_d;      // 1/s, damped frequency; 0 when overdamped
  double t_c;          // s, contact duration
  double restitution;  // -, normal restitution e (0 when overdamped)
  double gamma_n;      // the normal dashpot's coefficient of this pair (spring_dashpot: 1/s; 0: none)
};

class ContactLaw {
 public:
  virtual ~ContactLaw() = default;
  virtual const char* name() const = 0;
  // Whether the force keeps a tangential spring per contact (its xi): the contacts then carry the
  // springs from step to step where the scene has friction (Contacts::friction()).
  virtual bool tangential_spring() const = 0;
  // J, energy stored in one contact of overlap delta (m) and tangential spring xi (m).
  virtual double energy(double delta, double xi) const = 0;
  // 1/s, natural frequency of the normal / tangential spring for an inverse effective mass inv_m (1/kg).
  virtual double omega_normal(double inv_m) const = 0;
  virtual double omega_tangential(double inv_m) const = 0;
  // 1/s, rates of the normal / tangential dashpots (they act on the relative velocity with m_ij) for an
  // inverse effective mass inv_m (1/kg), at overlaps up to delta_max (m): for the scheme's stability
  // limit (Integrator::stable_dt).
  virtual double damping_normal(double inv_m, double delta_max) const = 0;
  virtual double damping_tangential(double inv_m, double delta_max) const = 0;
  // s, damped duration of a contact whose spring has natural frequency omega (1/s).
  virtual double contact_time(double omega) const = 0;
  // Head-on collision of reduced mass m_ij (kg) whose dashpots use the mass m_d (kg: m_ij, or with
  // contact.damping_mass: particle the pair's mean mass, dashpot_mass in neighbours.hpp); clamped: with
  // F_n = max(0, F_n) in the force.
  virtual Collision collision(double m_ij, double m_d, bool clamped) const = 0;
  // Whether the scene clamps F_n (contact.clamp_normal); collision(m_ij) uses it.
  virtual bool clamped() const = 0;
  // The same with m_d = m_ij (contact.damping_mass: reduced).
  Collision collision(double m_ij, bool clamped) const { return collision(m_ij, m_ij, clamped); }
  Collision collision(double m_ij) const { return collision(m_ij, m_ij, clamped()); }
};

// A law's coefficients as the scene sets them: its struct of keys (laws/*.hpp: the members with their
// defaults, and keys(KeyTable&) with unit, range and meaning, numbers only) with the values of
// p.coefficients for the keys the scene gives.
template <class Coefficients>
Coefficients coefficients(const ContactParams& p) {
  Coefficients c;
  KeyTable t;
  c.keys(t);
  for (const Key& k : t.keys) {
    const auto it = p.coefficients.find(k.key);
    if (it != p.coefficients.end()) *std::get<double*>(k.ptr) = it->second;
  }
  return c;
}

}  // namespace exitflow
