# Granular silo of regular sphero-polygons: rounded squares (sides 4, sweeping radius 0.25 of the
# bounding radius) with the area of a 0.36 m disk. The polygon narrow phase is general and slow
# (about 0.4 M particle-steps/s): a scene for extending the study, not used by the paper's profiles.
kind: bunker
model: granular
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
driving: {g: 1.0, v0: 6.0}
particles: {count: 400, diameter: 0.36, sides: 4, rounding: 0.25, density: 1000.0}
bunker: {width: 10.0, height: 14.0, exit_width: 2.73}
measure: {transient: 5.0, window: 20.0, blocks: 5}
