// Forces at a distance (distance_forces.hpp): the social repulsion against its closed form for disks,
// stadia (side to side, cap to side, and at random near the range, against closest_skeletons over all
// pairs) and walls, its anisotropy, the cut-off range across neighbour list rebuilds (against brute
// force over all pairs), the scene errors of its parameters, and the vector path's blocks against the
// scalar loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "helpers.hpp"

using namespace exitflow;
using exitflow::test::scene;

namespace {

constexpr double kA = 2000, kB = 0.08;

std::string social_scene(const std::string& bodies, const std::string& extra = "") {
  return fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
contact: {{mu: 0.3}}
forces: [social]
social: {{A: {}, B: {}, range: 0.8}}
{}
bodies:
{}
)",
                     kA, kB, extra, bodies);
}

double repulsion(double s) { return kA * std::exp(-s / kB); }

}  // namespace

TEST(SocialRepulsion, TwoDisksAtAFixedGap) {
  for (double s : {0.01, 0.1, 0.3, 0.79}) {
    World w(scene(social_scene(fmt::format("  - {{x: 0, y: 0, diameter: 0.36}}\n  - {{x: {}, y: 0, diameter: 0.36}}\n",
                                           0.36 + s))));
    const Bodies& b = w.bodies();
    EXPECT_NEAR(b.fx[0], -repulsion(s), 1e-9 * repulsion(s)) << "s = " << s;
    EXPECT_NEAR(b.fx[1], repulsion(s), 1e-9 * repulsion(s));
    EXPECT_EQ(b.fy[0], 0.0);
    EXPECT_EQ(b.tq[0], 0.0);  // a disk: no torque
  }
  // Beyond the range: nothing.
  World far(scene(social_scene("  - {x: 0, y: 0, diameter: 0.36}\n  - {x: 1.17, y: 0, diameter: 0.36}\n")));
  EXPECT_EQ(far.bodies().fx[0], 0.0);
}

TEST(SocialRepulsion, StadiaSideToSideAndCapToSide) {
  // Two parallel stadia (theta = 0: long axis along x) one above the other: the gap is between the
  // sides, the force along y, and by symmetry no torque.
  const double s = 0.2;
  World side(scene(social_scene(
      fmt::format("  - {{x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}}\n"
                  "  - {{x: 0, y: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                  0.0))));
  const double r = side.bodies().r[0];
  World side2(scene(social_scene(fmt::format("  - {{x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}}\n"
                                             "  - {{x: 0, y: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                                             2 * r + s))));
  const Bodies& b = side2.bodies();
  EXPECT_NEAR(b.fy[1], repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(b.fy[0], -repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(b.fx[1], 0.0, 1e-9 * repulsion(s));
  EXPECT_NEAR(b.tq[1], 0.0, 1e-9 * repulsion(s));
  // Cap to side: the upper stadium stands upright (theta = pi/2) above the lower one's middle; the gap
  // is from its lower cap to the lower one's side.
  const double h = b.h[0];
  World cap(scene(social_scene(fmt::format("  - {{x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}}\n"
                                           "  - {{x: 0, y: {}, theta: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                                           2 * r + s + h, M_PI / 2))));
  EXPECT_NEAR(cap.bodies().fy[1], repulsion(s), 1e-9 * repulsion(s));
  // Off-centre cap to side: the force on the lower stadium acts off its centre, so it turns it.
  World off(scene(social_scene(fmt::format("  - {{x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}}\n"
                                           "  - {{x: {}, y: {}, theta: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                                           0.5 * h, 2 * r + s + h, M_PI / 2))));
  EXPECT_NEAR(off.bodies().fy[0], -repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(off.bodies().tq[0], 0.5 * h * -repulsion(s), 1e-9 * repulsion(s));
}

TEST(SocialRepulsion, WallsRepelUnlessTurnedOff) {
  const std::string wall = "walls:\n  - {x1: -5, y1: 0, x2: 5, y2: 0}\n";
  const double s = 0.25;
  World w(scene(social_scene(fmt::format("  - {{x: 1, y: {}, diameter: 0.36}}\n", 0.18 + s), wall)));
  EXPECT_NEAR(w.bodies().fy[0], repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(w.bodies().fx[0], 0.0, 1e-9);
  World off(parse_scene(social_scene(fmt::format("  - {{x: 1, y: {}, diameter: 0.36}}\n", 0.18 + s), wall), "test.yaml",
                        {"social.walls=false"}));  // not a second `social:` in the text: a key given twice
  EXPECT_EQ(off.bodies().fy[0], 0.0);
}

TEST(SocialRepulsion, AnisotropyWeighsWhatIsAhead) {
  // Pedestrians far above the exit target (0, -0.5) want to go down: e = (0, -1). j is below i, i.e.
  // ahead of i (cos phi = 1, weight 1), and i is behind j (cos phi = -1, weight lambda).
  const double s = 0.1, lambda = 0.3;
  // Two pedestrians at (x1, y1) and (x2, y2), anisotropic repulsion, no drive.
  const auto pair = [&](double x1, double y1, double x2, double y2) {
    return scene(fmt::format(R"(
kind: explicit
model: pedestrian
driving: {{g: 0, v0: .inf}}
forces: [social]
social: {{A: {}, B: {}, range: 0.8, anisotropy: {}}}
bodies:
  - {{x: {}, y: {}, diameter: 0.36}}
  - {{x: {}, y: {}, diameter: 0.36}}
)",
                             kA, kB, lambda, x1, y1, x2, y2));
  };
  World w(pair(0, 20, 0, 20 - 0.36 - s));
  const Bodies& b = w.bodies();
  EXPECT_NEAR(b.fy[0], repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(b.fy[1], -lambda * repulsion(s), 1e-9 * repulsion(s));
  // Side by side (cos phi = 0): weight lambda + (1 - lambda)/2.
  World side(pair(-0.23, 200, 0.23, 200));
  // Body 1 at x = 0.23 aims at (0, -0.5): cos phi = e_1 . (-1, 0) = 0.23 / |(0.23, 200.5)|, nearly 0.
  const double cos_phi = 0.23 / std::hypot(0.23, 200.5);
  const double wside = lambda + 0.5 * (1 - lambda) * (1 + cos_phi);
  EXPECT_NEAR(side.bodies().fx[1], wside * repulsion(0.1), 1e-9 * repulsion(0.1));
}

// Pairs just inside and just outside the range, approaching from beyond the list's cut-off and moving
// apart through the range, across list rebuilds: every step, every force equals the brute-force sum
// over all pairs (no pair within range missed, none beyond it counted).
TEST(SocialRepulsion, NoPairWithinRangeIsMissedAcrossRebuilds) {
  const double range = 0.8, A = 1e-3;  // weak: the bodies move at nearly constant speed
  std::string bodies;
  // Pair k: two disks on a horizontal line at height 3k, relative speed u_k, starting at gap g_k.
  const double gaps[] = {2.0, 1.2, 0.81, 0.79, 0.3, 0.05};
  const double speeds[] = {-1.0, -0.6, -0.02, 0.02, 0.8, 1.0};
  for (int k = 0; k < 6; ++k) {
    const double x1 = 0.36 + gaps[k];
    bodies += fmt::format("  - {{x: 0, y: {}, vx: {}, diameter: 0.36}}\n  - {{x: {}, y: {}, vx: {}, diameter: 0.36}}\n",
                          3.0 * k, -0.5 * speeds[k], x1, 3.0 * k, 0.5 * speeds[k]);
  }
  World w(scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
forces: [social]
social: {{A: {}, B: 0.08, range: {}}}
bodies:
{}
)",
                            A, range, bodies)));
  Bodies& b = w.bodies();
  int inside = 0, outside = 0;
  for (int step = 0; step < 5000; ++step) {
    w.step();
    for (int i = 0; i < b.size(); ++i) {
      double fx = 0, fy = 0;
      for (int j = 0; j < b.size(); ++j) {
        if (j == i) continue;
        const double dx = b.x[i] - b.x[j], dy = b.y[i] - b.y[j], d = std::hypot(dx, dy);
        const double s = d - b.r[i] - b.r[j];
        if (s >= range) {
          if (s < range + 0.01) ++outside;
          continue;
        }
        if (s > range - 0.01) ++inside;
        fx += A * std::exp(-s / 0.08) * dx / d;
        fy += A * std::exp(-s / 0.08) * dy / d;
      }
      ASSERT_NEAR(b.fx[i], fx, 1e-12) << "body " << i << " step " << step;
      ASSERT_NEAR(b.fy[i], fy, 1e-12) << "body " << i << " step " << step;
    }
  }
  EXPECT_GT(w.neighbour_rebuilds(), 5);
  EXPECT_GT(inside, 20);   // the test saw gaps just inside the range ...
  EXPECT_GT(outside, 20);  // ... and just outside it
  EXPECT_DOUBLE_EQ(w.neighbours().extra_range(), range);
}

TEST(SocialRepulsion, SceneWithoutForcesKeepsTheContactCutOff) {
  World w(scene("kind: explicit\nbodies: [{x: 0, y: 0}]\n"));
  EXPECT_EQ(w.neighbours().extra_range(), 0.0);
}

TEST(SocialRepulsion, BadParametersAreClearErrors) {
  const auto error = [](const std::string& social) {
    try {
      scene("kind: explicit\nforces: [social]\nsocial: " + social + "\nbodies: [{x: 0, y: 0}]\n");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{A: -1}").find("social.A = -1: must be in [0, inf) N"), std::string::npos) << error("{A: -1}");
  EXPECT_NE(error("{B: 0}").find("social.B = 0: must be in (0, inf) m"), std::string::npos) << error("{B: 0}");
  EXPECT_NE(error("{B: 0.1, range: 0.2}").find("social.range = 0.2: must be >= 3 social.B"), std::string::npos)
      << error("{B: 0.1, range: 0.2}");
  EXPECT_NE(error("{anisotropy: 1.5}").find("social.anisotropy = 1.5: must be in [0, 1]"), std::string::npos)
      << error("{anisotropy: 1.5}");
  try {
    scene("kind: explicit\nforces: [gravity_wells]\nbodies: [{x: 0, y: 0}]\n");
    FAIL() << "unknown force kind accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("forces[0] = gravity_wells: must be one of social"), std::string::npos)
        << e.what();
  }
}

TEST(SocialRepulsion, StadiaNearTheRangeAreAllFound) {
  // Pairs of stadia (aspect 2) at random orientations, their gaps straddling the range, 6 m apart
  // from the other pairs: the force on each body against the sum over all pairs from
  // closest_skeletons. Pass 1's tighter test for a stadium i (dist(skeleton of i, centre of j) - h_j)
  // must not drop a pair within range; `decided` counts the pairs within range that a test without
  // the h_j term would have dropped (cap towards side), so the check sees that case.
  const double range = 0.8, A = 1e-3, B = 0.08;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::string bodies;
  for (int k = 0; k < 200; ++k) {
    const double phi = 2 * M_PI * u(rng), c = 0.55 + 0.9 * u(rng);  // centre distance, m
    bodies += fmt::format("  - {{x: 0, y: {}, theta: {}, diameter: 0.36, aspect_ratio: 2.0}}\n"
                          "  - {{x: {}, y: {}, theta: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                          6.0 * k, 6 * u(rng), c * std::cos(phi), 6.0 * k + c * std::sin(phi), 6 * u(rng));
  }
  World w(scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
forces: [social]
social: {{A: {}, B: {}, range: {}}}
bodies:
{}
)",
                            A, B, range, bodies)));
  const Bodies& b = w.bodies();
  std::vector<Vec2> v(2 * b.size());
  for (int i = 0; i < b.size(); ++i) skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], &v[2 * i]);
  int within = 0, decided = 0;
  for (int i = 0; i < b.size(); ++i) {
    double fx = 0, fy = 0;
    for (int j = 0; j < b.size(); ++j) {
      if (j == i) continue;
      const Closest cl = closest_skeletons(&v[2 * i], 2, &v[2 * j], 2);
      const double s = cl.distance - b.r[i] - b.r[j];
      if (s >= range) continue;
      ++within;
      const Closest to_centre = closest_point_segment({b.x[j], b.y[j]}, v[2 * i], v[2 * i + 1]);
      decided += to_centre.distance - b.r[i] - b.r[j] >= range;
      fx += A * std::exp(-s / B) * cl.normal.x;
      fy += A * std::exp(-s / B) * cl.normal.y;
    }
    ASSERT_NEAR(b.fx[i], fx, 1e-12 * A) << "body " << i;
    ASSERT_NEAR(b.fy[i], fy, 1e-12 * A) << "body " << i;
  }
  EXPECT_GT(within, 100);
  EXPECT_GT(decided, 10);
}

TEST(SocialRepulsion, StadiaBesideAPolygonKeepTheirOwnSkeletons) {
  // A polygon body makes the skeletons' stride larger than a stadium's 2 vertices, so the scalar loop
  // runs; the two stadia's segment test must still read their own vertices (stride x index), not those
  // at 2 x index. Side to side at gap s (as StadiaSideToSideAndCapToSide), the square 20 m away, and a
  // wall below them for the stadium-wall test.
  const double s = 0.2;
  World probe(scene(social_scene("  - {x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}\n")));
  const double r = probe.bodies().r[0];
  World w(scene(social_scene(fmt::format("  - {{x: 20, y: 20, diameter: 0.36, sides: 4}}\n"
                                         "  - {{x: 0, y: 0, diameter: 0.36, aspect_ratio: 2.0}}\n"
                                         "  - {{x: 0, y: {}, diameter: 0.36, aspect_ratio: 2.0}}\n",
                                         2 * r + s))));
  const Bodies& b = w.bodies();
  ASSERT_GT(b.vertex_count(0), 2);
  EXPECT_NEAR(b.fy[2], repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(b.fy[1], -repulsion(s), 1e-9 * repulsion(s));
  EXPECT_NEAR(b.fx[2], 0.0, 1e-9 * repulsion(s));
}

TEST(SocialRepulsion, VectorBlocksGiveTheScalarLoopsBits) {
  // Many disks and a few stadia (every disk pair and wall within range is screened in place, and a
  // block of the vector path ends at 1024 such entries long before it holds 256 stadium pairs): the
  // forces after some steps with contact.simd on and off, bit for bit, and the stadia moved.
  std::string bodies;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  int stadia = 0;
  for (int r = 0; r < 30; ++r)
    for (int c = 0; c < 40; ++c) {
      const bool stadium = (r * 40 + c) % 37 == 0;
      stadia += stadium;
      bodies += fmt::format("  - {{x: {}, y: {}, theta: {}, diameter: 0.3, aspect_ratio: {}}}\n", 0.45 * c + u(rng),
                            0.45 * r + u(rng), 50 * u(rng), stadium ? 2.0 : 1.0);
    }
  const std::string walls = "walls:\n  - {x1: -0.5, y1: -0.5, x2: 19, y2: -0.5}\n  - {x1: -0.5, y1: -0.5, x2: -0.5, y2: 14}\n";
  auto run = [&](bool simd) {
    World w(parse_scene(social_scene(bodies, walls), "test.yaml", {fmt::format("contact.simd={}", simd)}));
    for (int s = 0; s < 50; ++s) w.step();
    return w.bodies();
  };
  const Bodies on = run(true), off = run(false);
  ASSERT_GT(stadia, 20);
  for (int i = 0; i < on.size(); ++i) {
    ASSERT_EQ(on.fx[i], off.fx[i]) << "body " << i;
    ASSERT_EQ(on.fy[i], off.fy[i]) << "body " << i;
    ASSERT_EQ(on.tq[i], off.tq[i]) << "body " << i;
    ASSERT_EQ(on.x[i], off.x[i]) << "body " << i;
  }
  double moved = 0;
  for (int i = 0; i < on.size(); ++i) moved = std::max(moved, std::abs(on.w[i]));
  EXPECT_GT(moved, 0);
}
