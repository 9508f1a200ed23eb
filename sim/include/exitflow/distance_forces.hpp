// Stage 3, forces at a distance: forces between bodies that need not touch (social repulsion, ...),
// and between a body and a wall.
//
// Each kind declares its range: the surface gap beyond which it is zero. World grows the neighbour
// list's cut-off by the largest range of the scene's kinds (Neighbours' `extra_range`), so no pair
// within range is ever missed: a pair in the list stays in it until some body has moved skin/2, and a
// pair not in it was farther than R_i + R_j + range + skin apart at the last build
// (tests/test_distance_forces.cpp places pairs just inside and just outside the range, across rebuilds).
// A scene that names no kind (Params::forces empty) pays nothing: World does not call this stage and
// the cut-off is unchanged.
//
// Geometry, as the contacts' narrow phase: the closest points of the two skeletons (closest_skeletons:
// disks, stadia and polygons alike) give the surface gap s = distance - r_i - r_j (< 0 when they
// overlap) and the unit normal n from j to i. The force on i acts at i's surface point facing j
// (pa - r_i n), the force on j at j's (pb + r_j n): stadia and polygons feel a torque, disks none.
// Cost: the entries are screened first (bounding circles; for a stadium i the distance from its
// skeleton to j's centre, less h_j); in scenes of disks and stadia (contact.simd), the closest points
// of the stadium pairs left come from the vector kernels (contacts_simd.hpp) by blocks of 256, and
// every pair's force is then added in list order, as the scalar loop adds it: the same bits.
//
// A new kind: a class deriving from DistanceForce in distance_forces.cpp, its parameters in
// params.hpp (a struct of its own with its keys(), a member of Params and its section in
// Params::keys), one line in distance_forces(), and a closed-form test (docs/extending.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/driving.hpp"
#include "exitflow/neighbours.hpp"
#include "exitflow/params.hpp"
#include "exitflow/registry.hpp"

namespace exitflow {

// One pair at a distance, seen from body i.
struct Gap {
  int i, j;  // bodies; j < 0 is the wall -1 - j
  double s;  // m, surface gap (< 0: overlapping)
  Vec2 n;    // unit normal from j to i
};

class DistanceForce {
 public:
  virtual ~DistanceForce() = default;
  virtual double range() const = 0;  // m: no force at s >= range
  virtual bool walls() const = 0;    // acts between a body and a wall too
  // Force on i from j (N). For a pair of bodies a symmetric kind is called once and j receives the
  // opposite force; otherwise it is called again for j (i and j swapped, n reversed).
  virtual Vec2 on_i(const Gap& g, const Bodies& b, const std::vector<Vec2>& desired) const = 0;
  virtual bool symmetric() const = 0;
  // Reads `desired` (the desired direction of every body, from the model; filled only when some kind asks).
  virtual bool needs_direction() const { return false; }
};

// A kind of the registry: its factory from the scene's parameters.
struct DistanceForceKind {
  std::unique_ptr<DistanceForce> (*make)(const Params& p);
};
const Registry<DistanceForceKind>& distance_forces();  // social, ... (distance_forces.cpp)

class DistanceForces {
 public:
  // The kinds named in p.forces.
  DistanceForces(const Params& p, const Bodies& b);
  // The largest range of the kinds p.forces names (m; 0 when none): the neighbour list's extra cut-off.
  static double range_of(const Params& p);
  bool empty() const { return kinds_.empty(); }
  double range() const { return range_; }  // m, the largest range of the kinds (0 when none)
  // Adds the forces and torques of every pair within range to f and tq.
  void compute(Bodies& b, const std::vector<Wall>& walls, const PairList& list, const Drive& drive,
               const Model& model);

 private:
  std::vector<std::unique_ptr<DistanceForce>> kinds_;
  struct Kind {
    double range;
    bool walls, symmetric;
  };
  std::vector<Kind> info_;  // each kind's constants, read once (not through a virtual call per pair)
  double range_ = 0;
  bool walls_ = false, direction_ = false;
  bool shapes_ = false;        // some body is not a disk: skeleton vertices are needed
  int stride_ = 2;             // vertex slots per body
  std::vector<Vec2> vertices_;  // world-frame skeleton vertices, stride_ per body (the vector path: then
                                // the walls' ends, two per wall)
  std::vector<Vec2> desired_;   // desired directions (when a kind needs them)
  bool simd_ = true;            // contact.simd: stadium pairs' closest points by the vector kernels
  // A block's entries within reach, in list order, written in place by screen(): the closest points
  // of an entry of kind 1 (disks, and walls against disks; the pairs of kinds 2 and 3, a stadium
  // against a stadium or a wall, get theirs from the kernels or the scalar code). Copying a whole
  // Closest per entry into a vector of structs, as before, cost a failed store-to-load forwarding per
  // entry: about 10 % of a social room's step.
  std::vector<Closest> screened_cl_;

  int screen(const Bodies& b, const std::vector<Wall>& walls, const PairList& list, int k, Closest& cl) const;
  Closest segment_test(const std::vector<Wall>& walls, const PairList& list, int k) const;
  // The skeleton distance of body i from wall w, as screen() and segment_test() compute it (edge_owns).
  double wall_distance(const Bodies& b, int i, const Wall& w) const;
  void apply_pair(Bodies& b, const PairList& list, int k, const Closest& cl, const std::vector<Wall>& walls);
};

}  // namespace exitflow
