// Stage 2, contacts. See contacts.hpp; the force on a pair is contact_law.hpp.
#include "exitflow/contacts.hpp"

#include <algorithm>
#include <cmath>

namespace exitflow {
namespace {

// Body i of the current row, held in registers: its state is read once per row and its force and
// torque are summed in a local and stored once at the end of the row. The order of the additions into
// f_i is unchanged (first the earlier rows' contributions as j, already in b.fx[i], then row i's in list
// order), so the sums are bit-identical to scattering into b.fx[i] pair by pair.
struct RowBody {
  double x, y, vx, vy, w, m, r, h;
  double fx, fy, tq;  // running sums
};

// Everything the law needs about one touching pair, and the scatter of the result.
// A is body i; B is body j (or a wall: inv mass 0, velocity 0, not updated).
template <bool Friction, bool Record>
inline void apply(const Contacts::Setup& s, Bodies& b, RowBody& a, int i, int j, bool wall, Vec2 n,
                  double delta, Vec2 c, double mu, double dt_xi, double* xi, std::vector<ContactRecord>* rec) {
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
  a.fx += Fx;
  a.fy += Fy;
  a.tq += cax * Fy - cay * Fx;
  if (!wall) {
    b.fx[j] -= Fx;
    b.fy[j] -= Fy;
    b.tq[j] -= cbx * Fy - cby * Fx;
  }
  if constexpr (Record)
    rec->push_back({i, j, c.x, c.y, n.x, n.y, fn, ft, delta, Friction ? *xi : 0.0});
}

inline void check_overlap(OverlapViolation& v, double delta, double rmin, double max_ratio, int i, int j) {
  const double ratio = delta / rmin;
  if (ratio > max_ratio && ratio > v.ratio) v = {true, i, j, ratio};
}

template <bool Friction, bool Disks, bool Record>
void kernel(const Contacts::Setup& s, Bodies& b, const std::vector<Wall>& walls, PairList& list,
            double dt_xi, std::vector<ContactRecord>* rec, OverlapViolation& viol,
            std::vector<double>& axis) {
  const int n = b.size();
  std::fill(b.fx.begin(), b.fx.end(), 0.0);
  std::fill(b.fy.begin(), b.fy.end(), 0.0);
  std::fill(b.tq.begin(), b.tq.end(), 0.0);
  if constexpr (!Disks) {
    axis.resize(2 * n);
    for (int i = 0; i < n; ++i) {
      axis[2 * i] = b.h[i] * std::cos(b.th[i]);
      axis[2 * i + 1] = b.h[i] * std::sin(b.th[i]);
    }
  }
  for (int i = 0; i < n; ++i) {
    const int k0 = list.start[i], k1 = list.start[i + 1];
    if (k0 == k1) continue;
    RowBody a{b.x[i], b.y[i], b.vx[i], b.vy[i], b.w[i], b.m[i], b.r[i], b.h[i], b.fx[i], b.fy[i], b.tq[i]};
    const Vec2 xa{a.x, a.y};
    for (int k = k0; k < k1; ++k) {
      const int j = list.j[k];
      double* xi = Friction ? &list.xi[k] : nullptr;
      Closest cl;
      double rb, rmin;
      bool wall = j < 0;
      if (wall) {
        const Wall& w = walls[-1 - j];
        if (!w.enabled) continue;
        if constexpr (Disks) {
          cl = closest_point_segment(xa, w.a, w.b);
        } else {
          const Vec2 e{axis[2 * i], axis[2 * i + 1]};
          cl = closest_segment_segment(xa - e, xa + e, w.a, w.b);
        }
        rb = w.r;
        rmin = a.r;
      } else {
        const double dx = a.x - b.x[j], dy = a.y - b.y[j];
        const double reach = a.r + b.r[j] + (Disks ? 0.0 : a.h + b.h[j]);
        if (dx * dx + dy * dy >= reach * reach) {
          if constexpr (Friction) *xi = 0;
          continue;
        }
        if constexpr (Disks) {
          const double d = std::sqrt(dx * dx + dy * dy);
          cl.pa = xa;
          cl.pb = {b.x[j], b.y[j]};
          cl.distance = d;
          cl.normal = d > 0 ? Vec2{dx / d, dy / d} : Vec2{0, 1};
        } else {
          const Vec2 ea{axis[2 * i], axis[2 * i + 1]}, eb{axis[2 * j], axis[2 * j + 1]};
          const Vec2 xb{b.x[j], b.y[j]};
          cl = closest_segment_segment(xa - ea, xa + ea, xb - eb, xb + eb);
        }
        rb = b.r[j];
        rmin = std::min(a.r, b.r[j]);
      }
      const double delta = a.r + rb - cl.distance;
      if (delta <= 0) {
        if constexpr (Friction) *xi = 0;
        continue;
      }
      check_overlap(viol, delta, rmin, s.max_overlap, i, j);
      // Contact point: middle of the overlap, on the line of the two closest skeleton points.
      const Vec2 c = cl.pb + (rb - 0.5 * delta) * cl.normal;
      apply<Friction, Record>(s, b, a, i, j, wall, cl.normal, delta, c, wall ? s.mu_wall : s.mu, dt_xi, xi,
                              rec);
    }
    b.fx[i] = a.fx;
    b.fy[i] = a.fy;
    b.tq[i] = a.tq;
  }
}

}  // namespace

Contacts::Contacts(const ContactParams& p, double max_overlap, bool all_disks)
    : setup_{ContactLaw(p), p.mu, p.mu_wall < 0 ? p.mu : p.mu_wall, max_overlap} {
  friction_ = p.k_t > 0 && (setup_.mu > 0 || setup_.mu_wall > 0);
  if (friction_) {
    kernel_ = all_disks ? kernel<true, true, false> : kernel<true, false, false>;
    kernel_record_ = all_disks ? kernel<true, true, true> : kernel<true, false, true>;
  } else {
    kernel_ = all_disks ? kernel<false, true, false> : kernel<false, false, false>;
    kernel_record_ = all_disks ? kernel<false, true, true> : kernel<false, false, true>;
  }
}

void Contacts::compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
                       std::vector<ContactRecord>* records) {
  violation_ = {};
  if (records) {
    records->clear();
    kernel_record_(setup_, b, walls, list, dt_xi, records, violation_, axis_);
  } else {
    kernel_(setup_, b, walls, list, dt_xi, nullptr, violation_, axis_);
  }
}

}  // namespace exitflow
