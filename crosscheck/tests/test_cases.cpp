// The simple cases: both engines against the closed forms, within the tolerances stated in
// src/cases.cpp (each CaseRow carries its own). Scenes: scenes/crosscheck/*.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "crosscheck/box2d_world.hpp"
#include "crosscheck/cases.hpp"
#include "exitflow/scene.hpp"

using namespace crosscheck;

namespace {

const char* kScenes = "scenes/crosscheck";  // tests run in the source root (gtest_discover_tests)

// All cases once (about a second), shared by the tests below.
const std::map<std::string, CaseRow>& rows() {
  static const std::map<std::string, CaseRow> all = [] {
    std::map<std::string, CaseRow> m;
    for (const CaseRow& r : run_cases(kScenes, Box2DOptions{})) m[r.id] = r;
    return m;
  }();
  return all;
}

void expect_within(const std::string& id) {
  ASSERT_TRUE(rows().count(id)) << id;
  const CaseRow& r = rows().at(id);
  if (!std::isnan(r.tol_exitflow)) {
    EXPECT_LE(r.err_exitflow, r.tol_exitflow) << id << " " << r.quantity << ": exitflow " << r.exitflow
                                              << " vs closed form " << r.closed;
  }
  if (!std::isnan(r.tol_box2d)) {
    EXPECT_LE(r.err_box2d, r.tol_box2d) << id << " " << r.quantity << ": Box2D " << r.box2d << " vs closed form "
                                        << r.closed;
  }
}

}  // namespace

TEST(Cases, InclineFixedRotationSticksBelowTanThetaEqualsMu) { expect_within("a1"); }
TEST(Cases, InclineFixedRotationSlidesAboveTanThetaEqualsMu) { expect_within("a2"); }
TEST(Cases, RollingWithoutSlip) {
  expect_within("b1");
  expect_within("b1w");
}
TEST(Cases, RollingWithSlipAboveTanThetaEqualsThreeMu) {
  expect_within("b2");
  expect_within("b2w");
}
TEST(Cases, HeadOnPairRestitution) {
  expect_within("c1");
  expect_within("c1t");
}
TEST(Cases, HeadOnWallRestitution) {
  expect_within("c2");
  expect_within("c2t");
}
TEST(Cases, TerminalSpeedUnderDrag) {
  expect_within("d");
  expect_within("dv");
  // Box2D follows its own Pade step exactly: the whole difference from the exponential is that step.
  const CaseRow& r = rows().at("d");
  EXPECT_NEAR(r.box2d, r.box2d_discrete, 1e-4 * r.box2d_discrete);
}
TEST(Cases, ColumnWallsCarryTheWeight) {
  expect_within("e");
  const CaseRow& f = rows().at("ef");
  // Floor shares: positive and of order one in both engines (no closed form; see cases.hpp).
  EXPECT_GT(f.exitflow, 0.8);
  EXPECT_GT(f.box2d, 0.8);
  EXPECT_LT(f.exitflow, 1.1);
  EXPECT_LT(f.box2d, 1.1);
}

// exitflow's restitution error is first order in dt / t_c (the contact switches on between steps):
// at 4x the default resolution it must be ~4x smaller than the default 2 % tolerance.
TEST(Cases, ExitflowCollisionConvergesInDt) {
  const auto fine = run_cases(kScenes, Box2DOptions{}, "c", {"integration.steps_per_tc=200"});
  ASSERT_EQ(fine.size(), 4u);
  for (const CaseRow& r : fine) EXPECT_LE(r.err_exitflow, 0.005) << r.id << " " << r.quantity;
}

// Why the threshold is lowered: with Box2D's default of 1 m/s, an impact at 1 m/s does not bounce.
TEST(Cases, Box2DDefaultRestitutionThresholdKillsSlowBounces) {
  Box2DOptions opt;
  opt.restitution_threshold = 1.0;  // b2FixtureDef's default
  const auto rows_default = run_cases(kScenes, opt, "c1");
  ASSERT_FALSE(rows_default.empty());
  EXPECT_LT(rows_default[0].box2d, 1e-3);
}

// Both engines start from the same bodies; the skin shift puts Box2D's wall surfaces where ours are.
TEST(Box2DWorld, SameInitialStateAndExactExitWidth) {
  const exitflow::Params p =
      exitflow::load_scene("scenes/crosscheck/silo.yaml", {"particles.count=100", "bunker.width=5", "seed=7"});
  std::mt19937_64 rng(p.seed);
  const exitflow::Scene s = exitflow::build_scene(p, rng);
  Box2DWorld w(p, Box2DOptions{});
  ASSERT_EQ(w.bodies().size(), s.bodies.size());
  for (int i = 0; i < s.bodies.size(); ++i) {
    EXPECT_EQ(w.bodies().x[i], s.bodies.x[i]);
    EXPECT_EQ(w.bodies().y[i], s.bodies.y[i]);
  }
  // Floor segments: the top of the skin at y = 0, the rounded end's inner edge at x = -+D/2.
  const double skin = 0.01, he = 0.5 * p.bunker.exit_width;
  int ends = 0;
  for (int k = 0; k < static_cast<int>(s.walls.size()); ++k) {
    if (k == s.lid) continue;
    double x1, y1, x2, y2;
    w.box2d_wall(k, x1, y1, x2, y2);
    for (auto [x, y] : {std::pair{x1, y1}, std::pair{x2, y2}})
      if (std::abs(y + skin) < 1e-7 && std::abs(std::abs(x) - he - skin) < 1e-7) ++ends;
  }
  EXPECT_EQ(ends, 2);
  double x1, y1, x2, y2;
  w.box2d_wall(0, x1, y1, x2, y2);  // left side wall, moved out by the skin
  EXPECT_NEAR(x1, -0.5 * p.bunker.width - skin, 1e-7);  // the skin is a float
}
