// Stage 4, time integration. See integrate.hpp for the schemes and where forces are evaluated.
#include "exitflow/integrate.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace exitflow {
namespace {

class Verlet final : public Integrator {
 public:
  void before_forces(Bodies& b, double dt) override {
    kick(b, 0.5 * dt);
    const int n = b.size();
    for (int i = 0; i < n; ++i) {
      if (!b.active[i]) continue;
      b.x[i] += dt * b.vx[i];
      b.y[i] += dt * b.vy[i];
      b.th[i] += dt * b.w[i];
    }
  }
  void after_forces(Bodies& b, double dt) override { kick(b, 0.5 * dt); }
  double stability_omega_dt() const override { return 2.0; }
  int order() const override { return 2; }

 private:
  static void kick(Bodies& b, double h) {
    const int n = b.size();
    for (int i = 0; i < n; ++i) {
      if (!b.active[i]) continue;
      b.vx[i] += h * b.fx[i] * b.inv_m[i];
      b.vy[i] += h * b.fy[i] * b.inv_m[i];
      b.w[i] += h * b.tq[i] * b.inv_I[i];
    }
  }
};

class Euler final : public Integrator {
 public:
  void before_forces(Bodies&, double) override {}
  void after_forces(Bodies& b, double dt) override {
    const int n = b.size();
    for (int i = 0; i < n; ++i) {
      if (!b.active[i]) continue;
      b.vx[i] += dt * b.fx[i] * b.inv_m[i];
      b.vy[i] += dt * b.fy[i] * b.inv_m[i];
      b.w[i] += dt * b.tq[i] * b.inv_I[i];
      b.x[i] += dt * b.vx[i];
      b.y[i] += dt * b.vy[i];
      b.th[i] += dt * b.w[i];
    }
  }
  double stability_omega_dt() const override { return 2.0; }
  int order() const override { return 1; }
};

// Gear 6-value predictor-corrector. For each degree of freedom q (x, y, theta) it keeps the scaled
// derivatives q1 = dt q', q2 = dt^2 q''/2, q3 = dt^3 q'''/6, q4, q5; q0 is the position in Bodies.
class Gear5 final : public Integrator {
 public:
  explicit Gear5(const Bodies& b) {
    for (auto& dof : d_)
      for (auto& v : dof) v.assign(b.size(), 0.0);
    first_ = true;
  }
  void reset_body(const Bodies&, int i) override {
    for (auto& dof : d_)
      for (int k = 1; k <= 5; ++k) dof[k][i] = 0.0;  // placed at rest, derivatives unknown
  }
  void before_forces(Bodies& b, double dt) override {
    const int n = b.size();
    if (first_) start(b, dt, n);
    for (int q = 0; q < 3; ++q) {
      std::vector<double>& q0 = pos(b, q);
      auto& d = d_[q];
      for (int i = 0; i < n; ++i) {
        if (!b.active[i]) continue;
        q0[i] += d[1][i] + d[2][i] + d[3][i] + d[4][i] + d[5][i];
        d[1][i] += 2 * d[2][i] + 3 * d[3][i] + 4 * d[4][i] + 5 * d[5][i];
        d[2][i] += 3 * d[3][i] + 6 * d[4][i] + 10 * d[5][i];
        d[3][i] += 4 * d[4][i] + 10 * d[5][i];
        d[4][i] += 5 * d[5][i];
      }
      std::vector<double>& v = vel(b, q);
      for (int i = 0; i < n; ++i)
        if (b.active[i]) v[i] = d[1][i] / dt;
    }
  }
  void after_forces(Bodies& b, double dt) override {
    static constexpr std::array<double, 6> alpha{3.0 / 20, 251.0 / 360, 1.0, 11.0 / 18, 1.0 / 6,
                                                 1.0 / 60};
    const int n = b.size();
    const double h2 = 0.5 * dt * dt;
    for (int q = 0; q < 3; ++q) {
      std::vector<double>& q0 = pos(b, q);
      std::vector<double>& v = vel(b, q);
      const std::vector<double>& f = q == 0 ? b.fx : q == 1 ? b.fy : b.tq;
      const std::vector<double>& inv = q == 2 ? b.inv_I : b.inv_m;
      auto& d = d_[q];
      for (int i = 0; i < n; ++i) {
        if (!b.active[i]) continue;
        const double corr = h2 * f[i] * inv[i] - d[2][i];
        q0[i] += alpha[0] * corr;
        d[1][i] += alpha[1] * corr;
        d[2][i] += alpha[2] * corr;
        d[3][i] += alpha[3] * corr;
        d[4][i] += alpha[4] * corr;
        d[5][i] += alpha[5] * corr;
        v[i] = d[1][i] / dt;
      }
    }
  }
  // Measured by the stability study (study/): undamped spring, 6-value Gear, alpha0 = 3/20.
  double stability_omega_dt() const override { return kGearStability; }
  int order() const override { return 5; }
  static constexpr double kGearStability = 0.9;

 private:
  static std::vector<double>& pos(Bodies& b, int q) { return q == 0 ? b.x : q == 1 ? b.y : b.th; }
  static std::vector<double>& vel(Bodies& b, int q) { return q == 0 ? b.vx : q == 1 ? b.vy : b.w; }
  // First step: q1 and q2 from the velocities and the forces already in Bodies; higher ones zero.
  void start(Bodies& b, double dt, int n) {
    for (int q = 0; q < 3; ++q) {
      const std::vector<double>& v = vel(b, q);
      const std::vector<double>& f = q == 0 ? b.fx : q == 1 ? b.fy : b.tq;
      const std::vector<double>& inv = q == 2 ? b.inv_I : b.inv_m;
      for (int i = 0; i < n; ++i) {
        d_[q][1][i] = dt * v[i];
        d_[q][2][i] = 0.5 * dt * dt * f[i] * inv[i];
      }
    }
    first_ = false;
  }
  std::array<std::array<std::vector<double>, 6>, 3> d_;
  bool first_ = true;
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(const std::string& scheme, const Bodies& b) {
  if (scheme == "verlet") return std::make_unique<Verlet>();
  if (scheme == "euler") return std::make_unique<Euler>();
  if (scheme == "gear5") return std::make_unique<Gear5>(b);
  throw std::invalid_argument("unknown integration scheme '" + scheme + "'");
}

}  // namespace exitflow
