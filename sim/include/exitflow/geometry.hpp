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

}  // namespace exitflow
