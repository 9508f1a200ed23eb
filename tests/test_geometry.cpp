// Narrow phase against brute force, crossings, contact counting, shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "exitflow/bodies.hpp"
#include "exitflow/bunker.hpp"
#include "exitflow/geometry.hpp"
#include "exitflow/trig.hpp"
#include "helpers.hpp"

using namespace exitflow;

namespace {

double brute_distance(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  double best = 1e300;
  const int n = 400;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a0 + (double(i) / n) * (a1 - a0);
    // exact point-segment distance on the other side keeps the brute force tight
    best = std::min(best, closest_point_segment(p, b0, b1).distance);
  }
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = b0 + (double(i) / n) * (b1 - b0);
    best = std::min(best, closest_point_segment(p, a0, a1).distance);
  }
  return best;
}

bool segments_cross(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const double d1 = cross(a1 - a0, b0 - a0), d2 = cross(a1 - a0, b1 - a0);
  const double d3 = cross(b1 - b0, a0 - b0), d4 = cross(b1 - b0, a1 - b0);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

}  // namespace

TEST(Geometry, PointSegmentBasics) {
  const Closest c = closest_point_segment({0.5, 2}, {0, 0}, {1, 0});
  EXPECT_DOUBLE_EQ(c.distance, 2);
  EXPECT_DOUBLE_EQ(c.pb.x, 0.5);
  EXPECT_DOUBLE_EQ(c.normal.y, 1);
  const Closest end = closest_point_segment({3, 4}, {0, 0}, {0, 0});  // degenerate segment
  EXPECT_DOUBLE_EQ(end.distance, 5);
}

TEST(Geometry, SegmentDistanceMatchesBruteForceOnRandomPairs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 a0{u(rng), u(rng)}, a1{u(rng), u(rng)}, b0{u(rng), u(rng)};
    // every 5th pair has a point skeleton (disk) on one side
    const Vec2 b1 = k % 5 == 0 ? b0 : Vec2{u(rng), u(rng)};
    const Closest c = closest_segment_segment(a0, a1, b0, b1);
    if (segments_cross(a0, a1, b0, b1)) {
      EXPECT_TRUE(c.crossed) << k;
      EXPECT_LT(c.distance, 0) << k;
      continue;
    }
    const double brute = brute_distance(a0, a1, b0, b1);
    // brute force is an upper bound that converges from above; the exact value cannot exceed it
    ASSERT_LE(c.distance, brute + 1e-12) << k;
    ASSERT_GE(c.distance, brute - 1e-4) << k;
    // the reported points are on the segments and realise the distance
    EXPECT_NEAR(norm(c.pa - c.pb), c.distance, 1e-12);
    EXPECT_NEAR(closest_point_segment(c.pa, a0, a1).distance, 0, 1e-12);
    EXPECT_NEAR(closest_point_segment(c.pb, b0, b1).distance, 0, 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// The screening distance (neighbours.cpp's wall test) against closest_point_segment: within
// kScreenMargin of it on random points and segments (long walls, points, points on the segment), so a
// screened test with that margin keeps every pair the exact test keeps.
TEST(Geometry, ScreeningDistanceIsWithinItsMarginOfTheExactOne) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-20, 20);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec2 a{u(rng), u(rng)}, b = k % 7 == 0 ? a : Vec2{u(rng), u(rng)};
    Vec2 p{u(rng), u(rng)};
    if (k % 5 == 0) p = a + 0.3 * (b - a);  // on the segment: distance 0
    const double exact = closest_point_segment(p, a, b).distance, screened = std::sqrt(distance2(screen_of(a, b), p));
    EXPECT_NEAR(screened, exact, 1e-13 * (1 + norm(b - a) + norm(p - a))) << k;
    if (exact > 0.1) worst = std::max(worst, std::abs(screened - exact) / exact);
  }
  EXPECT_LT(worst, 1e-3 * kScreenMargin);  // the margin is a thousand times the largest relative error
}

TEST(Geometry, CrossingSkeletonsAreDetectedWithAnUncrossingNormal) {
  // An X: A horizontal, B vertical but mostly above A. Cheapest uncrossing: move A down by 0.1
  // (B's lower end pokes 0.1 below A's line) -> normal from B to A is -y, depth 0.1.
  const Closest c = closest_segment_segment({-1, 0}, {1, 0}, {0.2, -0.1}, {0.2, 1.0});
  EXPECT_TRUE(c.crossed);
  EXPECT_NEAR(c.distance, -0.1, 1e-12);
  EXPECT_NEAR(c.normal.y, -1, 1e-12);
}

TEST(Geometry, ParallelStadiaTouchAtTheMiddleOfTheCommonStretch) {
  const Closest c = closest_segment_segment({0, 0.3}, {2, 0.3}, {1, 0}, {4, 0});
  EXPECT_NEAR(c.distance, 0.3, 1e-12);
  EXPECT_NEAR(c.pa.x, 1.5, 1e-12);  // common stretch is x in [1, 2]
  EXPECT_NEAR(c.normal.y, 1, 1e-12);
}

TEST(Shapes, AspectRatioEqualAreaAndEqualWidth) {
  const Shape s = shape_from_diameter(0.36, 2.0, true);
  EXPECT_NEAR(area(s), M_PI * 0.18 * 0.18, 1e-12);
  EXPECT_NEAR((2 * s.h + 2 * s.r) / (2 * s.r), 2.0, 1e-12);
  const Shape w = shape_from_diameter(0.36, 2.0, false);
  EXPECT_DOUBLE_EQ(w.r, 0.18);
  EXPECT_NEAR(w.h, 0.18, 1e-12);
  const Shape d = shape_from_diameter(0.36, 1.0, true);
  EXPECT_DOUBLE_EQ(d.h, 0);
  EXPECT_DOUBLE_EQ(d.r, 0.18);
}

TEST(Shapes, MomentOfInertiaMatchesNumericalIntegration) {
  for (double alpha : {1.0, 1.1, 2.0, 5.0}) {
    const Shape s = shape_from_diameter(0.36, alpha, true);
    // midpoint rule over a fine grid of the bounding box
    const int n = 1500;
    const double X = s.h + s.r, Y = s.r, hx = 2 * X / n, hy = 2 * Y / n;
    double I = 0, A = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec2 p{-X + (i + 0.5) * hx, -Y + (j + 0.5) * hy};
        if (closest_point_segment(p, {-s.h, 0}, {s.h, 0}).distance > s.r) continue;
        A += hx * hy;
        I += hx * hy * dot(p, p);
      }
    EXPECT_NEAR(A, area(s), 2e-3 * area(s)) << alpha;
    EXPECT_NEAR(1000 * I, moment_of_inertia(s, 1000), 3e-3 * moment_of_inertia(s, 1000)) << alpha;
  }
}

TEST(Shapes, SpheroPolygonAreaAndInertiaMatchNumericalIntegration) {
  for (int sides : {3, 4, 6}) {
    const Shape s = polygon_from_diameter(0.36, sides, 0.3, true);
    EXPECT_NEAR(area(s), M_PI * 0.18 * 0.18, 1e-12) << sides;  // equal-area size rule
    Vec2 v[8];
    const int nv = skeleton_vertices(s, 0, 0, 0.2, v);  // orientation does not matter
    ASSERT_EQ(nv, sides);
    auto inside = [&](Vec2 p) {
      bool in_poly = true;
      for (int k = 0; k < nv; ++k) in_poly = in_poly && cross(v[(k + 1) % nv] - v[k], p - v[k]) >= 0;
      if (in_poly) return true;
      for (int k = 0; k < nv; ++k)
        if (closest_point_segment(p, v[k], v[(k + 1) % nv]).distance <= s.r) return true;
      return false;
    };
    const int n = 900;
    const double X = s.h + s.r, hx = 2 * X / n;
    double I = 0, A = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec2 p{-X + (i + 0.5) * hx, -X + (j + 0.5) * hx};
        if (!inside(p)) continue;
        A += hx * hx;
        I += hx * hx * dot(p, p);
      }
    EXPECT_NEAR(A, area(s), 3e-3 * area(s)) << sides;
    EXPECT_NEAR(1000 * I, moment_of_inertia(s, 1000), 4e-3 * moment_of_inertia(s, 1000)) << sides;
  }
}

TEST(Geometry, PolygonSkeletonDistanceMatchesBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int k = 0; k < 400; ++k) {
    const Shape sa{0.05, 0.3, 3 + k % 4}, sb{0.05, 0.25, k % 3 == 0 ? 0 : 3 + (k / 3) % 4};
    Vec2 va[8], vb[8];
    const int na = skeleton_vertices(sa, 0, 0, u(rng) * 3, va);
    const int nb = skeleton_vertices(sb, 1.2 * u(rng), 1.2 * u(rng), u(rng) * 3, vb);
    const Closest c = closest_skeletons(va, na, vb, nb);
    double brute = 1e300;
    bool crossing = false;
    for (int ea = 0; ea < na; ++ea)
      for (int eb = 0; eb < (nb >= 3 ? nb : 1); ++eb) {
        const Vec2 a0 = va[ea], a1 = va[(ea + 1) % na];
        const Vec2 b0 = vb[eb], b1 = nb == 1 ? vb[0] : vb[(eb + 1) % nb];
        crossing = crossing || segments_cross(a0, a1, b0, b1);
        brute = std::min(brute, brute_distance(a0, a1, b0, b1));
      }
    if (crossing) {
      EXPECT_TRUE(c.crossed) << k;
      continue;
    }
    EXPECT_LE(c.distance, brute + 1e-12) << k;
    EXPECT_GE(c.distance, brute - 1e-4) << k;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

namespace {
// closest_skeletons' rule (geometry.hpp) over every edge pair, without its skipping of far edge pairs.
Closest every_edge_pair(const Vec2* a, int na, const Vec2* b, int nb) {
  const int ma = na >= 3 ? na : 1, mb = nb >= 3 ? nb : 1;
  auto pair = [&](int ea, int eb) {
    return closest_segment_segment(a[ea], na == 1 ? a[0] : a[(ea + 1) % na], b[eb], nb == 1 ? b[0] : b[(eb + 1) % nb]);
  };
  Closest best;
  best.distance = 1e300;
  bool crossed = false;
  for (int ea = 0; ea < ma; ++ea)
    for (int eb = 0; eb < mb; ++eb) {
      const Closest c = pair(ea, eb);
      if (c.crossed) {
        if (!crossed || c.distance > best.distance) best = c;
        crossed = true;
      } else if (!crossed && c.distance < best.distance) {
        best = c;
      }
    }
  if (crossed || (na < 3 && nb < 3)) return best;
  const double tol = 1e-12 + 1e-9 * best.distance;
  Vec2 pa{0, 0}, pb{0, 0};
  int count = 0;
  for (int ea = 0; ea < ma; ++ea)
    for (int eb = 0; eb < mb; ++eb) {
      const Closest c = pair(ea, eb);
      if (c.distance > best.distance + tol) continue;
      pa = pa + c.pa;
      pb = pb + c.pb;
      ++count;
    }
  best.pa = (1.0 / count) * pa;
  best.pb = (1.0 / count) * pb;
  return best;
}

bool same_bits(const Closest& x, const Closest& y) {
  return x.distance == y.distance && x.crossed == y.crossed && x.pa.x == y.pa.x && x.pa.y == y.pa.y &&
         x.pb.x == y.pb.x && x.pb.y == y.pb.y && x.normal.x == y.normal.x && x.normal.y == y.normal.y &&
         std::signbit(x.normal.x) == std::signbit(y.normal.x) && std::signbit(x.normal.y) == std::signbit(y.normal.y);
}
}  // namespace

TEST(Geometry, SkippingFarEdgePairsGivesTheSameBitsAsTestingEvery) {
  // Polygons of 3-8 sides against polygons, segments, points and walls, at gaps around touching, with
  // orientations on a grid of pi/4 in half the cases, so that faces lie flat on faces (ties) and edges
  // cross; with and without `reach` (the contacts pass the sum of the sweeping radii).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int touching = 0, ties = 0, crossings = 0, beyond = 0;
  for (int k = 0; k < 4000; ++k) {
    const int sides_a = 3 + k % 6, kind_b = k % 9;  // b: 0 point, 1 segment, 2 wall, else a polygon
    const Shape sa{0.06, 0.25, sides_a}, sb{0.05, 0.2, kind_b < 3 ? 0 : 3 + (k / 9) % 6};
    const bool grid = k % 2 == 0;
    const double tha = grid ? M_PI / 4 * (k / 7 % 8) : 6 * u(rng), thb = grid ? M_PI / 4 * (k / 5 % 8) : 6 * u(rng);
    Vec2 va[8], vb[8];
    const int na = skeleton_vertices(sa, 0, 0, tha, va);
    const double dir = 2 * M_PI * (grid ? (k / 3 % 8) / 8.0 : u(rng));
    const double gap = 0.3 + 0.35 * u(rng);  // centre distance, m: crossing to apart
    int nb;
    double rb;
    if (kind_b == 2) {  // a long wall across the direction dir, at distance gap
      const Vec2 c{gap * std::cos(dir), gap * std::sin(dir)}, t{-std::sin(dir), std::cos(dir)};
      vb[0] = c - 5.0 * t;
      vb[1] = c + 5.0 * t;
      nb = 2;
      rb = 0;
    } else if (kind_b < 2) {
      const Shape seg{0.05, kind_b == 0 ? 0.0 : 0.2, 0};
      nb = skeleton_vertices(seg, gap * std::cos(dir), gap * std::sin(dir), thb, vb);
      rb = 0.05;
    } else {
      nb = skeleton_vertices(sb, gap * std::cos(dir), gap * std::sin(dir), thb, vb);
      rb = sb.r;
    }
    const Closest all = every_edge_pair(va, na, vb, nb);
    ASSERT_TRUE(same_bits(closest_skeletons(va, na, vb, nb), all)) << k;
    const double reach = sa.r + rb;
    const Closest c = closest_skeletons(va, na, vb, nb, reach);
    if (all.distance < reach) {
      ASSERT_TRUE(same_bits(c, all)) << k;
      ++touching;
      crossings += all.crossed;
      int close = 0;
      for (int ea = 0; ea < na; ++ea)
        for (int eb = 0; eb < (nb >= 3 ? nb : 1); ++eb)
          close += closest_segment_segment(va[ea], va[(ea + 1) % na], vb[eb], nb == 1 ? vb[0] : vb[(eb + 1) % nb])
                       .distance <= all.distance + 1e-12 + 1e-9 * all.distance;
      ties += !all.crossed && close > 1;
    } else {
      EXPECT_GE(c.distance, reach) << k;
      ++beyond;
    }
  }
  // Points and segments (stadia, walls: one edge pair, a path of its own), crossing or apart.
  for (int k = 0; k < 1000; ++k) {
    Vec2 va[2], vb[2];
    const int na = skeleton_vertices(Shape{0.05, k % 3 == 0 ? 0.0 : 0.2, 0}, 0, 0, 6 * u(rng), va);
    const int nb = skeleton_vertices(Shape{0.05, k % 5 == 0 ? 0.0 : 0.2, 0}, 0.5 * u(rng), 0.5 * u(rng), 6 * u(rng), vb);
    ASSERT_TRUE(same_bits(closest_skeletons(va, na, vb, nb), every_edge_pair(va, na, vb, nb))) << k;
    ASSERT_TRUE(same_bits(closest_skeletons(va, na, vb, nb, 0.1), every_edge_pair(va, na, vb, nb))) << k;
  }
  // The cases the test means to cover do occur.
  EXPECT_GT(touching, 500);
  EXPECT_GT(ties, 50);
  EXPECT_GT(crossings, 50);
  EXPECT_GT(beyond, 500);
}

TEST(ContactCounting, FlatFaceOnAWallPressesAtTheMiddleOfTheFace) {
  // A square skeleton (circumradius h, first vertex at theta = pi/4: a flat bottom face) resting on a
  // floor: the bottom face and its two corners are equally close; one contact, at the face's middle.
  const Shape s{0.05, 0.2, 4};
  Vec2 v[4];
  skeleton_vertices(s, 0.3, 0.05 + 0.2 * std::cos(M_PI / 4) - 0.01, M_PI / 4, v);
  const Vec2 wall[2] = {{-5, 0}, {5, 0}};
  const Closest c = closest_skeletons(v, 4, wall, 2);
  EXPECT_NEAR(c.distance, 0.04, 1e-12);
  EXPECT_NEAR(c.pa.x, 0.3, 1e-12);
  EXPECT_NEAR(c.pb.x, 0.3, 1e-12);
  EXPECT_NEAR(c.normal.y, 1, 1e-12);
}

// Contact counting: one contact per pair, stiffness k_n side-to-side and cap-to-side.
namespace {
std::vector<ContactRecord> pair_contacts(double xb, double yb, double thb) {
  World w(test::scene(fmt::format(R"(
kind: explicit
driving: {{g: 0, v0: .inf}}
particles: {{size_rule: equal_width}}
bodies:
  - {{x: 0, y: 0, theta: 0, diameter: 0.3, aspect_ratio: 3}}
  - {{x: {}, y: {}, theta: {}, diameter: 0.3, aspect_ratio: 3}}
)",
                                                  xb, yb, thb)));
  return w.contacts_now();
}
}  // namespace

TEST(ContactCounting, ParallelSideBySideIsOneContactOfStiffnessKn) {
  // equal_width, d = 0.3, alpha = 3: r = 0.15, h = 0.3; overlap 0.01
  const auto c = pair_contacts(0.2, 0.29, 0.0);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].delta, 0.01, 1e-12);
  EXPECT_NEAR(c[0].fn, 1.0e6 * 0.01, 1e-6);
  EXPECT_NEAR(c[0].cx, 0.5 * (-0.1 + 0.3), 1e-12);  // middle of the common stretch [-0.1, 0.3]
}

TEST(ContactCounting, NormalForceIsContinuousWhenSlidingFromSideOntoCap) {
  // B slides along A's axis at a lateral offset of 0.29 m (side overlap 0.01 m). Once B's end passes
  // A's end (xb > 0.6) the contact is cap-to-cap. One contact per pair means F_n = k_n (0.3 - gap)
  // with the skeleton gap, continuous everywhere; a per-vertex-edge sum would give 2 k_n delta while
  // the sides are parallel and drop to k_n delta at the end.
  for (double xb = 0.0; xb <= 0.75; xb += 0.005) {
    const auto c = pair_contacts(xb, 0.29, 0.0);
    const double gap = xb <= 0.6 ? 0.29 : std::hypot(xb - 0.6, 0.29);
    const double expected = std::max(0.0, 1.0e6 * (0.3 - gap));
    ASSERT_LE(c.size(), 1u);
    EXPECT_NEAR(c.empty() ? 0.0 : c[0].fn, expected, 1e-6) << xb;
  }
}

TEST(ContactCounting, CapOnSideHasTheSameStiffness) {
  // B perpendicular, its cap pressing on A's side with overlap 0.01.
  const auto c = pair_contacts(0.0, 0.15 + 0.3 + 0.15 - 0.01, M_PI / 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].fn, 1.0e6 * 0.01, 1e-6);
}

TEST(Neighbours, ContactHistorySurvivesRebuilds) {
  Bodies b;
  for (int i = 0; i < 4; ++i) b.add({0.1, 0}, 1000, 0.19 * i, 0, 0, false);
  Neighbours nb(0.05, true);
  nb.update(b, {}, true);
  auto& l = nb.list();
  ASSERT_EQ(l.j.size(), l.xi.size());
  for (size_t k = 0; k < l.xi.size(); ++k) l.xi[k] = 1e-3 * (k + 1) + 1e-4 * l.j[k];
  const PairList before = l;
  b.x[3] += 10;  // move one body away: its pair disappears, the others keep their springs
  nb.update(b, {}, true);
  EXPECT_EQ(nb.rebuilds(), 2);
  for (int i = 0; i < 4; ++i)
    for (int k = l.start[i]; k < l.start[i + 1]; ++k)
      for (int o = before.start[i]; o < before.start[i + 1]; ++o)
        if (before.j[o] == l.j[k]) {
          EXPECT_DOUBLE_EQ(l.xi[k], before.xi[o]);
        }
  for (int k = l.start[2]; k < l.start[3]; ++k) EXPECT_NE(l.j[k], 3);
}

// The list built by blocks of rows on two threads (neighbours.cpp, N >= 2048) is the one-thread list,
// entry by entry, contact history included; a wall, parked bodies and a cluster-free gap are in it. The
// grid, built by parts of the bodies on the threads, gives the one-thread cell order (which the sort by
// cell renumbers the bodies by, and which the rows' sorting would hide).
TEST(Neighbours, TwoThreadsBuildTheSameListWithItsHistory) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bodies b;
  for (int i = 0; i < 6000; ++i) {
    const double x = 30 * u(rng), y = x > 14 && x < 16 ? 0.3 * u(rng) : 10 * u(rng);
    b.add({0.08 + 0.04 * u(rng), 0.05 * u(rng)}, 1000, x, y, 6.3 * u(rng), false);
    if (i % 97 == 0) b.active.back() = 0;
  }
  const std::vector<Wall> walls = {{{0, -0.1}, {30, -0.1}, 0.05, true}};
  Neighbours one(0.05, true), two(0.05, true);
  two.threads = 2;
  one.update(b, walls, true);
  two.update(b, walls, true);
  ASSERT_GT(one.list().j.size(), 10000u);
  for (Neighbours* nb : {&one, &two})
    for (size_t k = 0; k < nb->list().xi.size(); ++k) nb->list().xi[k] = 1e-3 * (k % 13) + 1e-6 * nb->list().j[k];
  for (int i = 0; i < b.size(); ++i) b.x[i] += 0.01 * (u(rng) - 0.5);  // a few pairs come and go
  one.update(b, walls, true);
  two.update(b, walls, true);
  const PairList &a = one.list(), &c = two.list();
  EXPECT_EQ(a.start, c.start);
  EXPECT_EQ(a.i, c.i);
  EXPECT_EQ(a.j, c.j);
  EXPECT_EQ(a.m_ij, c.m_ij);
  EXPECT_EQ(a.xi, c.xi);
  EXPECT_TRUE(std::any_of(a.xi.begin(), a.xi.end(), [](double v) { return v != 0; }));
  EXPECT_TRUE(std::any_of(a.j.begin(), a.j.end(), [](int j) { return j < 0; }));
  const std::vector<int> order = one.cell_order(b);
  EXPECT_EQ(two.cell_order(b), order);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < b.size(); ++i) ASSERT_EQ(sorted[i], i);  // a permutation ...
  for (int k = b.size() - (b.size() + 96) / 97; k < b.size(); ++k) EXPECT_FALSE(b.active[order[k]]);  // ... parked last
}

// sin_cos (trig.hpp): the stadia's axes. Against libm in long double on many angles, small and large
// (bodies turn many times in a long run), the quadrant boundaries and the libm fall-back beyond 4e5 rad:
// within 3 ulp of the exact value (the cos kernel lacks fdlibm's correction for |r| > 0.3: 2.1 ulp at
// worst here), plus the reduction's absolute error (|x| 2^-101: pi/2's third part is good to 2^-103)
// where a value is near a zero; and, being plain double arithmetic, the same bits in a loop of one as in
// a loop of many.
TEST(Geometry, SinCosIsWithinThreeUlpOfTheExactValue) {
  std::mt19937_64 rng(7);
  std::vector<double> x = {0.0, -0.0, 1e-300, M_PI / 4, M_PI / 2, M_PI, 1.5 * M_PI, 2 * M_PI, -M_PI / 2, 1e5, -3.9e5,
                           4e5, 4.1e5, 1e9};
  for (int k = 0; k < 200000; ++k) {
    const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-8, 5.6)(rng));
    x.push_back(std::uniform_real_distribution<double>(-1, 1)(rng) * scale);
  }
  std::vector<double> s(x.size()), c(x.size());
  sin_cos(static_cast<int>(x.size()), x.data(), s.data(), c.data());
  const auto ulps = [](double got, long double exact, double xi) {  // error over the allowance's unit
    const long double ulp = exact == 0 ? 0x1p-1074L : std::ldexp(1.0L, std::ilogb(static_cast<double>(exact)) - 52);
    return static_cast<double>(std::fabs(got - exact) / (ulp + 0x1p-101L * std::max(1.0, std::fabs(xi))));
  };
  double worst = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double es = ulps(s[i], std::sin(static_cast<long double>(x[i])), x[i]);
    const double ec = ulps(c[i], std::cos(static_cast<long double>(x[i])), x[i]);
    worst = std::max({worst, es, ec});
    ASSERT_LE(es, 3.0) << "sin " << x[i] << " = " << s[i];
    ASSERT_LE(ec, 3.0) << "cos " << x[i] << " = " << c[i];
    double s1, c1;
    sin_cos(1, &x[i], &s1, &c1);
    ASSERT_EQ(s1, s[i]);
    ASSERT_EQ(c1, c[i]);
  }
  std::printf("sin_cos: %zu angles, worst error %.2f (ulp + reduction allowance)\n", x.size(), worst);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
}

// atan2_plain (trig.hpp): the pedestrians' facing. Against libm in long double on directions of every
// quadrant and length, the axes and the diagonals, and libm's own special cases.
TEST(Geometry, Atan2PlainIsWithinTwoUlpOfTheExactValue) {
  std::mt19937_64 rng(11);
  std::vector<std::pair<double, double>> yx = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1},
                                               {1e-300, 1}, {1, 1e-300}, {3, 4}, {-0.0, -1}, {0.0, -1}};
  for (int k = 0; k < 200000; ++k) {
    const double a = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const double len = std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(rng));
    yx.push_back({len * std::sin(a), len * std::cos(a)});
  }
  double worst = 0;
  for (const auto& [y, x] : yx) {
    const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    const double got = atan2_plain(y, x);
    const long double ulp = exact == 0 ? 0x1p-1074L : std::ldexp(1.0L, std::ilogb(static_cast<double>(exact)) - 52);
    const double e = static_cast<double>(std::fabs(got - exact) / ulp);
    worst = std::max(worst, e);
    ASSERT_LE(e, 2.0) << "atan2(" << y << ", " << x << ") = " << got;
  }
  std::printf("atan2_plain: %zu directions, worst error %.2f ulp\n", yx.size(), worst);
  for (double y : {0.0, -0.0})
    for (double x : {0.0, -0.0, 1.0, -1.0}) EXPECT_EQ(atan2_plain(y, x), std::atan2(y, x)) << y << " " << x;
  EXPECT_NEAR(atan2_plain(INFINITY, -INFINITY), 0.75 * M_PI, 1e-15);  // libm's
  EXPECT_TRUE(std::isnan(atan2_plain(NAN, 1.0)));
}
