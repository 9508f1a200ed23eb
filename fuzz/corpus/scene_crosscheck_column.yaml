# Box2D cross-check, case e: a settled column of 60 disks (d = 0.36 m) in a closed box 1.5 m wide,
# frictional walls. Closed form: the walls (floor + sides) carry the weight N m g; the floor alone
# carries less when the side walls' friction screens it (Janssen).
# Every key and its unit: sim/include/exitflow/params.hpp. Run by `exitflow-box2d cases` (crosscheck/).
kind: box
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 60, diameter: 0.36, density: 1000.0}
bunker: {width: 1.5, height: 10.0}
integration: {t_end: 20.0}
measure: {window: 5.0}
