# Extreme case: Coulomb friction mu = 1 (disks, d = 0.36 m, exit 2.73 m).
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 1, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter: 0.36, density: 1000.0}
bunker: {width: 12.0, height: 14.0, exit_width: 2.73}
