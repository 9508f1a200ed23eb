# Box2D cross-check, disk silo: monodisperse frictional disks (d = 0.36 m), gravity g = v0/tau with
# drag g/v0, flat floor, centred exit, re-injection at the top. The exit width and the measurement
# window come from the config (crosscheck: section) as --set overrides; both engines run this file.
# Every key and its unit: sim/include/exitflow/params.hpp.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter: 0.36, aspect_ratio: 1.0, density: 1000.0}
bunker: {width: 12.0, height: 14.0, exit_width: 2.16, settle_time: 3.0}
measure: {transient: 10.0, window: 40.0, blocks: 8}
