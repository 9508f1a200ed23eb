// Stability limits of the integrators and the time-step guards (issue 5): the limit computed from the
// spectral radius matches the real scheme's behaviour on both sides, a user dt above the limit is
// refused with the limit in the message, a run that goes unstable stops with step, particle and an
// energy history, and the automatic dt follows the stiffest and lightest contact of the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exitflow/integrate.hpp"
#include "exitflow/run.hpp"
#include "helpers.hpp"

namespace exitflow {
namespace {

TEST(Stability, UndampedLimits) {
  EXPECT_NEAR(stable_omega_dt("verlet", 0), 2.0, 1e-6);
  EXPECT_NEAR(stable_omega_dt("euler", 0), 2.0, 1e-6);
  // The constant reported by gear5 is the measured limit (weakly unstable beyond: growth > 1e-7/step).
  const double gear = stable_omega_dt("gear5", 0);
  EXPECT_NEAR(make_integrator("gear5", Bodies{})->stability_omega_dt(), gear, 1e-3);
  EXPECT_GT(amplification_radius("gear5", 0.5, 0), 1 + 1e-5);
  EXPECT_LT(amplification_radius("gear5", 0.5, 0.02 * 0.5), 1.0);  // a little damping stabilises it
  for (const char* s : {"verlet", "euler"}) EXPECT_NEAR(make_integrator(s, Bodies{})->stability_omega_dt(), 2.0, 1e-9);
}

TEST(Stability, DampingLowersTheLimit) {
  for (const char* s : {"verlet", "euler", "gear5"}) {
    double last = 1e9;
    for (double z : {0.1, 0.3, 1.0, 3.0}) {
      const double w = stable_omega_dt(s, z);
      EXPECT_LT(w, last) << s << " zeta " << z;
      last = w;
    }
  }
  // Verlet, critically damped: omega0 dt < 2 (sqrt(2) - 1) from its characteristic polynomial.
  EXPECT_NEAR(stable_omega_dt("verlet", 1.0), 2 * (std::sqrt(2.0) - 1), 1e-6);
}

// Amplitude growth of the real scheme on x'' = -w^2 x - g x' over n steps of dt.
double growth(const std::string& scheme, double w, double g, double dt, int n) {
  Bodies b;
  b.add(Shape{0.1, 0.0}, 1.0, 1.0, 0.0, 0.0, true);
  b.m[0] = b.inv_m[0] = 1.0;
  auto integ = make_integrator(scheme, b);
  const auto force = [&] { b.fx[0] = -w * w * b.x[0] - g * b.vx[0]; };
  force();
  double amp = 0;
  for (int k = 0; k < n; ++k) {
    integ->before_forces(b, dt);
    force();
    integ->after_forces(b, dt);
    if (!std::isfinite(b.x[0] + b.vx[0])) return INFINITY;
    if (k >= n - 50) amp = std::max(amp, std::hypot(b.x[0], b.vx[0] / w));
  }
  return amp;
}

TEST(Stability, RealSchemesFollowTheComputedLimit) {
  const double w = 100.0;
  for (const char* s : {"verlet", "euler", "gear5"})
    for (double zeta : {0.14, 1.0}) {
      const double g = 2 * zeta * w;
      const double dt = make_integrator(s, Bodies{})->stable_dt(w, g);
      EXPECT_LT(growth(s, w, g, 0.97 * dt, 3000), 1.0) << s << " zeta " << zeta;
      EXPECT_GT(growth(s, w, g, 1.03 * dt, 3000), 10.0) << s << " zeta " << zeta;
    }
}

const char* kBox = R"(
kind: box
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 0.0}
driving: {g: 1.0, v0: .inf}
particles: {count: 100, diameter: 0.36, initial_speed: 1.0}
bunker: {width: 3.8, height: 5.0}
)";

TEST(Guards, UserDtAboveTheLimitIsRefusedWithTheLimit) {
  for (const char* s : {"verlet", "euler", "gear5"}) {
    Params p = test::scene(std::string(kBox) + fmt::format("integration: {{scheme: {}}}\n", s));
    const double limit = World(p).timestep().dt_limit;
    p.integration.dt = 1.01 * limit;
    try {
      World w(p);
      FAIL() << s << ": dt above the limit was accepted";
    } catch (const std::exception& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(fmt::format("{:.4g}", limit)), std::string::npos) << msg;
      EXPECT_NE(msg.find(s), std::string::npos) << msg;
    }
    p.integration.dt = 0.99 * limit;
    EXPECT_NO_THROW(World w(p));
  }
}

TEST(Guards, DefaultDtFollowsTheStiffestAndLightestContact) {
  // Changes are --set strings: a second `contact:` or `particles:` in the text would be a key given twice.
  const auto box = [](const std::vector<std::string>& sets) { return World(parse_scene(kBox, "test.yaml", sets)); };
  const double mono = box({}).dt();
  // Four times the stiffness: half the step (the tangential spring scales along).
  EXPECT_NEAR(box({"contact.k_n=4.0e6", "contact.k_t=4.0e5"}).dt() / mono, 0.5, 1e-9);
  // Polydisperse 0.2-0.44 m: the lightest particle present sets the step, dt ~ sqrt(m_min).
  World poly = box({"particles.diameter_min=0.2", "particles.diameter_max=0.44", "bunker.width=6.0", "bunker.height=10.0"});
  double m_min = 1e300;
  for (double m : poly.bodies().m) m_min = std::min(m_min, m);
  const double m_mono = World(test::scene(kBox)).bodies().m[0];
  EXPECT_LT(poly.dt(), mono);
  EXPECT_NEAR(poly.dt() / mono, std::sqrt(m_min / m_mono), 1e-6);
}

TEST(Guards, InstabilityStopsWithStepParticleAndEnergyHistory) {
  // A settling box at 0.98 of the pair limit: stable for one contact, unstable in the dense pile
  // (study/stability_map: the box limit is 0.7-0.8 of the pair limit for Verlet).
  Params p = test::scene(std::string(kBox) + "integration: {t_end: 3.0}\n");
  p.integration.dt = 0.98 * World(p).timestep().dt_limit;
  const std::string dir = (std::filesystem::temp_directory_path() / "exitflow_test_unstable").string();
  std::filesystem::remove_all(dir);
  EXPECT_EQ(run_scene(p, RunOptions{dir, false}).status, RunStatus::unstable);
  std::ifstream in(dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["status"], "unstable");
  const std::string err = j["error"];
  EXPECT_NE(err.find("step"), std::string::npos) << err;
  EXPECT_NE(err.find("particle"), std::string::npos) << err;
  ASSERT_TRUE(j["energy_history"].is_array());
  EXPECT_GT(j["energy_history"].size(), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace exitflow
