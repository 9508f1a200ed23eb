# Pedestrian room: stadia of aspect ratio 1.1 (area of a 0.36 m disk) walking towards the exit with
# desired speed v0 = 6 m/s and relaxation time tau = v0/g, shoulders turned perpendicular to the
# desired direction by the orientation torque (params.hpp, PedestrianParams). Seen from above: the
# "floor" y = 0 is the wall with the exit. Keys and units: sim/include/exitflow/params.hpp.
kind: bunker
model: pedestrian
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
pedestrian: {omega_rot: 4.0, zeta: 1.0, target_depth: 0.5}
particles: {count: 600, diameter: 0.36, aspect_ratio: 1.1, size_rule: equal_area, density: 1000.0}
bunker: {width: 12.0, height: 18.0, exit_width: 2.73}
measure: {transient: 10.0, window: 40.0, blocks: 8}
