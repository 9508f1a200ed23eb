// Stage 2, contacts: the path of scenes with sphero-polygons (contacts.hpp). The segment tests of
// the edge pairs by the vector kernel (simd::segment_pairs), the rest of the narrow phase and the law
// by the scalar code, in list order: the same bits as the scalar path.
#include "contacts_entry.hpp"

#include "exitflow/contacts_simd.hpp"

namespace exitflow {
namespace {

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
// tested by the scalar code. Disabled walls, the edges of polygon obstacles, and pairs of a point or
// segment with a point or segment, take narrow_phase. The same bits as the scalar loop: each segment test's result is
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
      if (j >= r1 || (j < 0 && (!walls[-1 - j].enabled || walls[-1 - j].next >= 0))) continue;  // edges: narrow_phase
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
                                         j < 0 ? wall_mu(s, walls[-1 - j]) : s.mu, list, dt_xi, nullptr, viol, f))
          continue;
      }
      scatter(b, i, j, f);
    }
    c0 += ne;
  }
}

// The rows pass of Contacts::Passes, with local copies of the constants (as rows_pass, contacts_scalar.cpp).
template <class Law, bool Friction>
void rows_polygons(const Contacts::Setup& setup, Bodies& b, const std::vector<Wall>& walls, PairList& list,
                   double dt_xi, int r0, int r1, OverlapViolation& viol, const Contacts::Scratch& sc, int* cand,
                   const double* stored, const unsigned char* touched) {
  const Contacts::Setup s = setup;
  const Law law = *static_cast<const Law*>(s.law);
  rows_pass_polygons<Law, Friction>(s, law, b, walls, list, dt_xi, r0, r1, viol, sc, cand, stored, touched);
}

// Every law; the threaded step's first phase (few entries) stays the scalar one.
template <class Law, bool Friction, int Mode>
struct PolygonPasses {
  static void set(Contacts::Passes& out) {
    if constexpr (Mode == kPolygons) {
      out.kernel = serial<rows_polygons<Law, Friction>, kPolygons>;
      out.rows = rows_polygons<Law, Friction>;
      out.path = "polygons";
    }
  }
};

}  // namespace

void polygon_passes(int law, bool friction, Contacts::Passes& out) {
  specialise<PolygonPasses>(law, friction, kPolygons, out);
}

}  // namespace exitflow
