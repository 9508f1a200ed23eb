# quick: the default profile (`snakemake -c2`). Regenerates every figure, table and the paper in about
# 13-15 min on a 2-core machine (measured times: docs/pipeline.md). Few seeds and short measurement
# windows: the error bars are honest and therefore wide. Paper-quality statistics: config/full.yaml.
# An overlay of config/base.yaml: only what differs from it (~ removes a key of the base).
profile: quick
fit:
  bootstrap: 1000
defaults:    # every run: settle 3 s (exit closed, unless bunker.settle_time), then transient + window (s)
  measure.transient: 5.0
  measure.window: 25.0
  measure.blocks: 5
experiments:
  fig2a:
    D_over_d: [3, 4, 5, 6, 7, 8]
    seeds: 3
  fig2b:
    D_over_d: [3, 4, 5, 6, 7, 8]
    seeds: 3
  fig2c:
    values: [2, 4, 6]
    D_over_d: [3, 4, 5, 6, 7, 8]
    seeds: 3
  pedexp:
    D_over_d: [3, 4, 5, 6, 7, 8]
  table1:
    seeds: 3
    set:
      measure.force_times: [10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0, 32.5]
      measure.snapshot_times: [20.0]
helbing:
  v0: [0.8, 1.2, 1.5, 2, 3, 5]     # 1.2 and 2 around the minimum: the fit's window has 3 points
  seeds: 3
social:
  steady:
    set:
      particles.count: 60
      measure.transient: 3.0
      measure.window: 10.0
      measure.clog_time: 10.0
  evacuation:
    set:
      particles.count: 50
      measure.window: 120.0
      measure.clog_time: 15.0
  silo:
    D_over_d: [2.5, 3]
obstacles:             # reduced (the paper says what the power calculation asks for): the pedestrians at one size and two
  models:                # heights; the social repulsion (about 55 s a run, 3.5x the contacts-only model) only in full
    pedestrian: {sizes: [1], heights: [1, 2], seeds: 2}
    pedestrian-social: ~
numerics:
  collisions:
    phases: 20
    ref_steps: 20000
  stability:
    kn: [100000.0, 10000000.0, 1000000000.0]
    zeta: [0, 0.14, 1, 2]
    tc: 300
    min_time: 2.0
    iters: 6
  result:
    steps_per_tc: [10, 25, 70]
    reference: 140
    seeds: 4
    transient: 5.0
    window: 25.0
    blocks: 5
  extreme:
    transient: 3.0
    window: 10.0
  timestep:
    # A smaller study, for a stated purpose: to bound the bias at the default by the fit (its table in the
    # paper) and run the choice end to end. At this size it is not expected to establish a coarser step, so the reference
    # (2/3 of the study's cost) is left out: without it only the fit could, and the choice keeps the default.
    steps_per_tc: [10, 25, 70]
    reference: ~
    seeds: 2
    window: 10.0
    extrapolate: {seeds: 12}
crosscheck:
  D_over_d: [4, 5, 6, 7, 8]
  seeds: 3
  set:
    measure.transient: 5.0
    measure.window: 25.0
    measure.blocks: 5
movies:
  duration: 6.0
  size: 480
  gif:
    frames: 30
    size: 240
bunker_size:
  counts: [300, 600, 900, 1200, 1800]
  widths: [8, 12, 16, 20]
  seeds: 2
  set:
    measure.transient: 4.0
    measure.window: 10.0
    measure.blocks: 5
sensitivity:
  seeds: 2
  set:
    measure.transient: 4.0
    measure.window: 10.0
    measure.blocks: 5
  choices:
    steps_200: ~
