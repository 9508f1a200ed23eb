// Stage 2, contacts. See contacts.hpp; the force on a pair is the contact law (contact_law.hpp, laws/).
#include "exitflow/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

#include <omp.h>
#include <type_traits>

#include "exitflow/contacts_simd.hpp"
#include "exitflow/parallel.hpp"
#include "exitflow/registries.hpp"

#include "exitflow/laws/helbing.hpp"
#include "exitflow/laws/spring_dashpot.hpp"

namespace exitflow {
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
  L.template force<Friction>(delta, vn, vt, m_ij, mu, dt_xi, Friction ? *xi : xi_dummy, fn, ft);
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

template <bool Friction, int Mode>
int broad_phase(const Bodies& b, PairList& list, const Contacts::Scratch& sc, int k0, int k1, int* cand) {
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

// The end of pass 2 for entry k (row i), the closest points `cl` of the skeletons known: whether the
// pair touches (else the spring is reset and false returned), then the law. rb: the radius of j (or of
// the wall); rmin: the smaller radius of the pair.
template <class Law, bool Friction, bool Record>
inline bool touch(const Contacts::Setup& s, const Law& L, const Bodies& b, int k, bool wall, const Closest& cl,
                  double rb, double rmin, PairList& list, double dt_xi, std::vector<ContactRecord>* rec,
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
  out = law<Law, Friction, Record>(L, b, i, j, wall, cl.normal, delta, c, list.m_ij[k], wall ? s.mu_wall : s.mu, dt_xi,
                                   xi, rec);
  return true;
}

// Pass 2 for one kept entry k (row i): exact narrow phase, then the law. Returns false (and resets the
// spring) when the pair does not touch.
template <class Law, bool Friction, int Mode, bool Record>
inline bool narrow_phase(const Contacts::Setup& s, const Law& L, const Bodies& b, int k, const std::vector<Wall>& walls,
                         PairList& list, double dt_xi, std::vector<ContactRecord>* rec, OverlapViolation& viol,
                         const Contacts::Scratch& sc, PairForce& out) {
  const int i = list.i[k], j = list.j[k];
  const Vec2 xa{b.x[i], b.y[i]};
  Closest cl;
  double rb, rmin;
  const bool wall = j < 0;
  if (wall) {
    const Wall& w = walls[-1 - j];
    if (!w.enabled) return false;
    if constexpr (Mode == kDisks) {
      cl = closest_point_segment(xa, w.a, w.b);
    } else if constexpr (Mode == kSegments) {
      const Vec2 e = sc.axis[i];
      cl = closest_segment_segment(xa - e, xa + e, w.a, w.b);
    } else {
      const Vec2 ends[2] = {w.a, w.b};
      cl = closest_skeletons(&sc.vertices[s.stride * i], b.vertex_count(i), ends, 2, b.r[i] + w.r);
    }
    rb = w.r;
    rmin = b.r[i];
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
  return touch<Law, Friction, Record>(s, L, b, k, wall, cl, rb, rmin, list, dt_xi, rec, viol, out);
}

void zero_forces(Bodies& b) {
  std::fill(b.fx.begin(), b.fx.end(), 0.0);
  std::fill(b.fy.begin(), b.fy.end(), 0.0);
  std::fill(b.tq.begin(), b.tq.end(), 0.0);
}

// Scratch of the step: kDisks, the walls as simd::wall_forces reads them; kSegments, the half axis
// h (cos th, sin th) of each body; kPolygons, the world-frame skeleton vertices of each body, `stride`
// slots per body (skeleton_vertices). The constant 1 / h^2 of kSegments is set once, by the constructor.
void compute_shapes(const Bodies& b, const std::vector<Wall>& walls, Contacts::Scratch& sc, int mode, int stride) {
  const int n = b.size();
  if (mode == kPolygons) {
    sc.vertices.resize(static_cast<size_t>(stride) * n);
    sc.circles.resize(3 * static_cast<size_t>(stride) * n);
    sc.edge_ends.resize(4 * (static_cast<size_t>(stride) * n + walls.size()));
    // The walls: their ends (as narrow_phase passes them to closest_skeletons), their circles, and
    // their edges after the bodies' in edge_ends (wall w at stride n + w).
    sc.wall_ends.resize(2 * walls.size());
    sc.wall_circles.resize(3 * walls.size());
    for (size_t w = 0; w < walls.size(); ++w) {
      sc.wall_ends[2 * w] = walls[w].a;
      sc.wall_ends[2 * w + 1] = walls[w].b;
      double* c = &sc.wall_circles[3 * w];
      edge_circles(&sc.wall_ends[2 * w], 2, c, c + 1, c + 2);
      double* o = &sc.edge_ends[4 * (static_cast<size_t>(stride) * n + w)];
      o[0] = walls[w].a.x, o[1] = walls[w].a.y, o[2] = walls[w].b.x, o[3] = walls[w].b.y;
    }
    for (int i = 0; i < n; ++i) {
      const Vec2* v = &sc.vertices[stride * i];
      skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], &sc.vertices[stride * i]);
      const int nv = b.vertex_count(i);
      double* c = &sc.circles[3 * stride * i];
      edge_circles(v, nv, c, c + stride, c + 2 * stride);
      for (int e = 0; e < skeleton_edges(nv); ++e) {
        Vec2 p0, p1;
        skeleton_edge(v, nv, e, p0, p1);
        double* o = &sc.edge_ends[4 * (stride * i + e)];
        o[0] = p0.x, o[1] = p0.y, o[2] = p1.x, o[3] = p1.y;
      }
    }
  } else if (mode == kDisks) {
    sc.wall_data.assign(simd::kWallFields * walls.size(), 0.0);
    for (size_t w = 0; w < walls.size(); ++w) {
      const Vec2 d = walls[w].b - walls[w].a;  // as closest_point_segment computes d and |d|^2
      double* o = &sc.wall_data[simd::kWallFields * w];
      o[0] = walls[w].a.x, o[1] = walls[w].a.y, o[2] = d.x, o[3] = d.y, o[4] = dot(d, d), o[5] = walls[w].r;
    }
  } else if (mode == kSegments) {
    sc.axis.resize(n);
    for (int i = 0; i < n; ++i) {
      double sn, cs;
      sincos(b.th[i], &sn, &cs);  // glibc: both at the cost of one
      sc.axis[i] = {b.h[i] * cs, b.h[i] * sn};
    }
  }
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

// The vector kernels (contacts_simd.hpp) cover disks and stadia with the default law; other laws and
// steps that record their contacts take the scalar loops, and polygons rows_pass_polygons (below).
template <class Law, int Mode, bool Record>
constexpr bool kVectorKernels = Mode != kPolygons && !Record && std::is_same_v<Law, SpringDashpot>;

// Kept entries per call of the kernels: their outputs stay in the L1 cache (one buffer for all kept
// entries of 10^5 disks was 11 MB per step, and two threads were slower than one).
constexpr int kBlock = 256;

// The vector kernels' inputs: the bodies and entries (stadia: their half axes), and the law's constants
// with friction mu (the pairs', or the walls' for simd::wall_forces).
template <int Mode>
inline simd::PairArrays pair_arrays(const Bodies& b, const PairList& list, const Contacts::Scratch& sc) {
  return {b.x.data(), b.y.data(), b.vx.data(), b.vy.data(), b.w.data(), b.r.data(),
          Mode == kSegments ? &sc.axis[0].x : nullptr, list.i.data(), list.j.data(), list.m_ij.data()};
}
template <bool Friction>
inline simd::LawConstants law_constants(const SpringDashpot& law, double mu, double dt_xi) {
  return {law.k_n, law.k_t, law.gamma_n, law.gamma_t, mu, dt_xi, law.clamp_normal, Friction};
}

// Entry k's lane of the kernels' output (`out[q * cap]` is its value q, contacts_simd.hpp), of
// simd::pair_forces, or with Wall of simd::wall_forces: what touch() and law() give. False, with the
// spring reset, when the pair does not touch; else the overlap checked, the spring after the step kept
// and the force and torques in f (no torque on a wall).
// Always inlined: left to itself GCC kept it out of line in scatter_vector, which then ran 3.6 % more
// instructions in the 600-disk silo (callgrind).
template <bool Friction, bool Wall>
[[gnu::always_inline]] inline bool lane_force(const Contacts::Setup& s, const Bodies& b, PairList& list, int k, int i,
                                              int j, const double* out, int cap, OverlapViolation& viol, PairForce& f) {
  const double delta = out[0];
  if (delta <= 0) {
    if constexpr (Friction) list.xi[k] = 0;
    return false;
  }
  check_overlap(viol, delta, Wall ? b.r[i] : std::min(b.r[i], b.r[j]), s.max_overlap, i, j);
  if constexpr (Friction) list.xi[k] = out[5 * cap];
  f = {out[cap], out[2 * cap], out[3 * cap], Wall ? 0.0 : out[4 * cap]};
  return true;
}

// Entry k of rows [r0, r1) after the kernels, its lane at `out`: scattered at once.
template <bool Friction, int Mode>
inline void scatter_vector(const Contacts::Setup& s, const SpringDashpot& law, Bodies& b, const std::vector<Wall>& walls,
                           PairList& list, double dt_xi, int r1, OverlapViolation& viol, const Contacts::Scratch& sc,
                           int k, const double* out, int cap, const double* stored, const unsigned char* touched) {
  const int i = list.i[k], j = list.j[k];
  if (j >= r1) {
    add_stored(b, i, k, stored, touched);
    return;
  }
  PairForce f;
  if (Mode == kDisks && j < 0) {  // simd::wall_forces' lane
    if (!walls[-1 - j].enabled || !lane_force<Friction, true>(s, b, list, k, i, j, out, cap, viol, f)) return;
  } else if (j < 0 || (Mode == kSegments && out[6 * cap] != 0)) {
    if (!narrow_phase<SpringDashpot, Friction, Mode, false>(s, law, b, k, walls, list, dt_xi, nullptr, viol, sc, f))
      return;
  } else if (!lane_force<Friction, false>(s, b, list, k, i, j, out, cap, viol, f)) {
    return;
  }
  scatter(b, i, j, f);
}

// Rows [r0, r1) with the vector kernels: pass 1 (as in the scalar loop), then, by blocks of kBlock
// kept entries, pass 2's arithmetic into `block` and the scatter in list order, with the walls and the
// lanes the kernels leave out run by the scalar narrow_phase. Each pair's numbers are the scalar
// narrow_phase's, bit for bit.
template <bool Friction, int Mode>
void rows_pass_vector(const Contacts::Setup& s, const SpringDashpot& law, Bodies& b, const std::vector<Wall>& walls,
                      PairList& list, double dt_xi, int r0, int r1, OverlapViolation& viol,
                      const Contacts::Scratch& sc, int* cand, const double* stored, const unsigned char* touched) {
  const int kept = broad_phase<Friction, Mode>(b, list, sc, list.start[r0], list.start[r1], cand);
  const simd::PairArrays a = pair_arrays<Mode>(b, list, sc);
  const simd::LawConstants L = law_constants<Friction>(law, s.mu, dt_xi);
  const simd::LawConstants Lw = law_constants<Friction>(law, s.mu_wall, dt_xi);  // kDisks: the walls' kernel
  alignas(64) double block[simd::kOutputs * kBlock];
  alignas(64) double wall_block[Mode == kDisks ? simd::kOutputs * kBlock : 1];
  int wall_cand[Mode == kDisks ? kBlock : 1], wall_slot[Mode == kDisks ? kBlock : 1];
  constexpr int cap = kBlock;
  for (int c0 = 0; c0 < kept; c0 += kBlock) {
    const int nb = std::min(kBlock, kept - c0);
    simd::pair_forces(L, a, Friction ? list.xi.data() : nullptr, cand + c0, nb, block, cap);
    if constexpr (Mode == kDisks) {
      // The disk-wall entries of enabled walls by their own kernel (slot -1: disabled, or a pair).
      int nw = 0;
      for (int c = 0; c < nb; ++c) {
        const int k = cand[c0 + c], j = list.j[k];
        wall_slot[c] = -1;
        if (j < 0 && walls[-1 - j].enabled) {
          wall_slot[c] = nw;
          wall_cand[nw++] = k;
        }
      }
      if (nw) simd::wall_forces(Lw, a, sc.wall_data.data(), Friction ? list.xi.data() : nullptr, wall_cand, nw,
                                wall_block, cap);
      for (int c = 0; c < nb; ++c) {
        const double* o = wall_slot[c] >= 0 ? wall_block + wall_slot[c] : block + c;
        scatter_vector<Friction, Mode>(s, law, b, walls, list, dt_xi, r1, viol, sc, cand[c0 + c], o, cap, stored,
                                       touched);
      }
    } else {
      for (int c = 0; c < nb; ++c) scatter_vector<Friction, Mode>(s, law, b, walls, list, dt_xi, r1, viol, sc,
                                                                   cand[c0 + c], block + c, cap, stored, touched);
    }
  }
}

inline EdgeCircles circles_of(const Contacts::Scratch& sc, int stride, int i) {
  const double* c = &sc.circles[3 * stride * i];
  return {c, c + stride, c + 2 * stride};
}

// The partner j of a polygon's entry, body (j >= 0) or wall -1 - j: its skeleton's vertices, their
// count, its edges' circles, its first edge in Scratch::edge_ends, and its radius.
struct Partner {
  const Vec2* vertices;
  int n;
  EdgeCircles circles;
  int edge0;
  double r;
};
inline Partner partner(const Bodies& b, const std::vector<Wall>& walls, const Contacts::Scratch& sc, int stride,
                       int j) {
  if (j >= 0) return {&sc.vertices[stride * j], b.vertex_count(j), circles_of(sc, stride, j), stride * j, b.r[j]};
  const int w = -1 - j;
  const double* c = &sc.wall_circles[3 * w];
  return {&sc.wall_ends[2 * w], 2, {c, c + 1, c + 2}, stride * b.size() + w, walls[w].r};
}

// Rows [r0, r1) of polygons: pass 1, then by blocks of kept entries the segment tests of their edge
// pairs by the vector kernel (simd::segment_pairs over the edges' ends of Scratch::edge_ends), then
// per entry in list order closest_skeletons_by() over those results and the law, scattered at once.
// Lanes: every edge pair of the two skeletons (a body's, or a wall's: one edge) whose circles come
// within reach (the loosest bound the skipping of closest_skeletons uses), so every pair it tests has
// a lane; a pair without one, or a lane the kernel leaves out (crossing, parallel, a point), is
// tested by the scalar code. Disabled walls, and pairs of a point or segment with a point or segment,
// take narrow_phase. The same bits as the scalar loop: each segment test's result is
// closest_segment_segment's, and the rest is its code.
template <class Law, bool Friction>
void rows_pass_polygons(const Contacts::Setup& s, const Law& law, Bodies& b, const std::vector<Wall>& walls,
                        PairList& list, double dt_xi, int r0, int r1, OverlapViolation& viol,
                        const Contacts::Scratch& sc, int* cand, const double* stored, const unsigned char* touched) {
  const int kept = broad_phase<Friction, kPolygons>(b, list, sc, list.start[r0], list.start[r1], cand);
  constexpr int kEntries = 256, cap = 512;
  static_assert(cap <= simd::kLanes);
  alignas(64) double out[simd::kSegmentOutputs * cap];
  int lane_i[cap], lane_j[cap], base[kEntries];
  std::uint64_t lanes[kEntries];       // bit ea * mb + eb: the edge pair has a lane ...
  unsigned char lane_of[kEntries][64];  // ... lane base + lane_of[ea * mb + eb]
  const int stride = s.stride;
  for (int c0 = 0; c0 < kept;) {
    int ne = 0, nl = 0;
    for (; c0 + ne < kept && ne < kEntries; ++ne) {
      const int k = cand[c0 + ne], i = list.i[k], j = list.j[k];
      lanes[ne] = 0;
      base[ne] = nl;
      if (j >= r1 || (j < 0 && !walls[-1 - j].enabled)) continue;
      const Partner o = partner(b, walls, sc, stride, j);
      const int ma = skeleton_edges(b.vertex_count(i)), mb = skeleton_edges(o.n);
      if (ma * mb == 1 || ma * mb > 64) continue;
      if (nl + ma * mb > cap) break;
      const EdgeCircles ca = circles_of(sc, stride, i);
      const double bound = std::max(0.0, b.r[i] + o.r);
      for (int ea = 0; ea < ma; ++ea)
        for (int eb = 0; eb < mb; ++eb)
          if (edge_pair_may_matter(ca, o.circles, ea, eb, bound)) {
            lanes[ne] |= std::uint64_t{1} << (ea * mb + eb);
            lane_of[ne][ea * mb + eb] = static_cast<unsigned char>(nl - base[ne]);
            lane_i[nl] = stride * i + ea;
            lane_j[nl++] = o.edge0 + eb;
          }
    }
    if (nl) simd::segment_pairs(sc.edge_ends.data(), lane_i, lane_j, simd::lanes(), nl, out, cap);
    for (int e = 0; e < ne; ++e) {
      const int k = cand[c0 + e], i = list.i[k], j = list.j[k];
      if (j >= r1) {
        add_stored(b, i, k, stored, touched);
        continue;
      }
      PairForce f;
      if (lanes[e] == 0) {
        if (!narrow_phase<Law, Friction, kPolygons, false>(s, law, b, k, walls, list, dt_xi, nullptr, viol, sc, f))
          continue;
      } else {
        const Partner p = partner(b, walls, sc, stride, j);
        const int na = b.vertex_count(i), mb = skeleton_edges(p.n);
        const std::uint64_t has = lanes[e];
        const double* o0 = out + base[e];
        const unsigned char* of = lane_of[e];
        auto segment = [&](int ea, int eb, Vec2 a0, Vec2 a1, Vec2 b0, Vec2 b1) {
          const int q = ea * mb + eb;
          Closest c;
          if (has >> q & 1 && simd::lane_closest(o0 + of[q], cap, c)) return c;
          return closest_segment_segment(a0, a1, b0, b1);
        };
        const EdgeCircles ca = circles_of(sc, stride, i);
        const Closest cl = closest_skeletons_by(&sc.vertices[stride * i], na, p.vertices, p.n, b.r[i] + p.r, &ca,
                                                &p.circles, segment, has);  // no lane: failed at the reach
        if (!touch<Law, Friction, false>(s, law, b, k, j < 0, cl, p.r, j < 0 ? b.r[i] : std::min(b.r[i], b.r[j]),
                                         list, dt_xi, nullptr, viol, f))
          continue;
      }
      scatter(b, i, j, f);
    }
    c0 += ne;
  }
}

// Rows [r0, r1): passes 1 and 2 over their entries, each force scattered at once, so the additions
// into f_p come in list order: first the entries where p is the partner (rows < p), then row p's own.
// Entries whose partner lies beyond r1 (in a later thread's rows) were evaluated before by cross_pass
// and are read from `stored`; here only their share of row i is added. With r0 = 0, r1 = n (nothing
// beyond) this is the whole serial step.
template <class Law, bool Friction, int Mode, bool Record>
void rows_pass(const Contacts::Setup& setup, Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
               int r0, int r1, std::vector<ContactRecord>* rec, OverlapViolation& viol, const Contacts::Scratch& sc,
               int* cand, const double* stored, const unsigned char* touched) {
  // Local copies of the constants: the stores into the force arrays below cannot alias them, so they
  // stay in registers (read through the references, they were reloaded for every pair, and how much
  // that cost depended on where the World happened to lie in memory: up to 15 % for disks).
  const Contacts::Setup s = setup;
  const Law law = *static_cast<const Law*>(s.law);
  if constexpr (kVectorKernels<Law, Mode, Record>) {
    if (s.simd) {
      rows_pass_vector<Friction, Mode>(s, law, b, walls, list, dt_xi, r0, r1, viol, sc, cand, stored, touched);
      return;
    }
  }
  if constexpr (Mode == kPolygons && !Record) {
    if (s.simd) {
      rows_pass_polygons<Law, Friction>(s, law, b, walls, list, dt_xi, r0, r1, viol, sc, cand, stored, touched);
      return;
    }
  }
  const int kept = broad_phase<Friction, Mode>(b, list, sc, list.start[r0], list.start[r1], cand);
  for (int c = 0; c < kept; ++c) {
    const int k = cand[c], i = list.i[k], j = list.j[k];
    if (j >= r1) {
      add_stored(b, i, k, stored, touched);
      continue;
    }
    PairForce f;
    if (!narrow_phase<Law, Friction, Mode, Record>(s, law, b, k, walls, list, dt_xi, rec, viol, sc, f)) continue;
    scatter(b, i, j, f);
  }
}

// Serial path.
template <class Law, bool Friction, int Mode, bool Record>
void kernel(const Contacts::Setup& s, Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
            std::vector<ContactRecord>* rec, OverlapViolation& viol, Contacts::Scratch& sc) {
  zero_forces(b);
  compute_shapes(b, walls, sc, Mode, s.stride);
  sc.cand.resize(list.start[b.size()]);
  rows_pass<Law, Friction, Mode, Record>(s, b, walls, list, dt_xi, 0, b.size(), rec, viol, sc, sc.cand.data(), nullptr,
                                         nullptr);
}

// cross_pass (below) with the vector kernels: pass 1 over a block of the entries, the kernel over the
// kept ones, then per entry what scatter_vector does, stored instead of scattered. 4 001 cross entries
// of 200 152 at 10^5 disks on two threads took 8 % of the contacts' time by the scalar loop.
template <bool Friction, int Mode>
void cross_pass_vector(const Contacts::Setup& s, const SpringDashpot& law, const Bodies& b,
                       const std::vector<Wall>& walls, PairList& list, double dt_xi, const int* ks, int nk,
                       OverlapViolation& viol, const Contacts::Scratch& sc, double* out, unsigned char* touched) {
  const simd::PairArrays a = pair_arrays<Mode>(b, list, sc);
  const simd::LawConstants L = law_constants<Friction>(law, s.mu, dt_xi);
  alignas(64) double block[simd::kOutputs * kBlock];
  constexpr int cap = kBlock;
  int cand[kBlock];
  for (int c0 = 0; c0 < nk; c0 += kBlock) {
    const int c1 = std::min(nk, c0 + kBlock);
    int kept = 0;
    for (int c = c0; c < c1; ++c) {
      const int k = ks[c];
      if (may_touch<Mode>(b, list, sc, k)) {
        cand[kept++] = k;
      } else {
        touched[k] = 0;
        if constexpr (Friction) list.xi[k] = 0.0;
      }
    }
    simd::pair_forces(L, a, Friction ? list.xi.data() : nullptr, cand, kept, block, cap);
    for (int c = 0; c < kept; ++c) {
      const int k = cand[c], i = list.i[k], j = list.j[k];
      PairForce f;
      const bool touch = j < 0 || (Mode == kSegments && block[6 * cap + c] != 0)
                             ? narrow_phase<SpringDashpot, Friction, Mode, false>(s, law, b, k, walls, list, dt_xi,
                                                                                  nullptr, viol, sc, f)
                             : lane_force<Friction, false>(s, b, list, k, i, j, block + c, cap, viol, f);
      touched[k] = touch;
      double* o = out + 4 * k;
      if (touch) o[0] = f.Fx, o[1] = f.Fy, o[2] = f.tq_i, o[3] = f.tq_j;
    }
  }
}

// Threaded path, first phase: the entries `ks` whose partner lies in a later thread's rows; each
// result (force on i, torques on i and j) is stored per entry.
template <class Law, bool Friction, int Mode>
void cross_pass(const Contacts::Setup& setup, const Bodies& b, const std::vector<Wall>& walls, PairList& list,
                double dt_xi, const int* ks, int nk, OverlapViolation& viol, const Contacts::Scratch& sc,
                double* out, unsigned char* touched) {
  const Contacts::Setup s = setup;  // local copies, as in rows_pass
  const Law law = *static_cast<const Law*>(s.law);
  if constexpr (kVectorKernels<Law, Mode, false>) {
    if (s.simd) {
      cross_pass_vector<Friction, Mode>(s, law, b, walls, list, dt_xi, ks, nk, viol, sc, out, touched);
      return;
    }
  }
  for (int c = 0; c < nk; ++c) {
    const int k = ks[c];
    PairForce f;
    touched[k] = may_touch<Mode>(b, list, sc, k) &&
                 narrow_phase<Law, Friction, Mode, false>(s, law, b, k, walls, list, dt_xi, nullptr, viol, sc, f);
    if (touched[k]) {
      out[4 * k] = f.Fx;
      out[4 * k + 1] = f.Fy;
      out[4 * k + 2] = f.tq_i;
      out[4 * k + 3] = f.tq_j;
    } else if constexpr (Friction) {
      list.xi[k] = 0.0;
    }
  }
}

// The rows_pass a threaded step uses (Record = false; a bare function so it fits Contacts::RowsPass).
template <class Law, bool Friction, int Mode>
void rows_pass_plain(const Contacts::Setup& s, Bodies& b, const std::vector<Wall>& walls, PairList& list,
                     double dt_xi, int r0, int r1, OverlapViolation& viol, const Contacts::Scratch& sc, int* cand,
                     const double* stored, const unsigned char* touched) {
  rows_pass<Law, Friction, Mode, false>(s, b, walls, list, dt_xi, r0, r1, nullptr, viol, sc, cand, stored, touched);
}

}  // namespace

namespace {
template <class Law, bool Friction, int Mode>
void pick(Contacts::Passes& p) {
  p.kernel = kernel<Law, Friction, Mode, false>;
  p.kernel_record = kernel<Law, Friction, Mode, true>;
  p.cross = cross_pass<Law, Friction, Mode>;
  p.rows = rows_pass_plain<Law, Friction, Mode>;
}
template <class Law, bool Friction>
void pick(int mode, Contacts::Passes& p) {
  if (mode == kDisks) pick<Law, Friction, kDisks>(p);
  else if (mode == kSegments) pick<Law, Friction, kSegments>(p);
  else pick<Law, Friction, kPolygons>(p);
}
template <class Law>
ContactLawEntry law_entry() {
  return {[](const ContactParams& p) -> std::unique_ptr<ContactLaw> { return std::make_unique<Law>(p); },
          [](bool friction, int mode, Contacts::Passes& out) {
            if (friction) pick<Law, true>(mode, out);
            else pick<Law, false>(mode, out);
          }};
}
}  // namespace

// The laws of contact.law: a header in laws/ and one line here (contact_law.hpp says what a law is).
const Registry<ContactLawEntry>& contact_laws() {
  static const Registry<ContactLawEntry> r{
      {"spring_dashpot", law_entry<SpringDashpot>(), "paper Eqs. (4)-(6): linear spring-dashpot, Cundall-Strack friction"},
      {"helbing", law_entry<HelbingContact>(), "Helbing et al. (2000): body force k delta, sliding friction kappa delta v_t"},
  };
  return r;
}
const Names& contact_law_names() { return contact_laws(); }

std::unique_ptr<ContactLaw> make_contact_law(const ContactParams& p) {
  return contact_laws().at(p.law, "contact law").make(p);
}

Contacts::Contacts(const ContactParams& p, double max_overlap, const Bodies& b)
    : law_(make_contact_law(p)), setup_{law_.get(), p.mu, p.mu_wall < 0 ? p.mu : p.mu_wall, max_overlap, 2, p.simd} {
  friction_ = p.k_t > 0 && (setup_.mu > 0 || setup_.mu_wall > 0);
  threads_ = std::max(1, p.threads);
  share_.resize(threads_ + 1);  // equal shares until the threads' times are measured (rebalance)
  for (int t = 0; t <= threads_; ++t) share_[t] = static_cast<double>(t) / threads_;
  busy_.assign(threads_, 0.0);
  // The narrow phase the scene needs: centre distances for disks only, segment tests for disks and
  // stadia, vertex lists once a polygon is present.
  mode_ = kDisks;
  for (int i = 0; i < b.size(); ++i) {
    if (b.sides[i] >= 3) {
      mode_ = kPolygons;
      setup_.stride = std::max(setup_.stride, b.sides[i]);
    } else if (b.h[i] > 0 && mode_ == kDisks) {
      mode_ = kSegments;
    }
  }
  if (mode_ == kSegments) {
    scratch_.inv_h2.resize(b.size());
    for (int i = 0; i < b.size(); ++i) scratch_.inv_h2[i] = b.h[i] > 0 ? 1.0 / (b.h[i] * b.h[i]) : 0.0;
  }
  contact_laws().at(p.law, "contact law").passes(friction_, mode_, passes_);
}

void Contacts::compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
                       std::vector<ContactRecord>* records) {
  violation_ = {};
  if (records) {
    records->clear();
    passes_.kernel_record(setup_, b, walls, list, dt_xi, records, violation_, scratch_);
  } else if (threads_ > 1) {
    compute_threaded(b, walls, list, dt_xi);
  } else {
    passes_.kernel(setup_, b, walls, list, dt_xi, nullptr, violation_, scratch_);
  }
}

// The shares of the next cut from the time each thread spent in its own rows since the last one: a
// thread's rows cost busy_[t] / width, and the new widths are proportional to the inverse, so equal
// time if that cost per unit of estimated work stays. Half of the change is taken at a time (a step
// that happened to be slow moves the cut only half way), and no thread gets less than 1 / (8 T).
void Contacts::rebalance() {
  const int T = threads_;
  std::vector<double> rate(T);
  double sum = 0;
  for (int t = 0; t < T; ++t) {
    const double width = share_[t + 1] - share_[t];
    if (busy_[t] <= 0) return;  // no step since the last cut
    rate[t] = width / busy_[t];
    sum += rate[t];
  }
  const double floor = 1.0 / (8 * T);
  double total = 0;
  for (int t = 0; t < T; ++t) {
    rate[t] = std::max(floor, 0.5 * (share_[t + 1] - share_[t]) + 0.5 * rate[t] / sum);
    total += rate[t];
  }
  for (int t = 0; t < T; ++t) share_[t + 1] = share_[t] + rate[t] / total;
  share_[T] = 1.0;
  busy_.assign(T, 0.0);
}

void Contacts::compute_threaded(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi) {
  const int n = b.size(), T = threads_;
  const int entries = list.start[n];
  compute_shapes(b, walls, scratch_, mode_, setup_.stride);
  if (tversion_ != list.version || static_cast<int>(tstart_.size()) != n + 1) {
    // Thread t owns rows [cut_[t], cut_[t+1]). Any cut gives the same result, bit for bit; the cut
    // only decides how long each thread takes. The rows are weighed by an estimate of their work, 1 per
    // entry (pass 1) plus 4 per entry that passes the broad test now (pass 2, the narrow phase and the
    // law), so that a pile dense in some rows and loose in others starts balanced. Thread t gets the
    // fraction share_[t+1] - share_[t] of that work, and the shares follow the measured time: entries
    // of equal estimate differ in cost (a wall entry takes the scalar path and costs several kept disk
    // pairs; the wide silo's bottom row lies on the floor), and equal estimates left thread 0 1.5x
    // slower than thread 1 at 10^5 disks (docs/performance.md, round two, part seven).
    // Its cross entries are those whose partner lies in a later thread's rows; tstart_/tentry_ index
    // them by partner p, in increasing row order (the order in which the serial loop adds them to f_p).
    // The estimate row by row on the threads (it reads every entry, as pass 1 does), then summed.
    std::vector<long>& work = work_;
    work.assign(n + 1, 0);
    for_each_index(T, n, [&](int i) {
      long w = 0;
      for (int k = list.start[i]; k < list.start[i + 1]; ++k) w += 1 + 4 * may_touch_any(mode_, b, list, scratch_, k);
      work[i + 1] = w;
    });
    std::partial_sum(work.begin(), work.end(), work.begin());
    rebalance();
    cut_.assign(T + 1, n);
    cut_[0] = 0;
    for (int t = 1; t < T; ++t) {
      const long target = std::lround(static_cast<double>(work[n]) * share_[t]);
      cut_[t] = static_cast<int>(std::lower_bound(work.begin(), work.end(), target) - work.begin());
      cut_[t] = std::clamp(cut_[t], cut_[t - 1], n);
    }
    cross_.clear();
    tstart_.assign(n + 1, 0);
    for (int t = 0; t < T; ++t)
      for (int i = cut_[t]; i < cut_[t + 1]; ++i) {
        const int k0 = list.start[i], k1 = list.start[i + 1];
        if (k0 == k1 || list.j[k1 - 1] < cut_[t + 1]) continue;  // a row is sorted by j: its last is its largest
        for (int k = k0; k < k1; ++k)
          if (list.j[k] >= cut_[t + 1]) {
            cross_.push_back(k);
            ++tstart_[list.j[k] + 1];
          }
      }
    for (int p = 0; p < n; ++p) tstart_[p + 1] += tstart_[p];
    tentry_.resize(tstart_[n]);
    std::vector<int>& fill = fill_;
    fill.assign(tstart_.begin(), tstart_.end() - 1);
    for (int k : cross_) tentry_[fill[list.j[k]]++] = k;
    tversion_ = list.version;
  }
  pair_f_.resize(4 * static_cast<size_t>(entries));
  touched_.resize(entries);
  scratch_.cand.resize(entries);
  std::vector<OverlapViolation>& viol = thread_violations_;
  viol.assign(2 * T, OverlapViolation{});  // no allocation after the first step
  // One parallel region (OpenMP keeps its threads between steps).
#pragma omp parallel num_threads(T)
  {
    const int t = omp_get_thread_num();
    // Phase 1: the cross entries, results stored per entry, shared evenly by the threads (they lie in
    // every row block but the last, so by blocks the last thread had none: with two threads, thread 1
    // waited while thread 0 ran them all).
    const int nc = static_cast<int>(cross_.size()), c0 = nc * t / T, c1 = nc * (t + 1) / T;
    passes_.cross(setup_, b, walls, list, dt_xi, cross_.data() + c0, c1 - c0, viol[2 * t], scratch_, pair_f_.data(),
                  touched_.data());
#pragma omp barrier
    // Phase 2, own rows only: f_p starts with the cross entries of earlier threads' rows where p is the
    // partner (in row order), then the serial loop over the own rows continues it.
    const int r0 = cut_[t], r1 = cut_[t + 1];
    const double started = omp_get_wtime();
    for (int p = r0; p < r1; ++p) {
      double fx = 0.0, fy = 0.0, tq = 0.0;
      for (int e = tstart_[p]; e < tstart_[p + 1]; ++e) {
        const int k = tentry_[e];
        if (!touched_[k]) continue;
        fx -= pair_f_[4 * k];
        fy -= pair_f_[4 * k + 1];
        tq -= pair_f_[4 * k + 3];
      }
      b.fx[p] = fx;
      b.fy[p] = fy;
      b.tq[p] = tq;
    }
    passes_.rows(setup_, b, walls, list, dt_xi, r0, r1, viol[2 * t + 1], scratch_,
                 scratch_.cand.data() + list.start[r0], pair_f_.data(), touched_.data());
    busy_[t] += omp_get_wtime() - started;
  }
  // The largest violation.
  for (const OverlapViolation& v : viol)
    if (v.found && v.ratio > violation_.ratio) violation_ = v;
}

}  // namespace exitflow
