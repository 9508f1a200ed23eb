// Weighted power-law fits with Eigen's Levenberg-Marquardt; see fit.hpp for the models and the
// two kinds of confidence interval.
#include "exitflow_fit/fit.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace exitflow_fit {

const char* model_name(Model m) {
  switch (m) {
    case Model::power: return "power";
    case Model::beverloo: return "beverloo";
    case Model::beverloo_fixed: return "beverloo_fixed";
    case Model::janda: return "janda";
  }
  return "?";
}
int model_parameter_count(Model m) { return m == Model::beverloo || m == Model::janda ? 3 : 2; }

WeightedPoint reduce(const Point& p) {
  const auto n = static_cast<double>(p.y.size());
  const double mean = std::accumulate(p.y.begin(), p.y.end(), 0.0) / n;
  double var_seeds = 0;  // s^2 / n, the squared standard error across seeds
  if (p.y.size() >= 2) {
    double ss = 0;
    for (double v : p.y) ss += (v - mean) * (v - mean);
    var_seeds = ss / (n - 1) / n;
  }
  double var_within = 0;  // mean(stderr^2) / n, the within-run error of the mean
  for (double e : p.y_stderr) var_within += e * e;
  var_within = p.y_stderr.empty() ? 0 : var_within / static_cast<double>(p.y_stderr.size()) / n;
  double sigma = std::sqrt(std::max(var_seeds, var_within));
  // A last resort for data without any error (e.g. synthetic): 0.1 % of the value.
  if (!(sigma > 0)) sigma = std::max(1e-3 * std::abs(mean), 1e-12);
  return {p.x, mean, sigma};
}

double t_quantile_975(int dof) {
  static const double table[] = {0,      12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365,
                                 2.306,  2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
                                 2.120,  2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069,
                                 2.064,  2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 0) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return table[dof];
  return 1.960 + 2.4 / dof;  // within 0.003 of the exact quantile for dof > 30
}

namespace {

// Residuals r_i = (C z_i^beta - y_i) / sigma_i with p = (ln C, beta[, u]) (power, beverloo) or
// p = (ln C, u) (beverloo_fixed, beta = beta0); z = x (power) or z = x - k, k = x_min - exp(u).
struct Residuals : Eigen::DenseFunctor<double> {
  Residuals(Model model, const std::vector<WeightedPoint>& pts, double x_min, double beta0)
      : DenseFunctor(model_parameter_count(model), static_cast<int>(pts.size())),
        model_(model), pts_(pts), x_min_(x_min), beta0_(beta0) {}

  // Index of u in p (-1: no k) and of beta (-1: fixed).
  int u_index() const { return model_ == Model::beverloo ? 2 : model_ == Model::beverloo_fixed ? 1 : -1; }
  int beta_index() const { return model_ == Model::beverloo_fixed ? -1 : 1; }
  double beta(const InputType& p) const { return beta_index() < 0 ? beta0_ : p(beta_index()); }

  double z(const InputType& p, double x) const {
    return u_index() < 0 ? x : x - x_min_ + std::exp(p(u_index()));
  }

  int operator()(const InputType& p, ValueType& f) const {
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      f(static_cast<Eigen::Index>(i)) =
          (std::exp(p(0)) * std::pow(z(p, q.x), beta(p)) - q.y) / q.sigma;
    }
    return 0;
  }

  int df(const InputType& p, JacobianType& J) const {
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      const auto r = static_cast<Eigen::Index>(i);
      const double zi = z(p, q.x);
      const double m = std::exp(p(0)) * std::pow(zi, beta(p));
      J(r, 0) = m / q.sigma;
      if (beta_index() >= 0) J(r, beta_index()) = m * std::log(zi) / q.sigma;
      if (u_index() >= 0) J(r, u_index()) = m * beta(p) / zi * std::exp(p(u_index())) / q.sigma;
    }
    return 0;
  }

  Model model_;
  const std::vector<WeightedPoint>& pts_;
  double x_min_;
  double beta0_;
};

// Residuals of Janda's form, p = (ln C, a1, w), a2 = exp(w): r_i = (C (1 - a1 E_i) x_i^beta0 - y_i) / sigma_i,
// E_i = exp(-x_i / (2 a2)).
struct JandaResiduals : Eigen::DenseFunctor<double> {
  JandaResiduals(const std::vector<WeightedPoint>& pts, double beta0)
      : DenseFunctor(3, static_cast<int>(pts.size())), pts_(pts), beta0_(beta0) {}

  int operator()(const InputType& p, ValueType& f) const {
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      const double E = std::exp(-q.x / (2 * std::exp(p(2))));
      f(static_cast<Eigen::Index>(i)) = (std::exp(p(0)) * (1 - p(1) * E) * std::pow(q.x, beta0_) - q.y) / q.sigma;
    }
    return 0;
  }

  int df(const InputType& p, JacobianType& J) const {
    const double a2 = std::exp(p(2));
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& q = pts_[i];
      const auto r = static_cast<Eigen::Index>(i);
      const double E = std::exp(-q.x / (2 * a2)), Cx = std::exp(p(0)) * std::pow(q.x, beta0_);
      J(r, 0) = Cx * (1 - p(1) * E) / q.sigma;
      J(r, 1) = -Cx * E / q.sigma;
      J(r, 2) = -Cx * p(1) * E * q.x / (2 * a2) / q.sigma;  // dE/dw = E x / (2 a2)
    }
    return 0;
  }

  const std::vector<WeightedPoint>& pts_;
  double beta0_;
};

// Weighted linear regression of ln y on ln(x - k): a starting point for the fit. With
// fixed_beta finite, only ln C is fitted (beta = fixed_beta).
bool loglinear_start(const std::vector<WeightedPoint>& pts, double k, double& lnC, double& beta,
                     double fixed_beta = std::numeric_limits<double>::quiet_NaN()) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& q : pts) {
    if (q.y <= 0 || q.x - k <= 0) continue;
    const double w = (q.y / q.sigma) * (q.y / q.sigma);  // sigma of ln y is sigma / y
    const double lx = std::log(q.x - k), ly = std::log(q.y);
    sw += w, sx += w * lx, sy += w * ly, sxx += w * lx * lx, sxy += w * lx * ly;
  }
  if (std::isfinite(fixed_beta)) {
    if (!(sw > 0)) return false;
    beta = fixed_beta;
    lnC = (sy - beta * sx) / sw;
    return std::isfinite(lnC);
  }
  const double det = sw * sxx - sx * sx;
  if (!(sw > 0) || !(std::abs(det) > 1e-300)) return false;
  beta = (sw * sxy - sx * sy) / det;
  lnC = (sy - beta * sx) / sw;
  return std::isfinite(beta) && std::isfinite(lnC);
}

template <class F>
double chi2_of(F& f, const Eigen::VectorXd& p) {
  Eigen::VectorXd r(f.values());
  f(p, r);
  return r.squaredNorm();
}

// Levenberg-Marquardt from p; false (and why) when it does not converge.
template <class F>
bool minimise(F& f, Eigen::VectorXd& p, std::string& message) {
  Eigen::LevenbergMarquardt<F> lm(f);
  lm.setXtol(1e-12);
  lm.setFtol(1e-12);
  lm.setMaxfev(4000);
  const auto status = lm.minimize(p);
  const bool ok_status = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::FtolTooSmall ||
                         status == Eigen::LevenbergMarquardtSpace::GtolTooSmall;
  if (!ok_status || !p.allFinite()) {
    message = "Levenberg-Marquardt status " + std::to_string(static_cast<int>(status));
    return false;
  }
  return true;
}

// Standard errors of p from the weighted Jacobian's covariance, scaled by the reduced chi^2 when it
// exceeds 1.
template <class F>
Eigen::VectorXd standard_errors(F& f, const Eigen::VectorXd& p, double chi2, int dof) {
  Eigen::MatrixXd J(f.values(), p.size());
  f.df(p, J);
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  Eigen::MatrixXd cov = JtJ.completeOrthogonalDecomposition().pseudoInverse();
  cov *= std::max(1.0, chi2 / dof);  // dof > 0: checked by the caller
  return cov.diagonal().cwiseMax(0.0).cwiseSqrt();
}

// Janda's form: the start is the best of a grid over (a1, a2) with C solved linearly (C enters
// linearly: C = sum w f y / sum w f^2, f = (1 - a1 E) x^beta0).
void fit_janda(FitResult& res, const std::vector<WeightedPoint>& pts, double beta0) {
  JandaResiduals f(pts, beta0);
  Eigen::VectorXd p(3);
  double best = std::numeric_limits<double>::infinity();
  for (double a2 = 0.1; a2 < 20.0; a2 *= 1.2) {
    for (double a1 = -1.0; a1 <= 1.0001; a1 += 0.05) {
      double sfy = 0, sff = 0;
      for (const auto& q : pts) {
        const double fx = (1 - a1 * std::exp(-q.x / (2 * a2))) * std::pow(q.x, beta0), w = 1 / (q.sigma * q.sigma);
        sfy += w * fx * q.y, sff += w * fx * fx;
      }
      if (!(sfy > 0 && sff > 0)) continue;
      Eigen::VectorXd t(3);
      t << std::log(sfy / sff), a1, std::log(a2);
      const double c2 = chi2_of(f, t);
      if (c2 < best) best = c2, p = t;
    }
  }
  if (!std::isfinite(best)) {
    res.message = "no starting point";
    return;
  }
  if (!minimise(f, p, res.message)) return;
  res.converged = true;
  res.chi2 = chi2_of(f, p);
  res.C = std::exp(p(0));
  res.beta = beta0;
  res.a1 = p(1);
  res.a2 = std::exp(p(2));
  const Eigen::VectorXd se = standard_errors(f, p, res.chi2, res.dof);
  res.C_se = res.C * se(0);
  res.a1_se = se(1);
  res.a2_se = res.a2 * se(2);
  if (se.allFinite()) {
    const double t = t_quantile_975(res.dof);
    res.C_ci = Interval{std::exp(p(0) - t * se(0)), std::exp(p(0) + t * se(0))};
    res.a1_ci = Interval{p(1) - t * se(1), p(1) + t * se(1)};
    res.a2_ci = Interval{std::exp(p(2) - t * se(2)), std::exp(p(2) + t * se(2))};
  }
}

}  // namespace

FitResult fit(Model model, const std::vector<WeightedPoint>& pts, double fixed_beta) {
  FitResult res;
  res.model = model;
  res.n_points = static_cast<int>(pts.size());
  const int np = model_parameter_count(model);
  res.dof = res.n_points - np;
  if (pts.empty()) {
    res.message = "no points";
    return res;
  }
  res.x_min = std::min_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x < b.x; })->x;
  res.x_max = std::max_element(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x < b.x; })->x;
  if (res.n_points <= np) {
    // chi^2 = 0 whatever the data: no error estimate, no interval, no goodness of fit.
    res.message = "refused: no degrees of freedom (" + std::to_string(res.n_points) + " points for " +
                  std::to_string(np) + " parameters of " + model_name(model) + "; needs at least " +
                  std::to_string(np + 1) + " exit widths)";
    return res;
  }
  if ((model == Model::beverloo_fixed || model == Model::janda) && !(std::isfinite(fixed_beta) && fixed_beta > 0)) {
    res.message = "fixed beta must be finite and > 0";
    return res;
  }
  for (const auto& q : pts) {
    if (!(q.y > 0) || !(q.x > 0) || !(q.sigma > 0) || !std::isfinite(q.y)) {
      res.message = "points need x > 0, y > 0 and sigma > 0";
      return res;
    }
  }

  if (model == Model::janda) {
    fit_janda(res, pts, fixed_beta);
    return res;
  }
  Residuals f(model, pts, res.x_min, fixed_beta);
  Eigen::VectorXd p(np);
  if (model == Model::power) {
    double lnC, beta;
    if (!loglinear_start(pts, 0.0, lnC, beta)) {
      res.message = "no starting point";
      return res;
    }
    p << lnC, beta;
  } else {
    // Scan k on a grid below x_min and start from the best log-linear fit.
    const bool fixed = model == Model::beverloo_fixed;
    double best = std::numeric_limits<double>::infinity();
    for (double gap = 0.02; gap < res.x_min + 5.0; gap *= 1.25) {
      double lnC, beta;
      if (!loglinear_start(pts, res.x_min - gap, lnC, beta,
                           fixed ? fixed_beta : std::numeric_limits<double>::quiet_NaN()))
        continue;
      Eigen::VectorXd q(np);
      if (fixed) q << lnC, std::log(gap);
      else q << lnC, beta, std::log(gap);
      const double c2 = chi2_of(f, q);
      if (c2 < best) best = c2, p = q;
    }
    if (!std::isfinite(best)) {
      res.message = "no starting point";
      return res;
    }
  }

  if (!minimise(f, p, res.message)) return res;
  res.converged = true;
  res.chi2 = chi2_of(f, p);
  res.C = std::exp(p(0));
  res.beta = f.beta(p);
  const int iu = f.u_index(), ib = f.beta_index();
  if (iu >= 0) res.k = res.x_min - std::exp(p(iu));

  const Eigen::VectorXd se = standard_errors(f, p, res.chi2, res.dof);
  res.C_se = res.C * se(0);
  res.beta_se = ib >= 0 ? se(ib) : 0.0;
  if (iu >= 0) res.k_se = std::exp(p(iu)) * se(iu);
  if (se.allFinite()) {
    const double t = t_quantile_975(res.dof);
    res.C_ci = Interval{std::exp(p(0) - t * se(0)), std::exp(p(0) + t * se(0))};
    if (ib >= 0) res.beta_ci = Interval{p(ib) - t * se(ib), p(ib) + t * se(ib)};
    if (iu >= 0)
      res.k_ci = Interval{res.x_min - std::exp(p(iu) + t * se(iu)), res.x_min - std::exp(p(iu) - t * se(iu))};
  }
  return res;
}

namespace {

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double frac = pos - static_cast<double>(i);
  if (i + 1 >= v.size()) return v.back();
  return v[i] * (1 - frac) + v[i + 1] * frac;
}

}  // namespace

FitResult fit_with_bootstrap(Model model, const std::vector<Point>& pts, int n_boot,
                             std::uint64_t seed, double fixed_beta) {
  std::vector<WeightedPoint> reduced;
  for (const auto& p : pts)
    if (!p.y.empty()) reduced.push_back(reduce(p));
  FitResult res = fit(model, reduced, fixed_beta);
  const bool any_replicable =
      std::any_of(pts.begin(), pts.end(), [](const Point& p) { return p.y.size() >= 2; });
  if (!res.converged || n_boot <= 0 || !any_replicable) return res;

  std::mt19937_64 rng(seed);
  std::vector<double> Cs, betas, ks;
  for (int b = 0; b < n_boot; ++b) {
    std::vector<WeightedPoint> rep;
    for (const auto& p : pts) {
      if (p.y.empty()) continue;
      std::uniform_int_distribution<std::size_t> pick(0, p.y.size() - 1);
      Point q{p.x, {}, {}};
      for (std::size_t s = 0; s < p.y.size(); ++s) {
        const std::size_t j = pick(rng);
        q.y.push_back(p.y[j]);
        if (j < p.y_stderr.size()) q.y_stderr.push_back(p.y_stderr[j]);
      }
      rep.push_back(reduce(q));
    }
    const FitResult r = fit(model, rep, fixed_beta);
    if (!r.converged) continue;
    Cs.push_back(r.C), betas.push_back(r.beta), ks.push_back(r.k);
  }
  res.boot_ok = static_cast<int>(betas.size());
  if (res.boot_ok >= std::max(20, n_boot / 2)) {
    res.C_boot = Interval{percentile(Cs, 0.025), percentile(Cs, 0.975)};
    if (model != Model::beverloo_fixed && model != Model::janda)
      res.beta_boot = Interval{percentile(betas, 0.025), percentile(betas, 0.975)};
    if (model == Model::beverloo || model == Model::beverloo_fixed) res.k_boot = Interval{percentile(ks, 0.025), percentile(ks, 0.975)};
  }
  return res;
}

double evaluate(const FitResult& r, double x) {
  if (r.model == Model::janda) return r.C * (1 - r.a1 * std::exp(-x / (2 * r.a2))) * std::pow(x, r.beta);
  return r.C * std::pow(x - r.k, r.beta);
}

}  // namespace exitflow_fit
