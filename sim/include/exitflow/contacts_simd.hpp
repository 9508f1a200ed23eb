// Vector kernels of pass 2 of the contacts (contacts_vector.cpp) for disks and stadia, with any law
// of ContactLaws (contact_laws.hpp: each law's force, written once over the value type, is compiled
// here for vectors): the narrow phase and the law over the entries pass 1 kept; the segment tests of
// polygons' edge pairs (contacts_polygons.cpp); and the closest points of stadium pairs for the forces
// at a distance (distance_forces.cpp). One binary runs on
// any x86-64: Google Highway compiles contacts_simd.cpp once per instruction set (SSE4, AVX2, AVX-512,
// ...) and calls the best the CPU has, chosen at run time.
//
// Bit-identical to the scalar loops: each lane does the scalar path's operations in its order
// (products grouped the same way, the same comparisons, sqrt and division correctly rounded in both),
// the build forbids fused multiply-adds (-ffp-contract=off), and contacts_vector.cpp still scatters the
// forces one pair at a time in list order. What the vectors do not cover is marked and left to the
// scalar code: walls of stadia, and for stadia a disk among them, crossing or (nearly) parallel segments.
// Test: tests/test_simd.cpp runs scenes with contact.simd on (on every instruction set the CPU has)
// and off and compares the trajectory hashes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exitflow/contact_law.hpp"
#include "exitflow/geometry.hpp"

namespace exitflow::simd {

// What the kernels read: the bodies (SoA), their half axes for stadia, the list's entries.
struct PairArrays {
  const double *x, *y, *vx, *vy, *w, *r;
  const double* axis;  // stadia: the half axis (x, y) of each body, interleaved; null: disks only
  const int *li, *lj;  // list entries (i, j); j < 0 is a wall
  const double* m_ij;  // reduced mass per entry
};

// The law of the pairs of one call: the law, of the type at `index` in ContactLaws (contact_laws.hpp),
// the Coulomb mu of these pairs (the bodies', or the walls' for wall_forces), the springs' time
// increment, and whether the scene keeps springs (friction).
struct LawCall {
  int index;
  const ContactLaw* law;
  double mu, dt_xi;
  bool friction;
};

// Pass 2's arithmetic for the kept entries cand[0, n), each as a pair of two bodies (wall entries give
// values the caller ignores). Per entry c, out[q cap + c] holds, for q =
//   0: the overlap delta (<= 0: not touching);
//   1, 2: the force (x, y) on i; 3: the torque on i; 4: the torque subtracted from j;
//   5: with friction, the tangential spring xi after the step (list.xi itself is only read);
//   6: stadia only, 1 where the lane is left to the scalar narrow phase (its other values are void).
constexpr int kOutputs = 7;
void pair_forces(const LawCall& law, const PairArrays& a, const double* xi, const int* cand, int n, double* out,
                 int cap);

// The disk-wall entries cand[0, n) of enabled walls (list.j = -1 - w): closest_point_segment of the
// disk's centre, touch() and law() with the wall at rest, as narrow_phase does them, with law.mu the
// walls' friction. `walls` holds kWallFields values per wall w at walls[kWallFields w]: its end a (x, y),
// d = b - a (x, y), |d|^2 and its radius (the rest padding). Per entry c, out[q cap + c] holds q = 0:
// delta (<= 0: not touching); 1, 2: the force on i; 3: the torque on i; 5: with friction, the spring
// after the step.
constexpr int kWallFields = 8;
void wall_forces(const LawCall& law, const PairArrays& a, const double* walls, const double* xi, const int* cand,
                 int n, double* out, int cap);

// The closest points of two stadia's skeletons for the forces at a distance (distance_forces.cpp):
// closest_segment_segment(v[2 i], v[2 i + 1], v[2 j], v[2 j + 1]) of the bodies i = li[k], j = lj[k]
// of the entries k = cand[0, n), with v the skeleton vertices (x, y), two per body. Per entry c,
// out[q cap + c] holds, for q = 0, 1: pa; 2, 3: pb; 4, 5: the normal; 6: the distance; 7: 1 where the
// lane is left to the scalar closest_segment_segment (crossing or (nearly) parallel segments, a
// point), its other values void.
constexpr int kSegmentOutputs = 8;
void segment_pairs(const double* vertices, const int* li, const int* lj, const int* cand, int n, double* out, int cap);
// Lane o = out + c of segment_pairs' output: false where it is left to the scalar
// closest_segment_segment (or not finite), else true with its closest points written into `cl`.
inline bool lane_closest(const double* o, int cap, Closest& cl) {
  if (o[7 * cap] != 0 || !(o[6 * cap] < 1e300)) return false;
  cl.pa = {o[0], o[cap]};
  cl.pb = {o[2 * cap], o[3 * cap]};
  cl.normal = {o[4 * cap], o[5 * cap]};
  cl.distance = o[6 * cap];
  return true;
}
// 0, 1, ..., kLanes - 1: the `cand` of pairs whose li, lj are already in lane order.
constexpr int kLanes = 1024;
const int* lanes();

// The instruction set the kernels run on ("AVX3" is AVX-512), and every one the CPU and the build have.
std::string target();
std::vector<std::int64_t> targets();
// Restricts the kernels to `target` (one of targets()); 0 lifts the restriction. For tests.
void force_target(std::int64_t target);
const char* target_name(std::int64_t target);

}  // namespace exitflow::simd
