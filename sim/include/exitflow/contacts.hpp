// Stage 2, contacts: narrow phase (geometry.hpp) + contact law (contact_law.hpp) over the Verlet list.
//
// The loop is specialised once per scene, not branched per pair ("a scene pays only for what it
// uses"): Friction = false drops the tangential spring and its history; Mode picks the narrow phase:
// kDisks (all skeletons are points: a centre distance), kSegments (disks and stadia: the segment-segment
// test) or kPolygons (any sphero-polygon: closest_skeletons over vertex lists); Record = true (only on
// steps where forces are written or energies measured) also writes one ContactRecord per touching pair.
//
// Performance (issue 6; measured with bench/ and callgrind): body i's state is read once per row of the
// list and its force is summed in registers, stored once per row (same order of additions, so
// bit-identical). The narrow phase for stadia is the branch-light vertex-edge test of geometry.hpp.
//
// Threads (contact.threads > 1): the loop is split in two passes, each over contiguous ranges on
// std::threads. Pass 1 (over rows) evaluates every pair once and stores its force and both torques
// per list entry; pass 2 (over particles) sums them into f_p in exactly the serial order: first the
// entries where p is the partner j, by increasing row (a transposed index, rebuilt with the list),
// then row p's own entries. No order-dependent sums, so results are bit-identical to one thread.
#pragma once

#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/contact_law.hpp"
#include "exitflow/neighbours.hpp"

namespace exitflow {

enum ContactMode { kDisks = 0, kSegments = 1, kPolygons = 2 };

struct ContactRecord {
  int i, j;        // bodies; j < 0 is the wall -1 - j
  double cx, cy;   // m, contact point
  double nx, ny;   // unit normal from j to i
  double fn, ft;   // N, normal (> 0 repels) and tangential force on i
  double delta;    // m, overlap
  double xi;       // m, tangential spring
};

struct OverlapViolation {
  bool found = false;
  int i = -1, j = 0;
  double ratio = 0;  // delta / smaller radius
};

class Contacts {
 public:
  // `b` decides the narrow phase (kDisks, kSegments or kPolygons, below) once for the scene.
  Contacts(const ContactParams& p, double max_overlap, const Bodies& b);
  int threads() const { return threads_; }
  bool friction() const { return friction_; }

  // Sets f and tq of every body to the sum of its contact forces and torques. `dt_xi` is the time
  // increment of the tangential springs (dt; 0 for an evaluation that must not advance them).
  // `records`, when given, receives every touching contact.
  void compute(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi,
               std::vector<ContactRecord>* records);
  const OverlapViolation& violation() const { return violation_; }

  struct Setup {
    ContactLaw law;
    double mu, mu_wall, max_overlap;
    int stride;  // vertex slots per body in the kPolygons scratch
  };

 public:
  using Kernel = void (*)(const Setup&, Bodies&, const std::vector<Wall>&, PairList&, double,
                          std::vector<ContactRecord>*, OverlapViolation&, std::vector<double>&);
  using PairPass = void (*)(const Setup&, const Bodies&, const std::vector<Wall>&, PairList&, double, int, int,
                            OverlapViolation&, const std::vector<double>&, double*, unsigned char*);
 private:
  void compute_threaded(Bodies& b, const std::vector<Wall>& walls, PairList& list, double dt_xi);
  Setup setup_;
  bool friction_;
  int mode_;
  int threads_;
  Kernel kernel_, kernel_record_;
  PairPass pass_;
  // Threaded path: per-entry results (Fx, Fy, torque on i, torque on j), touched flags, and the
  // transposed index (entries whose partner is p, by increasing row) of list version `tversion_`.
  std::vector<double> pair_f_;
  std::vector<unsigned char> touched_;
  std::vector<int> tstart_, tentry_;
  long tversion_ = -1;
  OverlapViolation violation_;
  std::vector<double> axis_;  // scratch: stadium axes or polygon vertices (contacts.cpp, compute_axes)
};

}  // namespace exitflow
