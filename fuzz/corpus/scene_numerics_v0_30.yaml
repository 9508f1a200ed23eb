# Extreme case: desired speed v0 = 30 m/s at the default relaxation time tau = v0/g = 6 s (g = 5 m/s^2):
# fast impacts, overlaps up to v/omega0 (dt does not adapt to speed; measure.max_overlap guards it).
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 5.0, v0: 30.0}
particles: {count: 600, diameter: 0.36, density: 1000.0}
bunker: {width: 12.0, height: 14.0, exit_width: 2.73}
