// Particles (struct of arrays) and walls.
//
// Hot data, touched every step, lives in flat arrays indexed by particle index i (Box2D's
// b2BodyState habit): positions, velocities, forces, inverse masses, shape. Everything else
// (ids for output, flags) sits beside them. Indices, never pointers.
//
// Index and id. A body's index i is where it is stored; its id is its number in the scene (the order of
// `add`, the lattice's filling order) and is what every output, exit event and error message names. The
// two are the same unless the scene renumbers the bodies by cell (contact.sort_every, neighbours.hpp):
// then `permute` moves every array, id included, and the outputs write their rows in id order.
#pragma once

#include <cstdint>
#include <vector>

#include "exitflow/geometry.hpp"

namespace exitflow {

// Shape of a sphero-polygon: a skeleton swept by a disk of radius r. sides = 0: the skeleton is a
// segment of half-length h (h = 0: a disk, else a stadium); sides >= 3: a regular polygon of
// circumradius h whose first vertex points along the body's orientation. In both cases h is the
// largest distance of a skeleton point from the centre, so h + r is the bounding radius.
struct Shape {
  double r = 0;   // m, sweeping radius
  double h = 0;   // m, skeleton half-length (segment) or circumradius (polygon)
  int sides = 0;  // 0 (disk, stadium) or >= 3 (polygon)
};

// Aspect ratio alpha = (L + 2r) / (2r) and the size rule of params.hpp:
// equal_area: area pi r^2 + 4 r h equals pi d^2 / 4; equal_width: 2r = d.
Shape shape_from_diameter(double d, double aspect_ratio, bool equal_area);
// A regular sphero-polygon with `sides` sides and rounding = r / (h + r) in (0, 1], of the area of a
// disk of diameter d (equal_area) or of bounding diameter d (equal_width).
Shape polygon_from_diameter(double d, int sides, double rounding, bool equal_area);
// Skeleton vertices of body i in world coordinates: 1 (disk), 2 (stadium) or `sides` points.
int skeleton_vertices(Shape s, double x, double y, double th, Vec2* out);
double area(Shape s);                                 // m^2
double moment_of_inertia(Shape s, double density);    // kg m^2 about the centre, exact
inline double bounding_radius(Shape s) { return s.h + s.r; }

struct Bodies {
  // Hot: per-step state (8 bytes each).
  std::vector<double> x, y, th;    // m, m, rad
  std::vector<double> vx, vy, w;   // m/s, m/s, rad/s
  std::vector<double> fx, fy, tq;  // N, N, N m (accumulated each step)
  std::vector<double> m, inv_m, inv_I;  // kg, 1/kg, 1/(kg m^2) (0 = fixed rotation)
  std::vector<double> r, h;        // m: shape (see Shape)
  std::vector<int> sides;          // shape (see Shape)
  std::vector<std::uint8_t> active;  // 0 = parked (left the bunker, waiting for re-injection)
  std::vector<std::uint8_t> exited;  // 1 = crossed the exit line, counted once
  // Cold.
  std::vector<double> I;  // kg m^2, moment of inertia (kept for energies)
  std::vector<int> id;    // the body's number in the scene (see above); id[i] = i until a renumbering

  int size() const { return static_cast<int>(x.size()); }
  void add(Shape s, double density, double px, double py, double angle, bool fixed_rotation);
  Shape shape(int i) const { return {r[i], h[i], sides[i]}; }
  // Skeleton vertices of body i (what skeleton_vertices writes): 1 (disk), 2 (stadium) or `sides`.
  int vertex_count(int i) const { return sides[i] >= 3 ? sides[i] : (h[i] > 0 ? 2 : 1); }
  // The indices in id order: what outputs run over, so that their rows do not depend on the storage.
  std::vector<int> by_id() const;
};

// f(array) for every per-body array of b (Bodies or const Bodies), in the checkpoint's order: the
// doubles x .. I, then sides, active, exited and id. What renumbers, saves or loads the bodies runs over
// this one list, so a new array is added here once.
template <class B, class F>
void for_each_array(B& b, F&& f) {
  for (auto* v : {&b.x, &b.y, &b.th, &b.vx, &b.vy, &b.w, &b.fx, &b.fy, &b.tq, &b.m, &b.inv_m, &b.inv_I, &b.r, &b.h, &b.I})
    f(*v);
  f(b.sides);
  f(b.active);
  f(b.exited);
  f(b.id);
}

// Renumbering: the body stored at order[k] moves to index k, in every array (id included). `order` is a
// permutation of 0..size-1.
void permute(Bodies& b, const std::vector<int>& order);
// The same move for one per-body array of a stage's own state (the integrator's, ...).
template <class T>
void permute(std::vector<T>& v, const std::vector<int>& order) {
  std::vector<T> out(v.size());
  for (size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

struct Wall {
  Vec2 a, b;          // m, end points of the skeleton segment (a = b: a disk)
  double r = 0;       // m, rounding radius
  bool enabled = true;  // the bunker's lid is disabled when the exit opens
  double mu = -1;     // its own Coulomb friction (an obstacle's mu); < 0: contact.mu_wall
  // An edge of a polygon obstacle (obstacles.hpp): the walls of the edges before and after it, else -1.
  // Its edges share their corners, so a body near a corner would touch two of them: a body touches such
  // an edge only where it is the polygon's closest edge (contacts_entry.hpp, edge_owns), so that the
  // polygon gives one contact, as a sphero-polygon body does, and one social repulsion.
  int prev = -1, next = -1;
  // What the vector kernel of disks against walls takes (simd::wall_forces): the walls' friction, no edge.
  bool plain() const { return mu < 0 && next < 0; }
};

// Whether an edge of a polygon obstacle, at skeleton distance d from a body, is the polygon's closest
// edge to it, the edges before and after it at d_prev and d_next: of two edges equally close (a shared
// corner) the later one. Around a convex polygon exactly one edge wins (the closest; with ties, the last
// of them), the distances compared bit for bit as they are computed.
inline bool edge_owns(double d, double d_prev, double d_next) { return d < d_next && d <= d_prev; }

}  // namespace exitflow
