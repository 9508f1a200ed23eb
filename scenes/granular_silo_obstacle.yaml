# Granular silo with an obstacle above the exit: the silo of granular_silo.yaml (600 disks, d = 0.36 m,
# exit D = 2.73 m) and a fixed disk of radius D/2 centred 1.5 D above the exit's centre. Obstacles
# (`obstacles:`, any shape, placed from the exit centre): sim/include/exitflow/params.hpp, ObstacleParams.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 600, diameter: 0.36, aspect_ratio: 1.0, density: 1000.0}
bunker: {width: 12.0, height: 14.0, exit_width: 2.73}
obstacles:
  - {shape: disk, h: 4.095, offset: 0.0, radius: 1.365}
measure: {transient: 10.0, window: 40.0, blocks: 8}
