// Narrow phase: distances between sphero-polygon skeletons (pure functions, no state).
//
// A particle is a skeleton (a point for a disk, a segment for a stadium, a convex polygon for a
// sphero-polygon) swept by a disk of radius r;
// a wall is a segment swept by a disk of radius r_w (usually 0). Two bodies overlap when the distance
// between their skeletons is below r_a + r_b; the overlap is delta = r_a + r_b - distance
// (the "vertex to edge distance" of the spheropolygon method: for two segments the closest points are
// always a vertex of one against the other segment, or a crossing).
//
// Contact counting (a design decision the paper leaves open): ONE contact per pair of bodies, at the
// closest points of the two skeletons. When two stadia lie side by side, parallel, every point of the
// common stretch is closest; we then take the middle of that stretch. So the stiffness of a pair is k_n
// whether the pair touches cap-to-side or side-to-side, and it does not jump when a contact slides from
// a cap onto a side (a per-vertex-edge sum would double it for parallel stadia). tests/test_geometry.cpp
// pins this.
//
// Performance (issue 6): closest_point_segment is inline and takes one sqrt. closest_segment_segment
// tests the crossing on the numerators (a division only for a real crossing), compares the four
// vertex-edge candidates by squared distance side by side (no early branches) and takes one sqrt and
// one division for the winner only.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace exitflow {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }

// Closest points of two skeletons. `pa` lies on A, `pb` on B; `normal` is the unit vector from B to A
// (valid when distance > 0 or crossed). When the skeletons cross (distance 0), `crossed` is true,
// `distance` is the negative depth by which A must move along `normal` to uncross.
struct Closest {
  Vec2 pa, pb;
  Vec2 normal;
  double distance = 0;  // m, skeleton distance (negative when the skeletons cross)
  bool crossed = false;
};

// Point p against segment [b0, b1] (b0 == b1 allowed). Inline: it is the inner loop of the narrow
// phase (walls, and the four vertex-edge candidates of two stadia). One sqrt gives both the distance
// and the normal (the same values as norm() and unit vector computed separately).
inline Closest closest_point_segment(Vec2 p, Vec2 b0, Vec2 b1) {
  const Vec2 d = b1 - b0;
  const double dd = dot(d, d);
  const double t = dd > 0 ? std::min(1.0, std::max(0.0, dot(p - b0, d) / dd)) : 0.0;
  Closest c;
  c.pa = p;
  c.pb = b0 + t * d;
  const Vec2 e = p - c.pb;
  c.distance = std::sqrt(dot(e, e));
  c.normal = c.distance > 1e-300 ? (1.0 / c.distance) * e : Vec2{0, 1};
  return c;
}

// A segment [a, a + d] prepared for screening tests: 1/|d|^2 once (0 for a point), so that the squared
// distance of a point costs no division and no square root. The projection multiplies by inv_dd where
// closest_point_segment divides by |d|^2, so the two distances may differ in their last bits: a
// screening test that must keep every pair the exact test keeps adds a margin (kScreenMargin).
struct SegmentScreen {
  Vec2 a, d;
  double inv_dd = 0;
};
inline SegmentScreen screen_of(Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double dd = dot(d, d);
  return {a, d, dd > 0 ? 1.0 / dd : 0.0};
}
inline double distance2(const SegmentScreen& s, Vec2 p) {
  const double t = std::min(1.0, std::max(0.0, dot(p - s.a, s.d) * s.inv_dd));
  const Vec2 e = p - (s.a + t * s.d);
  return dot(e, e);
}
// Relative margin on a screening reach: far above the rounding of distance2 (about 1e-15 of the
// segment's length), far below anything physical.
constexpr double kScreenMargin = 1e-9;

// Segment [a0, a1] against segment [b0, b1] (either may be degenerate: a point).
Closest closest_segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1);

// Skeletons given by their vertices: a point (n = 1), a segment (n = 2) or a closed convex polygon
// (n >= 3, its n edges). One contact per pair here too: the closest pair of edges. Where several edge
// pairs are equally close (a face lying flat on a wall or on another face also touches it with the
// corners of that face), their closest points are averaged, so a flat face presses at the middle of
// the common stretch. Crossing skeletons: the crossing edge pair that is cheapest to uncross.
// `reach`: callers that need the closest points only when the skeletons are closer than reach (the
// sum of the sweeping radii: touching) pass it. Below reach the result is exact; at reach or beyond,
// only `distance >= reach` is certain (1e300 where no edge pair comes near reach; the tie pass is
// skipped). Edge pairs whose bounding circles lie farther apart than the best distance so far (or
// reach) are skipped without their segment test; the bits of the result are those of testing all.
Closest closest_skeletons(const Vec2* a, int na, const Vec2* b, int nb, double reach = 1e300);

// The parts of closest_skeletons, for callers that keep the edge circles per body and compute the edge
// pairs' closest points their own way (contacts_polygons.cpp: their segment tests by vector kernels).
constexpr int kMaxEdges = 64;  // the most edges a scene allows a skeleton (particles.sides, params.hpp)
inline int skeleton_edges(int n) { return n >= 3 ? n : 1; }
// Edge e of a skeleton with n vertices: [p0, p1] (a point, p0 = p1, for n = 1).
inline void skeleton_edge(const Vec2* v, int n, int e, Vec2& p0, Vec2& p1) {
  p0 = v[e];
  p1 = v[e + 1 < n ? e + 1 : 0];  // the next vertex, the first after the last (for n = 1 the point itself)
}
// Each edge's middle and half length (a circle around the edge): two edges are at least
// |m_a - m_b| - l_a - l_b apart.
inline void edge_circles(const Vec2* v, int n, double* mx, double* my, double* hl) {
  Vec2 p0, p1;
  for (int e = 0; e < skeleton_edges(n); ++e) {
    skeleton_edge(v, n, e, p0, p1);
    mx[e] = 0.5 * (p0.x + p1.x);
    my[e] = 0.5 * (p0.y + p1.y);
    hl[e] = 0.5 * norm(p1 - p0);
  }
}
struct EdgeCircles {
  const double *mx, *my, *hl;
};
inline double tie_tolerance(double distance) { return 1e-12 + 1e-9 * distance; }
// Whether edge pair (ea, eb) can change a result found so far at `bound` (the best distance, or reach
// if smaller; 0 once crossed): its circles lie within bound, plus the tie tolerance, of each other. The
// 1e-9 m allowance is far above the rounding of the circles (~1e-14 m at coordinates of 10^2 m), so no
// pair that could matter is skipped and the result is the same bits as without the test.
inline bool edge_pair_may_matter(const EdgeCircles& a, const EdgeCircles& b, int ea, int eb, double bound) {
  const double dx = a.mx[ea] - b.mx[eb], dy = a.my[ea] - b.my[eb];
  const double lim = bound + tie_tolerance(bound) + a.hl[ea] + b.hl[eb] + 1e-9;
  return dx * dx + dy * dy <= lim * lim;
}

// closest_skeletons with the edge circles given (null: no pair is skipped) and each edge pair's closest
// points from segment(ea, eb, a0, a1, b0, b1), which must return closest_segment_segment(a0, a1, b0, b1).
// `candidates` (bit ea * mb + eb, for up to 64 edge pairs) may leave out the pairs that fail
// edge_pair_may_matter at bound max(0, reach): they fail it at every bound used here (which is never
// larger, and the test is monotone in it), so they are skipped without the test, with the same result.
template <class Segment>
Closest closest_skeletons_by(const Vec2* a, int na, const Vec2* b, int nb, double reach, const EdgeCircles* ca,
                             const EdgeCircles* cb, Segment&& segment, std::uint64_t candidates = ~std::uint64_t{0}) {
  const int ma = skeleton_edges(na), mb = skeleton_edges(nb);
  Vec2 a0, a1, b0, b1;
  if (ma * mb == 1) {  // points and segments (stadia, walls): one edge pair, what the loops below give
    const Closest c = segment(0, 0, a[0], na == 1 ? a[0] : a[1], b[0], nb == 1 ? b[0] : b[1]);
    if (c.crossed || c.distance < 1e300) return c;
    Closest none;
    none.distance = 1e300;
    return none;
  }
  auto may_matter = [&](int ea, int eb, double bound) {
    return !ca || !cb || edge_pair_may_matter(*ca, *cb, ea, eb, bound);
  };
  Closest best;
  best.distance = 1e300;
  bool crossed = false;
  // The edge pairs' results, kept for the tie pass below (up to 64 pairs: octagons; beyond, recomputed);
  // a skipped pair keeps distance 1e300. Plain arrays: a Closest[64] would be zeroed at every call.
  constexpr int kKept = 64;
  double kd[kKept], kax[kKept], kay[kKept], kbx[kKept], kby[kKept];
  const bool keep = ma * mb <= kKept;
  for (int ea = 0; ea < ma; ++ea)
    for (int eb = 0; eb < mb; ++eb) {
      const int q = ea * mb + eb;
      if ((keep && !(candidates >> q & 1)) ||
          !may_matter(ea, eb, crossed ? 0.0 : std::max(0.0, std::min(reach, best.distance)))) {
        if (keep) kd[q] = 1e300;
        continue;
      }
      skeleton_edge(a, na, ea, a0, a1);
      skeleton_edge(b, nb, eb, b0, b1);
      const Closest c = segment(ea, eb, a0, a1, b0, b1);
      if (keep) {
        kd[q] = c.distance;
        kax[q] = c.pa.x, kay[q] = c.pa.y, kbx[q] = c.pb.x, kby[q] = c.pb.y;
      }
      if (c.crossed) {
        // among crossings, the shallowest (distance closest to zero from below)
        if (!crossed || c.distance > best.distance) best = c;
        crossed = true;
      } else if (!crossed && c.distance < best.distance) {
        best = c;
      }
    }
  if (crossed || (na < 3 && nb < 3) || best.distance >= reach) return best;
  // Ties: average the closest points of every edge pair as close as the best one.
  const double tol = tie_tolerance(best.distance);
  Vec2 pa{0, 0}, pb{0, 0};
  int count = 0;
  for (int ea = 0; ea < ma; ++ea)
    for (int eb = 0; eb < mb; ++eb) {
      if (keep) {
        const int q = ea * mb + eb;
        if (kd[q] > best.distance + tol) continue;  // a skipped pair too (1e300): its points were never set
        pa = pa + Vec2{kax[q], kay[q]};
        pb = pb + Vec2{kbx[q], kby[q]};
      } else {
        if (!may_matter(ea, eb, best.distance)) continue;
        skeleton_edge(a, na, ea, a0, a1);
        skeleton_edge(b, nb, eb, b0, b1);
        const Closest c = segment(ea, eb, a0, a1, b0, b1);
        if (c.distance > best.distance + tol) continue;
        pa = pa + c.pa;
        pb = pb + c.pb;
      }
      ++count;
    }
  best.pa = (1.0 / count) * pa;
  best.pb = (1.0 / count) * pb;
  return best;
}

}  // namespace exitflow
