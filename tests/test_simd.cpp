// The vector kernels of the contacts (contacts_simd.hpp) against the scalar loops (contact.simd =
// false): the same forces, torques and springs bit for bit, on every instruction set this CPU and the
// build have (polygons too), the same closest points of stadium pairs for the forces at a distance,
// and the same trajectories for whole scenes (social repulsion among stadia, and rounded squares,
// included).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>

#include "exitflow/contacts.hpp"
#include "exitflow/contacts_simd.hpp"
#include "exitflow/geometry.hpp"
#include "exitflow/measure.hpp"
#include "exitflow/neighbours.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace exitflow {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A dense, random pile: stadia of several lengths with disks among them (mixed == true), random
// orientations and velocities, some pairs exactly parallel, one pair with coincident centres, some
// deep enough for their skeletons to cross; a floor. About half of the kept entries touch.
Bodies pile(bool stadia, bool mixed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bodies b;
  for (int i = 0; i < 400; ++i) {
    const double h = stadia && !(mixed && i % 5 == 0) ? 0.05 + 0.15 * u(rng) : 0.0;
    const double th = i % 7 == 0 ? 0.25 : 6.3 * u(rng);  // every 7th: the same angle, parallel
    b.add({0.1 + 0.05 * u(rng), h}, 1000, 6 * u(rng), 4 * u(rng), th, false);
    b.vx.back() = u(rng) - 0.5;
    b.vy.back() = u(rng) - 0.5;
    b.w.back() = 4 * (u(rng) - 0.5);
  }
  b.x[1] = b.x[0];  // coincident centres
  b.y[1] = b.y[0];
  return b;
}

// A dense, random pile of sphero-polygons of 3 to 9 sides (so some pairs have more than the 64 edge
// pairs the vector path takes, 9 x 8) with disks and stadia among them; every 7th at the same angle
// (parallel edges), random placement (some skeletons cross).
Bodies polygon_pile(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bodies b;
  for (int i = 0; i < 400; ++i) {
    Shape s{0.03 + 0.05 * u(rng), 0.08 + 0.08 * u(rng), i % 6 < 2 ? 0 : 3 + i % 7};
    if (i % 6 == 0) s.h = 0;  // a disk
    const double th = i % 7 == 0 ? 0.25 : 6.3 * u(rng);
    b.add(s, 1000, 6 * u(rng), 4 * u(rng), th, false);
    b.vx.back() = u(rng) - 0.5;
    b.vy.back() = u(rng) - 0.5;
    b.w.back() = 4 * (u(rng) - 0.5);
  }
  return b;
}

struct Forces {
  std::vector<double> fx, fy, tq, xi;
};

// Two evaluations of the contacts (the second with the springs the first left), as a step does.
// Walls: a floor; one slanted and one upright through the pile (bodies on both sides, some centres
// nearly on them); a short one whose ends are touched; a point; and a disabled one. The vector path
// runs the disks' wall entries by a kernel of their own (simd::wall_forces) and leaves the stadia's to
// the scalar narrow phase, scattered in list order among the pairs; these check that the mix keeps the
// bits. The mu_wall case has walls slippery enough that it differs from mu_wall = mu.
Forces contact_forces(Bodies b, bool simd, int threads, double mu, bool clamp, double mu_wall = -1,
                      const std::string& law = "spring_dashpot", const std::map<std::string, double>& coefficients = {},
                      bool mean_mass = false) {
  ContactParams p;
  p.law = law;
  p.coefficients = coefficients;
  p.mu = mu;
  p.mu_wall = mu_wall;
  p.clamp_normal = clamp;
  p.simd = simd;
  p.threads = threads;
  const std::vector<Wall> walls = {{{-1, 0.05}, {7, 0.05}, 0.05, true},  {{0, 3.5}, {6, 2.5}, 0.02, true},
                                   {{5.5, -1}, {5.5, 5}, 0.01, true},    {{2.0, 1.0}, {2.3, 1.2}, 0.0, true},
                                   {{4, 2}, {4, 2}, 0.03, true},         {{0, 2}, {6, 2}, 0.05, false}};
  Contacts c(p, 1e9, b);
  Neighbours nb(0.05, true);
  nb.threads = threads;
  nb.mean_mass = mean_mass;
  nb.update(b, walls, true);
  for (size_t k = 0; k < nb.list().xi.size(); ++k) nb.list().xi[k] = 1e-5 * static_cast<double>(k % 11) - 4e-5;
  c.compute(b, walls, nb.list(), 1e-4, nullptr);
  for (int i = 0; i < b.size(); ++i) {  // move a little: some springs slip, some pairs part
    b.x[i] += 1e-3 * b.vx[i];
    b.th[i] += 1e-3 * b.w[i];
  }
  c.compute(b, walls, nb.list(), 1e-4, nullptr);
  return {b.fx, b.fy, b.tq, nb.list().xi};
}

void expect_same(const Forces& a, const Forces& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.fx, b.fx)) << what << ": fx";
  EXPECT_TRUE(same_bits(a.fy, b.fy)) << what << ": fy";
  EXPECT_TRUE(same_bits(a.tq, b.tq)) << what << ": torque";
  EXPECT_TRUE(same_bits(a.xi, b.xi)) << what << ": springs";
}

TEST(Simd, TheBuildHasVectorTargets) {
  ASSERT_FALSE(simd::targets().empty());
  for (std::int64_t t : simd::targets()) std::printf("vector target: %s\n", simd::target_name(t));
  EXPECT_NE(simd::target(), "none");
}

// Pass 1 resets the spring of every pair that no longer touches (contacts_entry.hpp: broad_phase, for disks
// through a mask on the bits, keep_or_reset). Pairs of disks, stadia and rounded squares whose springs
// hold xi of either sign, moved apart but kept in the list (within the skin), must come out with xi
// exactly +0.0, on the vector and scalar loops and on one thread and two; touching pairs keep a spring.
// The pinned trajectories do not see this reset (a pair's spring is near 0 by the time it parts): with
// the reset left out they held, and only this test and the bit comparison below failed.
TEST(Contacts, PartedPairsHaveTheirSpringsResetToPlusZero) {
  const Shape shapes[] = {{0.18, 0.0, 0}, shape_from_diameter(0.36, 2.0, true), polygon_from_diameter(0.36, 4, 0.25, true)};
  for (const Shape& sh : shapes) {
    Bodies b;
    const double reach = 2 * bounding_radius(sh);
    for (int pair = 0; pair < 4; ++pair) {  // pairs 0, 2 touch; 1, 3 are apart by 1 % of reach
      const double y = 2.0 * reach * pair, gap = pair % 2 ? 1.01 * reach : 0.9 * reach;
      b.add(sh, 1000, 0, y, 0, false);
      b.add(sh, 1000, gap, y, 0, false);
    }
    for (bool simd : {true, false})
      for (int threads : {1, 2}) {
        ContactParams p;
        p.mu = 0.3;
        p.simd = simd;
        p.threads = threads;
        Contacts c(p, 1e9, b);
        ASSERT_TRUE(c.friction());
        Neighbours nb(0.2 * reach, true);
        nb.update(b, {}, true);
        PairList& list = nb.list();
        ASSERT_EQ(list.j.size(), 4u) << "all four pairs in the list";
        for (size_t k = 0; k < list.xi.size(); ++k) list.xi[k] = k % 2 ? -1e-5 : 1e-5;
        Bodies state = b;
        c.compute(state, {}, list, 1e-4, nullptr);
        for (size_t k = 0; k < list.xi.size(); ++k) {
          const int pair = list.i[k] / 2;
          const std::string what = std::string(sh.sides ? "squares" : sh.h > 0 ? "stadia" : "disks") +
                                   (simd ? ", vector" : ", scalar") + ", " + std::to_string(threads) + " threads";
          if (pair % 2) {
            EXPECT_EQ(list.xi[k], 0.0) << what;
            EXPECT_FALSE(std::signbit(list.xi[k])) << what << ": -0.0";
          } else {
            EXPECT_NE(list.xi[k], 0.0) << what << ": a touching pair keeps its spring";
          }
        }
      }
  }
}

TEST(Simd, ForcesMatchTheScalarLoopsBitForBitOnEveryInstructionSet) {
  struct Case {
    const char* name;
    bool stadia, mixed;
    double mu;
    bool clamp;
    double mu_wall = -1;
  };
  const Case cases[] = {{"disks", false, false, 0.3, false},       {"disks, no friction", false, false, 0.0, false},
                        {"disks, clamped", false, false, 0.5, true}, {"disks, mu_wall", false, false, 0.3, false, 0.001},
                        {"stadia", true, false, 0.3, false},
                        {"stadia and disks", true, true, 0.3, false}, {"stadia, no friction", true, false, 0.0, true}};
  // Every law of the registry (contact_laws.hpp): each force is one template, compiled for the scalar
  // loops and for the vector kernels.
  for (const std::string& law : contact_laws().names())
    for (const Case& k : cases) {
      const Bodies b = pile(k.stadia, k.mixed, 11);
      const Forces scalar = contact_forces(b, false, 1, k.mu, k.clamp, k.mu_wall, law);
      // The pile touches: the comparison is not one of zeros.
      int touching = 0;
      for (double f : scalar.fx) touching += f != 0;
      ASSERT_GT(touching, 200) << k.name << ", " << law;
      if (k.mu_wall >= 0 && law == "spring_dashpot") {  // the walls' friction is felt: some wall contact slides
        EXPECT_FALSE(same_bits(contact_forces(b, false, 1, k.mu, k.clamp, -1, law).fx, scalar.fx)) << k.name;
      }
      for (std::int64_t t : simd::targets()) {
        simd::force_target(t);
        const std::string what = std::string(k.name) + ", " + law + " on " + simd::target_name(t);
        expect_same(contact_forces(b, true, 1, k.mu, k.clamp, k.mu_wall, law), scalar, what);
        expect_same(contact_forces(b, true, 2, k.mu, k.clamp, k.mu_wall, law), scalar, what + ", 2 threads");
      }
      simd::force_target(0);
    }
}

// contact.restitution (each pair's gamma_n from its own m_ij: a square root per contact) and
// contact.damping_mass: particle (the list's mean masses) on the vector kernels of disks, stadia and
// polygons: the scalar loops' bits, and not those of the default damping.
TEST(Simd, RestitutionAndMeanMassMatchTheScalarLoopsBitForBit) {
  struct Case {
    const char* name;
    std::map<std::string, double> coefficients;
    bool mean_mass, clamp;
  };
  const Case cases[] = {{"restitution 0.3", {{"restitution", 0.3}}, false, false},
                        {"restitution 0.3, clamped", {{"restitution", 0.3}}, false, true},
                        {"damping_mass particle", {}, true, false},
                        {"damping_mass particle, gamma_t", {{"gamma_t", 20.0}}, true, false}};
  const Bodies piles[] = {pile(false, false, 11), pile(true, true, 11), polygon_pile(13)};
  for (const Case& k : cases)
    for (const Bodies& b : piles) {
      const Forces scalar = contact_forces(b, false, 1, 0.3, k.clamp, -1, "spring_dashpot", k.coefficients, k.mean_mass);
      const Forces plain = contact_forces(b, false, 1, 0.3, k.clamp, -1, "spring_dashpot",
                                          k.coefficients.count("gamma_t") ? k.coefficients : std::map<std::string, double>{});
      EXPECT_FALSE(same_bits(scalar.fx, plain.fx)) << k.name << ": the damping is not the default one";
      for (std::int64_t t : simd::targets()) {
        simd::force_target(t);
        const std::string what = std::string(k.name) + " on " + simd::target_name(t);
        expect_same(contact_forces(b, true, 1, 0.3, k.clamp, -1, "spring_dashpot", k.coefficients, k.mean_mass), scalar,
                    what);
        expect_same(contact_forces(b, true, 2, 0.3, k.clamp, -1, "spring_dashpot", k.coefficients, k.mean_mass), scalar,
                    what + ", 2 threads");
      }
      simd::force_target(0);
    }
}

// Every law takes the vector path where the scene's shapes have one (no law is left to the scalar
// loops for being new), and with contact.simd = false none does.
TEST(Simd, EveryLawHasTheVectorPath) {
  const Bodies disks = pile(false, false, 3), stadia = pile(true, true, 3), polygons = polygon_pile(3);
  for (const std::string& law : contact_laws().names())
    for (bool simd : {true, false}) {
      ContactParams p;
      p.law = law;
      p.simd = simd;
      EXPECT_EQ(std::string(Contacts(p, 1e9, disks).path()), simd ? "vector" : "scalar") << law;
      EXPECT_EQ(std::string(Contacts(p, 1e9, stadia).path()), simd ? "vector" : "scalar") << law;
      EXPECT_EQ(std::string(Contacts(p, 1e9, polygons).path()), simd ? "polygons" : "scalar") << law;
    }
}

// Polygons: the segment tests of their edge pairs by the vector kernel (contacts_polygons.cpp,
// rows_pass_polygons) give the scalar loop's forces, torques and springs, on every instruction set, on
// one thread and two.
TEST(Simd, PolygonsMatchTheScalarLoopBitForBitOnEveryInstructionSet) {
  for (const std::string& law : contact_laws().names())
    for (const double mu : {0.3, 0.0}) {
      const Bodies b = polygon_pile(13);
      const Forces scalar = contact_forces(b, false, 1, mu, false, -1, law);
      int touching = 0;
      for (double f : scalar.fx) touching += f != 0;
      ASSERT_GT(touching, 200) << "mu " << mu << ", " << law;
      for (std::int64_t t : simd::targets()) {
        simd::force_target(t);
        const std::string what = "polygons, mu " + std::to_string(mu) + ", " + law + " on " + simd::target_name(t);
        expect_same(contact_forces(b, true, 1, mu, false, -1, law), scalar, what);
        expect_same(contact_forces(b, true, 2, mu, false, -1, law), scalar, what + ", 2 threads");
      }
      simd::force_target(0);
    }
}

// The closest points of stadium pairs (the forces at a distance): every lane the kernels do not leave
// to the scalar code is closest_segment_segment's result bit for bit, on every instruction set; the
// lanes they leave are the crossing, (nearly) parallel and point ones, and those occur.
TEST(Simd, SegmentPairsMatchClosestSegmentSegmentOnEveryInstructionSet) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int bodies = 300;
  std::vector<Vec2> v(2 * bodies);
  for (int i = 0; i < bodies; ++i) {
    const double h = i % 13 == 0 ? 0.0 : 0.05 + 0.2 * u(rng), th = i % 7 == 0 ? 0.5 : 6.3 * u(rng);
    const Vec2 c{2 * u(rng), 2 * u(rng)}, e{h * std::cos(th), h * std::sin(th)};
    v[2 * i] = c - e;
    v[2 * i + 1] = c + e;
  }
  std::vector<int> li, lj, cand;
  for (int i = 0; i < bodies; ++i)
    for (int j = i + 1; j < bodies; j += 7) {
      li.push_back(i);
      lj.push_back(j);
    }
  for (int k = 0; k < static_cast<int>(li.size()); k += 1 + k % 3) cand.push_back(k);  // gaps, as pass 1 leaves
  const int n = static_cast<int>(cand.size()), cap = n;
  for (const std::int64_t t : simd::targets()) {
    simd::force_target(t);
    std::vector<double> out(simd::kSegmentOutputs * cap);
    simd::segment_pairs(&v[0].x, li.data(), lj.data(), cand.data(), n, out.data(), cap);
    int left = 0, crossed = 0;
    for (int c = 0; c < n; ++c) {
      const int i = li[cand[c]], j = lj[cand[c]];
      const Closest s = closest_segment_segment(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]);
      if (out[7 * cap + c] != 0) {
        ++left;
        crossed += s.crossed;
        continue;
      }
      ASSERT_FALSE(s.crossed) << simd::target_name(t) << " entry " << c;
      const double got[7] = {out[c], out[cap + c], out[2 * cap + c], out[3 * cap + c], out[4 * cap + c],
                             out[5 * cap + c], out[6 * cap + c]};
      const double want[7] = {s.pa.x, s.pa.y, s.pb.x, s.pb.y, s.normal.x, s.normal.y, s.distance};
      ASSERT_EQ(std::memcmp(got, want, sizeof got), 0) << simd::target_name(t) << " entry " << c;
    }
    EXPECT_GT(left, 10) << simd::target_name(t);
    EXPECT_GT(crossed, 0) << simd::target_name(t);
    EXPECT_LT(left, n / 4) << simd::target_name(t);
  }
  simd::force_target(0);
}

// Whole scenes, with exits, re-injection and the lid: the trajectory hash with the vector kernels is
// the scalar loops' hash (on the best instruction set; the pinned hashes of test_pinned.cpp hold too).
TEST(Simd, ScenesKeepTheirTrajectories) {
  const std::vector<std::string> small = {"particles.count=150", "bunker.width=6", "bunker.height=10",
                                          "bunker.exit_width=1.5", "bunker.settle_time=0.3"};
  for (const char* scene : {"scenes/granular_silo_aspect2.yaml", "scenes/pedestrian_room_aspect1.1.yaml",
                            "scenes/granular_silo_poly.yaml", "scenes/social_room.yaml",
                            "scenes/granular_silo_squares.yaml", "scenes/helbing_room.yaml"}) {
    std::uint64_t hash[2];
    for (int simd = 0; simd < 2; ++simd) {
      std::vector<std::string> sets = small;
      if (std::string(scene) == "scenes/helbing_room.yaml") sets.push_back("particles.count=60");  // larger bodies
      sets.push_back(std::string("contact.simd=") + (simd ? "true" : "false"));
      World w(load_scene(scene, sets));
      for (int s = 0; s < 12000; ++s) w.step();
      hash[simd] = state_hash(w.bodies());
      EXPECT_GT(w.exits().size(), 0u) << scene << ": the run reaches the outflow";
    }
    EXPECT_EQ(hash[0], hash[1]) << scene;
  }
}

}  // namespace
}  // namespace exitflow
