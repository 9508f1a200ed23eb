// Particles (struct of arrays) and walls.
//
// Hot data, touched every step, lives in flat arrays indexed by particle index i (Box2D's
// b2BodyState habit): positions, velocities, forces, inverse masses, shape. Everything else
// (ids for output, flags) sits beside them. Indices, never pointers.
#pragma once

#include <cstdint>
#include <vector>

#include "exitflow/geometry.hpp"

namespace exitflow {

// Shape of a sphero-segment: a segment of half-length h (0 for a disk) swept by a disk of radius r.
struct Shape {
  double r = 0;  // m, sweeping radius
  double h = 0;  // m, skeleton half-length; the skeleton length is L = 2h
};

// Aspect ratio alpha = (L + 2r) / (2r) and the size rule of params.hpp:
// equal_area: area pi r^2 + 4 r h equals pi d^2 / 4; equal_width: 2r = d.
Shape shape_from_diameter(double d, double aspect_ratio, bool equal_area);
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
  std::vector<std::uint8_t> active;  // 0 = parked (left the bunker, waiting for re-injection)
  std::vector<std::uint8_t> exited;  // 1 = crossed the exit line, counted once
  // Cold.
  std::vector<double> I;  // kg m^2, moment of inertia (kept for energies)

  int size() const { return static_cast<int>(x.size()); }
  void add(Shape s, double density, double px, double py, double angle, bool fixed_rotation);
  Vec2 axis(int i) const;  // unit vector along the skeleton
};

struct Wall {
  Vec2 a, b;          // m, end points of the skeleton segment
  double r = 0;       // m, rounding radius
  bool enabled = true;  // the bunker's lid is disabled when the exit opens
};

}  // namespace exitflow
