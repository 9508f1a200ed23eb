// Stage 2, contacts: the vector path for disks and stadia (contacts.hpp). Pass 1 as in the scalar
// loop, then pass 2's narrow phase and law by the vector kernels (contacts_simd.hpp) over blocks of the
// kept entries, and the scatter in list order; the entries the kernels leave out (walls of stadia, a
// disk among stadia, crossing or parallel segments) go to the scalar narrow phase. The same bits as
// the scalar path.
#include "contacts_entry.hpp"

#include "exitflow/contacts_simd.hpp"

namespace exitflow {
namespace {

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
template <bool Friction, class Law>
inline simd::LawCall law_call(const Law& law, double mu, double dt_xi) {
  return {law_index<Law>, &law, mu, dt_xi, Friction};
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
template <class Law, bool Friction, int Mode>
inline void scatter_vector(const Contacts::Setup& s, const Law& law, Bodies& b, const std::vector<Wall>& walls,
                           PairList& list, double dt_xi, int r1, OverlapViolation& viol, const Contacts::Scratch& sc,
                           int k, const double* out, int cap, const double* stored, const unsigned char* touched) {
  const int i = list.i[k], j = list.j[k];
  if (j >= r1) {
    add_stored(b, i, k, stored, touched);
    return;
  }
  PairForce f;
  if (Mode == kDisks && j < 0 && walls[-1 - j].plain()) {  // simd::wall_forces' lane
    if (!walls[-1 - j].enabled || !lane_force<Friction, true>(s, b, list, k, i, j, out, cap, viol, f)) return;
  } else if (j < 0 || (Mode == kSegments && out[6 * cap] != 0)) {
    if (!narrow_phase<Law, Friction, Mode, false>(s, law, b, k, walls, list, dt_xi, nullptr, viol, sc, f))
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
template <class Law, bool Friction, int Mode>
void rows_pass_vector(const Contacts::Setup& s, const Law& law, Bodies& b, const std::vector<Wall>& walls,
                      PairList& list, double dt_xi, int r0, int r1, OverlapViolation& viol,
                      const Contacts::Scratch& sc, int* cand, const double* stored, const unsigned char* touched) {
  const int kept = broad_phase<Friction, Mode>(b, list, sc, list.start[r0], list.start[r1], cand);
  const simd::PairArrays a = pair_arrays<Mode>(b, list, sc);
  const simd::LawCall L = law_call<Friction>(law, s.mu, dt_xi);
  const simd::LawCall Lw = law_call<Friction>(law, s.mu_wall, dt_xi);  // kDisks: the walls' kernel
  alignas(64) double block[simd::kOutputs * kBlock];
  alignas(64) double wall_block[Mode == kDisks ? simd::kOutputs * kBlock : 1];
  int wall_cand[Mode == kDisks ? kBlock : 1], wall_slot[Mode == kDisks ? kBlock : 1];
  constexpr int cap = kBlock;
  for (int c0 = 0; c0 < kept; c0 += kBlock) {
    const int nb = std::min(kBlock, kept - c0);
    simd::pair_forces(L, a, Friction ? list.xi.data() : nullptr, cand + c0, nb, block, cap);
    if constexpr (Mode == kDisks) {
      // The disk-wall entries of enabled plain walls (bodies.hpp) by their own kernel (slot -1: disabled,
      // an obstacle's own friction or edge, taken by narrow_phase, or a pair).
      int nw = 0;
      for (int c = 0; c < nb; ++c) {
        const int k = cand[c0 + c], j = list.j[k];
        wall_slot[c] = -1;
        if (j < 0 && walls[-1 - j].enabled && walls[-1 - j].plain()) {
          wall_slot[c] = nw;
          wall_cand[nw++] = k;
        }
      }
      if (nw) simd::wall_forces(Lw, a, sc.wall_data.data(), Friction ? list.xi.data() : nullptr, wall_cand, nw,
                                wall_block, cap);
      for (int c = 0; c < nb; ++c) {
        const double* o = wall_slot[c] >= 0 ? wall_block + wall_slot[c] : block + c;
        scatter_vector<Law, Friction, Mode>(s, law, b, walls, list, dt_xi, r1, viol, sc, cand[c0 + c], o, cap, stored,
                                       touched);
      }
    } else {
      for (int c = 0; c < nb; ++c) scatter_vector<Law, Friction, Mode>(s, law, b, walls, list, dt_xi, r1, viol, sc,
                                                                   cand[c0 + c], block + c, cap, stored, touched);
    }
  }
}

// The threaded step's first phase (cross_pass, contacts_scalar.cpp) with the vector kernels: pass 1 over a block of the entries, the kernel over the
// kept ones, then per entry what scatter_vector does, stored instead of scattered. 4 001 cross entries
// of 200 152 at 10^5 disks on two threads took 8 % of the contacts' time by the scalar loop.
template <class Law, bool Friction, int Mode>
void cross_pass_vector(const Contacts::Setup& s, const Law& law, const Bodies& b,
                       const std::vector<Wall>& walls, PairList& list, double dt_xi, const int* ks, int nk,
                       OverlapViolation& viol, const Contacts::Scratch& sc, double* out, unsigned char* touched) {
  const simd::PairArrays a = pair_arrays<Mode>(b, list, sc);
  const simd::LawCall L = law_call<Friction>(law, s.mu, dt_xi);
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
                             ? narrow_phase<Law, Friction, Mode, false>(s, law, b, k, walls, list, dt_xi,
                                                                                  nullptr, viol, sc, f)
                             : lane_force<Friction, false>(s, b, list, k, i, j, block + c, cap, viol, f);
      touched[k] = touch;
      double* o = out + 4 * k;
      if (touch) o[0] = f.Fx, o[1] = f.Fy, o[2] = f.tq_i, o[3] = f.tq_j;
    }
  }
}

// The passes of Contacts::Passes, with local copies of the constants (as rows_pass, contacts_scalar.cpp).
template <class Law, bool Friction, int Mode>
void rows_vector(const Contacts::Setup& setup, Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
                 int r0, int r1, OverlapViolation& viol, const Contacts::Scratch& sc, int* cand, const double* stored,
                 const unsigned char* touched) {
  const Contacts::Setup s = setup;
  const Law law = *static_cast<const Law*>(s.law);
  rows_pass_vector<Law, Friction, Mode>(s, law, b, walls, list, dt_xi, r0, r1, viol, sc, cand, stored, touched);
}
template <class Law, bool Friction, int Mode>
void cross_vector(const Contacts::Setup& setup, const Bodies& b, const std::vector<Wall>& walls, PairList& list,
                  double dt_xi, const int* ks, int nk, OverlapViolation& viol, const Contacts::Scratch& sc,
                  double* out, unsigned char* touched) {
  const Contacts::Setup s = setup;
  const Law law = *static_cast<const Law*>(s.law);
  cross_pass_vector<Law, Friction, Mode>(s, law, b, walls, list, dt_xi, ks, nk, viol, sc, out, touched);
}

// Disks and stadia, every law of ContactLaws (polygons: contacts_polygons.cpp).
template <class Law, bool Friction, int Mode>
struct VectorPasses {
  static void set(Contacts::Passes& out) {
    if constexpr (Mode != kPolygons) {
      out.kernel = serial<rows_vector<Law, Friction, Mode>, Mode>;
      out.cross = cross_vector<Law, Friction, Mode>;
      out.rows = rows_vector<Law, Friction, Mode>;
      out.path = "vector";
    }
  }
};

}  // namespace

void vector_passes(int law, bool friction, int mode, Contacts::Passes& out) {
  specialise<VectorPasses>(law, friction, mode, out);
}

}  // namespace exitflow
