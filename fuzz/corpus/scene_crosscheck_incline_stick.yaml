# Box2D cross-check, case a1: fixed-rotation disk on a 10 deg incline, tan(theta) < mu: it sticks
# Closed form: a = 0
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: .inf}
particles: {density: 1000.0}
# Incline of 10 deg through the origin, down to the right; the disk (d = 0.36 m) touches it at rest.
integration: {t_end: 4.0}
bodies:
  - {x: 0.03125667198, y: 0.177265395542, diameter: 0.36, fixed_rotation: true}
walls:
  - {x1: -5.90884651807, y1: 1.041889066, x2: 5.90884651807, y2: -1.041889066}
