# The base of every profile: what config/ci.yaml, quick.yaml and full.yaml share. Each of those is an
# overlay holding only what differs (workflow/pipeline/config.py: a mapping merges key by key, any other
# value replaces the base's, ~ removes a key). `snakemake -c2` runs the quick profile; another one:
# `snakemake -c2 --configfile config/full.yaml` (the Snakefile puts this base under it).
#
# Every run is one scene file + `--set` overrides (keys of sim/include/exitflow/params.hpp), in the
# order defaults < experiment `set` < value/variant < exit width. Adding a sweep is config only:
# see docs/pipeline.md. The sizes (seeds, exit widths, windows) are the profiles'.
published: config/published.yaml

# Every sweep run (the experiments below) also coarse-grains its fields on the exit line, for the study of
# the flow rates (workflow/studies/flowrates.py); fields only read the state, so the trajectories and Q are
# the same bits with or without them. The profiles' `defaults:` add the windows.
defaults:
  measure.fields: exit
  measure.fields_width: 0.18       # m, the Gaussian's standard deviation: d/2 (R/w = 1.5 D/d)
  measure.fields_margin: 1.08      # m, 6 w beyond each edge: the smoothed flux of the grains that converge on the exit from the side
  measure.fields_points: 61        # along the line
  measure.fields_interval: 0.01    # s, a sample about every 30 steps
  measure.fields_stress: false     # the study needs no contact stress: no contact records, the vector path every step

fit: {seed: 1, fixed_beta: 1.5}

# Every study's clogging statistics (workflow/pipeline/clogging.py: the social, obstacle and avalanche studies):
# the tail exponent alpha of the lapses between exits is fitted only with at least min_tail uncensored lapses in
# the tail. Chosen before any result: the MLE's alpha - 1 has the relative standard error 1/sqrt(n) (Gamma(n, 1)),
# so 50 lapses give about 14 %, enough to tell Zuriguel's alpha <= 2 from a tail twice as steep; with fewer no
# exponent is fitted or printed (the tables show "--", the figures the CCDF alone).
clogging: {min_tail: 50}   # bootstrap: the profiles'; fixed_beta: exponent of the fixed-exponent Beverloo fit (dimensionless; 3/2 = Beverloo in 2D)

experiments:
  fig2a:
    title: "Friction (granular, monodisperse d = 0.36 m)"
    scene: scenes/granular_silo.yaml
    param: mu
    label: "μ"
    key: contact.mu
    values: [0, 0.25, 0.5]
    d: 0.36
    set: {particles.diameter: 0.36, measure.clog_break: 2.0}  # clog_break (s): a lapse that long is a clog, broken; Q = flowing state (docs/outputs.md, "Clogs")
    figure: fig2a

  fig2b:
    title: "Polydispersity (granular)"
    scene: scenes/granular_silo.yaml
    param: size
    label: "size"
    variants:
      mono: {set: {particles.diameter: 0.36}}
      poly: {set: {particles.diameter_min: 0.2, particles.diameter_max: 0.44}}
    d: 0.36
    set: {measure.clog_break: 2.0}  # clog_break (s): a lapse that long is a clog, broken; Q = flowing state (docs/outputs.md, "Clogs")
    figure: fig2b

  fig2c:
    title: "Desired speed, drag gamma = g/v0 (granular, monodisperse)"
    scene: scenes/granular_silo.yaml
    param: v0
    label: "v0 (m/s)"
    key: driving.v0
    d: 0.36
    set: {particles.diameter: 0.36, measure.clog_break: 2.0}  # clog_break (s): a lapse that long is a clog, broken; Q = flowing state (docs/outputs.md, "Clogs")
    figure: fig2c

  pedexp:
    title: "Pedestrian exponent (pedestrian model)"
    scene: scenes/pedestrian_room_aspect2.yaml
    param: aspect
    label: "aspect ratio"
    key: particles.aspect_ratio
    values: [2.0]
    d: 0.36
    seeds: 2
    set: {measure.clog_break: 2.0}  # clog_break (s): a lapse that long is a clog, broken; Q = flowing state (docs/outputs.md, "Clogs")

  table1:
    title: "Table 1: exit width 2.73 m"
    param: model
    variants:
      granular-1.1: {scene: scenes/granular_silo_aspect1.1.yaml}
      granular-2.0: {scene: scenes/granular_silo_aspect2.yaml}
      pedestrian-1.1: {scene: scenes/pedestrian_room_aspect1.1.yaml}
      pedestrian-2.0: {scene: scenes/pedestrian_room_aspect2.yaml}
    exit_width: [2.73]
    fit: false

table1: {experiment: table1}
fig1: {variant: pedestrian-2.0, seed: 1, snapshot: 0}
fig2d: {seed: 1}

# Why the flow rates are what they are (workflow/studies/flowrates.py, paper/sections/flowrates.tex): the
# exit-line fields of the sweeps' own runs (measure.fields: exit in `defaults:` above) against Janda et al.'s
# profiles, and Janda's Q(D) beside the power law and Beverloo's.
flowrates:
  fitted: [fig2a, fig2b, pedexp]
  profiles: [fig2a, fig2b, pedexp, table1]
  tolerance: 0.03                # |Q_CG / Q_counted - 1|
  alpha: 0.05                    # a form fits a series when P(chi2 >= chi2_fit) >= alpha

# Helbing, Farkas & Vicsek's escape-panic room (workflow/rules/helbing.smk, paper/sections/helbing.tex):
# 200 pedestrians leave the room of scenes/helbing_room.yaml; the escape time against the desired speed
# v0 at a fixed relaxation time tau (every run sets driving.v0 = v0 and driving.g = v0 / tau). The
# config's `defaults:` do not apply here (they would cut the evacuation short); `set:` does.
helbing:
  scene: scenes/helbing_room.yaml
  tau: 0.5                       # s, Helbing's
  fraction: 0.9                  # T_k = time of the ceil(0.9 N)-th exit: Helbing's first 180 of 200
  alpha: 0.05                    # one-sided Welch test of the faster-is-slower verdict
  set: {measure.window: 900.0}   # s, a cap: a run ends when the last one has left (or on a clog)
  # the minimum's position: a parabola in ln v0 over the grid point of the smallest mean and its
  # `neighbours` on each side, with a bootstrap over the seeds (workflow/studies/helbing.py, minimum)
  minimum: {neighbours: 1, replicates: 2000, seed: 2000}

# The paper's pedestrian model with Helbing's social repulsion, clogging statistics and claim C8
# (workflow/rules/social.smk, paper/sections/social.tex; the run paths: workflow/scripts/social_design.py).
# Every model (aspect x mu x repulsion x desire) runs at every exit width D/d, v0 and seed, twice: steady
# (re-injection: Q) and evac (a finite crowd: the evacuation time). desire paper: g fixed, drag g/v0;
# helbing: tau fixed, g = v0/tau. The config's `defaults:` do not apply; `set:` < steady/evacuation `set:`.
social:
  scene: scenes/social_room.yaml   # A, B scaled from Helbing's to d = 0.36 m: see the scene file
  d: 0.36                          # m
  aspects: [2]
  mu: [0.3, 0]
  repulsion: [none, social]
  desire: [paper, helbing]
  g: 1.0                           # m/s^2, the paper's (desire paper)
  tau: 0.5                         # s, Helbing's (desire helbing)
  D_over_d: [3]
  v0: [1.5, 6]                     # m/s
  seeds: 1
  alpha: 0.05                      # faster-is-slower tests (Bonferroni over the neighbouring pairs)
  fraction: 0.9                    # T_k = time of the ceil(0.9 N)-th exit
  steady: {set: {measure.blocks: 5}}
  evacuation: {set: {measure.transient: 0.0}}
  # the granular silo (fig2a's settings) below fig2a's narrowest width, for the clogging statistics
  silo:
    scene: scenes/granular_silo.yaml
    mu: [0.5]
    seeds: 1
    set: {particles.diameter: 0.36, measure.transient: 5.0, measure.window: 25.0, measure.blocks: 5}
  clogging:
    tmin_factor: 5                 # the power-law tail is fitted above 5 x the median lapse of the set
    burst_factor: 5                # a burst ends at a lapse longer than 5 x the median lapse
    level: 0.95                    # interval of alpha
    fig2a: {experiment: fig2a, D_over_d: [4]}   # fig2a's narrowest widths, analysed as they are

# Obstacles before the exit (issue 32; workflow/studies/obstacles/, paper/sections/obstacles.tex): Q against a
# disk obstacle's height h (its centre, in exit widths D) and size (its diameter / D) for a model = a value of a
# sweep experiment (its scene and overrides at that exit width, the config's `defaults:` included), then the
# model's `set`, then the obstacle; the obstacle-free point (h = infinity) is the sweep's own run. Claims C9 (an
# obstacle can raise Q) and C10 (it reduces clogging), each judged by the criterion the module states.
# A model may narrow the grid with its own D_over_d, sizes, heights, seeds.
obstacles:
  models:
    granular: {experiment: fig2a, value: "0.5"}               # the disks of Fig. 2a, mu = 0.5, clog breaker 2 s
    pedestrian: {experiment: pedexp, value: "2"}              # stadia of aspect 2, contacts only
    pedestrian-social:                                        # the same with Helbing's repulsion (scenes/social_room.yaml's A, B)
      experiment: pedexp
      value: "2"
      set: {forces: [social], social.A: 2545.0, social.B: 0.048, social.range: 0.48, social.walls: true}
  D_over_d: [3, 5]               # a narrow exit, where obstacles matter, and a wider one
  sizes: [0.5, 1]                # obstacle diameter / D
  heights: [0.75, 1, 1.5, 2, 3]  # h / D, the obstacle's centre above the exit line
  seeds: 3
  alpha: 0.05                    # one-sided tests (Welch for Q, binomial for the clog rate), Holm over each family
  delta: 0.05                    # the relative change of Q the power calculation sizes for (and C9's margin)
  power: 0.8
  level: 0.95                    # intervals (the ratio's upper bound is one-sided at this level)
  clogging: {model: granular, D_over_d: 3, tmin_factor: 5, burst_factor: 5}   # the width of the clogging statistics
  # Forces on people with and without a column (issue 32, item 4; workflow/studies/obstacles/loads.py): the force
  # bands of Fig. 2d and the largest load at the door, in the pedestrian models above and in Helbing's room.
  loads:
    models: [pedestrian, pedestrian-social]  # of `models` above (those the profile keeps), at D_over_d
    D_over_d: 3
    column: {size: 1, h: 1.5, offset: 0.5}   # diameter, centre height, lateral offset (in D): off the door's axis, as Helbing et al.'s column
    seeds: 3
    snapshots: 5                 # force snapshots per pedestrian run, evenly over its measurement window
    door: 1.5                    # "at the door": a centre within door x D of the exit's centre
    helbing: {v0: [1.5, 5], seeds: 5, times: [10, 20, 30, 40]}   # m/s (the helbing block's room and tau); s after the door opened

# Avalanches and clogs (issue 30, item 4; workflow/studies/avalanches.py, paper/sections/avalanches.tex): with the
# clog breaker on (the experiments' measure.clog_break), per model and narrow exit width the avalanche sizes s (exits
# between clogs), their distribution against the exponential of To, Lai & Pak (2001) and Janda et al. (2008), <s>
# against D/d (Janda's exp(C (D/d)^2)), and the lapses' tail exponent against Zuriguel et al.'s alpha <= 2 (2014).
# A model is a value of a sweep experiment (its scene and overrides at that width, `defaults:` included), then the
# block's `set`, then the model's; a model may narrow D_over_d and seeds with keys of its own.
avalanches:
  models:
    granular-mu0: {experiment: fig2a, value: "0", label: "disks μ = 0", tag: MuZero}
    granular-mu0.5: {experiment: fig2a, value: "0.5", label: "disks μ = 0.5", tag: MuHalf}
    pedestrian: {experiment: pedexp, value: "2", label: "pedestrians", tag: Ped}
  D_over_d: [2.5, 3, 3.5, 4, 4.5]
  seeds: 1
  set: {measure.fields: none, measure.transient: 5.0, measure.window: 60.0}   # s; no exit-line fields (the flow-rate study reads the sweeps')
  target_clogs: 100              # per width: <s> of exponential sizes then has a relative standard error of 1/sqrt(100) = 10 %
  budget_core_min: 1.3           # per model and width: the full profile's 20 core-minutes over its 15 points; beyond it the paper states the cost
  level: 0.95                    # intervals (<s>, alpha, C) and the Poisson bound of a rate without clogs
  alpha: 0.05                    # the exponential form fits when the goodness-of-fit p >= alpha
  replicates: 2000               # parametric bootstrap of that test
  seed: 30                       # its random numbers
  tmin_factor: 5                 # the lapse tail is fitted above 5 x the median lapse (as the social study's)
  burst_factor: 5                # pipeline.clogging's bursts (not reported here)

# Numerics study (issue 5, workflow/studies/numerics.py; timestep: workflow/rules/numerics.smk): small enough for the quick profile.
numerics:
  collisions: {steps: [5, 7, 10, 14, 20, 30, 50, 70, 100, 140, 200, 300, 500]}
  stability: {count: 100}
  result:
    scenes: {granular: scenes/granular_silo_aspect1.1.yaml, pedestrian: scenes/pedestrian_room_aspect1.1.yaml}
    default: 70
  extreme:
    cases: [aspect5, poly1to5, mu0, mu1, v0_30, narrow_exit, wide_exit, dense_overlap60, dense_overlap30]
  timestep:
    mode: auto                   # auto: the experiments named below read data/timestep_choice.json; fixed: all at the default
    default: 70                  # kept when no coarser step is established
    reference: 200               # steps per t_c of the reference, finer than twice the default
    transient: 5.0               # s, after the exit opens
    blocks: 5
    fraction: 0.3333             # tolerance: a third of the experiment's statistical error
    extrapolate:                 # Richardson-style: Q = a + b h^order over every step (h = 1/steps per t_c); the candidates' biases from the fit
      order: 1                   # Verlet with damping is first order (the numerics study's Table of orders)
      ladder: [6, 8]             # coarse steps run only for the fit (above the dense boxes' limit of about 5); never chosen
      seeds: 24                  # runs per model, width and ladder step (short runs: a ladder step costs ~1/10 of the default's)
    floor: {safety: 2.0, cases: [dense_overlap30]}   # safety factor on the dense-box stability limit; dense scenes that must stay stable
    models:                      # the study's scenes; each runs at the narrowest and widest exit (m) of the experiments it stands for
      disk-granular: {scene: scenes/granular_silo.yaml, set: {particles.diameter: 0.36}}   # fig2a-c's disks (mu 0.3, v0 6 of the scene)
      granular-1.1: {scene: scenes/granular_silo_aspect1.1.yaml}
      granular-2.0: {scene: scenes/granular_silo_aspect2.yaml}
      pedestrian-1.1: {scene: scenes/pedestrian_room_aspect1.1.yaml}
      pedestrian-2.0: {scene: scenes/pedestrian_room_aspect2.yaml}
    experiments:                 # experiment (or value) -> model; experiments not named run at the default
      fig2a: disk-granular
      fig2b: disk-granular
      fig2c: disk-granular
      pedexp: pedestrian-2.0
      table1: {granular-1.1: granular-1.1, granular-2.0: granular-2.0, pedestrian-1.1: pedestrian-1.1, pedestrian-2.0: pedestrian-2.0}

# Box2D cross-check (issue 4, workflow/studies/crosscheck.py): simple cases and the disk silo in both engines.
crosscheck:
  cases: scenes/crosscheck              # the simple cases (a)-(e), one scene file each
  scene: scenes/crosscheck/silo.yaml    # the disk silo, run by exitflow and exitflow-box2d
  d: 0.36
  box2d: {dt: 0.01, velocity_iterations: 8, position_iterations: 3}
  tolerance: 0.1                        # relative difference of Q the two engines should meet
  # the investigation of the difference: our engine with 10x stiffer tangential springs (closer to
  # Box2D's exact Coulomb impulses), at these widths and the same seeds
  probe: {set: {contact.k_t: 1.0e+6}, D_over_d: [6]}

# Movies (workflow/studies/movies.py, paper/sections/movies.tex): one short run per movie, with frames every
# 1/fps s of simulated time (so the MP4 plays in real time), drawn by exitflow-render (render/) into
# figures/out/movies/<name>.{mp4,gif,png}. Each Table 1 model (its exit width, the config's defaults) and
# Helbing's room at a desired speed where the door jams. Measured: together < 1 min on 2 cores (docs/pipeline.md).
movies:
  table1: [granular-1.1, granular-2.0, pedestrian-1.1, pedestrian-2.0]   # variants of the table1 experiment
  helbing: {v0: 5.0}           # m/s, with driving.g = v0 / helbing.tau; helbing's `set:` applies
  seed: 1
  fps: 25
  paraview: [pedestrian-2.0]   # these runs also write ParaView frames, frames.pvd (their cost: docs/performance.md)
  color: speed                 # speed | force (the sum of a particle's contact-force magnitudes)
  poster: 0.6                  # the poster frame, as a fraction of the movie
  gif: {fps: 10}

# The pedestrian model against bottleneck experiments with people (workflow/rules/pedflow.smk,
# paper/sections/pedflow.tex): Q/D of the model beside the published bands; no runs of its own.
pedflow:
  reference: reference/bottleneck_experiments.yaml   # published experiments: sources, widths b (m), flows J (1/s), how each was read
  experiment: pedexp           # the pedestrian-model experiment (exit widths in m) compared with them
  level: 0.95                  # two-sided level of the straight-line fit's intervals and of the band comparison

# Level (dimensionless) of the claims' statistical tests (workflow/scripts/claims.py); the other
# claims keys keep their schema defaults (config/schema.yaml).
claims: {alpha: 0.05}

# Precision targets (issue 30, item 1): for each claim, the quantity that decides it and the resolution it
# needs, with the reason; the claims table sets the precision each profile reached beside it, and what
# reaching it would cost (workflow/pipeline/claims/precision.py says how each is measured).
precision:
  power: 0.8                     # the power every "smallest detectable" difference is sized for
  budget_core_hours: 2.0         # per claim: a claim needing more is reported as "would need N core-hours"
  close_rms: 0.01                # a form chi2 rejects is "close" below this relative rms misfit (C1, C7)
  C1: {needed: 0.2, what: "largest half-width of a granular exponent's interval",
       why: "Beverloo's 1.5 and the paper's pedestrian 1.9 are 0.4 apart: a half-width below 0.2 excludes one of them"}
  C2: {needed: 0.1, what: "far end of TOST's 90 % interval of the mu != 0 difference, |d| + half-width, over Q",
       why: "TOST shows equivalence within the claims' 10 % margin exactly when this interval lies inside it (must equal claims.similar)"}
  C3: {needed: 0.05, what: "smallest poly - mono gap detected with power 0.8, over Q",
       why: "a polydispersity gain under 5 % of Q is smaller than the seed-to-seed scatter the paper's Fig. 2b shows"}
  C4: {needed: 0.05, what: "smallest decrease between neighbouring v0 detected with power 0.8 (Holm), over Q",
       why: "'no significant decrease' means little unless a decrease of 5 % of Q would have shown"}
  C5: {needed: 1.0, what: "smallest difference detected with power 0.8, over the published gap (worst ordering)",
       why: "an ordering of Table 1 is decided only where the published gap would show with power 0.8"}
  C6: {needed: 0.02, what: "smallest change of a band's share between force times detected with power 0.8",
       why: "a change of 2 points in the share of particles in a force band is the resolution of the paper's Fig. 2d"}
  C7: {needed: 0.2, what: "largest half-width of a pedestrian exponent's interval",
       why: "as C1: the published 1.9 +- 0.1 against Beverloo's 1.5"}
  C8: {needed: 0.05, what: "smallest rise of Helbing's T_k from its minimum to the largest v0 detected with power 0.8, over T_k",
       why: "faster-is-slower is a clear minimum in Helbing et al.'s figure; a rise under 5 % of T_k would not be one"}

# Bunker size (issue 15, item 1; workflow/studies/fidelity/, paper/sections/fidelity.tex): Q against the fill
# (particles.count at the scene's bunker.width) and against the bunker width (bunker.width, the count scaled
# with it so that the fill height stays the scene's), for each model: a variant of an experiment at one exit
# width. Runs: data/runs/fidelity/<model>.N<count>.W<width>/seed~<s>/ (workflow/studies/fidelity/design.py).
bunker_size:
  models:
    granular-1.1: {experiment: table1, value: granular-1.1, exit_width: 2.73}      # m, the Table 1 exit
    pedestrian-1.1: {experiment: table1, value: pedestrian-1.1, exit_width: 2.73}
    disk-D12: {experiment: fig2a, value: "0.5", D_over_d: 12}                       # 4.32 m, the widest sweep exit
  headroom: 1.0                  # m, added to the height that the fill and re-injection band need, where the scene's is too low
  tolerance: 0.01                # -, "deep/wide enough": Q within this fraction of its fitted limit
  set: {measure.force_times: [], measure.snapshot_times: [], measure.fields: none}   # no force files or fields; the windows are the profiles'

# Sensitivity of Table 1 to the reproduction's open choices (issue 15, item 2; workflow/studies/fidelity/):
# each choice changes the scene keys of `set` from the default for the Table 1 models it names (default: all
# of `models`, variants of the table1 experiment); the study's own `set` applies to every run, the baseline
# included. Runs: data/runs/fidelity/<model>.<choice>/seed~<s>/ (shared with bunker_size where identical).
sensitivity:
  models: [granular-1.1, granular-2.0, pedestrian-1.1, pedestrian-2.0]
  headroom: 1.0                  # m, as bunker_size.headroom
  set: {measure.force_times: [], measure.snapshot_times: [], measure.fields: none}
  choices:
    size_rule: {set: {particles.size_rule: equal_width}}         # default equal_area
    target_depth: {set: {pedestrian.target_depth: 2.0}, models: [pedestrian-1.1, pedestrian-2.0]}   # m, default 0.5
    omega_rot: {set: {pedestrian.omega_rot: 8.0}, models: [pedestrian-1.1, pedestrian-2.0]}         # 1/s, default 4
    zeta: {set: {pedestrian.zeta: 0.5}, models: [pedestrian-1.1, pedestrian-2.0]}                   # -, default 1
    reinject: {set: {bunker.reinject_height: 14.0}}              # m, default 0 = auto (one pitch above the fill)
    steps_25: {set: {integration.steps_per_tc: 25}}              # -, default 70
    steps_200: {set: {integration.steps_per_tc: 200}}            # -, default 70
    count_1200: {set: {particles.count: 1200}}                   # -, default 600 (the scenes' fill)
    # The paper's own statements (issue 31, item 2): its e_n = 0.3 (gamma_n per pair from the closed form:
    # about 100 1/s for the disks' pairs instead of 40); its dashpot read with the particle's mass instead of
    # m_ij (e_n 0.39 for an equal pair); its d = 0.3 m at Table 1's 2.73 m exit (9.1 diameters instead of
    # 7.6), the fill's area kept (600 (0.36/0.3)^2 = 864 particles)
    paper_restitution: {set: {contact.restitution: 0.3}}                  # -, default: gamma_n = 40 1/s
    particle_mass_dashpot: {set: {contact.damping_mass: particle}}        # default reduced (m_ij)
    paper_diameter: {set: {particles.diameter: 0.3, particles.count: 864}}   # m, default 0.36
