# Box2D cross-check, case c2: a disk hits a wall head on at 1 m/s, no gravity
# Closed form: as c1 with m_ij = m (the wall does not move)
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 0, v0: .inf}
particles: {density: 1000.0}
integration: {t_end: 1.0}
bodies:
  - {x: 0.5, y: 0, vx: -1.0, diameter: 0.36}
walls:
  - {x1: 0, y1: -1, x2: 0, y2: 1}
