// Stage 4, time integration. See integrate.hpp for the schemes and where forces are evaluated.
#include "exitflow/integrate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "exitflow/parallel.hpp"
#include "exitflow/registries.hpp"

namespace exitflow {
namespace {

// Body i's velocities by the forces over a time h, and its position by the velocities over h.
inline void kick(Bodies& b, int i, double h) {
  b.vx[i] += h * b.fx[i] * b.inv_m[i];
  b.vy[i] += h * b.fy[i] * b.inv_m[i];
  b.w[i] += h * b.tq[i] * b.inv_I[i];
}
inline void drift(Bodies& b, int i, double h) {
  b.x[i] += h * b.vx[i];
  b.y[i] += h * b.vy[i];
  b.th[i] += h * b.w[i];
}

// Verlet's loops over bodies [i0, i1), as kernels over raw arrays (parallel.hpp, for_each_block): the
// same operations as kick() and drift(), in the same order. Parked bodies (active = 0) get a step of 0
// instead of a branch (v + 0 f = v, x + 0 v = x), so the loops have no data-dependent branches.
void kick_block(int i0, int i1, double h, const std::uint8_t* __restrict active, const double* __restrict fx,
                const double* __restrict fy, const double* __restrict tq, const double* __restrict inv_m,
                const double* __restrict inv_I, double* __restrict vx, double* __restrict vy, double* __restrict w) {
  for (int i = i0; i < i1; ++i) {
    const double hi = active[i] ? h : 0.0;
    vx[i] += hi * fx[i] * inv_m[i];
    vy[i] += hi * fy[i] * inv_m[i];
    w[i] += hi * tq[i] * inv_I[i];
  }
}
void drift_block(int i0, int i1, double h, const std::uint8_t* __restrict active, const double* __restrict vx,
                 const double* __restrict vy, const double* __restrict w, double* __restrict x, double* __restrict y,
                 double* __restrict th) {
  for (int i = i0; i < i1; ++i) {
    const double hi = active[i] ? h : 0.0;
    x[i] += hi * vx[i];
    y[i] += hi * vy[i];
    th[i] += hi * w[i];
  }
}
void kick(Bodies& b, int i0, int i1, double h) {
  kick_block(i0, i1, h, b.active.data(), b.fx.data(), b.fy.data(), b.tq.data(), b.inv_m.data(), b.inv_I.data(),
             b.vx.data(), b.vy.data(), b.w.data());
}

class Verlet final : public Integrator {
 public:
  // One pass: half kick, then drift.
  void before_forces(Bodies& b, double dt) override {
    for_each_block(threads, b.size(), [&b, dt](int i0, int i1) {
      kick(b, i0, i1, 0.5 * dt);
      drift_block(i0, i1, dt, b.active.data(), b.vx.data(), b.vy.data(), b.w.data(), b.x.data(), b.y.data(),
                  b.th.data());
    });
  }
  void after_forces(Bodies& b, double dt) override {
    for_each_block(threads, b.size(), [&b, dt](int i0, int i1) { kick(b, i0, i1, 0.5 * dt); });
  }
  double stability_omega_dt() const override { return 2.0; }
  int order() const override { return 2; }
  const char* name() const override { return "verlet"; }
  // State carried between steps, per degree of freedom: x, v and the force of the last evaluation.
  static constexpr int kState = 3;
  void get(const Bodies& b, double* s) const { s[0] = b.x[0], s[1] = b.vx[0], s[2] = b.fx[0]; }
  void set(Bodies& b, const double* s) { b.x[0] = s[0], b.vx[0] = s[1], b.fx[0] = s[2]; }
};

class Euler final : public Integrator {
 public:
  void before_forces(Bodies&, double) override {}
  void after_forces(Bodies& b, double dt) override {
    const int n = b.size();
    for (int i = 0; i < n; ++i) {
      if (!b.active[i]) continue;
      kick(b, i, dt);
      drift(b, i, dt);
    }
  }
  double stability_omega_dt() const override { return 2.0; }
  int order() const override { return 1; }
  const char* name() const override { return "euler"; }
  static constexpr int kState = 2;  // x, v
  void get(const Bodies& b, double* s) const { s[0] = b.x[0], s[1] = b.vx[0]; }
  void set(Bodies& b, const double* s) { b.x[0] = s[0], b.vx[0] = s[1]; }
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
  void permute(const std::vector<int>& order) override {
    for (auto& dof : d_)
      for (auto& v : dof)
        if (v.size() == order.size()) exitflow::permute(v, order);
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
  // Largest stable omega0 dt of the undamped spring: stable_omega_dt("gear5", 0) (the spectral
  // radius of this class's own step; study/stability_map prints it, test_stability checks it).
  // With alpha0 = 3/20 the undamped spring is weakly unstable at every dt: the radius exceeds 1 by
  // ~1e-7 at omega0 dt = 0.186, 4e-6 at 0.3, 2e-4 at 0.5, 0.08 at 0.9. "Stable" here means a growth
  // below 1e-7 per step (a factor e in 1e7 steps). A little damping removes it: with zeta = 0.01 the
  // limit is 0.80, with the paper's zeta = 0.14 it is 0.43, with zeta = 1 only 0.081.
  double stability_omega_dt() const override { return kGearStability; }
  int order() const override { return 5; }
  const char* name() const override { return "gear5"; }
  static constexpr double kGearStability = 0.1857;
  static constexpr int kState = 6;  // x, dt v, dt^2 a/2, ... (the velocity is d1/dt)
  void get(const Bodies& b, double* s) const {
    s[0] = b.x[0];
    for (int k = 1; k <= 5; ++k) s[k] = d_[0][k][0];
  }
  void save(CheckpointOut& out) const override {
    for (const auto& q : d_)
      for (const auto& d : q) out.put(d);
    out.put(first_);
  }
  void load(CheckpointIn& in) override {
    for (auto& q : d_)
      for (auto& d : q) in.get(d);
    in.get(first_);
  }
  void set(Bodies& b, const double* s) {
    b.x[0] = s[0];
    for (int k = 1; k <= 5; ++k) d_[0][k][0] = s[k];
    first_ = false;
  }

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

// Spectral radius of an n x n matrix (row-major) from the growth of its powers: A^(2^k) by repeated
// squaring, renormalised at every squaring, rho = lim |A^N|^(1/N).
double spectral_radius(std::vector<double> a, int n) {
  double log_scale = 0;  // log of the factor divided out so far, per power 2^k
  double power = 1;
  std::vector<double> c(n * n);
  for (int k = 0; k < 40; ++k) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double s = 0;
        for (int l = 0; l < n; ++l) s += a[i * n + l] * a[l * n + j];
        c[i * n + j] = s;
      }
    double m = 0;
    for (double v : c) m = std::max(m, std::abs(v));
    if (m == 0 || !std::isfinite(m)) return m == 0 ? 0.0 : INFINITY;
    for (int i = 0; i < n * n; ++i) a[i] = c[i] / m;
    power *= 2;
    log_scale = 2 * log_scale + std::log(m);
  }
  return std::exp(log_scale / power);
}

// One step of scheme S on one body with the force -W^2 x - G v (dt = 1, m = 1), applied to each unit
// state: the columns of the amplification matrix.
template <class S>
double radius_of(S& scheme, double W, double G) {
  Bodies b;
  b.add(Shape{0.1, 0.0}, 1.0, 0, 0, 0, true);
  b.m[0] = b.inv_m[0] = 1.0;
  constexpr int n = S::kState;
  std::vector<double> a(n * n);
  for (int j = 0; j < n; ++j) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    s[j] = 1;
    scheme.set(b, s);
    scheme.before_forces(b, 1.0);
    b.fx[0] = -W * W * b.x[0] - G * b.vx[0];
    b.fy[0] = b.tq[0] = 0;
    scheme.after_forces(b, 1.0);
    scheme.get(b, s);
    for (int i = 0; i < n; ++i) a[i * n + j] = s[i];
  }
  return spectral_radius(a, n);
}

}  // namespace

double amplification_radius(const std::string& scheme, double omega_dt, double gamma_dt) {
  return schemes().at(scheme, "integration scheme").radius(omega_dt, gamma_dt);
}

double stable_omega_dt(const std::string& scheme, double zeta) {
  constexpr double tol = 1e-7;
  const auto stable = [&](double x) { return amplification_radius(scheme, x, 2 * zeta * x) <= 1 + tol; };
  // Scan for the first unstable omega0 dt (the stable set need not be an interval), then bisect.
  const double step = 0.01;
  double lo = 0, hi = 0;
  for (double x = step; x < 10; x += step) {
    if (!stable(x)) {
      hi = x;
      break;
    }
    lo = x;
  }
  if (hi == 0) return 10;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

double Integrator::stable_dt(double omega0, double gamma) const {
  if (omega0 > 0) return stable_omega_dt(name(), 0.5 * gamma / omega0) / omega0;
  if (gamma <= 0) return INFINITY;
  // A dashpot without a spring: scan gamma dt.
  double lo = 0, hi = 0;
  for (double x = 0.01; x < 10; x += 0.01) {
    if (amplification_radius(name(), 0, x) > 1 + 1e-7) {
      hi = x;
      break;
    }
    lo = x;
  }
  if (hi == 0) return 10 / gamma;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (amplification_radius(name(), 0, mid) <= 1 + 1e-7 ? lo : hi) = mid;
  }
  return lo / gamma;
}

std::unique_ptr<Integrator> make_integrator(const std::string& scheme, const Bodies& b) {
  return schemes().at(scheme, "integration scheme").make(b);
}

namespace {
template <class S>
Scheme scheme_entry() {
  return {[](const Bodies& b) -> std::unique_ptr<Integrator> {
            if constexpr (std::is_constructible_v<S, const Bodies&>) return std::make_unique<S>(b);
            else return std::make_unique<S>();
          },
          [](double omega_dt, double gamma_dt) {
            Bodies one;
            one.add(Shape{0.1, 0.0}, 1.0, 0, 0, 0, true);
            S s = [&] {
              if constexpr (std::is_constructible_v<S, const Bodies&>) return S(one);
              else return S();
            }();
            return radius_of(s, omega_dt, gamma_dt);
          }};
}
}  // namespace

// The schemes of integration.scheme. A new scheme: a class above and one line here.
const Registry<Scheme>& schemes() {
  static const Registry<Scheme> r{
      {"verlet", scheme_entry<Verlet>(), "velocity Verlet (kick-drift-kick), second order (default)"},
      {"euler", scheme_entry<Euler>(), "semi-implicit (symplectic) Euler, first order"},
      {"gear5", scheme_entry<Gear5>(), "Gear predictor-corrector, 6 values"},
  };
  return r;
}
const Names& scheme_names() { return schemes(); }

}  // namespace exitflow
