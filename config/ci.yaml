# ci: tiny, for CI (.ci/run) and the SLURM test: the whole graph (every rule, figure and the paper)
# with few particles, short windows, three exit widths and one or two seeds. Its numbers mean
# nothing physically; they prove that the pipeline runs.
# An overlay of config/base.yaml: only what differs from it (~ removes a key of the base).
profile: ci
fit:
  bootstrap: 200
defaults:    # every run: settle 3 s (exit closed, unless bunker.settle_time), then transient + window (s)
  measure.transient: 2.0
  measure.window: 5.0
  measure.blocks: 4
  bunker.settle_time: 1.0
  particles.count: 200
experiments:
  fig2a:
    values: [0, 0.5]
    D_over_d: [4, 6, 8]
    seeds: 2
  fig2b:
    D_over_d: [4, 6, 8]
    seeds: 2
  fig2c:
    values: [2, 6]
    D_over_d: [4, 6, 8]
    seeds: 2
  pedexp:
    D_over_d: [4, 6, 8]
  table1:
    seeds: 2
    set:
      measure.force_times: [3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0]
      measure.snapshot_times: [6.0]
helbing:
  v0: [0.8, 1.5, 5]
  seeds: 2
  set:
    particles.count: 40
    bunker.width: 6.0
    bunker.height: 6.0
    measure.window: ~
social:
  mu: [0.3]
  steady:
    set:
      particles.count: 30
      bunker.settle_time: 1.0
      measure.transient: 1.0
      measure.window: 4.0
      measure.blocks: 2
      measure.clog_time: 5.0
  evacuation:
    set:
      particles.count: 20
      bunker.settle_time: 1.0
      measure.window: 60.0
      measure.clog_time: 10.0
  silo:
    D_over_d: [3]
    set:
      particles.count: 200
      bunker.settle_time: 1.0
      measure.transient: 2.0
      measure.window: 5.0
      measure.blocks: 4
obstacles:
  sizes: [1]
  heights: [1, 2]
  seeds: 2
  loads: {seeds: 2, snapshots: 2, helbing: {v0: [5], seeds: 2, times: [1, 2], set: {particles.count: 30}}}   # 30: the column's cells leave too few rows for 40
numerics:
  collisions:
    phases: 3
    ref_steps: 2000
    steps: [10, 30, 100]
  stability:
    kn: [1000000.0]
    zeta: [0, 1]
    count: 50
    tc: 50
    min_time: 0.3
    iters: 2
  result:
    steps_per_tc: [25]
    default: 25
    reference: 50
    seeds: 1
    transient: 1.0
    window: 2.0
    blocks: 2
  extreme:
    cases: [narrow_exit, dense_overlap60]
    transient: 1.0
    window: 2.0
  timestep:
    steps_per_tc: [25, 70]
    reference: 140
    seeds: 1
    transient: 1.0
    window: 2.0
    blocks: 2
    extrapolate: {ladder: [10], seeds: 2}
    models:
      granular-2.0: ~
      pedestrian-1.1: ~
      pedestrian-2.0: ~
    experiments:
      table1:
        granular-2.0: ~
        pedestrian-1.1: ~
        pedestrian-2.0: ~
      fig2b: ~
      fig2c: ~
      pedexp: ~
crosscheck:
  D_over_d: [5, 6, 8]
  seeds: 1
  set:
    particles.count: 200
    bunker.width: 6.0
    bunker.height: 10.0
    bunker.settle_time: 1.0
    measure.transient: 2.0
    measure.window: 5.0
    measure.blocks: 4
movies:
  table1: [granular-2.0, pedestrian-2.0]
  duration: 1.5
  fps: 10
  size: 160
  color: force
  poster: 0.5
  gif:
    frames: 5
    size: 96
    fps: 5
bunker_size:
  counts: [100, 200]
  widths: [6, 12]
  seeds: 1
sensitivity:
  seeds: 1
  choices:
    target_depth: ~
    omega_rot: ~
    reinject: ~
    steps_25: ~
    steps_200: ~
    count_1200: ~
    particle_mass_dashpot: ~
    paper_diameter: ~
avalanches:          # two narrow widths, one seed, 30 s windows: about 10 s of simulation in all
  D_over_d: [2.5, 3]
  set: {measure.transient: 1.0, measure.window: 30.0}
  replicates: 199
