# Box2D cross-check, case b1: free disk on a 30 deg incline, tan(theta) < 3 mu: it rolls without slip
# Closed form: a = (2/3) g sin(theta), alpha = a / r
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: .inf}
particles: {density: 1000.0}
# Incline of 30 deg through the origin, down to the right; the disk (d = 0.36 m) touches it at rest.
integration: {t_end: 4.0}
bodies:
  - {x: 0.09, y: 0.155884572681, diameter: 0.36, fixed_rotation: false}
walls:
  - {x1: -5.19615242271, y1: 3, x2: 5.19615242271, y2: -3}
