// Stage 6, measurement, when a scene asks for it (measure.fields, FieldsParams in params.hpp): the
// coarse-grained continuum fields of Weinhart, Thornton, Luding & Bokhove, "From discrete particles to
// continuum fields near a boundary", Granular Matter 14, 289 (2012), as MercuryCG computes them, at
// fixed points, averaged over the samples of a time window. Only the writer of fields.csv (output.cpp)
// builds one: a run without fields has none of this. The fields only read the state.
//
// With a kernel W (normalised: its integral over the plane is 1), the sums of one sample are
//   packing fraction  phi(r) = sum_i A_i W(r - r_i)   (A_i the particle's true area: a point-mass
//                                                       approximation, the area counted at its centre)
//   mass density      rho(r) = sum_i m_i W(r - r_i)          number density  n(r) = sum_i W(r - r_i)
//   momentum          p(r)   = sum_i m_i v_i W(r - r_i)      number flux     j(r) = sum_i v_i W(r - r_i)
//   momentum flux     k(r)   = sum_i m_i v_i (x) v_i W(r - r_i)
//   contact stress    sigma^c(r) = sum over contacts, for each body b of the contact (both bodies of a
//                     pair, the one body of a wall contact): f_b (x) a_b int_0^1 W(r - r_b + s a_b) ds,
//                     f_b the contact's force on b, a_b = r_b - c the branch from the contact point c
//                     to b's centre (the integral runs along it, from the centre to c).
// For disks c lies on the line of the centres and the pair's two branches are Weinhart's one term
// f_ij (x) r_ij int_0^1 W(r - r_i + s r_ij) ds (r_ij = r_i - r_j); a wall contact's branch is his
// boundary term. The stress is then balanced up to the contact points: no force density of the walls
// is left over, and the stress of a particle ends where it touches a wall. Sign: compressive positive
// (a resting pile has sigma_yy > 0, the weight above per unit width), as MercuryCG's.
// The line integral: 3-point Gauss-Legendre along each branch (exact for a polynomial of degree 5 in s;
// for the Gaussian kernel its relative error is about 7e-6 (L/w)^6 for a branch of length L, below 1e-7
// for L = w/2; tests/test_fields.cpp measures both kernels).
//
// Averages over the S samples (the bar): v = p / rho, and the kinetic stress with the fluctuations
// about the averaged field v at the point (MercuryCG's k - rho v (x) v, compressive positive):
//   sigma^k = k_bar - p_bar (x) p_bar / rho_bar,
// so it holds the fluctuations in time at the point as well as those between the particles.
//
// At the walls the kernel is not cut: near a wall part of a particle's W lies beyond it, so the fields
// fall off over about 3 w at the walls and the mass leaks out of the domain: a grid over the inner
// box of the container holds less than the total mass, one reaching 3 w beyond every wall all of it.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/checkpoint.hpp"
#include "exitflow/contact_record.hpp"
#include "exitflow/params.hpp"

namespace exitflow {

// W(r), a function of r^2, zero at r >= cutoff(), with unit integral over the plane.
//   gaussian: W = exp(-r^2 / 2 w^2) / (2 pi w^2 (1 - exp(-9/2))), r < 3 w (normalised over that disc)
//   lucy:     W = 5 / (pi c^2) (1 + 3 q) (1 - q)^3, q = r / c < 1 (Lucy's 2D polynomial, c = width)
class Kernel {
 public:
  Kernel(const std::string& name, double width);
  double cutoff() const { return cutoff_; }  // m
  double sigma() const { return sigma_; }    // m, the standard deviation of one coordinate
  // The Gaussian is a (1/m^2) exp(b x^2) exp(b y^2): deposit() evaluates it by rows and columns.
  bool gaussian() const { return gaussian_; }
  double a() const { return a_; }
  double b() const { return b_; }
  double operator()(double r2) const {       // 1/m^2, for r2 < cutoff()^2
    if (gaussian_) return a_ * std::exp(b_ * r2);
    const double q = std::sqrt(r2) * b_, u = 1 - q;
    return a_ * (1 + 3 * q) * u * u * u;
  }

 private:
  bool gaussian_;
  double a_, b_, cutoff_, sigma_;
};

// The points: a grid of nx * ny cell centres, x fastest (the order of VTK's ImageData), or nx points
// on a line from `origin` in steps of `step`, both ends included.
struct FieldPoints {
  bool grid = false;
  Vec2 origin, step;  // m: the first point; the cell size (grid) or the step to the next point (line)
  int nx = 0, ny = 1;
  int size() const { return nx * ny; }
  Vec2 at(int k) const {
    return grid ? Vec2{origin.x + (k % nx) * step.x, origin.y + (k / nx) * step.y} : origin + k * step;
  }
};
// The points of measure.fields in this scene (its exit from -half_exit to half_exit at y = 0).
FieldPoints field_points(const Params& p, double half_exit);

// The averaged fields at one point (2D: per unit area, per unit length).
struct FieldValues {
  double phi, rho, n;                 // -, kg/m^2, 1/m^2
  double vx, vy;                      // m/s, p / rho (0 where rho = 0)
  double jx, jy;                      // 1/(m s), number flux
  double sk_xx, sk_xy, sk_yy;         // N/m, kinetic stress
  double sc_xx, sc_xy, sc_yx, sc_yy;  // N/m, contact stress: sc_xy = sum f_x a_y ...
};

class CoarseGraining {
 public:
  CoarseGraining(const Kernel& w, const FieldPoints& points);
  // Adds one sample: the active bodies and the contacts recorded at this state.
  void sample(const Bodies& b, const std::vector<ContactRecord>& contacts);
  long samples() const { return samples_; }
  const FieldPoints& points() const { return points_; }
  std::vector<FieldValues> averages() const;  // one per point; zeros before the first sample
  // Checkpoints (checkpoint.hpp): the sums so far and their count.
  void save(CheckpointOut& out) const;
  void load(CheckpointIn& in);

 private:
  template <class Add>
  void deposit(Vec2 c, Add&& add);  // add(point, W(point - c)) for every point within the cut-off
  void branch(Vec2 centre, Vec2 contact, Vec2 force);

  Kernel w_;
  FieldPoints points_;
  std::vector<double> sum_;  // kSums per point
  long samples_ = 0;
  std::vector<std::uint8_t> near_;  // per body: it may reach a point (sample's scratch)
  std::vector<double> column_;      // deposit's scratch: the Gaussian's factor of each column
};

}  // namespace exitflow
