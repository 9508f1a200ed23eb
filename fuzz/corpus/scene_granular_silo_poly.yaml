# Polydisperse granular silo (Fig. 2b): disk diameters uniform in [0.2, 0.44] m.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter_min: 0.2, diameter_max: 0.44, density: 1000.0}
bunker: {width: 12.0, height: 16.0, exit_width: 2.73}
measure: {transient: 10.0, window: 40.0, blocks: 8}
