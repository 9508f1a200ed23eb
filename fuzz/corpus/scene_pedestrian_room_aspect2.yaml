# Table 1 scene: pedestrian model, stadia of aspect ratio 2 with the area of a 0.36 m disk
# (size_rule equal_area), exit 2.73 m. Keys and units: sim/include/exitflow/params.hpp.
kind: bunker
model: pedestrian
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter: 0.36, aspect_ratio: 2, size_rule: equal_area, density: 1000.0}
bunker: {width: 12.0, height: 18.0, exit_width: 2.73}
measure: {transient: 10.0, window: 40.0, blocks: 8}
