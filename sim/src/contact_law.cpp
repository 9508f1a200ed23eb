#include "exitflow/contact_law.hpp"

namespace exitflow {

Collision collision_closed_form(double k_n, double gamma_n, double m_ij) {
  Collision c;
  c.omega0 = std::sqrt(k_n / m_ij);
  const double wd2 = k_n / m_ij - 0.25 * gamma_n * gamma_n;
  c.omega_d = wd2 > 0 ? std::sqrt(wd2) : 0.0;
  c.t_c = M_PI / (c.omega_d > 0 ? c.omega_d : c.omega0);
  c.restitution = c.omega_d > 0 ? std::exp(-0.5 * gamma_n * M_PI / c.omega_d) : 0.0;
  return c;
}

Collision collision_closed_form_clamped(double k_n, double gamma_n, double m_ij) {
  // delta(t) = (v/w_d) e^{-b t} sin(w_d t), b = gamma_n/2. F_n = 0 when
  // sin(phi) (w0^2 - 2 b^2)/w_d + 2 b cos(phi) = 0, phi = w_d t in (0, pi).
  Collision c = collision_closed_form(k_n, gamma_n, m_ij);
  if (c.omega_d <= 0) return c;
  const double b = 0.5 * gamma_n;
  const double A = (c.omega0 * c.omega0 - 2 * b * b) / c.omega_d, B = 2 * b;
  const double phi = std::atan2(B, -A);
  c.t_c = phi / c.omega_d;
  c.restitution = -std::exp(-b * c.t_c) * (std::cos(phi) - (b / c.omega_d) * std::sin(phi));
  return c;
}

}  // namespace exitflow
