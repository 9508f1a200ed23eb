// Vector kernels of pass 2 of the contacts; see contacts_simd.hpp. Highway's foreach_target.h
// includes this file once per instruction set (the code between HWY_BEFORE_NAMESPACE and
// HWY_AFTER_NAMESPACE), then once more with HWY_ONCE for the dispatching functions at the end.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "src/contacts_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <algorithm>
#include <type_traits>

#include "exitflow/contact_laws.hpp"
#include "exitflow/contacts_simd.hpp"

HWY_BEFORE_NAMESPACE();
namespace exitflow::simd {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// std::max(0.0, v) and std::min(1.0, v) exactly: (0 < v) ? v : 0 and (v < 1) ? v : 1, NaN included.
template <class D, class V>
HWY_INLINE V Max0(D d, V v) { return hn::IfThenElse(hn::Lt(hn::Zero(d), v), v, hn::Zero(d)); }
template <class D, class V>
HWY_INLINE V Min1(D d, V v) { return hn::IfThenElse(hn::Lt(v, hn::Set(d, 1.0)), v, hn::Set(d, 1.0)); }

// What a law's force (law_math.hpp, laws/*.hpp) computes with here: the pairs' values, one per lane,
// wrapped so that their operators and functions are plain inline functions compiled for this
// instruction set. The law's template is not (its header is compiled once): Highway's own operators,
// always inlined, cannot be called from it, these can, and the force, always inlined into LawForce,
// then has them inlined too. In a namespace of their own, so that the law's calls find these alone.
using DF = hn::ScalableTag<double>;
namespace lanes {
struct Lanes {
  hn::Vec<DF> v;
};
struct LanesMask {
  hn::Mask<DF> m;
};
struct LanesTag {};  // the law's d
inline Lanes Set(LanesTag, double x) { return {hn::Set(DF(), x)}; }
inline Lanes operator+(Lanes a, Lanes b) { return {hn::Add(a.v, b.v)}; }
inline Lanes operator-(Lanes a, Lanes b) { return {hn::Sub(a.v, b.v)}; }
inline Lanes operator*(Lanes a, Lanes b) { return {hn::Mul(a.v, b.v)}; }
inline Lanes operator/(Lanes a, Lanes b) { return {hn::Div(a.v, b.v)}; }
inline LanesMask operator<(Lanes a, Lanes b) { return {hn::Lt(a.v, b.v)}; }
inline LanesMask operator>(Lanes a, Lanes b) { return {hn::Gt(a.v, b.v)}; }
inline Lanes Neg(Lanes a) { return {hn::Neg(a.v)}; }
inline Lanes Abs(Lanes a) { return {hn::Abs(a.v)}; }
inline Lanes Sqrt(Lanes a) { return {hn::Sqrt(a.v)}; }
inline Lanes CopySign(Lanes magnitude, Lanes sign) { return {hn::CopySign(magnitude.v, sign.v)}; }
inline Lanes IfThenElse(LanesMask m, Lanes yes, Lanes no) { return {hn::IfThenElse(m.m, yes.v, no.v)}; }
}  // namespace lanes
using lanes::Lanes;
using lanes::LanesTag;

// All-false and all-true masks (Highway 1.0 has no MaskFalse).
template <class D>
HWY_INLINE hn::Mask<D> None(D d) { return hn::Lt(hn::Zero(d), hn::Zero(d)); }
template <class D>
HWY_INLINE hn::Mask<D> All(D d) { return hn::Eq(hn::Zero(d), hn::Zero(d)); }

// The closest points of two skeletons, as narrow_phase (contacts_entry.hpp) needs them: the point pb on j's
// skeleton, the unit normal n from j to i and the skeleton distance; `scalar` marks the lanes left to
// the scalar code.
template <class D>
struct Skeletons {
  hn::Vec<D> pax, pay, pbx, pby, nx, ny, dist;
  hn::Mask<D> scalar;
};

// kDisks: the centres (narrow_phase, contacts_entry.hpp, the kDisks branch).
template <class D, class V>
HWY_INLINE Skeletons<D> Disks(D d, V xa, V ya, V xb, V yb) {
  const auto zero = hn::Zero(d);
  const auto dx = hn::Sub(xa, xb), dy = hn::Sub(ya, yb);
  const auto dist = hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)));
  const auto inv_d = hn::Div(hn::Set(d, 1.0), dist);
  const auto apart = hn::Gt(dist, zero);
  return {xa, ya, xb, yb, hn::IfThenElse(apart, hn::Mul(dx, inv_d), zero),
          hn::IfThenElse(apart, hn::Mul(dy, inv_d), hn::Set(d, 1.0)), dist, None(d)};
}

// geometry.cpp's closest_segment_segment(a0, a1, b0, b1) for the common case, the closest endpoint of
// one segment against the other (vertex-edge). Lanes with a point skeleton (a disk among stadia),
// crossing segments or (nearly) parallel ones are marked `scalar`.
template <class D, class V>
HWY_INLINE Skeletons<D> SegmentEnds(D d, V a0x, V a0y, V a1x, V a1y, V b0x, V b0y, V b1x, V b1y) {
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const auto dax = hn::Sub(a1x, a0x), day = hn::Sub(a1y, a0y), dbx = hn::Sub(b1x, b0x), dby = hn::Sub(b1y, b0y);
  const auto la2 = hn::Add(hn::Mul(dax, dax), hn::Mul(day, day));
  const auto lb2 = hn::Add(hn::Mul(dbx, dbx), hn::Mul(dby, dby));
  const auto denom = hn::Sub(hn::Mul(dax, dby), hn::Mul(day, dbx));
  const auto rx = hn::Sub(b0x, a0x), ry = hn::Sub(b0y, a0y);
  const auto sg = hn::IfThenElse(hn::Gt(denom, zero), one, hn::Set(d, -1.0));
  const auto ns = hn::Mul(sg, hn::Sub(hn::Mul(rx, dby), hn::Mul(ry, dbx)));
  const auto nu = hn::Mul(sg, hn::Sub(hn::Mul(rx, day), hn::Mul(ry, dax)));
  const auto ad = hn::Mul(sg, denom);
  const auto crossing = hn::And(hn::And(hn::And(hn::Gt(ad, zero), hn::Gt(ns, zero)), hn::And(hn::Lt(ns, ad), hn::Gt(nu, zero))),
                                hn::Lt(nu, ad));
  const auto parallel = hn::Lt(hn::Mul(denom, denom), hn::Mul(hn::Mul(hn::Set(d, 1e-12), la2), lb2));
  const auto point = hn::Or(hn::Eq(la2, zero), hn::Eq(lb2, zero));
  // Vertex-edge: candidates 0, 1 are A's endpoints on B, 2, 3 B's endpoints on A; the nearest by
  // squared distance, strict < in that order.
  const auto inv_lb2 = hn::Div(one, lb2), inv_la2 = hn::Div(one, la2);
  const V px[4] = {a0x, a1x, b0x, b1x}, py[4] = {a0y, a1y, b0y, b1y};
  V bd2 = zero, bpx = zero, bpy = zero, bqx = zero, bqy = zero;
  auto on_b = None(d);
  for (int k = 0; k < 4; ++k) {
    const bool kb = k < 2;
    const V s0x = kb ? b0x : a0x, s0y = kb ? b0y : a0y, sdx = kb ? dbx : dax, sdy = kb ? dby : day;
    const V inv = kb ? inv_lb2 : inv_la2;
    const auto ux = hn::Sub(px[k], s0x), uy = hn::Sub(py[k], s0y);
    const auto t = Min1(d, Max0(d, hn::Mul(hn::Add(hn::Mul(ux, sdx), hn::Mul(uy, sdy)), inv)));
    const auto qx = hn::Add(s0x, hn::Mul(t, sdx)), qy = hn::Add(s0y, hn::Mul(t, sdy));
    const auto ex = hn::Sub(px[k], qx), ey = hn::Sub(py[k], qy);
    const auto d2 = hn::Add(hn::Mul(ex, ex), hn::Mul(ey, ey));
    const auto better = k == 0 ? All(d) : hn::Lt(d2, bd2);
    bd2 = hn::IfThenElse(better, d2, bd2);
    bpx = hn::IfThenElse(better, px[k], bpx);
    bpy = hn::IfThenElse(better, py[k], bpy);
    bqx = hn::IfThenElse(better, qx, bqx);
    bqy = hn::IfThenElse(better, qy, bqy);
    on_b = kb ? hn::Or(on_b, better) : hn::AndNot(better, on_b);
  }
  // pa, pb: (p, q) on B, (q, p) on A; e = pa - pb.
  const auto pax = hn::IfThenElse(on_b, bpx, bqx), pay = hn::IfThenElse(on_b, bpy, bqy);
  const auto pbx = hn::IfThenElse(on_b, bqx, bpx), pby = hn::IfThenElse(on_b, bqy, bpy);
  const auto ex = hn::IfThenElse(on_b, hn::Sub(bpx, bqx), hn::Sub(bqx, bpx));
  const auto ey = hn::IfThenElse(on_b, hn::Sub(bpy, bqy), hn::Sub(bqy, bpy));
  const auto dist = hn::Sqrt(bd2);
  const auto inv_d = hn::Div(one, dist);
  const auto apart = hn::Gt(dist, hn::Set(d, 1e-300));
  const auto nx = hn::IfThenElse(apart, hn::Mul(inv_d, ex), hn::IfThenElse(on_b, zero, hn::Set(d, -0.0)));
  const auto ny = hn::IfThenElse(apart, hn::Mul(inv_d, ey), hn::IfThenElse(on_b, one, hn::Set(d, -1.0)));
  return {pax, pay, pbx, pby, nx, ny, dist, hn::Or(hn::Or(crossing, parallel), point)};
}

// kSegments: closest_segment_segment(xa - ea, xa + ea, xb - eb, xb + eb), the stadia of the contacts.
template <class D, class V>
HWY_INLINE Skeletons<D> Segments(D d, V xa, V ya, V eax, V eay, V xb, V yb, V ebx, V eby) {
  return SegmentEnds(d, hn::Sub(xa, eax), hn::Sub(ya, eay), hn::Add(xa, eax), hn::Add(ya, eay), hn::Sub(xb, ebx),
                     hn::Sub(yb, eby), hn::Add(xb, ebx), hn::Add(yb, eby));
}

template <class D>
struct Force {
  hn::Vec<D> x, y;
};

// The end of law() (contacts_entry.hpp) for the entries k (reduced masses m), from the contact velocity
// (vrx, vry) of i relative to j: its normal and tangential parts, the law's force and the force
// vector, in their order. Stores delta, the force and the torque on i (lever arm (cax, cay)) into
// out[q cap, q cap + N) for q = 0..3, and with friction the spring after the step for q = 5.
template <class Law, bool Friction, class D, class VI>
HWY_INLINE Force<D> LawForce(D d, const Law& law, const LawCall& L, hn::Vec<D> m, const double* xi_in, VI k,
                             hn::Vec<D> delta, hn::Vec<D> vrx, hn::Vec<D> vry, hn::Vec<D> nx, hn::Vec<D> ny,
                             hn::Vec<D> cax, hn::Vec<D> cay, double* out, int cap) {
  const auto vn = hn::Add(hn::Mul(vrx, nx), hn::Mul(vry, ny));
  const auto vt = hn::Add(hn::Mul(hn::Neg(vrx), ny), hn::Mul(vry, nx));
  Lanes fn, ft, xi{Friction ? hn::GatherIndex(d, xi_in, k) : hn::Zero(d)};
  law.template force<Friction>(LanesTag(), Lanes{delta}, Lanes{vn}, Lanes{vt}, Lanes{m}, L.mu, L.dt_xi, xi, fn, ft);
  if constexpr (Friction) hn::StoreU(xi.v, d, out + 5 * cap);
  const Force<D> f{hn::Sub(hn::Mul(fn.v, nx), hn::Mul(ft.v, ny)), hn::Add(hn::Mul(fn.v, ny), hn::Mul(ft.v, nx))};
  hn::StoreU(delta, d, out);
  hn::StoreU(f.x, d, out + cap);
  hn::StoreU(f.y, d, out + 2 * cap);
  hn::StoreU(hn::Sub(hn::Mul(cax, f.y), hn::Mul(cay, f.x)), d, out + 3 * cap);
  return f;
}

// N entries ks[0, N): the rest of narrow_phase and law() (contacts_entry.hpp) and the law's force, in
// their order, into the N-lane slots out[q cap, q cap + N), q = 0..6 (contacts_simd.hpp).
template <class Law, bool Friction, bool Segs, class D>
HWY_INLINE void Pairs(D d, const Law& law, const LawCall& L, const PairArrays& a, const double* xi_in, const int* ks,
                      double* out, int cap) {
  const hn::RebindToSigned<D> di;
  const hn::Rebind<int32_t, D> d32;
  const auto k32 = hn::LoadU(d32, ks);
  const auto k = hn::PromoteTo(di, k32);
  const auto i32 = hn::GatherIndex(d32, a.li, k32);
  const auto j32 = hn::GatherIndex(d32, a.lj, k32);
  const auto i = hn::PromoteTo(di, i32);
  const auto j = hn::PromoteTo(di, hn::IfThenElse(hn::Lt(j32, hn::Zero(d32)), i32, j32));  // walls: ignored
  const auto xa = hn::GatherIndex(d, a.x, i), ya = hn::GatherIndex(d, a.y, i);
  const auto xb = hn::GatherIndex(d, a.x, j), yb = hn::GatherIndex(d, a.y, j);
  const auto ra = hn::GatherIndex(d, a.r, i), rb = hn::GatherIndex(d, a.r, j);
  Skeletons<D> sk;
  if constexpr (Segs) {
    const auto i2 = hn::Add(i, i), j2 = hn::Add(j, j), one = hn::Set(di, 1);  // axis: (x, y) per body
    sk = Segments(d, xa, ya, hn::GatherIndex(d, a.axis, i2), hn::GatherIndex(d, a.axis, hn::Add(i2, one)), xb, yb,
                  hn::GatherIndex(d, a.axis, j2), hn::GatherIndex(d, a.axis, hn::Add(j2, one)));
  } else {
    sk = Disks(d, xa, ya, xb, yb);
  }
  const auto nx = sk.nx, ny = sk.ny;
  const auto delta = hn::Sub(hn::Add(ra, rb), sk.dist);
  // Contact point, middle of the overlap: c = pb + (r_j - delta/2) n.
  const auto s = hn::Sub(rb, hn::Mul(hn::Set(d, 0.5), delta));
  const auto cx = hn::Add(sk.pbx, hn::Mul(s, nx)), cy = hn::Add(sk.pby, hn::Mul(s, ny));
  // Velocity of the contact point of i relative to j's.
  const auto cax = hn::Sub(cx, xa), cay = hn::Sub(cy, ya);
  const auto wa = hn::GatherIndex(d, a.w, i), wb = hn::GatherIndex(d, a.w, j);
  auto vrx = hn::Sub(hn::GatherIndex(d, a.vx, i), hn::Mul(wa, cay));
  auto vry = hn::Add(hn::GatherIndex(d, a.vy, i), hn::Mul(wa, cax));
  const auto cbx = hn::Sub(cx, xb), cby = hn::Sub(cy, yb);
  vrx = hn::Sub(vrx, hn::Sub(hn::GatherIndex(d, a.vx, j), hn::Mul(wb, cby)));
  vry = hn::Sub(vry, hn::Add(hn::GatherIndex(d, a.vy, j), hn::Mul(wb, cbx)));
  const Force<D> f =
      LawForce<Law, Friction>(d, law, L, hn::GatherIndex(d, a.m_ij, k), xi_in, k, delta, vrx, vry, nx, ny, cax, cay,
                              out, cap);
  hn::StoreU(hn::Sub(hn::Mul(cbx, f.y), hn::Mul(cby, f.x)), d, out + 4 * cap);
  if constexpr (Segs) hn::StoreU(hn::IfThenElseZero(sk.scalar, hn::Set(d, 1.0)), d, out + 6 * cap);
}

// N disk-wall entries ks[0, N) of enabled walls (wd: kWallFields per wall): closest_point_segment of
// the centre, touch() and law() with the wall at rest, in their order (contacts_entry.hpp), into
// out[q cap, q cap + N) for q = 0 (delta), 1, 2 (force on i), 3 (torque on i), 5 (the spring, with
// friction).
template <class Law, bool Friction, class D>
HWY_INLINE void WallPairs(D d, const Law& law, const LawCall& L, const PairArrays& a, const double* wd,
                          const double* xi_in, const int* ks, double* out, int cap) {
  const hn::RebindToSigned<D> di;
  const hn::Rebind<int32_t, D> d32;
  static_assert(kWallFields == 8);
  const auto k32 = hn::LoadU(d32, ks);
  const auto k = hn::PromoteTo(di, k32);
  const auto i = hn::PromoteTo(di, hn::GatherIndex(d32, a.li, k32));
  const auto w8 = hn::ShiftLeft<3>(hn::PromoteTo(di, hn::Sub(hn::Set(d32, -1), hn::GatherIndex(d32, a.lj, k32))));
  const auto field = [&](int q) { return hn::GatherIndex(d, wd, hn::Add(w8, hn::Set(di, q))); };
  const auto b0x = field(0), b0y = field(1), dx = field(2), dy = field(3), dd = field(4), rb = field(5);
  const auto zero = hn::Zero(d), one = hn::Set(d, 1.0);
  const auto px = hn::GatherIndex(d, a.x, i), py = hn::GatherIndex(d, a.y, i);
  // closest_point_segment(p, b0, b1): t = dd > 0 ? min(1, max(0, dot(p - b0, d) / dd)) : 0.
  const auto along = hn::Div(hn::Add(hn::Mul(hn::Sub(px, b0x), dx), hn::Mul(hn::Sub(py, b0y), dy)), dd);
  const auto t = hn::IfThenElse(hn::Gt(dd, zero), Min1(d, Max0(d, along)), zero);
  const auto pbx = hn::Add(b0x, hn::Mul(t, dx)), pby = hn::Add(b0y, hn::Mul(t, dy));
  const auto ex = hn::Sub(px, pbx), ey = hn::Sub(py, pby);
  const auto dist = hn::Sqrt(hn::Add(hn::Mul(ex, ex), hn::Mul(ey, ey)));
  const auto inv_d = hn::Div(one, dist);
  const auto apart = hn::Gt(dist, hn::Set(d, 1e-300));
  const auto nx = hn::IfThenElse(apart, hn::Mul(inv_d, ex), zero);
  const auto ny = hn::IfThenElse(apart, hn::Mul(inv_d, ey), one);
  // touch(): the overlap and the contact point pb + (r_wall - delta/2) n.
  const auto delta = hn::Sub(hn::Add(hn::GatherIndex(d, a.r, i), rb), dist);
  const auto s = hn::Sub(rb, hn::Mul(hn::Set(d, 0.5), delta));
  const auto cax = hn::Sub(hn::Add(pbx, hn::Mul(s, nx)), px), cay = hn::Sub(hn::Add(pby, hn::Mul(s, ny)), py);
  // law(), wall: the contact velocity of i alone.
  const auto wa = hn::GatherIndex(d, a.w, i);
  const auto vrx = hn::Sub(hn::GatherIndex(d, a.vx, i), hn::Mul(wa, cay));
  const auto vry = hn::Add(hn::GatherIndex(d, a.vy, i), hn::Mul(wa, cax));
  LawForce<Law, Friction>(d, law, L, hn::GatherIndex(d, a.m_ij, k), xi_in, k, delta, vrx, vry, nx, ny, cax, cay, out,
                          cap);
}

// kernel(ks, out, cap) over the entries cand[0, n), N at a time; the last n mod N as a full vector padded
// with the last entry, into a local block whose first lanes are copied to out (kOut slots per entry).
template <int kOut, class D, class Kernel>
HWY_INLINE void ByVectors(D d, const int* cand, int n, double* out, int cap, const Kernel& kernel) {
  const int N = static_cast<int>(hn::Lanes(d));
  int c = 0;
  for (; c + N <= n; c += N) kernel(cand + c, out + c, cap);
  if (c == n) return;
  constexpr int kMax = HWY_MAX_BYTES / sizeof(double);
  HWY_ALIGN int ks[kMax];
  HWY_ALIGN double tail[kOut * kMax];
  for (int l = 0; l < N; ++l) ks[l] = cand[std::min(c + l, n - 1)];
  kernel(ks, tail, N);
  for (int q = 0; q < kOut; ++q)
    for (int l = 0; c + l < n; ++l) out[q * cap + c + l] = tail[q * N + l];
}

template <class Law, bool Friction, bool Segs>
void ForcesT(const Law& law, const LawCall& L, const PairArrays& a, const double* xi, const int* cand, int n,
             double* out, int cap) {
  const DF d;
  ByVectors<kOutputs>(d, cand, n, out, cap,
                      [&](const int* ks, double* o, int c) { Pairs<Law, Friction, Segs>(d, law, L, a, xi, ks, o, c); });
}

template <class Law, bool Friction>
void WallsT(const Law& law, const LawCall& L, const PairArrays& a, const double* wd, const double* xi, const int* cand,
            int n, double* out, int cap) {
  const DF d;
  ByVectors<kOutputs>(d, cand, n, out, cap,
                      [&](const int* ks, double* o, int c) { WallPairs<Law, Friction>(d, law, L, a, wd, xi, ks, o, c); });
}

// f(law, friction): the law of L as its type (with_law, contact_laws.hpp), a local copy (its constants
// then stay in registers: the kernels' stores cannot alias it), and the friction as a constant.
template <class F>
void ByLaw(const LawCall& L, F&& f) {
  with_law(L.index, [&](auto* tag) {
    using Law = std::remove_pointer_t<decltype(tag)>;
    const Law law = *static_cast<const Law*>(L.law);
    if (L.friction) f(law, std::true_type{});
    else f(law, std::false_type{});
  });
}

void Forces(const LawCall& L, const PairArrays& a, const double* xi, const int* cand, int n, double* out, int cap) {
  ByLaw(L, [&](const auto& law, auto friction) {
    using Law = std::decay_t<decltype(law)>;
    if (a.axis) ForcesT<Law, decltype(friction)::value, true>(law, L, a, xi, cand, n, out, cap);
    else ForcesT<Law, decltype(friction)::value, false>(law, L, a, xi, cand, n, out, cap);
  });
}

void Walls(const LawCall& L, const PairArrays& a, const double* wd, const double* xi, const int* cand, int n,
           double* out, int cap) {
  ByLaw(L, [&](const auto& law, auto friction) {
    WallsT<std::decay_t<decltype(law)>, decltype(friction)::value>(law, L, a, wd, xi, cand, n, out, cap);
  });
}

// Entries ks[0, N): closest_segment_segment of the skeletons of bodies li[k] and lj[k], their vertices
// at v[4 i .. 4 i + 3] (x0, y0, x1, y1), into out[q cap, q cap + N) (contacts_simd.hpp).
template <class D>
HWY_INLINE void SegmentPairs(D d, const double* v, const int* li, const int* lj, const int* ks, double* out, int cap) {
  const hn::RebindToSigned<D> di;
  const hn::Rebind<int32_t, D> d32;
  const auto k32 = hn::LoadU(d32, ks);
  const auto i = hn::ShiftLeft<2>(hn::PromoteTo(di, hn::GatherIndex(d32, li, k32)));
  const auto j = hn::ShiftLeft<2>(hn::PromoteTo(di, hn::GatherIndex(d32, lj, k32)));
  const auto one = hn::Set(di, 1), two = hn::Set(di, 2), three = hn::Set(di, 3);
  const Skeletons<D> sk =
      SegmentEnds(d, hn::GatherIndex(d, v, i), hn::GatherIndex(d, v, hn::Add(i, one)), hn::GatherIndex(d, v, hn::Add(i, two)),
                  hn::GatherIndex(d, v, hn::Add(i, three)), hn::GatherIndex(d, v, j), hn::GatherIndex(d, v, hn::Add(j, one)),
                  hn::GatherIndex(d, v, hn::Add(j, two)), hn::GatherIndex(d, v, hn::Add(j, three)));
  hn::StoreU(sk.pax, d, out);
  hn::StoreU(sk.pay, d, out + cap);
  hn::StoreU(sk.pbx, d, out + 2 * cap);
  hn::StoreU(sk.pby, d, out + 3 * cap);
  hn::StoreU(sk.nx, d, out + 4 * cap);
  hn::StoreU(sk.ny, d, out + 5 * cap);
  hn::StoreU(sk.dist, d, out + 6 * cap);
  hn::StoreU(hn::IfThenElseZero(sk.scalar, hn::Set(d, 1.0)), d, out + 7 * cap);
}

void Segs(const double* v, const int* li, const int* lj, const int* cand, int n, double* out, int cap) {
  const hn::ScalableTag<double> d;
  ByVectors<kSegmentOutputs>(d, cand, n, out, cap,
                             [&](const int* ks, double* o, int c) { SegmentPairs(d, v, li, lj, ks, o, c); });
}

}  // namespace HWY_NAMESPACE
}  // namespace exitflow::simd
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace exitflow::simd {

HWY_EXPORT(Forces);
HWY_EXPORT(Segs);
HWY_EXPORT(Walls);

void pair_forces(const LawCall& law, const PairArrays& a, const double* xi, const int* cand, int n, double* out,
                 int cap) {
  HWY_DYNAMIC_DISPATCH(Forces)(law, a, xi, cand, n, out, cap);
}

void wall_forces(const LawCall& law, const PairArrays& a, const double* walls, const double* xi, const int* cand,
                 int n, double* out, int cap) {
  HWY_DYNAMIC_DISPATCH(Walls)(law, a, walls, xi, cand, n, out, cap);
}

void segment_pairs(const double* vertices, const int* li, const int* lj, const int* cand, int n, double* out, int cap) {
  HWY_DYNAMIC_DISPATCH(Segs)(vertices, li, lj, cand, n, out, cap);
}

const int* lanes() {
  static const std::vector<int> v = [] {
    std::vector<int> l(kLanes);
    for (int c = 0; c < kLanes; ++c) l[c] = c;
    return l;
  }();
  return v.data();
}

std::vector<std::int64_t> targets() { return hwy::SupportedAndGeneratedTargets(); }
const char* target_name(std::int64_t t) { return hwy::TargetName(t); }
std::string target() {
  // The best target both compiled here and supported by the CPU (or the one force_target chose).
  const std::vector<std::int64_t> t = targets();
  return t.empty() ? "none" : hwy::TargetName(t.front());
}
void force_target(std::int64_t t) { hwy::SetSupportedTargetsForTest(t); }

}  // namespace exitflow::simd
#endif
