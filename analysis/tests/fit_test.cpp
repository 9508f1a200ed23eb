// Fits of synthetic flow-rate data generated here with a known exponent.
#include "exitflow_fit/fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace exitflow_fit;

namespace {

std::vector<WeightedPoint> exact(double C, double beta, double k, std::vector<double> xs) {
  std::vector<WeightedPoint> pts;
  for (double x : xs) {
    const double y = C * std::pow(x - k, beta);
    pts.push_back({x, y, 0.01 * y});
  }
  return pts;
}

// n_seeds noisy "runs" per width: relative Gaussian noise rel, within-run error reported as rel*y.
std::vector<Point> noisy(double C, double beta, double k, const std::vector<double>& xs, int n_seeds,
                         double rel, std::mt19937_64& rng) {
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Point> pts;
  for (double x : xs) {
    Point p{x, {}, {}};
    const double y = C * std::pow(x - k, beta);
    for (int s = 0; s < n_seeds; ++s) {
      p.y.push_back(y * (1 + rel * n01(rng)));
      p.y_stderr.push_back(rel * y);
    }
    pts.push_back(p);
  }
  return pts;
}

const std::vector<double> widths = {3, 4, 5, 6, 7, 8, 10};

}  // namespace

TEST(Fit, ExactPowerLawIsRecovered) {
  const FitResult r = fit(Model::power, exact(2.5, 1.5, 0.0, widths));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.beta, 1.5, 1e-7);
  EXPECT_NEAR(r.C, 2.5, 1e-6);
  EXPECT_NEAR(r.chi2, 0.0, 1e-10);
  EXPECT_EQ(r.dof, 5);
  ASSERT_TRUE(r.beta_ci.has_value());
  EXPECT_LE(r.beta_ci->lo, 1.5);
  EXPECT_GE(r.beta_ci->hi, 1.5);
}

TEST(Fit, ExactBeverlooIsRecovered) {
  const FitResult r = fit(Model::beverloo, exact(1.8, 1.7, 1.2, widths));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.beta, 1.7, 1e-5);
  EXPECT_NEAR(r.k, 1.2, 1e-5);
  EXPECT_NEAR(r.C, 1.8, 1e-4);
  EXPECT_LT(r.k, r.x_min);
}

TEST(Fit, PlainPowerLawOfBeverlooDataHasLargerExponent) {
  // The plain fit absorbs k > 0 into a larger apparent exponent: the reason both are reported.
  const FitResult plain = fit(Model::power, exact(1.0, 1.5, 1.0, widths));
  ASSERT_TRUE(plain.converged);
  EXPECT_GT(plain.beta, 1.6);
  EXPECT_GT(plain.chi2, 0.0);
}

TEST(Fit, NoisySeedsGiveIntervalsThatContainTheTruth) {
  std::mt19937_64 rng(42);
  const auto pts = noisy(2.0, 1.9, 0.0, widths, 5, 0.03, rng);
  const FitResult r = fit_with_bootstrap(Model::power, pts, 500, 7);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.beta, 1.9, 0.1);
  ASSERT_TRUE(r.beta_ci.has_value());
  ASSERT_TRUE(r.beta_boot.has_value());
  EXPECT_LT(r.beta_ci->lo, 1.9);
  EXPECT_GT(r.beta_ci->hi, 1.9);
  EXPECT_LT(r.beta_boot->lo, 1.9);
  EXPECT_GT(r.beta_boot->hi, 1.9);
  EXPECT_GE(r.boot_ok, 450);
  EXPECT_LT(r.beta_ci->hi - r.beta_ci->lo, 0.5);
}

TEST(Fit, CovarianceIntervalCoversAboutNinetyFivePercent) {
  std::mt19937_64 rng(2024);
  const int trials = 400;
  int covered = 0;
  for (int t = 0; t < trials; ++t) {
    const auto pts = noisy(3.0, 1.5, 0.0, widths, 4, 0.05, rng);
    const FitResult r = fit_with_bootstrap(Model::power, pts, 0, 1);
    ASSERT_TRUE(r.converged);
    ASSERT_TRUE(r.beta_ci.has_value());
    covered += (r.beta_ci->lo <= 1.5 && 1.5 <= r.beta_ci->hi);
  }
  const double coverage = static_cast<double>(covered) / trials;
  EXPECT_GT(coverage, 0.88);  // nominal 0.95; scaling by max(1, chi2/dof) makes it conservative
  EXPECT_LE(coverage, 1.0);
}

TEST(Fit, BootstrapNeedsTwoSeeds) {
  std::mt19937_64 rng(1);
  const auto pts = noisy(2.0, 1.5, 0.0, widths, 1, 0.02, rng);
  const FitResult r = fit_with_bootstrap(Model::power, pts, 200, 1);
  ASSERT_TRUE(r.converged);
  EXPECT_FALSE(r.beta_boot.has_value());
  EXPECT_TRUE(r.beta_ci.has_value());
}

TEST(Fit, TooFewPointsIsReportedNotFitted) {
  const FitResult r = fit(Model::beverloo, exact(1.0, 1.5, 0.5, {3, 4}));
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.message.empty());
}

TEST(Fit, NoDegreesOfFreedomIsRefused) {
  // Three widths for the three parameters of the free Beverloo form: chi^2 would be 0 for any
  // data, so there is no error estimate; the fit is refused, with a reason, and has no interval.
  const FitResult r = fit(Model::beverloo, exact(1.0, 1.5, 0.5, {3, 4, 6}));
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("no degrees of freedom"), std::string::npos) << r.message;
  EXPECT_FALSE(r.beta_ci.has_value());
  std::mt19937_64 rng(5);
  const FitResult b = fit_with_bootstrap(Model::power, noisy(2.0, 1.5, 0.0, {4, 6}, 3, 0.03, rng), 200, 1);
  EXPECT_FALSE(b.converged);
  EXPECT_FALSE(b.beta_boot.has_value());
  EXPECT_EQ(b.boot_ok, 0);
  // one more width: fitted
  EXPECT_TRUE(fit(Model::beverloo, exact(1.0, 1.5, 0.5, {3, 4, 6, 8})).converged);
}

TEST(Fit, FixedBetaBeverlooRecoversCAndK) {
  const FitResult r = fit(Model::beverloo_fixed, exact(2.2, 1.5, 1.3, widths));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.beta, 1.5);
  EXPECT_NEAR(r.C, 2.2, 1e-5);
  EXPECT_NEAR(r.k, 1.3, 1e-5);
  EXPECT_EQ(r.dof, static_cast<int>(widths.size()) - 2);
  EXPECT_FALSE(r.beta_ci.has_value());  // beta is not a parameter
  ASSERT_TRUE(r.k_ci.has_value());
  ASSERT_TRUE(r.C_ci.has_value());
  EXPECT_LE(r.k_ci->lo, 1.3);
  EXPECT_GE(r.k_ci->hi, 1.3);
  // another beta0 gives another (worse) fit of the same data
  const FitResult w = fit(Model::beverloo_fixed, exact(2.2, 1.5, 1.3, widths), 2.0);
  ASSERT_TRUE(w.converged) << w.message;
  EXPECT_EQ(w.beta, 2.0);
  EXPECT_GT(w.chi2, 1.0);
}

TEST(Fit, FixedBetaIntervalsCoverCAndK) {
  std::mt19937_64 rng(11);
  const int trials = 300;
  int covered_k = 0, covered_c = 0;
  for (int t = 0; t < trials; ++t) {
    const FitResult r = fit_with_bootstrap(Model::beverloo_fixed, noisy(1.5, 1.5, 1.0, widths, 3, 0.04, rng), 0, 1);
    ASSERT_TRUE(r.converged) << r.message;
    ASSERT_TRUE(r.k_ci.has_value() && r.C_ci.has_value());
    covered_k += r.k_ci->lo <= 1.0 && 1.0 <= r.k_ci->hi;
    covered_c += r.C_ci->lo <= 1.5 && 1.5 <= r.C_ci->hi;
  }
  EXPECT_GT(covered_k, 0.88 * trials);
  EXPECT_GT(covered_c, 0.88 * trials);
}

std::vector<WeightedPoint> janda_exact(double C, double a1, double a2, const std::vector<double>& xs) {
  std::vector<WeightedPoint> pts;
  for (double x : xs) {
    const double y = C * (1 - a1 * std::exp(-x / (2 * a2))) * std::pow(x, 1.5);
    pts.push_back({x, y, 0.01 * y});
  }
  return pts;
}

TEST(Fit, ExactJandaIsRecovered) {
  const FitResult r = fit(Model::janda, janda_exact(1.7, 0.6, 1.8, widths));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.beta, 1.5);
  EXPECT_NEAR(r.C, 1.7, 1e-5);
  EXPECT_NEAR(r.a1, 0.6, 1e-5);
  EXPECT_NEAR(r.a2, 1.8, 1e-4);
  EXPECT_LT(r.chi2, 1e-8);
  EXPECT_EQ(r.dof, static_cast<int>(widths.size()) - 3);
  ASSERT_TRUE(r.a1_ci && r.a2_ci && r.C_ci);
  EXPECT_NEAR(evaluate(r, 5.0), 1.7 * (1 - 0.6 * std::exp(-5.0 / 3.6)) * std::pow(5.0, 1.5), 1e-6);
  // Its local exponent d ln Q / d ln x lies between 1.5 (a1 E -> 0) and 2.5 (a1 = 1, x << a2), so
  // Beverloo's (x - 1)^1.5 and even x^2.3 fit it within 1 % over D/d 3-10; x^3 does not.
  const FitResult b = fit(Model::janda, exact(1.0, 3.0, 0.0, widths));
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_GT(b.chi2 / b.dof, 10.0);
}

TEST(Fit, JandaIntervalsCoverA1) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int trials = 200;
  int covered = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<WeightedPoint> pts = janda_exact(1.2, 0.5, 1.5, widths);
    for (auto& q : pts) q.sigma = 0.02 * q.y, q.y *= 1 + 0.02 * n01(rng);
    const FitResult r = fit(Model::janda, pts);
    ASSERT_TRUE(r.converged) << r.message;
    ASSERT_TRUE(r.a1_ci.has_value());
    covered += r.a1_ci->lo <= 0.5 && 0.5 <= r.a1_ci->hi;
  }
  EXPECT_GT(covered, 0.88 * trials);
}

TEST(Reduce, SigmaIsTheLargerOfSeedScatterAndWithinRunError) {
  Point agree{5.0, {10.0, 10.0}, {1.0, 1.0}};  // seeds agree: within-run error wins
  EXPECT_NEAR(reduce(agree).sigma, std::sqrt(1.0 / 2.0), 1e-12);
  Point scatter{5.0, {8.0, 12.0}, {0.1, 0.1}};  // seeds disagree: s/sqrt(n) = sqrt(8)/sqrt(2) = 2
  EXPECT_NEAR(reduce(scatter).y, 10.0, 1e-12);
  EXPECT_NEAR(reduce(scatter).sigma, 2.0, 1e-12);
}

TEST(Quantile, StudentT) {
  EXPECT_NEAR(t_quantile_975(1), 12.706, 1e-3);
  EXPECT_NEAR(t_quantile_975(10), 2.228, 1e-3);
  EXPECT_NEAR(t_quantile_975(1000), 1.962, 1e-2);
  EXPECT_TRUE(std::isnan(t_quantile_975(0)));
}
