// Stage 2, contacts: the scalar path, one entry at a time (contacts.hpp). It runs every scene with
// contact.simd = false, every step that records its contacts (forces written, energies measured),
// and the entries the vector paths leave to it (contacts_vector.cpp, contacts_polygons.cpp).
#include "contacts_entry.hpp"

namespace exitflow {
namespace {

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

// Threaded path, first phase: the entries `ks` whose partner lies in a later thread's rows; each
// result (force on i, torques on i and j) is stored per entry.
template <class Law, bool Friction, int Mode>
void cross_pass(const Contacts::Setup& setup, const Bodies& b, const std::vector<Wall>& walls, PairList& list,
                double dt_xi, const int* ks, int nk, OverlapViolation& viol, const Contacts::Scratch& sc,
                double* out, unsigned char* touched) {
  const Contacts::Setup s = setup;  // local copies, as in rows_pass
  const Law law = *static_cast<const Law*>(s.law);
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

template <class Law, bool Friction, int Mode>
struct ScalarPasses {
  static void set(Contacts::Passes& out) {
    out.kernel = kernel<Law, Friction, Mode, false>;
    out.kernel_record = kernel<Law, Friction, Mode, true>;
    out.cross = cross_pass<Law, Friction, Mode>;
    out.rows = rows_pass_plain<Law, Friction, Mode>;
    out.path = "scalar";
  }
};

}  // namespace

void scalar_passes(int law, bool friction, int mode, Contacts::Passes& out) {
  specialise<ScalarPasses>(law, friction, mode, out);
}

}  // namespace exitflow
