# Extreme case: polydispersity 1:5 (diameters uniform in 0.1-0.5 m); the lightest particle sets dt.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter_min: 0.1, diameter_max: 0.5, density: 1000.0}
bunker: {width: 12.0, height: 30.0, exit_width: 2.73}
