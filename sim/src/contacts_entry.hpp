// The contacts' pieces for one entry of the list, shared by every path (contacts_scalar.cpp,
// contacts_vector.cpp, contacts_polygons.cpp, contacts_threads.cpp): the broad test of pass 1, the
// exact narrow phase and the law of pass 2, and the scatter of a pair's force. Internal to the engine
// (not installed). See contacts.hpp for the two passes and the threads.
//
// In an unnamed namespace, as when they were one file: each path's file has its own copies with
// internal linkage, so GCC inlines a function that is called once there, which the kernels' speed
// depends on (docs/performance.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "exitflow/contact_laws.hpp"
#include "exitflow/contacts.hpp"

namespace exitflow {

// The pair loops of each path, specialised for the scene's law (its index in ContactLaws,
// contact_laws.hpp), friction and narrow phase (ContactMode), written into `out`.
void scalar_passes(int law, bool friction, int mode, Contacts::Passes& out);   // contacts_scalar.cpp
void vector_passes(int law, bool friction, int mode, Contacts::Passes& out);   // contacts_vector.cpp
void polygon_passes(int law, bool friction, Contacts::Passes& out);            // contacts_polygons.cpp

// Scratch of the step: kDisks, the walls as simd::wall_forces reads them; kSegments, the half axis
// h (cos th, sin th) of each body; kPolygons, the world-frame skeleton vertices of each body, `stride`
// slots per body (skeleton_vertices). The constant 1 / h^2 of kSegments is set once, by the constructor.
void compute_shapes(const Bodies& b, const std::vector<Wall>& walls, Contacts::Scratch& sc, int mode,
                    int stride);  // contacts.cpp

namespace {

// Force on body i and the torques on i and j of one pair, before it is scattered.
struct PairForce {
  double Fx, Fy, tq_i, tq_j;  // tq_j is subtracted from j's torque
};

// The contact law for one touching pair: body i, and body j or a wall (velocity 0, not updated).
template <class Law, bool Friction, bool Record>
inline PairForce law(const Law& L, const Bodies& b, int i, int j, bool wall, Vec2 n, double delta,
                     Vec2 c, double m_ij, double mu, double dt_xi, double* xi, std::vector<ContactRecord>* rec) {
  const double cax = c.x - b.x[i], cay = c.y - b.y[i];
  double vrx = b.vx[i] - b.w[i] * cay, vry = b.vy[i] + b.w[i] * cax;
  double cbx = 0, cby = 0;
  if (!wall) {
    cbx = c.x - b.x[j];
    cby = c.y - b.y[j];
    vrx -= b.vx[j] - b.w[j] * cby;
    vry -= b.vy[j] + b.w[j] * cbx;
  }
  const double vn = vrx * n.x + vry * n.y;
  const double vt = -vrx * n.y + vry * n.x;  // t = (-n_y, n_x)
  double fn, ft, xi_dummy = 0;
  L.template force<Friction>(Scalar(), delta, vn, vt, m_ij, mu, dt_xi, Friction ? *xi : xi_dummy, fn, ft);
  const double Fx = fn * n.x - ft * n.y, Fy = fn * n.y + ft * n.x;
  if constexpr (Record)
    rec->push_back({i, j, c.x, c.y, n.x, n.y, fn, ft, delta, Friction ? *xi : 0.0});
  return {Fx, Fy, cax * Fy - cay * Fx, wall ? 0.0 : cbx * Fy - cby * Fx};
}

inline void check_overlap(OverlapViolation& v, double delta, double rmin, double max_ratio, int i, int j) {
  if (delta <= max_ratio * rmin) return;  // the common case, without a division
  const double ratio = delta / rmin;
  if (ratio > max_ratio && ratio > v.ratio) v = {true, i, j, ratio};
}

// Pass 1, broad phase, over list entries [k0, k1) as one flat loop: writes to `cand` (in
// list order) the entries that may touch, and every wall entry (tested exactly in pass 2), and resets
// the spring of every other entry. Returns how many were kept. Whether a pair touches is random from
// entry to entry; deciding it here without a branch (see keep_or_reset below for the springs), then
// running pass 2 only over the kept entries, saves the mispredicted branch per entry that a single loop
// pays.
// The test: disks and polygons, the bounding circles overlap; kSegments, the tighter
// dist(skeleton of i, centre of j) < r_i + r_j + h_j (every point of j's skeleton is within h_j of its
// centre, so no touching pair is dropped), which spares most of the segment-segment tests of
// elongated stadia.
template <int Mode>
inline bool may_touch(const Bodies& b, const PairList& list, const Contacts::Scratch& sc, int k) {
  const int i = list.i[k], j = list.j[k];
  const int jj = j < 0 ? i : j;  // a wall entry reads body i itself: distance 0, always kept
  double dx = b.x[jj] - b.x[i], dy = b.y[jj] - b.y[i];
  double reach = b.r[i] + b.r[jj];
  if constexpr (Mode == kSegments) {
    const Vec2 e = sc.axis[i];  // skeleton of i: x_i + t e, t in [-1, 1]
    const double t = std::clamp((dx * e.x + dy * e.y) * sc.inv_h2[i], -1.0, 1.0);
    dx -= t * e.x;
    dy -= t * e.y;
    reach += b.h[jj];
  } else if constexpr (Mode == kPolygons) {
    reach += b.h[i] + b.h[jj];
  }
  return dx * dx + dy * dy < reach * reach;
}

inline bool may_touch_any(int mode, const Bodies& b, const PairList& list, const Contacts::Scratch& sc, int k) {
  return mode == kDisks ? may_touch<kDisks>(b, list, sc, k)
                        : mode == kSegments ? may_touch<kSegments>(b, list, sc, k) : may_touch<kPolygons>(b, list, sc, k);
}

// Disks: the spring of a dropped entry is reset through a mask on its bits (xi, or +0.0), stored
// whether kept or not. Written as `keep ? xi : 0.0`, GCC makes it a conditional store: a branch on
// whether two disks touch, which flips at 0.42 of the entries in the 600-disk silo. How well that branch
// was predicted depended on where the code happened to lie in the binary: builds of the same code ran
// the silo at about 36.5 or about 42 M particle-steps/s, and with the mask at 40-42 in every build tried
// (docs/performance.md, round two, part seven). Stadia and polygons keep the branch: there the mask was
// 1-5 % slower in every build tried, and no build was seen to lose on the branch.
inline void keep_or_reset(double& xi, bool keep) {
  std::uint64_t bits;
  std::memcpy(&bits, &xi, sizeof bits);
  bits &= std::uint64_t{0} - static_cast<std::uint64_t>(keep);  // all ones if kept, else zero
  std::memcpy(&xi, &bits, sizeof bits);
}

// Out of line, as when one file held every path and it had several callers there: inlined into the
// stadia's vector rows pass (its only caller in contacts_vector.cpp), it pushed narrow_phase out of line
// instead, 1.3 % more instructions in the aspect-2 pedestrian room (callgrind).
template <bool Friction, int Mode>
[[gnu::noinline]] int broad_phase(const Bodies& b, PairList& list, const Contacts::Scratch& sc, int k0, int k1, int* cand) {
  int kept = 0;
  for (int k = k0; k < k1; ++k) {
    const bool keep = may_touch<Mode>(b, list, sc, k);
    cand[kept] = k;
    kept += keep;
    if constexpr (Friction && Mode == kDisks) keep_or_reset(list.xi[k], keep);
    else if constexpr (Friction) list.xi[k] = keep ? list.xi[k] : 0.0;
  }
  return kept;
}

// A wall's friction: its own (an obstacle's mu), else contact.mu_wall.
inline double wall_mu(const Contacts::Setup& s, const Wall& w) { return w.mu >= 0 ? w.mu : s.mu_wall; }

// The end of pass 2 for entry k (row i), the closest points `cl` of the skeletons known: whether the
// pair touches (else the spring is reset and false returned), then the law. rb: the radius of j (or of
// the wall); rmin: the smaller radius of the pair.
// mu: the pair's Coulomb friction (s.mu, or for a wall wall_mu).
template <class Law, bool Friction, bool Record>
inline bool touch(const Contacts::Setup& s, const Law& L, const Bodies& b, int k, bool wall, const Closest& cl,
                  double rb, double rmin, double mu, PairList& list, double dt_xi, std::vector<ContactRecord>* rec,
                  OverlapViolation& viol, PairForce& out) {
  const int i = list.i[k], j = list.j[k];
  double* xi = Friction ? &list.xi[k] : nullptr;
  const double delta = b.r[i] + rb - cl.distance;
  if (delta <= 0) {
    if constexpr (Friction) *xi = 0;
    return false;
  }
  check_overlap(viol, delta, rmin, s.max_overlap, i, j);
  // Contact point: middle of the overlap, on the line of the two closest skeleton points.
  const Vec2 c = cl.pb + (rb - 0.5 * delta) * cl.normal;
  out = law<Law, Friction, Record>(L, b, i, j, wall, cl.normal, delta, c, list.m_ij[k], mu, dt_xi, xi, rec);
  return true;
}

// Pass 2 for one kept entry k (row i): exact narrow phase, then the law. Returns false (and resets the
// spring) when the pair does not touch.
// Always inlined, as GCC did when every path was one file: in contacts_vector.cpp alone it kept it out
// of line (0.2 % more instructions in the aspect-2 pedestrian room, callgrind).
template <class Law, bool Friction, int Mode, bool Record>
[[gnu::always_inline]] inline bool narrow_phase(const Contacts::Setup& s, const Law& L, const Bodies& b, int k, const std::vector<Wall>& walls,
                         PairList& list, double dt_xi, std::vector<ContactRecord>* rec, OverlapViolation& viol,
                         const Contacts::Scratch& sc, PairForce& out) {
  const int i = list.i[k], j = list.j[k];
  const Vec2 xa{b.x[i], b.y[i]};
  Closest cl;
  double rb, rmin, mu = s.mu;
  const bool wall = j < 0;
  if (wall) {
    const Wall& w = walls[-1 - j];
    if (!w.enabled) return false;
    // Body i's skeleton against wall v (reach: exact only below it, closest_skeletons).
    const auto against = [&](const Wall& v, double reach) {
      if constexpr (Mode == kDisks) {
        return closest_point_segment(xa, v.a, v.b);
      } else if constexpr (Mode == kSegments) {
        const Vec2 e = sc.axis[i];
        return closest_segment_segment(xa - e, xa + e, v.a, v.b);
      } else {
        const Vec2 ends[2] = {v.a, v.b};
        return closest_skeletons(&sc.vertices[s.stride * i], b.vertex_count(i), ends, 2, reach);
      }
    };
    cl = against(w, b.r[i] + w.r);
    // An edge of a polygon obstacle touches only where it is the polygon's closest edge (bodies.hpp).
    if (w.next >= 0 && cl.distance < b.r[i] + w.r &&
        !edge_owns(cl.distance, against(walls[w.prev], 1e300).distance, against(walls[w.next], 1e300).distance)) {
      if constexpr (Friction) list.xi[k] = 0;
      return false;
    }
    rb = w.r;
    rmin = b.r[i];
    mu = wall_mu(s, w);
  } else {
    const Vec2 xb{b.x[j], b.y[j]};
    if constexpr (Mode == kDisks) {
      const double dx = xa.x - xb.x, dy = xa.y - xb.y;
      const double d = std::sqrt(dx * dx + dy * dy), inv_d = 1.0 / d;
      cl.pa = xa;
      cl.pb = xb;
      cl.distance = d;
      cl.normal = d > 0 ? Vec2{dx * inv_d, dy * inv_d} : Vec2{0, 1};
    } else if constexpr (Mode == kSegments) {
      const Vec2 ea = sc.axis[i], eb = sc.axis[j];
      cl = closest_segment_segment(xa - ea, xa + ea, xb - eb, xb + eb);
    } else {
      cl = closest_skeletons(&sc.vertices[s.stride * i], b.vertex_count(i), &sc.vertices[s.stride * j],
                             b.vertex_count(j), b.r[i] + b.r[j]);  // ties matter only when touching
    }
    rb = b.r[j];
    rmin = std::min(b.r[i], b.r[j]);
  }
  return touch<Law, Friction, Record>(s, L, b, k, wall, cl, rb, rmin, mu, list, dt_xi, rec, viol, out);
}

inline void zero_forces(Bodies& b) {
  std::fill(b.fx.begin(), b.fx.end(), 0.0);
  std::fill(b.fy.begin(), b.fy.end(), 0.0);
  std::fill(b.tq.begin(), b.tq.end(), 0.0);
}

// One pair's force and torques added to i and subtracted from j (nothing for a wall, j < 0).
inline void scatter(Bodies& b, int i, int j, const PairForce& f) {
  b.fx[i] += f.Fx;
  b.fy[i] += f.Fy;
  b.tq[i] += f.tq_i;
  if (j >= 0) {
    b.fx[j] -= f.Fx;
    b.fy[j] -= f.Fy;
    b.tq[j] -= f.tq_j;
  }
}

// Entry k, whose partner lies in a later thread's rows, was evaluated by cross_pass: row i's share.
inline void add_stored(Bodies& b, int i, int k, const double* stored, const unsigned char* touched) {
  if (!touched[k]) return;
  b.fx[i] += stored[4 * k];
  b.fy[i] += stored[4 * k + 1];
  b.tq[i] += stored[4 * k + 2];
}

// The serial step of a path whose rows pass is Rows: the forces zeroed, the shapes of the step, and
// Rows over every row (nothing beyond them, so nothing stored).
template <Contacts::RowsPass Rows, int Mode>
void serial(const Contacts::Setup& s, Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
            std::vector<ContactRecord>*, OverlapViolation& viol, Contacts::Scratch& sc) {
  zero_forces(b);
  compute_shapes(b, walls, sc, Mode, s.stride);
  sc.cand.resize(list.start[b.size()]);
  Rows(s, b, walls, list, dt_xi, 0, b.size(), viol, sc, sc.cand.data(), nullptr, nullptr);
}

// Pick<Law, Friction, Mode>::set(out) for the scene's law (its index in ContactLaws), friction and
// narrow phase: how each path's file writes its loops into Contacts::Passes.
template <template <class, bool, int> class Pick, class Law, bool Friction>
void specialise_mode(int mode, Contacts::Passes& out) {
  if (mode == kDisks) Pick<Law, Friction, kDisks>::set(out);
  else if (mode == kSegments) Pick<Law, Friction, kSegments>::set(out);
  else Pick<Law, Friction, kPolygons>::set(out);
}
template <template <class, bool, int> class Pick>
void specialise(int law, bool friction, int mode, Contacts::Passes& out) {
  with_law(law, [&](auto* tag) {
    using Law = std::remove_pointer_t<decltype(tag)>;
    if (friction) specialise_mode<Pick, Law, true>(mode, out);
    else specialise_mode<Pick, Law, false>(mode, out);
  });
}

}  // namespace
}  // namespace exitflow
