# Box2D cross-check, case b2: free disk on a 50 deg incline, tan(theta) > 3 mu: it rolls and slips
# Closed form: a = g (sin(theta) - mu cos(theta)), alpha = 2 mu g cos(theta) / r
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: .inf}
particles: {density: 1000.0}
# Incline of 50 deg through the origin, down to the right; the disk (d = 0.36 m) touches it at rest.
integration: {t_end: 4.0}
bodies:
  - {x: 0.137887999761, y: 0.115701769744, diameter: 0.36, fixed_rotation: false}
walls:
  - {x1: -3.85672565812, y1: 4.59626665871, x2: 3.85672565812, y2: -4.59626665871}
