// Stage 2, contacts: narrow phase (geometry.hpp) + contact law (contact_law.hpp, laws/) over the Verlet list.
//
// The loop is specialised once per scene, not branched per pair ("a scene pays only for what it
// uses"): Law is the contact law (contact.law, contact_laws.hpp); Friction = false drops the
// tangential spring and its history; Mode picks the narrow phase:
// kDisks (all skeletons are points: a centre distance), kSegments (disks and stadia: the segment-segment
// test) or kPolygons (any sphero-polygon: closest_skeletons over vertex lists); Record = true (only on
// steps where forces are written or energies measured) also writes one ContactRecord per touching pair.
//
// Two passes over the flat list of entries (i, j) (LAMMPS's habit, see neighbours.hpp): pass 1, the
// broad phase, is one branch-free loop that keeps the entries whose bounding circles overlap (and the
// walls); pass 2 runs the exact narrow phase and the law over the kept entries only and scatters each
// force at once. Whether an entry touches is random, so a single loop with that branch pays a
// mispredicted branch on about every other entry (bench/: disks ~1.3x faster this way).
//
// Threads (contact.threads > 1, OpenMP, one parallel region per step): thread t owns a contiguous
// block of rows (equal numbers of entries). Phase 1: each thread evaluates its cross entries (partner
// in a later thread's rows) and stores their results per entry. Phase 2: each thread starts f_p of
// its own particles from the stored cross entries where p is the partner, in row order, then runs the
// serial loop over its own rows (cross entries read from the store). Every f_p thus receives its
// terms in exactly the serial order: no order-dependent sums, results bit-identical to one thread.
// With particles numbered in space (the bunker's fill) few entries cross; once re-injection has
// scattered the numbering, more do, and phase 1 grows (the work is still split, not repeated).
//
// The paths, one file each (Contacts::path() names the scene's; summary.json and `exitflow show` say
// it): contacts_scalar.cpp, one entry at a time; contacts_vector.cpp, pass 2 of disks and stadia by the
// vector kernels (contacts_simd.hpp) with contact.simd; contacts_polygons.cpp, the polygons' segment
// tests by the same kernels; contacts_threads.cpp, the threaded step over the scene's path. What one
// entry costs in every path (pass 1's test, the narrow phase, the law, the scatter) is in
// src/contacts_entry.hpp; the choice of law, mode and path in contacts.cpp.
#pragma once

#include <memory>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/contact_law.hpp"
#include "exitflow/contact_laws.hpp"
#include "exitflow/contact_record.hpp"
#include "exitflow/neighbours.hpp"

namespace exitflow {

enum ContactMode { kDisks = 0, kSegments = 1, kPolygons = 2 };

struct OverlapViolation {
  bool found = false;
  int i = -1, j = 0;
  double ratio = 0;  // delta / smaller radius
};

class Contacts {
 public:
  // `b` decides the narrow phase (kDisks, kSegments or kPolygons, below) once for the scene; `walls`,
  // with their own friction (obstacles), whether the contacts need their tangential springs.
  Contacts(const ContactParams& p, double max_overlap, const Bodies& b, const std::vector<Wall>& walls = {});
  int threads() const { return threads_; }
  bool friction() const { return friction_; }
  const ContactLaw& law() const { return *law_; }
  // The loops the scene's steps run: "scalar", "vector" (the vector kernels of disks and stadia) or
  // "polygons" (the polygons' segment tests by vector); steps that record their contacts run "scalar".
  const char* path() const { return passes_.path; }

  // Sets f and tq of every body to the sum of its contact forces and torques. `dt_xi` is the time
  // increment of the tangential springs (dt; 0 for an evaluation that must not advance them).
  // `records`, when given, receives every touching contact.
  void compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
               std::vector<ContactRecord>* records);
  const OverlapViolation& violation() const { return violation_; }

  struct Setup {
    const ContactLaw* law;  // the concrete law of the kernels (they cast it back)
    double mu, mu_wall, max_overlap;
    int stride;  // vertex slots per body in the kPolygons scratch
    bool simd;   // contact.simd: the vector kernels of contacts_simd.hpp where the scene has them
  };
  // Per-step scratch: the kept entries of pass 1, and the bodies' world-frame shapes.
  struct Scratch {
    std::vector<int> cand;       // kept list entries (pass 1)
    std::vector<Vec2> axis;      // kSegments: half axis h (cos th, sin th) per body
    std::vector<double> sin_th, cos_th;  // kSegments: sin th and cos th per body (sin_cos, trig.hpp)
    std::vector<double> inv_h2;  // kSegments: 1 / h^2 per body (0 for a disk), set once by the constructor
    std::vector<Vec2> vertices;  // kPolygons: `stride` skeleton vertices per body
    std::vector<double> circles;    // kPolygons: per body, its edges' circles: `stride` middles x, y, half lengths
    std::vector<double> edge_ends;  // kPolygons: per body, `stride` edges (x0, y0, x1, y1), then one per wall: the vector kernel's input
    std::vector<Vec2> wall_ends;      // kPolygons: each wall's two ends
    std::vector<double> wall_circles;  // kPolygons: each wall's circle (middle x, y, half length)
    std::vector<double> wall_data;     // kDisks: each wall as simd::wall_forces reads it (kWallFields values)
  };

  using Kernel = void (*)(const Setup&, Bodies&, const std::vector<Wall>&, PairList&, double,
                          std::vector<ContactRecord>*, OverlapViolation&, Scratch&);
  using CrossPass = void (*)(const Setup&, const Bodies&, const std::vector<Wall>&, PairList&, double, const int*,
                             int, OverlapViolation&, const Scratch&, double*, unsigned char*);
  using RowsPass = void (*)(const Setup&, Bodies&, const std::vector<Wall>&, PairList&, double, int, int,
                            OverlapViolation&, const Scratch&, int*, const double*, const unsigned char*);
  // The loops of the scene's path, specialised for its law, friction and narrow phase: the serial step
  // (kernel; kernel_record, which records every contact, is always the scalar loop's) and the two
  // phases of the threaded step (cross, rows).
  struct Passes {
    Kernel kernel, kernel_record;
    CrossPass cross;
    RowsPass rows;
    const char* path;  // "scalar" (contacts_scalar.cpp), "vector" (contacts_vector.cpp) or "polygons"
  };

 private:
  void compute_threaded(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi);
  void rebalance();
  std::unique_ptr<ContactLaw> law_;
  Setup setup_;
  bool friction_;
  int mode_;
  int threads_;
  Passes passes_;
  // Threaded path (list version `tversion_`): the rows of each thread (cut_), the cross entries
  // (partner in a later thread's rows), their stored results (Fx, Fy, torque on i, torque on j) and
  // touched flags, and their index by partner (tstart_, tentry_).
  std::vector<int> cut_;
  // Each thread's share of the rows' estimated work (share_[t], share_[t+1]), and its seconds in its own
  // rows since the cut was last made (busy_), from which rebalance() sets the next shares.
  std::vector<double> share_, busy_;
  std::vector<int> cross_;
  std::vector<double> pair_f_;
  std::vector<unsigned char> touched_;
  std::vector<int> tstart_, tentry_;
  std::vector<long> work_;  // the rows' estimated work, summed (kept between builds: no allocation per build)
  std::vector<int> fill_;   // scratch of the index by partner
  std::vector<OverlapViolation> thread_violations_;  // two per thread: cross entries, own rows
  long tversion_ = -1;
  OverlapViolation violation_;
  Scratch scratch_;
};

}  // namespace exitflow
