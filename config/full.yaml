# full: paper-quality statistics (more seeds, more exit widths, the scenes' own 10 s transient and
# longer windows: about 4x the data per point of the quick profile, so error bars about half as wide).
# Measured time: docs/pipeline.md. Same rules and experiments as the quick profile.
# An overlay of config/base.yaml: only what differs from it (~ removes a key of the base).
profile: full
# seeds and windows sized by the design step from a pilot (tools/design.py; the file records the pilot and every
# claim's decision): merged after this file, so its sizes win (docs/pipeline.md, "Sizing experiments")
design_overlay: config/design/full.yaml
fit:
  bootstrap: 2000
defaults:    # every run: settle 3 s (exit closed, unless bunker.settle_time), then transient + window (s)
  measure.transient: 10.0
  measure.window: 40.0
  measure.blocks: 8
experiments:
  fig2a:
    D_over_d: [3, 3.5, 4, 4.5, 5, 6, 7, 8, 10, 12]
    seeds: 8
  fig2b:
    D_over_d: [3, 3.5, 4, 4.5, 5, 6, 7, 8, 10, 12]
    seeds: 8
  fig2c:
    values: [1, 2, 4, 6, 12]
    D_over_d: [3, 3.5, 4, 4.5, 5, 6, 7, 8, 10, 12]
    seeds: 8
  pedexp:
    values: [1.1, 2.0]
    D_over_d: [3, 3.5, 4, 4.5, 5, 6, 7, 8, 10, 12]
    seeds: 4
  table1:
    seeds: 8
    set:
      measure.force_times: [15.0, 19.0, 23.0, 27.0, 31.0, 35.0, 39.0, 43.0, 47.0, 51.0]
      measure.snapshot_times: [40.0]
helbing:
  # 1.35, 1.65, 1.8 and 2.25 refine the minimum (near 1.5-2): the fit's window there has 5 points
  v0: [0.5, 0.8, 1.0, 1.2, 1.35, 1.5, 1.65, 1.8, 2, 2.25, 2.5, 3, 4, 5]
  seeds: 10
  minimum: {neighbours: 2}
social:
  aspects: [1.1, 2]
  v0: [1, 2, 3, 4, 6, 8]
  seeds: 3
  steady:
    set:
      particles.count: 150
      measure.transient: 5.0
      measure.window: 20.0
      measure.clog_time: 15.0
  evacuation:
    set:
      particles.count: 150
      measure.window: 300.0
      measure.clog_time: 30.0
  silo:
    mu: [0, 0.25, 0.5]
    D_over_d: [2.5, 3, 3.5]
    seeds: 5
    set:
      measure.clog_time: 30.0
  clogging:
    fig2a:
      D_over_d: [4, 5]
obstacles:             # the seeds a model: the design overlay's (config/design/full.yaml, C9 and C10); these are the pilot's
  seeds: 5
  models:
    pedestrian: {sizes: [1], heights: [1, 1.5, 2], seeds: 3}
    pedestrian-social: {sizes: [1], heights: [1.5], seeds: 2}
numerics:
  collisions:
    phases: 100
    ref_steps: 50000
  stability:
    kn: [100000.0, 1000000.0, 10000000.0, 100000000.0, 1000000000.0]
    zeta: [0, 0.05, 0.14, 0.3, 0.5, 1, 2]
    tc: 500
    min_time: 3.0
    iters: 8
  result:
    steps_per_tc: [10, 15, 25, 50, 70]
    reference: 200
    seeds: 3
    transient: 10.0
    window: 30.0
    blocks: 6
  extreme:
    transient: 5.0
    window: 25.0
  timestep:
    steps_per_tc: [10, 15, 25, 40, 70]
    seeds: 3
    window: 15.0
    experiments:
      pedexp:
        '1.1': pedestrian-1.1
        '2': pedestrian-2.0
crosscheck:
  D_over_d: [4, 5, 6, 7, 8, 10, 12]
  seeds: 6
  set:
    measure.transient: 10.0
    measure.window: 40.0
    measure.blocks: 8
  probe:
    D_over_d: [5, 6, 8]
movies:
  duration: 20.0
  paraview: [granular-1.1, granular-2.0, pedestrian-1.1, pedestrian-2.0, helbing-v0-5]
  size: 720
  gif:
    frames: 40
    size: 320
bunker_size:
  counts: [300, 600, 900, 1200, 1800, 2400]
  widths: [8, 12, 16, 20, 24]
  seeds: 4
  set:
    measure.transient: 5.0
    measure.window: 35.0
    measure.blocks: 7
sensitivity:
  seeds: 4
  set:
    measure.transient: 5.0
    measure.window: 35.0
    measure.blocks: 7
avalanches:            # within 20 core-minutes (budget_core_min 1.3 per width x 15 points), estimated from quick's runs on
  seeds: 4               # 2 loaded cores (0.066 core-s per simulated s for the disks, 0.25 for the stadia): the disks
  set: {measure.window: 250.0}   # 4 x 258 s a width (1.1 core-min), the stadia 2 x 158 s (1.3); the target of 100 clogs
  models:                # needs more at most widths (quick's rates): the paper says how much
    pedestrian: {seeds: 2, set: {measure.window: 150.0}}
