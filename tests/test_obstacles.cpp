// Obstacles (obstacles.hpp): a body resting on a disk obstacle and one sliding down a segment against
// their closed forms, a polygon's corner touching and repelling once, the social repulsion from a disk
// obstacle, `obstacles: []` the same bits as none, the same bits on every contact path, the lattice kept
// out of them, their walls and outlines in a run's files, and each bad placement refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "exitflow/run.hpp"
#include "helpers.hpp"

using namespace exitflow;
using exitflow::test::run_for;
using exitflow::test::scene;

namespace {

constexpr double kN = 1e6;             // N/m, contact.k_n of the scenes below
constexpr double kR = 0.18;            // m, radius of their disks (diameter 0.36)
const double kMass = 1000 * M_PI * kR * kR;  // kg, density 1000 kg/m^2

// One disk in an explicit scene with `obstacles`, under gravity g (no drag).
std::string one_disk(double x, double y, const std::string& obstacles, const std::string& contact = "mu: 0.3",
                     double g = 1.0) {
  return fmt::format(R"(
kind: explicit
driving: {{g: {}, v0: .inf}}
contact: {{k_n: {}, k_t: 1.0e5, gamma_n: 40.0, gamma_t: 0.0, {}}}
obstacles: {}
bodies: [{{x: {}, y: {}, diameter: 0.36}}]
)",
                     g, kN, contact, obstacles, x, y);
}

std::string error_of(const std::string& yaml) {
  try {
    World w(scene(yaml));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// The silo of the checks below: 150 disks in a 6 m x 8 m bunker with a 1.5 m exit.
std::string small_silo(const std::string& obstacles, const std::string& extra = "") {
  return fmt::format(R"(
kind: bunker
contact: {{k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}}
particles: {{count: 150, diameter: 0.36}}
bunker: {{width: 6.0, height: 8.0, exit_width: 1.5, settle_time: 0.3}}
obstacles: {}
{}
)",
                     obstacles, extra);
}

}  // namespace

// A disk at rest on top of a disk obstacle (directly above its centre: off it, it would roll off):
// one contact along +y carrying m g, with the overlap m g / k_n.
TEST(Obstacles, DiskRestsOnADiskWithTheClosedFormForce) {
  const double R = 0.5, y0 = 1.0 + R + kR;  // obstacle centred at (0, 1)
  World w(scene(one_disk(0.0, y0, "[{shape: disk, h: 1.0, radius: 0.5}]")));
  run_for(w, 2.0);
  const std::vector<ContactRecord> c = w.contacts_now();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_LT(c[0].j, 0);  // a wall
  EXPECT_EQ(c[0].nx, 0.0);
  EXPECT_EQ(c[0].ny, 1.0);
  EXPECT_NEAR(c[0].fn, kMass, 1e-6 * kMass);  // m g, g = 1
  EXPECT_NEAR(c[0].delta, kMass / kN, 1e-6 * kMass / kN);
  EXPECT_NEAR(w.bodies().y[0], y0 - kMass / kN, 1e-9);
  EXPECT_EQ(w.bodies().x[0], 0.0);
}

// A non-rotating disk on a segment obstacle inclined at 30 degrees, with the obstacle's own friction
// mu = 0.3 < tan 30 (the scene's mu is 0, so only the obstacle's makes friction): it slides, the
// tangential force is mu F_n, F_n = m g cos 30, and it accelerates at g (sin 30 - mu cos 30).
TEST(Obstacles, DiskSlidesDownAnInclinedSegmentWithItsOwnFriction) {
  const double th = M_PI / 6, mu = 0.3, r_seg = 0.05;
  const Vec2 n{-std::sin(th), std::cos(th)};  // the segment's upper normal
  const double fn0 = kMass * std::cos(th), d = r_seg + kR - fn0 / kN;
  const double x0 = d * n.x, y0 = 2.0 + d * n.y;  // on the segment's middle, at the rest overlap
  std::string yaml = one_disk(x0, y0,
                              fmt::format("[{{shape: segment, h: 2.0, length: 6.0, radius: {}, angle: {}, mu: {}}}]",
                                          r_seg, th, mu),
                              "mu: 0.0");
  yaml.replace(yaml.find("diameter: 0.36"), 14, "diameter: 0.36, fixed_rotation: true");
  World w(scene(yaml));
  run_for(w, 0.5);
  const std::vector<ContactRecord> c = w.contacts_now();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].fn, fn0, 1e-3 * fn0);
  EXPECT_NEAR(std::abs(c[0].ft), mu * std::max(0.0, c[0].fn), 1e-9 * fn0);  // sliding: the Coulomb cap
  const double v0 = std::hypot(w.bodies().vx[0], w.bodies().vy[0]), t0 = w.time();
  run_for(w, 1.0);
  const double a = (std::hypot(w.bodies().vx[0], w.bodies().vy[0]) - v0) / (w.time() - t0);
  const double want = std::sin(th) - mu * std::cos(th);
  EXPECT_NEAR(a, want, 1e-3 * want);
}

// A square obstacle is four walls sharing corners: a disk pressed onto a corner, or near it, touches
// and is repelled once (the closest edge only), along the diagonal, as by a sphero-polygon body.
TEST(Obstacles, APolygonsCornerTouchesAndRepelsOnce) {
  // Corners at (+-a, 1 +- a), a = 0.5 / sqrt 2 (circumradius 0.5, first corner at 45 degrees).
  const std::string square = fmt::format("[{{shape: polygon, sides: 4, radius: 0.5, h: 1.0, angle: {}}}]", M_PI / 4);
  const double a = 0.5 / std::sqrt(2.0), delta = 1e-3;
  const double off = (kR - delta) / std::sqrt(2.0);
  World w(scene(one_disk(a + off, 1.0 + a + off, square, "mu: 0.0", 0.0)));
  const std::vector<ContactRecord> c = w.contacts_now();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].delta, delta, 1e-12);
  EXPECT_NEAR(c[0].nx, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c[0].ny, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(w.bodies().fx[0], kN * delta * std::sqrt(0.5), 1e-6);
  // The social repulsion at gap s from the corner: once, A exp(-s/B) along the diagonal.
  const double A = 2000, B = 0.08, s = 0.1, far = (kR + s) / std::sqrt(2.0);
  World f(scene(one_disk(a + far, 1.0 + a + far, square, "mu: 0.0", 0.0) +
                "forces: [social]\nsocial: {A: 2000, B: 0.08, range: 0.8}\n"));
  const double want = A * std::exp(-s / B) * std::sqrt(0.5);
  EXPECT_NEAR(f.bodies().fx[0], want, 1e-9 * want);
  EXPECT_NEAR(f.bodies().fy[0], want, 1e-9 * want);
}

// A pedestrian beside a disk obstacle feels the social repulsion of a wall at its gap s: A exp(-s/B)
// (isotropic), away from the obstacle's centre; and none with social.walls: false.
TEST(Obstacles, SocialRepulsionFromADiskObstacleIsTheWallsClosedForm) {
  const double A = 2000, B = 0.08;
  for (double s : {0.02, 0.2, 0.5}) {
    const std::string yaml = fmt::format(R"(
kind: explicit
model: pedestrian
driving: {{g: 0, v0: .inf}}
forces: [social]
social: {{A: {}, B: {}, range: 0.8}}
obstacles: [{{shape: disk, h: 2.0, offset: 1.0, radius: 0.4}}]
bodies: [{{x: {}, y: 2.0, diameter: 0.36, fixed_rotation: true}}]
)",
                                         A, B, 1.0 + 0.4 + kR + s);
    World w(scene(yaml));
    const double want = A * std::exp(-s / B);
    EXPECT_NEAR(w.bodies().fx[0], want, 1e-9 * want) << "s = " << s;
    EXPECT_NEAR(w.bodies().fy[0], 0.0, 1e-9 * want);
    std::string off = yaml;
    off.replace(off.find("range: 0.8"), 10, "range: 0.8, walls: false");
    World none(scene(off));
    EXPECT_EQ(none.bodies().fx[0], 0.0);
  }
}

// `obstacles: []` is no obstacle: the same walls, bodies and trajectory, bit for bit, as a scene without
// the key (whose pinned trajectories test_pinned.cpp keeps).
TEST(Obstacles, AnEmptyListIsTheSameBitsAsNone) {
  std::string without = small_silo("[]");
  without.erase(without.find("obstacles: []"), 13);
  World a(scene(without)), b(scene(small_silo("[]")));
  EXPECT_EQ(to_yaml(scene(without)), to_yaml(scene(small_silo("[]"))));
  EXPECT_EQ(a.walls().size(), b.walls().size());
  run_for(a, 1.0);
  run_for(b, 1.0);
  EXPECT_EQ(a.bodies().x, b.bodies().x);
  EXPECT_EQ(a.bodies().y, b.bodies().y);
  EXPECT_EQ(a.bodies().vx, b.bodies().vx);
}

// A silo with a disk and a pentagon of its own friction in the pile: the lattice leaves them room
// (no body within its bounding radius of an obstacle), and the scalar, vector and threaded paths give
// the same bits (the obstacles' walls take the scalar narrow phase on each).
const char* kTwoObstacles =
    "[{shape: disk, h: 1.2, radius: 0.5}, {shape: polygon, sides: 5, radius: 0.45, rounding: 0.05, h: 2.2, "
    "offset: 1.5, angle: 0.3, mu: 0.6}]";

TEST(Obstacles, TheLatticeKeepsOutOfThem) {
  World w(scene(small_silo(kTwoObstacles)));
  const Bodies& b = w.bodies();
  ASSERT_EQ(b.size(), 150);
  const Scene& s = w.scene();
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.walls.size() - s.first_obstacle, 1u + 5u);  // the disk's wall, the pentagon's edges
  EXPECT_GT(s.fill_top, 2.2 + 0.5);                       // the pile reaches above both
  int near = 0;
  for (const ObstacleShape& o : s.obstacles)
    for (int i = 0; i < b.size(); ++i) {
      EXPECT_GT(gap(o, {b.x[i], b.y[i]}), b.r[i] + b.h[i]) << "body " << i;
      near += gap(o, {b.x[i], b.y[i]}) < 0.4;
    }
  EXPECT_GT(near, 4);  // they lie in the pile, not above it
}

TEST(Obstacles, EveryContactPathGivesTheSameBits) {
  World ref(scene(small_silo(kTwoObstacles, "forces: [social]\nsocial: {A: 20, B: 0.05, range: 0.3}")));
  run_for(ref, 1.5);
  for (const char* set : {"contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0, simd: false}",
                          "contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0, threads: 2}"}) {
    std::string yaml = small_silo(kTwoObstacles, "forces: [social]\nsocial: {A: 20, B: 0.05, range: 0.3}");
    yaml.replace(yaml.find("contact: {"), yaml.find('\n', yaml.find("contact: {")) - yaml.find("contact: {"), set);
    World w(scene(yaml));
    run_for(w, 1.5);
    EXPECT_EQ(w.bodies().x, ref.bodies().x) << set;
    EXPECT_EQ(w.bodies().y, ref.bodies().y) << set;
  }
}

// Bad obstacles are scene errors (exit code 2 from the command line) naming the obstacle and the rule.
TEST(Obstacles, BadPlacementsAndSizesAreClearErrors) {
  const auto expect = [](const std::string& obstacles, std::vector<std::string> parts) {
    const std::string e = error_of(small_silo(obstacles));
    for (const auto& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "want '" << p << "' in: " << e;
  };
  expect("[{h: 9.0}]", {"test.yaml", "obstacles[0].h = 9", "outside the bunker", "bunker.height = 8"});
  expect("[{h: 2.0, offset: -3.5}]", {"obstacles[0].offset = -3.5", "outside the bunker", "bunker.width / 2 = 3"});
  expect("[{h: 2.0, offset: 2.7, radius: 0.5}]", {"obstacles[0]:", "overlaps the wall from (3, 0)"});
  expect("[{h: 2.0}, {h: 0.3, radius: 0.4}]", {"obstacles[1]:", "overlaps the exit line"});
  expect("[{shape: stadium, h: 7.95, length: 1.0, radius: 0.1}]", {"obstacles[0]:", "overlaps the wall from (-3, 8)"});
  expect("[{shape: disk, radius: 0}]", {"obstacles[0].radius = 0", "must be in (0, 1000] m for shape disk"});
  expect("[{shape: stadium, radius: 0.2}]", {"obstacles[0].length = 0", "for shape stadium"});
  expect("[{shape: polygon, radius: 0.3}]", {"obstacles[0].sides = 0", "[3, 64] for shape polygon"});
  expect("[{shape: disk, sides: 4}]", {"obstacles[0].sides = 4", "only polygons"});
  expect("[{shape: cone}]", {"obstacles[0].shape = cone", "must be one of disk, stadium, segment, polygon"});
  expect("[{height: 2}]", {"obstacles[0].height", "unknown key", "allowed: shape, h, offset"});
  expect("[{mu: 11}]", {"obstacles[0].mu = 11", "must be in [-1, 10]"});
  expect("{h: 2}", {"obstacles", "must be a list of maps"});
  // Over a body the scene places itself.
  EXPECT_NE(error_of(one_disk(0.2, 1.0, "[{h: 1.0, radius: 0.3}]")).find("obstacles[0]: overlaps bodies[0] at (0.2, 1)"),
            std::string::npos)
      << error_of(one_disk(0.2, 1.0, "[{h: 1.0, radius: 0.3}]"));
  // A body inside a polygon obstacle overlaps it too.
  EXPECT_NE(error_of(one_disk(0.0, 1.0, "[{shape: polygon, sides: 6, radius: 2.0, h: 1.0}]")).find("overlaps bodies[0]"),
            std::string::npos);
}

// A run's files show them: walls.csv ends with the obstacles' walls (the disk a row of length 0 with its
// radius, the triangle's three edges), and geometry.wkt has their outlines as a MULTIPOLYGON, the walls'
// lines without them.
TEST(Obstacles, TheyAreInTheWallsFileAndTheGeometry) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_obstacles_files";
  fs::remove_all(dir);
  Params p = scene(small_silo("[{h: 1.2, offset: 0.5, radius: 0.5}, {shape: polygon, sides: 3, radius: 0.4, h: 2.5}]",
                              "measure: {transient: 0.2, window: 0.5, blocks: 1, trajectory_rate: 2}"));
  run_scene(p, {dir.string(), false});
  const auto slurp = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string walls = slurp(dir / "walls.csv"), wkt = slurp(dir / "geometry.wkt");
  EXPECT_NE(walls.find("0.5,1.2,0.5,1.2,0.5\n"), std::string::npos) << walls;
  EXPECT_NE(walls.find("0.4,2.5,"), std::string::npos) << walls;  // the triangle's first corner, at angle 0
  int rows = 0;
  for (char c : walls) rows += c == '\n';
  EXPECT_EQ(rows, 1 + 5 + 1 + 3);  // header, the bunker's five walls (the lid gone), the disk, three edges
  EXPECT_NE(wkt.find("MULTIPOLYGON (((1 1.2, "), std::string::npos) << wkt;  // the disk's outline from (1, 1.2)
  EXPECT_NE(wkt.find("), ((0.4 2.5, "), std::string::npos) << wkt;           // the triangle's corners
  EXPECT_EQ(wkt.find("(0.5 1.2, 0.5 1.2)"), std::string::npos) << wkt;       // not among the lines
  fs::remove_all(dir);
}
