// Stage 2, contacts. See contacts.hpp; the force on a pair is contact_law.hpp.
#include "exitflow/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace exitflow {
namespace {

// Body i of the current row, held in registers: its state is read once per row and its force and
// torque are summed in a local and stored once at the end of the row. The order of the additions into
// f_i is unchanged (first the earlier rows' contributions as j, already in b.fx[i], then row i's in list
// order), so the sums are bit-identical to scattering into b.fx[i] pair by pair.
struct RowBody {
  double x, y, vx, vy, w, m, r, h;
  double fx, fy, tq;  // running sums (serial path)
};

RowBody row_body(const Bodies& b, int i) {
  return {b.x[i], b.y[i], b.vx[i], b.vy[i], b.w[i], b.m[i], b.r[i], b.h[i], b.fx[i], b.fy[i], b.tq[i]};
}

// Force on A and the torques on A and B of one pair, before it is scattered.
struct PairForce {
  double Fx, Fy, tq_i, tq_j;  // tq_j is subtracted from B's torque
};

// The contact law for one touching pair. A is body i; B is body j (or a wall: velocity 0, not updated).
template <bool Friction, bool Record>
inline PairForce law(const Contacts::Setup& s, const Bodies& b, const RowBody& a, int i, int j, bool wall,
                     Vec2 n, double delta, Vec2 c, double mu, double dt_xi, double* xi,
                     std::vector<ContactRecord>* rec) {
  const double cax = c.x - a.x, cay = c.y - a.y;
  double vrx = a.vx - a.w * cay, vry = a.vy + a.w * cax;
  double m_ij = a.m;
  double cbx = 0, cby = 0;
  if (!wall) {
    cbx = c.x - b.x[j];
    cby = c.y - b.y[j];
    vrx -= b.vx[j] - b.w[j] * cby;
    vry -= b.vy[j] + b.w[j] * cbx;
    m_ij = a.m * b.m[j] / (a.m + b.m[j]);
  }
  const double vn = vrx * n.x + vry * n.y;
  const double vt = -vrx * n.y + vry * n.x;  // t = (-n_y, n_x)
  double fn, ft, xi_dummy = 0;
  s.law.force<Friction>(delta, vn, vt, m_ij, mu, dt_xi, Friction ? *xi : xi_dummy, fn, ft);
  const double Fx = fn * n.x - ft * n.y, Fy = fn * n.y + ft * n.x;
  if constexpr (Record)
    rec->push_back({i, j, c.x, c.y, n.x, n.y, fn, ft, delta, Friction ? *xi : 0.0});
  return {Fx, Fy, cax * Fy - cay * Fx, wall ? 0.0 : cbx * Fy - cby * Fx};
}

// Skeleton vertices of body i in the kPolygons scratch, and how many there are (see skeleton_vertices).
inline const Vec2* vertices(const std::vector<double>& axis, int stride, int i) {
  return reinterpret_cast<const Vec2*>(&axis[2 * static_cast<size_t>(stride) * i]);
}
inline int vertex_count(const Bodies& b, int i) { return b.sides[i] >= 3 ? b.sides[i] : (b.h[i] > 0 ? 2 : 1); }

inline void check_overlap(OverlapViolation& v, double delta, double rmin, double max_ratio, int i, int j) {
  const double ratio = delta / rmin;
  if (ratio > max_ratio && ratio > v.ratio) v = {true, i, j, ratio};
}

// List entry k of row i: narrow phase, then the law. Returns false (and resets the spring) when the
// pair does not touch.
template <bool Friction, int Mode, bool Record>
inline bool pair(const Contacts::Setup& s, const Bodies& b, const RowBody& a, int i, int k,
                 const std::vector<Wall>& walls, PairList& list, double dt_xi, std::vector<ContactRecord>* rec,
                 OverlapViolation& viol, const std::vector<double>& axis, PairForce& out) {
  const int j = list.j[k];
  double* xi = Friction ? &list.xi[k] : nullptr;
  const Vec2 xa{a.x, a.y};
  Closest cl;
  double rb, rmin;
  const bool wall = j < 0;
  if (wall) {
    const Wall& w = walls[-1 - j];
    if (!w.enabled) return false;
    if constexpr (Mode == kDisks) {
      cl = closest_point_segment(xa, w.a, w.b);
    } else if constexpr (Mode == kSegments) {
      const Vec2 e{axis[2 * i], axis[2 * i + 1]};
      cl = closest_segment_segment(xa - e, xa + e, w.a, w.b);
    } else {
      const Vec2 ends[2] = {w.a, w.b};
      cl = closest_skeletons(vertices(axis, s.stride, i), vertex_count(b, i), ends, 2);
    }
    rb = w.r;
    rmin = a.r;
  } else {
    const double dx = a.x - b.x[j], dy = a.y - b.y[j];
    const double reach = a.r + b.r[j] + (Mode == kDisks ? 0.0 : a.h + b.h[j]);
    if (dx * dx + dy * dy >= reach * reach) {
      if constexpr (Friction) *xi = 0;
      return false;
    }
    if constexpr (Mode == kDisks) {
      const double d = std::sqrt(dx * dx + dy * dy);
      cl.pa = xa;
      cl.pb = {b.x[j], b.y[j]};
      cl.distance = d;
      cl.normal = d > 0 ? Vec2{dx / d, dy / d} : Vec2{0, 1};
    } else if constexpr (Mode == kSegments) {
      const Vec2 ea{axis[2 * i], axis[2 * i + 1]}, eb{axis[2 * j], axis[2 * j + 1]};
      const Vec2 xb{b.x[j], b.y[j]};
      cl = closest_segment_segment(xa - ea, xa + ea, xb - eb, xb + eb);
    } else {
      cl = closest_skeletons(vertices(axis, s.stride, i), vertex_count(b, i), vertices(axis, s.stride, j),
                             vertex_count(b, j));
    }
    rb = b.r[j];
    rmin = std::min(a.r, b.r[j]);
  }
  const double delta = a.r + rb - cl.distance;
  if (delta <= 0) {
    if constexpr (Friction) *xi = 0;
    return false;
  }
  check_overlap(viol, delta, rmin, s.max_overlap, i, j);
  // Contact point: middle of the overlap, on the line of the two closest skeleton points.
  const Vec2 c = cl.pb + (rb - 0.5 * delta) * cl.normal;
  out = law<Friction, Record>(s, b, a, i, j, wall, cl.normal, delta, c, wall ? s.mu_wall : s.mu, dt_xi, xi, rec);
  return true;
}

void zero_forces(Bodies& b) {
  std::fill(b.fx.begin(), b.fx.end(), 0.0);
  std::fill(b.fy.begin(), b.fy.end(), 0.0);
  std::fill(b.tq.begin(), b.tq.end(), 0.0);
}

// Scratch of the step: kSegments, h (cos th, sin th) per body; kPolygons, the world-frame skeleton
// vertices of each body, `stride` slots per body (skeleton_vertices).
void compute_axes(const Bodies& b, std::vector<double>& axis, int mode, int stride) {
  const int n = b.size();
  if (mode == kPolygons) {
    axis.resize(2 * static_cast<size_t>(stride) * n);
    for (int i = 0; i < n; ++i)
      skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], reinterpret_cast<Vec2*>(&axis[2 * stride * i]));
    return;
  }
  axis.resize(2 * n);
  for (int i = 0; i < n; ++i) {
    axis[2 * i] = b.h[i] * std::cos(b.th[i]);
    axis[2 * i + 1] = b.h[i] * std::sin(b.th[i]);
  }
}

// Serial path: one pass, scattering each pair at once.
template <bool Friction, int Mode, bool Record>
void kernel(const Contacts::Setup& s, Bodies& b, const std::vector<Wall>& walls, PairList& list,
            double dt_xi, std::vector<ContactRecord>* rec, OverlapViolation& viol,
            std::vector<double>& axis) {
  const int n = b.size();
  zero_forces(b);
  if constexpr (Mode != kDisks) compute_axes(b, axis, Mode, s.stride);
  for (int i = 0; i < n; ++i) {
    const int k0 = list.start[i], k1 = list.start[i + 1];
    if (k0 == k1) continue;
    RowBody a = row_body(b, i);
    for (int k = k0; k < k1; ++k) {
      PairForce f;
      if (!pair<Friction, Mode, Record>(s, b, a, i, k, walls, list, dt_xi, rec, viol, axis, f)) continue;
      a.fx += f.Fx;
      a.fy += f.Fy;
      a.tq += f.tq_i;
      const int j = list.j[k];
      if (j >= 0) {
        b.fx[j] -= f.Fx;
        b.fy[j] -= f.Fy;
        b.tq[j] -= f.tq_j;
      }
    }
    b.fx[i] = a.fx;
    b.fy[i] = a.fy;
    b.tq[i] = a.tq;
  }
}

// Threaded path, pass 1: rows [r0, r1), results stored per entry (see contacts.hpp).
template <bool Friction, int Mode>
void pair_pass(const Contacts::Setup& s, const Bodies& b, const std::vector<Wall>& walls, PairList& list,
               double dt_xi, int r0, int r1, OverlapViolation& viol, const std::vector<double>& axis,
               double* out, unsigned char* touched) {
  for (int i = r0; i < r1; ++i) {
    const int k0 = list.start[i], k1 = list.start[i + 1];
    if (k0 == k1) continue;
    const RowBody a = row_body(b, i);
    for (int k = k0; k < k1; ++k) {
      PairForce f;
      touched[k] = pair<Friction, Mode, false>(s, b, a, i, k, walls, list, dt_xi, nullptr, viol, axis, f);
      if (touched[k]) {
        out[4 * k] = f.Fx;
        out[4 * k + 1] = f.Fy;
        out[4 * k + 2] = f.tq_i;
        out[4 * k + 3] = f.tq_j;
      }
    }
  }
}

// Runs fn(t, lo, hi) on `threads` contiguous parts of [0, n) whose weights (cumulative `cum`, may be
// null: equal parts) are balanced; part 0 on the calling thread.
template <class Fn>
void parallel_parts(int threads, int n, const int* cum, Fn fn) {
  std::vector<int> cut(threads + 1, n);
  cut[0] = 0;
  for (int t = 1; t < threads; ++t) {
    if (!cum) {
      cut[t] = static_cast<int>(static_cast<long>(n) * t / threads);
    } else {
      const long target = static_cast<long>(cum[n]) * t / threads;
      cut[t] = static_cast<int>(std::lower_bound(cum, cum + n + 1, target) - cum);
      cut[t] = std::clamp(cut[t], cut[t - 1], n);
    }
  }
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(fn, t, cut[t], cut[t + 1]);
  fn(0, cut[0], cut[1]);
  for (auto& th : pool) th.join();
}

}  // namespace

namespace {
template <bool Friction, int Mode>
void pick(Contacts::Kernel& k, Contacts::Kernel& rec, Contacts::PairPass& pass) {
  k = kernel<Friction, Mode, false>;
  rec = kernel<Friction, Mode, true>;
  pass = pair_pass<Friction, Mode>;
}
template <bool Friction>
void pick(int mode, Contacts::Kernel& k, Contacts::Kernel& rec, Contacts::PairPass& pass) {
  if (mode == kDisks) pick<Friction, kDisks>(k, rec, pass);
  else if (mode == kSegments) pick<Friction, kSegments>(k, rec, pass);
  else pick<Friction, kPolygons>(k, rec, pass);
}
}  // namespace

Contacts::Contacts(const ContactParams& p, double max_overlap, const Bodies& b)
    : setup_{ContactLaw(p), p.mu, p.mu_wall < 0 ? p.mu : p.mu_wall, max_overlap, 2} {
  friction_ = p.k_t > 0 && (setup_.mu > 0 || setup_.mu_wall > 0);
  threads_ = std::max(1, p.threads);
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
  if (friction_)
    pick<true>(mode_, kernel_, kernel_record_, pass_);
  else
    pick<false>(mode_, kernel_, kernel_record_, pass_);
}

void Contacts::compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
                       std::vector<ContactRecord>* records) {
  violation_ = {};
  if (records) {
    records->clear();
    kernel_record_(setup_, b, walls, list, dt_xi, records, violation_, axis_);
  } else if (threads_ > 1) {
    compute_threaded(b, walls, list, dt_xi);
  } else {
    kernel_(setup_, b, walls, list, dt_xi, nullptr, violation_, axis_);
  }
}

void Contacts::compute_threaded(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi) {
  const int n = b.size();
  const int entries = list.start[n];
  if (tversion_ != list.version || static_cast<int>(tstart_.size()) != n + 1) {
    // Transposed index: for each particle p, the entries with partner p, in increasing row order.
    tstart_.assign(n + 1, 0);
    for (int k = 0; k < entries; ++k)
      if (list.j[k] >= 0) ++tstart_[list.j[k] + 1];
    for (int p = 0; p < n; ++p) tstart_[p + 1] += tstart_[p];
    tentry_.resize(tstart_[n]);
    std::vector<int> fill(tstart_.begin(), tstart_.end() - 1);
    for (int k = 0; k < entries; ++k)
      if (list.j[k] >= 0) tentry_[fill[list.j[k]]++] = k;
    tversion_ = list.version;
  }
  pair_f_.resize(4 * static_cast<size_t>(entries));
  touched_.resize(entries);
  if (mode_ != kDisks) compute_axes(b, axis_, mode_, setup_.stride);
  std::vector<OverlapViolation> viol(threads_);
  parallel_parts(threads_, n, list.start.data(), [&](int t, int lo, int hi) {
    pass_(setup_, b, walls, list, dt_xi, lo, hi, viol[t], axis_, pair_f_.data(), touched_.data());
  });
  // The first largest violation in row order, as the serial loop reports it.
  for (const OverlapViolation& v : viol)
    if (v.found && v.ratio > violation_.ratio) violation_ = v;
  // Pass 2: f_p = 0 - (entries where p is the partner, by row) + (row p), as in the serial loop.
  parallel_parts(threads_, n, nullptr, [&](int, int lo, int hi) {
    const double* f = pair_f_.data();
    const unsigned char* touched = touched_.data();
    for (int p = lo; p < hi; ++p) {
      double fx = 0.0, fy = 0.0, tq = 0.0;
      for (int e = tstart_[p]; e < tstart_[p + 1]; ++e) {
        const int k = tentry_[e];
        if (!touched[k]) continue;
        fx -= f[4 * k];
        fy -= f[4 * k + 1];
        tq -= f[4 * k + 3];
      }
      for (int k = list.start[p]; k < list.start[p + 1]; ++k) {
        if (!touched[k]) continue;
        fx += f[4 * k];
        fy += f[4 * k + 1];
        tq += f[4 * k + 2];
      }
      b.fx[p] = fx;
      b.fy[p] = fy;
      b.tq[p] = tq;
    }
  });
}

}  // namespace exitflow
