// Closest points between skeletons; see geometry.hpp for the contact-counting decision.
#include "exitflow/geometry.hpp"

#include <algorithm>

namespace exitflow {
namespace {

// Unit vector of d, or a fixed fallback when d is (numerically) zero: two coincident skeletons
// still get a definite normal, so the force pushes them apart instead of producing NaN.
Vec2 unit_or(Vec2 d, Vec2 fallback) {
  const double n = norm(d);
  return n > 1e-300 ? (1.0 / n) * d : fallback;
}

Closest make(Vec2 pa, Vec2 pb, Vec2 fallback_normal) {
  Closest c;
  c.pa = pa;
  c.pb = pb;
  c.distance = norm(pa - pb);
  c.normal = unit_or(pa - pb, fallback_normal);
  return c;
}

double clamp01(double t) { return std::min(1.0, std::max(0.0, t)); }

// Parameter of the point of [b0, b1] closest to p.
double project(Vec2 p, Vec2 b0, Vec2 b1) {
  const Vec2 d = b1 - b0;
  const double dd = dot(d, d);
  return dd > 0 ? clamp01(dot(p - b0, d) / dd) : 0.0;
}

// Depth by which the endpoints of `s` reach across the line of `l`, and the direction that uncrosses
// them (pointing to the side where most of `s` lies). Only called when the segments cross.
void uncross_against(Vec2 s0, Vec2 s1, Vec2 l0, Vec2 l1, double& depth, Vec2& dir) {
  const Vec2 d = l1 - l0;
  const Vec2 n = unit_or({-d.y, d.x}, {0, 1});
  const double h0 = dot(s0 - l0, n), h1 = dot(s1 - l0, n);
  // The endpoint with the smaller |h| is pushed back across; `s` moves along the other endpoint's side.
  if (std::abs(h0) < std::abs(h1)) {
    depth = std::abs(h0);
    dir = h1 >= 0 ? n : -1.0 * n;
  } else {
    depth = std::abs(h1);
    dir = h0 >= 0 ? n : -1.0 * n;
  }
}

}  // namespace

Closest closest_segment_segment(Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
  const Vec2 da = a1 - a0, db = b1 - b0;
  const double la2 = dot(da, da), lb2 = dot(db, db);
  if (la2 == 0) return closest_point_segment(a0, b0, b1);
  if (lb2 == 0) {
    Closest c = closest_point_segment(b0, a0, a1);  // B is a point: swap roles back
    std::swap(c.pa, c.pb);
    c.normal = -1.0 * c.normal;
    return c;
  }
  const double denom = cross(da, db);
  const Vec2 r = b0 - a0;
  // Proper crossing: both segments straddle each other's line, i.e. s = ns / denom (on A) and
  // u = nu / denom (on B) both lie in (0, 1); tested on the numerators, divided only when it holds.
  // Branch-free (& not &&): whether segments cross is random from pair to pair. Multiplying by the
  // sign of denom is exact.
  const double sg = denom > 0 ? 1.0 : -1.0;
  const double ns = sg * cross(r, db), nu = sg * cross(r, da), ad = sg * denom;
  const bool crossing = (ad > 0) & (ns > 0) & (ns < ad) & (nu > 0) & (nu < ad);
  if (crossing) {
    const double s = ns / ad;
    double depth_a, depth_b;
    Vec2 dir_a, dir_b;
    uncross_against(a0, a1, b0, b1, depth_a, dir_a);  // move A off B's line
    uncross_against(b0, b1, a0, a1, depth_b, dir_b);  // move B off A's line (A moves opposite)
    Closest c;
    c.pa = c.pb = a0 + s * da;
    c.crossed = true;
    if (depth_a <= depth_b) {
      c.distance = -depth_a;
      c.normal = dir_a;
    } else {
      c.distance = -depth_b;
      c.normal = -1.0 * dir_b;
    }
    return c;
  }
  // Parallel (or nearly: sin^2 of the angle below 1e-12) and overlapping in projection: middle of the
  // common stretch (see header).
  if (denom * denom < 1e-12 * la2 * lb2) {
    const double tb0 = dot(b0 - a0, da) / la2, tb1 = dot(b1 - a0, da) / la2;
    const double lo = std::max(0.0, std::min(tb0, tb1)), hi = std::min(1.0, std::max(tb0, tb1));
    if (lo <= hi) {
      const Vec2 pa = a0 + (0.5 * (lo + hi)) * da;
      const Vec2 pb = b0 + project(pa, b0, b1) * db;
      const Vec2 side = unit_or({-da.y, da.x}, {0, 1});
      return make(pa, pb, dot(a0 - b0, side) >= 0 ? side : -1.0 * side);
    }
  }
  // Otherwise the closest pair is an endpoint of one against the other segment (vertex-edge): pick the
  // nearest of the four candidates by squared distance (strict <, in the order a0, a1, b0, b1, so ties
  // go to the earlier one); only the winner takes a square root and is normalised. Candidates 0, 1 are
  // A's endpoints on B (normal from B to A = p - q), 2, 3 are B's endpoints on A (normal q - p).
  const Vec2 p[4] = {a0, a1, b0, b1};
  const Vec2 s0[2] = {b0, a0}, sd[2] = {db, da};
  const double inv_sdd[2] = {1.0 / lb2, 1.0 / la2};
  Vec2 q[4];
  double dist2[4];
  for (int k = 0; k < 4; ++k) {
    const int o = k >> 1;  // 0: on B, 1: on A
    const double t = std::min(1.0, std::max(0.0, dot(p[k] - s0[o], sd[o]) * inv_sdd[o]));
    q[k] = s0[o] + t * sd[o];
    const Vec2 e = p[k] - q[k];
    dist2[k] = dot(e, e);
  }
  int best = 0;
  for (int k = 1; k < 4; ++k) best = dist2[k] < dist2[best] ? k : best;
  Closest c;
  const bool on_b = best < 2;
  c.pa = on_b ? p[best] : q[best];
  c.pb = on_b ? q[best] : p[best];
  const Vec2 e = c.pa - c.pb;
  c.distance = std::sqrt(dist2[best]);
  c.normal = c.distance > 1e-300 ? (1.0 / c.distance) * e : (on_b ? Vec2{0, 1} : Vec2{-0.0, -1});
  return c;
}

Closest closest_skeletons(const Vec2* a, int na, const Vec2* b, int nb, double reach) {
  // Edge circles (up to kMaxEdges edges, the most scene.cpp allows; beyond, no edge pair is skipped).
  double amx[kMaxEdges], amy[kMaxEdges], ahl[kMaxEdges], bmx[kMaxEdges], bmy[kMaxEdges], bhl[kMaxEdges];
  const int ma = skeleton_edges(na), mb = skeleton_edges(nb);
  const bool bounded = ma * mb > 1 && ma <= kMaxEdges && mb <= kMaxEdges;
  if (bounded) {
    edge_circles(a, na, amx, amy, ahl);
    edge_circles(b, nb, bmx, bmy, bhl);
  }
  const EdgeCircles ca{amx, amy, ahl}, cb{bmx, bmy, bhl};
  return closest_skeletons_by(a, na, b, nb, reach, bounded ? &ca : nullptr, bounded ? &cb : nullptr,
                              [](int, int, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
                                return closest_segment_segment(a0, a1, b0, b1);
                              });
}

}  // namespace exitflow
