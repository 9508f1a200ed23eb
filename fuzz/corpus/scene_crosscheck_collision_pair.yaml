# Box2D cross-check, case c1: head-on collision of two equal disks at relative speed 1 m/s, no gravity
# Closed form: e = exp(-pi gamma_n / sqrt(4 k_n / m_ij - gamma_n^2)), t_c = pi / sqrt(k_n / m_ij - gamma_n^2 / 4), m_ij = m / 2
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 0, v0: .inf}
particles: {density: 1000.0}
integration: {t_end: 1.0}
bodies:
  - {x: -0.5, y: 0, vx: 0.5, diameter: 0.36}
  - {x: 0.5, y: 0, vx: -0.5, diameter: 0.36}
walls: []
