// Power-law fits of flow rate vs normalised exit width, for the exponent table of the paper.
//
//   power:     Q = C (D/d)^beta                     (2 parameters: C, beta)
//   beverloo:  Q = C (D/d - k)^beta, k < min(D/d)   (3 parameters: C, beta, k)
//   beverloo_fixed:  Q = C (D/d - k)^beta0 with beta0 given (2D Beverloo: 3/2; 2 parameters: C, k):
//         k and beta are strongly correlated over few widths, so the free beta is poorly
//         determined; with beta fixed, C and k are (issue 15, item 3).
//   janda:     Q = C (1 - a1 exp(-(D/d) / (2 a2))) (D/d)^beta0, beta0 given (3/2; 3 parameters: C, a1, a2):
//         Janda, Zuriguel & Maza, PRL 108, 248001 (2012): Q = integral of rho phi v across the exit, with
//         v_c ~ sqrt(g R) and a centre packing fraction phi_c(D) = phi_inf (1 - a1 e^{-D/2 a2}) that
//         saturates; no Beverloo k. a2 > 0 is in particle diameters (a2 = exp(w)); a1 is free (a1 <= 1
//         keeps Q > 0 at every D).
//
// Both are weighted least squares: each point i is a mean over seeds with an error bar sigma_i and
// the fit minimises chi^2 = sum_i ((model(x_i) - y_i) / sigma_i)^2 with Eigen's (unsupported)
// Levenberg-Marquardt and an analytic Jacobian. Positivity is built into the parametrisation:
// C = exp(c) and k = x_min - exp(u), so every trial point is defined.
//
// Two confidence intervals are reported for each parameter (95 %):
//   cov:  from the covariance (J^T W J)^-1 at the optimum, scaled by max(1, chi^2/dof) and with the
//         Student-t quantile for dof = points - parameters (delta method through exp() for C and k);
//   boot: a non-parametric bootstrap over seeds: at every exit width the seeds are resampled with
//         replacement, means and error bars recomputed, the fit redone; percentile interval.
//         Needs at least two seeds at some width, otherwise it is not available. With 2-3 seeds
//         per width it undercovers (resampling n seeds shrinks their variance by (n-1)/n: 0.7-0.8
//         of the classical standard error), so the claims use the covariance interval; the
//         bootstrap is kept as a diagnostic.
// A fit with no degrees of freedom (as many points as parameters) is refused (converged = false,
// message says why): its chi^2 is 0 whatever the data, so it has no error estimate, no interval
// and no goodness of fit.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace exitflow_fit {

enum class Model { power, beverloo, beverloo_fixed, janda };

// Beverloo's exponent in two dimensions (dimensional analysis: Q ~ sqrt(g) D^{3/2}).
inline constexpr double kBeverlooBeta2D = 1.5;

const char* model_name(Model m);
int model_parameter_count(Model m);

// One exit width: the flow rates of the individual seeds and their within-run standard errors.
struct Point {
  double x = 0;                      // D/d
  std::vector<double> y;             // Q of each seed (1/s)
  std::vector<double> y_stderr;      // within-run standard error of each Q (1/s)
};

// The (x, mean, sigma) that a weighted fit uses, from the per-seed data of one width.
// sigma^2 = max(s^2/n, mean(stderr^2)/n): the larger of the scatter across seeds and the
// within-run error, so that two seeds that happen to agree do not get a near-infinite weight.
struct WeightedPoint {
  double x, y, sigma;
};
WeightedPoint reduce(const Point& p);

struct Interval {
  double lo, hi;
};

struct FitResult {
  Model model = Model::power;
  bool converged = false;
  std::string message;            // why it did not converge, if it did not
  double C = 0, beta = 0, k = 0;  // k = 0 for the plain power law and janda; beta = beta0 if fixed
  double a1 = 0, a2 = 0;          // janda only (0 otherwise)
  double C_se = 0, beta_se = 0, k_se = 0, a1_se = 0, a2_se = 0;  // standard errors (scaled covariance)
  std::optional<Interval> C_ci, beta_ci, k_ci, a1_ci, a2_ci;    // 95 %, covariance + Student t
  std::optional<Interval> C_boot, beta_boot, k_boot;            // 95 %, bootstrap percentile
  int boot_ok = 0;                // bootstrap replicates whose fit converged
  double chi2 = 0;
  int dof = 0;
  int n_points = 0;
  double x_min = 0, x_max = 0;
};

// Weighted fit of already reduced points (no bootstrap). fixed_beta is beta0 of beverloo_fixed
// and janda (ignored by the other models).
FitResult fit(Model model, const std::vector<WeightedPoint>& pts,
              double fixed_beta = kBeverlooBeta2D);

// Fit of per-seed data: reduce, fit, then `n_boot` bootstrap replicates (0 = none).
FitResult fit_with_bootstrap(Model model, const std::vector<Point>& pts, int n_boot,
                             std::uint64_t seed, double fixed_beta = kBeverlooBeta2D);

// Evaluate the model at x.
double evaluate(const FitResult& r, double x);

// Two-sided 95 % Student-t quantile for `dof` degrees of freedom (normal for large dof).
double t_quantile_975(int dof);

}  // namespace exitflow_fit
