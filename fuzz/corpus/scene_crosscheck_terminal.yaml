# Box2D cross-check, case d: a disk falls from rest under gravity g and drag gamma = g / v0
# Closed form: v(t) = v0 (1 - exp(-t / tau)), tau = 1 / gamma = v0 / g; terminal speed v0
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: explicit
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {density: 1000.0}
integration: {t_end: 60.0}
bodies:
  - {x: 0, y: 0, diameter: 0.36}
walls: []
