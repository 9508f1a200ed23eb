# Helbing, Farkas & Vicsek, Nature 407, 487 (2000), "Simulating dynamical features of escape panic":
# 200 pedestrians (disks of radius 0.25-0.35 m, 80 kg, not rotating) leave a 15 m x 15 m room through a
# 1 m door; social repulsion A = 2000 N, B = 0.08 m; Helbing's contact terms (k = 1.2e5 kg/s^2,
# kappa = 2.4e5 kg/(m s)); relaxation time tau = 0.5 s, so g = v0 / tau (here v0 = 1.5 m/s). No
# re-injection: the run ends when the last one has left (summary.json: evacuation_time).
# Differences from the paper: the crowd starts on a jittered lattice from the floor up (theirs: at
# random in the room), the door is a gap in the wall at y = 0, and the exit line is the wall itself.
kind: bunker
model: pedestrian
contact: {law: helbing, k_body: 1.2e5, kappa: 2.4e5, mu: 0.0}
forces: [social]
social: {A: 2000.0, B: 0.08, range: 0.8, walls: true}
driving: {g: 3.0, v0: 1.5}
particles: {count: 200, diameter_min: 0.5, diameter_max: 0.7, mass: 80.0, fixed_rotation: true}
bunker: {width: 15.0, height: 15.0, exit_width: 1.0, settle_time: 0.0, reinject: false}
measure: {transient: 0.0, window: 300.0, blocks: 4, clog_time: 60.0}
