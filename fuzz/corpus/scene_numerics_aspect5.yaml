# Extreme case (issue 5): stadia of aspect ratio 5 (equal area of a 0.36 m disk), Table 1 exit 2.73 m.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 300, diameter: 0.36, aspect_ratio: 5.0, size_rule: equal_area, density: 1000.0}
bunker: {width: 12.0, height: 40.0, exit_width: 2.73}
