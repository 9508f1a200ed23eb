#include "exitflow/bodies.hpp"

#include <cmath>

namespace exitflow {

Shape shape_from_diameter(double d, double aspect_ratio, bool equal_area) {
  // alpha = (2h + 2r) / (2r)  =>  h = r (alpha - 1).
  const double a1 = aspect_ratio - 1.0;
  double r = 0.5 * d;
  if (equal_area) r = 0.5 * d * std::sqrt(M_PI / (M_PI + 4.0 * a1));  // pi r^2 + 4 r^2 a1 = pi d^2/4
  return {r, r * a1};
}

double area(Shape s) { return M_PI * s.r * s.r + 4.0 * s.r * s.h; }

double moment_of_inertia(Shape s, double rho) {
  // Rectangle 2h x 2r plus two half disks whose centroids sit 4r/(3 pi) beyond the segment ends.
  const double m_rect = rho * 4.0 * s.r * s.h;
  const double i_rect = m_rect * ((2 * s.h) * (2 * s.h) + (2 * s.r) * (2 * s.r)) / 12.0;
  const double m_half = rho * 0.5 * M_PI * s.r * s.r;
  const double c = 4.0 * s.r / (3.0 * M_PI);
  const double i_half_centroid = m_half * s.r * s.r * (0.5 - 16.0 / (9.0 * M_PI * M_PI));
  const double arm = s.h + c;
  return i_rect + 2.0 * (i_half_centroid + m_half * arm * arm);
}

void Bodies::add(Shape s, double density, double px, double py, double angle, bool fixed_rotation) {
  const double mass = density * area(s);
  const double inertia = moment_of_inertia(s, density);
  x.push_back(px);
  y.push_back(py);
  th.push_back(angle);
  vx.push_back(0);
  vy.push_back(0);
  w.push_back(0);
  fx.push_back(0);
  fy.push_back(0);
  tq.push_back(0);
  m.push_back(mass);
  inv_m.push_back(1.0 / mass);
  inv_I.push_back(fixed_rotation ? 0.0 : 1.0 / inertia);
  I.push_back(inertia);
  r.push_back(s.r);
  h.push_back(s.h);
  active.push_back(1);
  exited.push_back(0);
}

Vec2 Bodies::axis(int i) const { return {std::cos(th[i]), std::sin(th[i])}; }

}  // namespace exitflow
