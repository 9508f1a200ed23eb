// Coarse-grained fields (fields.hpp) against closed forms: a lattice's packing fraction, a rigid
// motion's momentum and flux, the total mass, the weight on a resting column; the line integral's
// quadrature; the scene's checks of measure.fields; and a run with fields that ends in the pinned state.
// Each test prints what it measured ([measured] lines).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "exitflow/fields.hpp"
#include "exitflow/output.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/scene_error.hpp"
#include "helpers.hpp"

using namespace exitflow;

namespace {

// Disks of diameter d on a square (hex = false) or hexagonal lattice of spacing a, filling
// [-L/2, L/2]^2; density 1000 kg/m^2.
Bodies lattice(double d, double a, double L, bool hex) {
  Bodies b;
  const double dy = hex ? a * std::sqrt(3.0) / 2 : a;
  for (int j = 0; -0.5 * L + j * dy <= 0.5 * L; ++j)
    for (int i = 0; -0.5 * L + i * a <= 0.5 * L; ++i)
      b.add({0.5 * d, 0, 0}, 1000.0, -0.5 * L + i * a + (hex && j % 2 ? 0.5 * a : 0.0), -0.5 * L + j * dy, 0, false);
  return b;
}

FieldPoints grid(double x0, double x1, double y0, double y1, int nx, int ny) {
  FieldPoints p;
  p.grid = true;
  p.nx = nx;
  p.ny = ny;
  p.step = {(x1 - x0) / nx, (y1 - y0) / ny};
  p.origin = {x0 + 0.5 * p.step.x, y0 + 0.5 * p.step.y};
  return p;
}

}  // namespace

// A lattice's packing fraction at interior points. Why it is that close: the lattice sum of a kernel is
// one per cell area plus the kernel's Fourier transform at the reciprocal lattice vectors, |G| >= 2 pi / a
// (Poisson summation). The uncut Gaussian's, exp(-2 pi^2 w^2 / a^2), is 1e-7 at w = a; what remains is
// the cut's: W jumps by exp(-9/2), 1.1 % of its peak, at r = 3 w, and that edge aliases into 0.1-0.6 %
// whatever w >= 0.75 a (measured from w = 0.75 a to 4 a). The Lucy polynomial is continuous with two
// derivatives at its edge: 3e-3 at c = 3 a, 6e-4 at c = 4 a, falling fast with c / a.
TEST(Fields, LatticeGivesItsPackingFraction) {
  const double d = 0.36, a = 0.4;
  for (bool hex : {false, true}) {
    const Bodies b = lattice(d, a, 16.0, hex);
    const double phi = M_PI * d * d / 4 / (hex ? a * a * std::sqrt(3.0) / 2 : a * a);
    for (const auto& [kernel, width] :
         {std::pair{"gaussian", 0.5}, std::pair{"gaussian", 0.8}, std::pair{"lucy", 1.2}, std::pair{"lucy", 1.6}}) {
      CoarseGraining cg(Kernel(kernel, width), grid(-2, 2, -2, 2, 13, 11));
      cg.sample(b, {});
      double worst = 0;
      for (const FieldValues& v : cg.averages()) worst = std::max(worst, std::abs(v.phi / phi - 1));
      std::printf("[measured] %s lattice, %s w = %g: phi = %.4f, largest relative error %.2e\n",
                  hex ? "hexagonal" : "square", kernel, width, phi, worst);
      EXPECT_LT(worst, 0.005) << kernel << (hex ? " hexagonal" : " square");
    }
  }
}

// A rigid motion: p = rho v and j = n v at every point, so v is the lattice's velocity; no kinetic
// stress (no fluctuation).
TEST(Fields, RigidMotionGivesItsVelocityAndFlux) {
  Bodies b = lattice(0.36, 0.4, 8.0, true);
  for (int i = 0; i < b.size(); ++i) b.vx[i] = 0.3, b.vy[i] = -0.7;
  CoarseGraining cg(Kernel("gaussian", 0.3), grid(-3, 3, -3, 3, 9, 8));
  for (int s = 0; s < 3; ++s) cg.sample(b, {});
  double dv = 0, dj = 0, sk = 0;
  for (const FieldValues& v : cg.averages()) {
    dv = std::max({dv, std::abs(v.vx - 0.3), std::abs(v.vy + 0.7)});
    dj = std::max({dj, std::abs(v.jx - 0.3 * v.n) / v.n, std::abs(v.jy + 0.7 * v.n) / v.n});
    sk = std::max(sk, std::max({std::abs(v.sk_xx), std::abs(v.sk_xy), std::abs(v.sk_yy)}) / (v.rho * 0.58));
  }
  std::printf("[measured] rigid motion: |v - V| <= %.1e m/s, |j - n V| / n <= %.1e m/s, |sigma^k| / (rho V^2) <= %.1e\n",
              dv, dj, sk);
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(dj, 1e-12);
  EXPECT_LT(sk, 1e-12);
}

// A line and a grid row through the same points give the same fields (the line's Gaussian by its
// recurrence along the line, the grid's by rows and columns, Lucy's directly), with contacts.
TEST(Fields, LineAndGridRowAgree) {
  Params p = test::scene("kind: box\nparticles: {count: 200}\nbunker: {width: 4, height: 10}\n");
  World w(p);
  test::run_for(w, 1.0);
  std::vector<ContactRecord> rec;
  w.step_recording(rec);
  for (const auto& [kernel, width] : {std::pair{"gaussian", 0.2}, std::pair{"lucy", 0.6}}) {
    FieldPoints line;
    line.nx = 40;
    line.origin = {-1.95, 0.7};
    line.step = {0.1, 0.0};
    CoarseGraining a(Kernel(kernel, width), line), b(Kernel(kernel, width), grid(-2, 2, 0.65, 0.75, 40, 1));
    a.sample(w.bodies(), rec);
    b.sample(w.bodies(), rec);
    const std::vector<FieldValues> va = a.averages(), vb = b.averages();
    double worst = 0;
    for (int k = 0; k < 40; ++k)
      worst = std::max({worst, std::abs(va[k].rho - vb[k].rho) / vb[k].rho,
                        std::abs(va[k].sc_yy - vb[k].sc_yy) / std::abs(vb[k].sc_yy)});
    std::printf("[measured] %s: line against grid row, largest relative difference %.1e\n", kernel, worst);
    EXPECT_LT(worst, 1e-12) << kernel;
  }
}

// The integral of rho over a grid reaching 3 w beyond every particle is the total mass; over the
// container's inner box it is less: the kernel does not stop at the walls (fields.hpp).
TEST(Fields, MassIntegralIsTheTotalMass) {
  Params p = test::scene("kind: box\nparticles: {count: 200}\nbunker: {width: 4, height: 10}\n");
  World w(p);
  test::run_for(w, 2.0);
  double mass = 0;
  for (int i = 0; i < w.bodies().size(); ++i) mass += w.bodies().m[i];
  for (const auto& [kernel, width] : {std::pair{"gaussian", 0.2}, std::pair{"lucy", 0.6}}) {
    const Kernel W(kernel, width);
    const double R = W.cutoff();
    for (bool beyond : {true, false}) {
      const double m = beyond ? R : 0.0;
      const FieldPoints pts = grid(-2 - m, 2 + m, -m, 10 + m, static_cast<int>(std::lround((4 + 2 * m) / 0.05)),
                                   static_cast<int>(std::lround((10 + 2 * m) / 0.05)));
      CoarseGraining cg(W, pts);
      cg.sample(w.bodies(), {});
      double sum = 0;
      for (const FieldValues& v : cg.averages()) sum += v.rho * pts.step.x * pts.step.y;
      std::printf("[measured] %s w = %g, grid %s: integral of rho / total mass - 1 = %.2e\n", kernel, width,
                  beyond ? "3 w beyond the walls" : "of the inner box", sum / mass - 1);
      if (beyond)
        EXPECT_NEAR(sum / mass, 1.0, 1e-3) << kernel;
      else
        EXPECT_LT(sum / mass, 0.99) << kernel;  // the leak
    }
  }
}

// The line integral of the contact stress by 3-point Gauss-Legendre against a 4000-point midpoint rule,
// for one wall contact of branch length L = 0.18 m (a disk on the floor), at points all around it, out
// past the cut-off. The Gaussian's error is its cut's: at points about 3 w from the branch the circle
// r = 3 w crosses it and the jump of W there (1.1 % of the peak) falls between the nodes; elsewhere the
// rule's error is about 7e-6 (L / w)^6. Lucy's polynomial has no jump: its error is smooth in L / c.
TEST(Fields, BranchQuadratureError) {
  for (const auto& [kernel, width] : {std::pair{"gaussian", 0.18}, std::pair{"gaussian", 0.36},
                                      std::pair{"lucy", 0.6}, std::pair{"lucy", 1.2}}) {
    const Kernel W(kernel, width);
    const double R = W.cutoff(), L = 0.18;
    Bodies b;
    b.add({L, 0, 0}, 1000.0, 0.0, 0.0, 0, false);
    const ContactRecord wall{0, -1, 0.0, -L, 0.0, 1.0, 10.0, 0.0, 0.0, 0.0};  // the floor below body 0, 10 N up
    const FieldPoints pts = grid(-R - 0.1, R + 0.1, -L - R - 0.1, R + 0.1, 41, 43);
    CoarseGraining cg(W, pts);
    cg.sample(b, {wall});
    const std::vector<FieldValues> v = cg.averages();
    double worst = 0, worst_inside = 0, peak = 0;
    for (int k = 0; k < pts.size(); ++k) {
      const Vec2 r = pts.at(k);
      double exact = 0;
      const int n = 4000;
      for (int q = 0; q < n; ++q) {
        const Vec2 d = r - Vec2{0.0, -L * (q + 0.5) / n};  // along the branch, from the centre to the contact
        if (dot(d, d) < R * R) exact += 10.0 * L * W(dot(d, d)) / n;
      }
      const double err = std::abs(v[k].sc_yy - exact);
      worst = std::max(worst, err);
      const double far = std::max(norm(r), norm(r - Vec2{0.0, -L}));  // the cut does not cross the branch
      if (far < R) worst_inside = std::max(worst_inside, err);
      peak = std::max(peak, exact);
    }
    std::printf("[measured] branch L = %g m, %s width %g: largest error / peak of sigma^c_yy %.1e "
                "(%.1e where the cut-off circle does not cross the branch)\n",
                L, kernel, width, worst / peak, worst_inside / peak);
    if (kernel == std::string("gaussian")) {
      EXPECT_LT(worst / peak, 0.01);  // the jump at the cut
      EXPECT_LT(worst_inside / peak, 2e-5 * std::pow(L / width, 6));
    } else {
      EXPECT_LT(worst / peak, 1e-3);
    }
  }
}

// A resting column of disks in a box with frictionless walls: the integral of sigma_yy (contact +
// kinetic) across the box at height y is the weight above y, m g times each disk's share of its kernel
// above y (the coarse-grained weight), and about the weight of the disks whose centres lie above y.
// Settled for 12 s with strong damping (gamma_n = 200 /s and a drag of g / v0 = 1 /s, which vanishes at
// rest; the floor then carries the weight within 3e-4), then sampled every 10 steps for 1000 steps.
TEST(Fields, RestingColumnCarriesTheWeightAbove) {
  Params p = test::scene(R"(
kind: box
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 200.0, gamma_t: 0.0, mu_wall: 0.0}
driving: {g: 1.0, v0: 1.0}
particles: {count: 140, diameter: 0.36}
bunker: {width: 2.7, height: 10}
)");
  World w(p);
  test::run_for(w, 12.0);
  const double g = 1.0, width = 0.36;
  const Kernel W("gaussian", width);
  const double R = W.cutoff();
  const Bodies& b = w.bodies();
  double top = 0;
  for (int i = 0; i < b.size(); ++i) top = std::max(top, b.y[i]);
  const FieldPoints pts = grid(-1.35 - R, 1.35 + R, 0, 8, 100, 80);
  CoarseGraining cg(W, pts);
  std::vector<ContactRecord> rec;
  for (int s = 0; s < 1000; ++s) {
    w.step_recording(rec);
    if (s % 10 == 0) cg.sample(b, rec);
  }
  // The kernel's share above a height u over its centre: its marginal in y, integrated (fine sums).
  const int m = 2000;
  std::vector<double> above(m + 1, 0.0);  // above[k]: share above u = -R + 2 R k / m
  for (int k = m - 1; k >= 0; --k) {
    const double u = -R + 2 * R * (k + 0.5) / m;
    double marginal = 0;
    for (int q = 0; q < m; ++q) {
      const double x = -R + 2 * R * (q + 0.5) / m;
      if (x * x + u * u < R * R) marginal += W(x * x + u * u) * 2 * R / m;
    }
    above[k] = above[k + 1] + marginal * 2 * R / m;
  }
  const auto share = [&](double u) {  // of a kernel centred at 0, above u
    if (u <= -R) return 1.0;
    if (u >= R) return 0.0;
    return above[static_cast<int>(std::lround((u + R) / (2 * R) * m))];
  };
  const std::vector<FieldValues> v = cg.averages();
  std::printf("[measured] resting column: top centre at %.2f m, w = %.2f m\n", top, width);
  for (int row = 0; row < pts.ny; ++row) {
    const double y = pts.at(row * pts.nx).y;
    if (y < R + 0.5 || y > top - R) continue;  // the floor's contacts and the top out of the kernel's reach
    double sigma = 0, kinetic = 0, cg_weight = 0, weight = 0;
    for (int i = 0; i < pts.nx; ++i) {
      const FieldValues& f = v[row * pts.nx + i];
      sigma += (f.sc_yy + f.sk_yy) * pts.step.x;
      kinetic += std::abs(f.sk_yy) * pts.step.x;
    }
    for (int i = 0; i < b.size(); ++i) {
      cg_weight += b.m[i] * g * share(y - b.y[i]);
      if (b.y[i] > y) weight += b.m[i] * g;
    }
    if (row % 8 == 0)
      std::printf("[measured]   y = %.2f: int sigma_yy dx / coarse-grained weight above - 1 = %+.1e, "
                  "/ weight of the centres above - 1 = %+.1e, kinetic part %.1e\n",
                  y, sigma / cg_weight - 1, sigma / weight - 1, kinetic / sigma);
    EXPECT_NEAR(sigma / cg_weight, 1.0, 1e-3) << "y = " << y;  // asked: 2 %
    EXPECT_LT(kinetic / sigma, 1e-3) << "y = " << y;
  }
}

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_scene(yaml, "bad.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Fields, BadOptionsAreClearErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"measure: {fields: grid, fields_width: 0}", "measure.fields_width = 0: must be in (0, 1000] m"},
      {"measure: {fields: grid, fields_width: -0.1}", "measure.fields_width = -0.1: must be in (0, 1000] m"},
      {"measure: {fields: grid, fields_x: [1, 1]}", "measure.fields_x = [1, 1]: must be [lo, hi] with hi > lo (m), or []"},
      {"measure: {fields: grid, fields_y: [2, 0]}", "measure.fields_y = [2, 0]: must be [lo, hi] with hi > lo (m), or []"},
      {"measure: {fields: grid, fields_x: [0]}", "measure.fields_x = [0]: must be [lo, hi]"},
      {"kind: explicit\nbodies: [{x: 0, y: 1}]\nmeasure: {fields: grid, fields_y: [0, 1]}",
       "measure.fields_x = []: must be [lo, hi] with hi > lo (m)"},
      {"measure: {fields: line, fields_points: 1}", "measure.fields_points = 1: must be in [2, "},
      {"measure: {fields: line, fields_from: [1, 2], fields_to: [1, 2]}", "measure.fields_to = [1, 2]: must differ"},
      {"measure: {fields: line, fields_to: [1]}", "measure.fields_to = [1]: must be a point [x, y] (m)"},
      {"measure: {fields: exit, fields_window: [5, 2]}",
       "measure.fields_window = [5, 2]: must be [lo, hi] with hi > lo (s), or []"},
      {"measure: {fields: exit, fields_window: [-1, 2]}", "measure.fields_window[0] = -1: must be in [0, inf) s"},
      {"kind: box\nmeasure: {fields: exit}", "measure.fields = exit: must be none, grid or line for kind: box"},
      {"measure: {fields: yes}", "measure.fields = yes: must be one of none, grid, line, exit"},
      {"measure: {fields: grid, fields_kernel: cubic}", "measure.fields_kernel = cubic: must be one of gaussian, lucy"},
      {"measure: {fields: grid, fields_nx: 2.5}", "measure.fields_nx = 2.5: must be a whole number"},
  };
  for (const auto& [yaml, want] : cases) {
    const std::string msg = error_of(yaml);
    EXPECT_NE(msg.find(want), std::string::npos) << yaml << "\n  gave: " << msg << "\n  want: " << want;
  }
  // A window with fields off is not checked (the keys are not read), nor a grid's with a line.
  EXPECT_EQ(error_of("measure: {fields_window: [5, 2]}"), "");
  EXPECT_EQ(error_of("measure: {fields: line, fields_x: [1, 1]}"), "");
}

// The fields only read the state: the pinned disk silo (tests/test_pinned.cpp) run by the run loop with
// a grid sampled at every step from t = 0 ends in the pinned state; and its files.
TEST(Fields, RunWithFieldsEndsInThePinnedState) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_fields";
  fs::remove_all(dir);
  const std::vector<std::string> small = {"particles.count=150", "bunker.width=6", "bunker.height=8",
                                          "bunker.exit_width=1.5", "bunker.settle_time=0.3"};
  const auto params = [&](const std::vector<std::string>& more) {
    std::vector<std::string> s = small;
    s.insert(s.end(), more.begin(), more.end());
    Params p = load_scene("scenes/granular_silo.yaml", s);
    World probe(p);
    p.integration.t_end = 12000 * probe.dt();  // the pinned 12000 steps
    return p;
  };
  const Params p = params({"measure.fields=grid", "measure.fields_interval=0", "measure.fields_window=[0, 100]",
                           "measure.fields_nx=12", "measure.fields_ny=16"});
  begin_output(p, dir.string());
  World w(p);
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r = run(w, p, opt);
  EXPECT_EQ(w.steps(), 12000);
  EXPECT_EQ(state_hash(w.bodies()), 0xa12fb8184108457bULL);
  EXPECT_EQ(r.summary["fields"]["samples"], 12000);
  EXPECT_EQ(r.summary["fields"]["points"], 12 * 16);
  std::ifstream csv(dir / "fields.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 12 * 16);
  std::stringstream vti;
  vti << std::ifstream(dir / "fields.vti").rdbuf();
  EXPECT_NE(vti.str().find("<ImageData WholeExtent=\"0 11 0 15 0 0\" Origin=\"-2.75 0.25 0\" Spacing=\"0.5 0.5 1\">"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "fields.csv.tmp"));
}

// The exit line: -int j_y dx (summary.json's fields.exit_flux) against the counted flow rate of the same
// window. The two differ by the change of the coarse-grained count above the line over the window
// (a few particles' worth) and by what the line misses at its ends (none with a margin of 3 w).
TEST(Fields, ExitFluxMatchesTheCountedFlowRate) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_fields_exit";
  fs::remove_all(dir);
  const Params p = load_scene("scenes/granular_silo.yaml",
                              {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5",
                               "bunker.settle_time=0.3", "measure.transient=1", "measure.window=8", "measure.fields=exit",
                               "measure.fields_width=0.18", "measure.fields_margin=0.54", "measure.fields_interval=0"});
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r = run_scene(p, opt);
  const double q = r.summary["flow_rate"], q_cg = r.summary["fields"]["exit_flux"];
  const double window = p.measure.window;
  std::printf("[measured] exit line: Q counted %.3f /s (%d exits), Q_CG %.3f /s: difference %.2f particles over %g s\n",
              q, r.summary["exits_in_window"].get<int>(), q_cg, (q_cg - q) * window, window);
  EXPECT_NEAR(q_cg * window, q * window, 2.0);  // within two particles of the count
  EXPECT_EQ(r.summary["fields"]["exit_line"][0], -0.75 - 0.54);
}

// measure.fields_stress: false records no contacts on sample steps (the vector contact path every step):
// the same trajectory and the same density, velocity, flux and kinetic stress, the contact stress nan.
TEST(Fields, WithoutStressTheOtherFieldsAreTheSameBits) {
  namespace fs = std::filesystem;
  const auto run_with = [](const std::string& stress) {
    const fs::path dir = fs::temp_directory_path() / ("exitflow_test_fields_stress_" + stress);
    fs::remove_all(dir);
    const Params p = load_scene("scenes/granular_silo.yaml",
                                {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5",
                                 "bunker.settle_time=0.3", "measure.transient=1", "measure.window=2",
                                 "measure.fields=exit", "measure.fields_width=0.18", "measure.fields_interval=0.005",
                                 "measure.fields_stress=" + stress});
    RunOptions opt;
    opt.out_dir = dir.string();
    const RunResult r = run_scene(p, opt);
    std::ifstream csv(dir / "fields.csv");
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(csv, line);) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
      rows.push_back(cells);
    }
    return std::make_pair(r.summary, rows);
  };
  const auto [with, a] = run_with("true");
  const auto [without, b] = run_with("false");
  EXPECT_EQ(with["exits_in_window"], without["exits_in_window"]);
  EXPECT_EQ(with["fields"]["exit_flux"], without["fields"]["exit_flux"]);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 1; k < a.size(); ++k) {
    for (int c = 0; c < 12; ++c) EXPECT_EQ(a[k][c], b[k][c]) << "row " << k << " column " << a[0][c];  // x .. sk_yy
    for (int c = 12; c < 16; ++c) EXPECT_EQ(b[k][c], "nan") << "row " << k << " column " << a[0][c];
  }
}
