#include "exitflow/bodies.hpp"

#include <cmath>
#include <vector>

#include "exitflow/trig.hpp"

namespace exitflow {

Shape shape_from_diameter(double d, double aspect_ratio, bool equal_area) {
  // alpha = (2h + 2r) / (2r)  =>  h = r (alpha - 1).
  const double a1 = aspect_ratio - 1.0;
  double r = 0.5 * d;
  if (equal_area) r = 0.5 * d * std::sqrt(M_PI / (M_PI + 4.0 * a1));  // pi r^2 + 4 r^2 a1 = pi d^2/4
  return {r, r * a1};
}

Shape polygon_from_diameter(double d, int sides, double rounding, bool equal_area) {
  const Shape unit{rounding, 1.0 - rounding, sides};  // bounding radius 1
  const double scale = equal_area ? std::sqrt(M_PI * d * d / 4.0 / area(unit)) : 0.5 * d;
  return {scale * unit.r, scale * unit.h, sides};
}

namespace {
// The angle of vertex k of a regular n-gon from its first, 2 pi k / n, for n <= 64 (what scene.cpp
// allows): computed once, by the expression skeleton_vertices used per vertex (the same bits, without a
// division per vertex and step).
const double* vertex_angles(int n) {
  static const std::vector<double> table = [] {
    std::vector<double> t(65 * 64, 0.0);
    for (int m = 3; m <= 64; ++m)
      for (int k = 0; k < m; ++k) t[64 * m + k] = 2 * M_PI * k / m;
    return t;
  }();
  return &table[64 * n];
}
}  // namespace

int skeleton_vertices(Shape s, double x, double y, double th, Vec2* out) {
  if (s.sides >= 3) {
    const double* angle = s.sides <= 64 ? vertex_angles(s.sides) : nullptr;
    for (int k = 0; k < s.sides; ++k) {
      const double a = th + (angle ? angle[k] : 2 * M_PI * k / s.sides);
      out[k] = {x + s.h * std::cos(a), y + s.h * std::sin(a)};
    }
    return s.sides;
  }
  if (s.h == 0) {
    out[0] = {x, y};
    return 1;
  }
  double sn, cs;
  sin_cos(1, &th, &sn, &cs);  // as the contacts' axes (trig.hpp)
  const double ex = s.h * cs, ey = s.h * sn;
  out[0] = {x - ex, y - ey};
  out[1] = {x + ex, y + ey};
  return 2;
}

namespace {
// Regular polygon of circumradius h with n sides: area, perimeter, and the polar moment of the
// polygon itself about its centre (n triangles (0, v_k, v_k+1): m (|a|^2 + |b|^2 + a.b) / 6).
double polygon_area(int n, double h) { return 0.5 * n * h * h * std::sin(2 * M_PI / n); }
double polygon_side(int n, double h) { return 2 * h * std::sin(M_PI / n); }
}  // namespace

double area(Shape s) {
  if (s.sides >= 3) return polygon_area(s.sides, s.h) + s.sides * polygon_side(s.sides, s.h) * s.r + M_PI * s.r * s.r;
  return M_PI * s.r * s.r + 4.0 * s.r * s.h;
}

double moment_of_inertia(Shape s, double rho) {
  if (s.sides >= 3) {
    // Polygon + one rectangle (side x r) outside each side + one circular sector (angle 2 pi / n,
    // radius r) at each vertex: together exactly the sphero-polygon.
    const int n = s.sides;
    const double h = s.h, r = s.r, L = polygon_side(n, h), apothem = h * std::cos(M_PI / n);
    const double tri = rho * 0.5 * h * h * std::sin(2 * M_PI / n);
    const double i_poly = n * tri * (2 * h * h + h * h * std::cos(2 * M_PI / n)) / 6.0;
    const double m_rect = rho * L * r, arm_rect = apothem + 0.5 * r;
    const double i_rect = n * (m_rect * (L * L + r * r) / 12.0 + m_rect * arm_rect * arm_rect);
    const double phi = 2 * M_PI / n, m_sec = rho * 0.5 * phi * r * r;
    const double d = 4.0 * r * std::sin(0.5 * phi) / (3.0 * phi);  // sector centroid from its apex
    const double i_sec_apex = rho * phi * r * r * r * r / 4.0;
    // the sector's bisector points radially outward from the vertex at distance h from the centre
    const double i_sec = n * (i_sec_apex - m_sec * d * d + m_sec * (h + d) * (h + d));
    return i_poly + i_rect + i_sec;
  }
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
  sides.push_back(s.sides);
  active.push_back(1);
  exited.push_back(0);
  id.push_back(static_cast<int>(id.size()));
}

std::vector<int> Bodies::by_id() const {
  std::vector<int> index(id.size());
  for (int i = 0; i < static_cast<int>(id.size()); ++i) index[id[i]] = i;
  return index;
}

void permute(Bodies& b, const std::vector<int>& order) {
  for_each_array(b, [&order](auto& v) { permute(v, order); });
}

}  // namespace exitflow
