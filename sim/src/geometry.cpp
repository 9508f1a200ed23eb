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

namespace {
// Edge e of a skeleton with n vertices (see closest_skeletons).
inline void edge(const Vec2* v, int n, int e, Vec2& p0, Vec2& p1) {
  p0 = v[e];
  p1 = n == 1 ? v[0] : v[(e + 1) % n];
}
inline int edges(int n) { return n >= 3 ? n : 1; }

// Each edge's middle and half length (a circle around the edge): two edges are at least
// |m_a - m_b| - l_a - l_b apart.
inline void edge_circles(const Vec2* v, int n, double* mx, double* my, double* hl) {
  Vec2 p0, p1;
  for (int e = 0; e < edges(n); ++e) {
    edge(v, n, e, p0, p1);
    mx[e] = 0.5 * (p0.x + p1.x);
    my[e] = 0.5 * (p0.y + p1.y);
    hl[e] = 0.5 * norm(p1 - p0);
  }
}
inline double tie_tolerance(double distance) { return 1e-12 + 1e-9 * distance; }
}  // namespace

Closest closest_skeletons(const Vec2* a, int na, const Vec2* b, int nb, double reach) {
  const int ma = edges(na), mb = edges(nb);
  if (ma * mb == 1) {  // points and segments (stadia, walls): one edge pair, what the loops below give
    const Closest c = closest_segment_segment(a[0], na == 1 ? a[0] : a[1], b[0], nb == 1 ? b[0] : b[1]);
    if (c.crossed || c.distance < 1e300) return c;
    Closest none;
    none.distance = 1e300;
    return none;
  }
  // Edge circles (up to 64 edges, the most scene.cpp allows; beyond, no edge pair is skipped).
  constexpr int kEdges = 64;
  const bool bounded = ma <= kEdges && mb <= kEdges;
  double amx[kEdges], amy[kEdges], ahl[kEdges], bmx[kEdges], bmy[kEdges], bhl[kEdges];
  if (bounded) {
    edge_circles(a, na, amx, amy, ahl);
    edge_circles(b, nb, bmx, bmy, bhl);
  }
  // Whether edge pair (ea, eb) can change the result, found so far at `bound`: the best distance (or
  // reach, if smaller; 0 once crossed) plus the tie tolerance. A pair whose circles are farther apart
  // than that is skipped; the 1e-9 m allowance is far above the rounding of the circles (~1e-14 m at
  // coordinates of 10^2 m), so no pair that could matter is skipped and the result is the same bits
  // as without the test.
  auto may_matter = [&](int ea, int eb, double bound) {
    if (!bounded) return true;
    const double dx = amx[ea] - bmx[eb], dy = amy[ea] - bmy[eb];
    const double lim = bound + tie_tolerance(bound) + ahl[ea] + bhl[eb] + 1e-9;
    return dx * dx + dy * dy <= lim * lim;
  };
  Closest best;
  best.distance = 1e300;
  bool crossed = false;
  Vec2 a0, a1, b0, b1;
  // The edge pairs' results, kept for the tie pass below (up to 64 pairs: octagons; beyond, recomputed);
  // a skipped pair keeps distance 1e300. Plain arrays: a Closest[64] would be zeroed at every call.
  constexpr int kKept = 64;
  double kd[kKept], kax[kKept], kay[kKept], kbx[kKept], kby[kKept];
  const bool keep = ma * mb <= kKept;
  for (int ea = 0; ea < ma; ++ea)
    for (int eb = 0; eb < mb; ++eb) {
      const int q = ea * mb + eb;
      if (!may_matter(ea, eb, crossed ? 0.0 : std::max(0.0, std::min(reach, best.distance)))) {
        if (keep) kd[q] = 1e300;
        continue;
      }
      edge(a, na, ea, a0, a1);
      edge(b, nb, eb, b0, b1);
      const Closest c = closest_segment_segment(a0, a1, b0, b1);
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
        edge(a, na, ea, a0, a1);
        edge(b, nb, eb, b0, b1);
        const Closest c = closest_segment_segment(a0, a1, b0, b1);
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
