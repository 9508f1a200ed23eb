# JSON Schema of a pipeline config (config/quick.yaml, full.yaml, ci.yaml); the Snakefile
# validates the config against it before building the DAG, and fills in the defaults.
$schema: "http://json-schema.org/draft-07/schema#"
description: exitflow pipeline configuration
type: object
required: [profile, experiments]
additionalProperties: false

definitions:
  overrides:
    description: "scene key path (as in sim/include/exitflow/params.hpp) -> value, passed as --set key=value"
    type: object
    propertyNames: {pattern: "^[a-z_]+(\\.[a-z_0-9]+)*$"}
    additionalProperties:
      type: [number, string, boolean, array]
  variant:
    type: object
    additionalProperties: false
    properties:
      scene: {type: string, description: "base scene file (default: the experiment's scene)"}
      set: {$ref: "#/definitions/overrides"}
  experiment:
    type: object
    additionalProperties: false
    required: [param, seeds]
    properties:
      title: {type: string, description: "one line, used in figure titles and tables"}
      scene: {type: string, description: "base scene file, relative to the repository root"}
      param:
        type: string
        pattern: "^[A-Za-z][A-Za-z0-9_]*$"
        description: "name of the swept parameter in run paths (mu in .../mu~0.25/...)"
      label: {type: string, description: "how the figure key names the parameter (default: param)"}
      key: {type: string, pattern: "^[a-z_]+(\\.[a-z_0-9]+)*$", description: "scene key set to each of values"}
      values:
        type: array
        minItems: 1
        items: {type: [number, string]}
      variants:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9._-]*$"}
        additionalProperties: {$ref: "#/definitions/variant"}
      d: {type: number, exclusiveMinimum: 0, description: "reference diameter d (m): exit width = D/d * d"}
      D_over_d:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
      exit_width:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        description: "exit widths in metres (instead of D_over_d)"
      seeds:
        description: "N (seeds 1..N) or an explicit list of seeds"
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      set: {$ref: "#/definitions/overrides"}
      figure:
        type: string
        pattern: "^[A-Za-z0-9_]+$"
        default: sweep
        description: "figures/<figure>.gp draws Q vs D/d of this experiment; sweep = the generic one"
      fit: {type: boolean, description: "fit power laws (default: true with 3 or more exit widths)"}
    oneOf:
      - required: [key, values]
        not: {required: [variants]}
      - required: [variants]
        not: {anyOf: [{required: [key]}, {required: [values]}]}
    anyOf:
      - required: [D_over_d, d]
        not: {required: [exit_width]}
      - required: [exit_width]
        not: {required: [D_over_d]}

properties:
  profile:
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    description: "name written into every CSV, figure and the paper"
  published:
    type: string
    default: "config/published.yaml"
    description: "the published values, relative to the repository root"
  build:
    type: object
    default: {}
    additionalProperties: false
    properties:
      dir: {type: string, default: build}
      type: {type: string, default: Release}
      jobs: {type: integer, minimum: 1, default: 2}
  clogging:
    type: object
    additionalProperties: false
    required: [min_tail]
    description: "every study's clogging statistics (workflow/pipeline/clogging.py)"
    properties:
      min_tail: {type: integer, minimum: 2, description: "uncensored lapses in the tail below which no tail exponent is fitted or printed"}
  resources:
    type: object
    default: {}
    additionalProperties: false
    description: "per-rule resources for cluster execution (workflow/profiles/slurm)"
    properties:
      simulate_mem_mb: {type: integer, minimum: 100, default: 1000}
      simulate_runtime: {type: integer, minimum: 1, default: 30, description: "minutes"}
  fit:
    type: object
    default: {}
    additionalProperties: false
    properties:
      bootstrap: {type: integer, minimum: 0, default: 1000}
      seed: {type: integer, minimum: 0, default: 1}
      fixed_beta: {type: number, exclusiveMinimum: 0, default: 1.5, description: "exponent (dimensionless) of the fixed-exponent Beverloo fit Q = C (D/d - k)^fixed_beta; 3/2 is Beverloo's in 2D"}
  defaults:
    $ref: "#/definitions/overrides"
    default: {}
    description: "--set overrides applied to every run (measurement window etc.)"
  table1:
    type: object
    default: {}
    additionalProperties: false
    description: "which experiment is Table 1 (and gives Fig. 1 and Fig. 2d)"
    properties:
      experiment: {type: string, default: table1}
  fig1:
    type: object
    default: {}
    additionalProperties: false
    properties:
      variant: {type: string, default: "pedestrian-2.0", description: "a variant of the table1 experiment"}
      seed: {type: integer, default: 1}
      snapshot: {type: integer, minimum: 0, default: 0, description: "index K of snapshot_K.csv"}
  fig2d:
    type: object
    default: {}
    additionalProperties: false
    properties:
      seed: {type: integer, default: 1, description: "the run whose force files are drawn"}
  claims:
    type: object
    default: {}
    additionalProperties: false
    description: "which experiments the claims C1-C7 are judged on"
    properties:
      friction: {type: string, default: fig2a}
      polydispersity: {type: string, default: fig2b}
      speed: {type: string, default: fig2c}
      pedestrian: {type: string, default: pedexp}
      sigmas: {type: number, exclusiveMinimum: 0, default: 2.0, description: "a difference is significant beyond this many combined standard errors"}
      similar: {type: number, exclusiveMinimum: 0, default: 0.1, description: "two flow rates are similar below this relative difference"}
      max_interval: {type: number, exclusiveMinimum: 0, default: 0.6, description: "an exponent's 95 % interval must be narrower than this to count (conclusive)"}
      majority: {type: number, minimum: 0, maximum: 1, default: 0.8, description: "fraction of exit widths on which a comparison must hold"}
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: "level (dimensionless) of the claims' tests: TOST, Welch with Holm, ANOVA, chi2 goodness of fit, one-sided t bounds"}
  design_overlay: {type: string, description: "a design overlay (tools/design.py) merged after the profile: its seeds and windows"}
  design:
    type: object
    description: "the design's record (tools/design.py): the pilot, the budget and each claim's decision; the paper prints it"
  precision:
    type: object
    description: "each claim's precision target (workflow/pipeline/claims/precision.py): what decides it, the resolution it needs, why"
    additionalProperties: false
    required: [power, budget_core_hours, close_rms, C1, C2, C3, C4, C5, C6, C7, C8]
    properties:
      power: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      budget_core_hours: {type: number, exclusiveMinimum: 0, description: "per claim"}
      close_rms: {type: number, minimum: 0, description: "relative rms misfit below which a rejected form is close"}
    patternProperties:
      "^C[0-9]+$":
        type: object
        additionalProperties: false
        required: [needed, what, why]
        properties:
          needed: {type: number, exclusiveMinimum: 0}
          what: {type: string}
          why: {type: string}
  numerics:
    type: object
    description: "the numerics study (workflow/studies/numerics.py, issue 5; its timestep part: workflow/rules/numerics.smk)"
    additionalProperties: false
    required: [timestep]
    default:
      collisions: {phases: 5, ref_steps: 5000, steps: [10, 30, 100]}
      stability: {kn: [1.0e+6], zeta: [0, 1], count: 100, tc: 100, min_time: 0.5, iters: 3}
      result:
        scenes: {granular: scenes/granular_silo_aspect1.1.yaml}
        steps_per_tc: [25, 50]
        default: 50
        reference: 100
        seeds: 1
        transient: 2.0
        window: 5.0
        blocks: 5
      extreme: {cases: [narrow_exit, dense_overlap60], transient: 1.0, window: 3.0}
    properties:
      collisions:
        type: object
        additionalProperties: false
        properties:
          phases: {type: integer, minimum: 1, description: "random contact onsets per point"}
          ref_steps: {type: number, minimum: 100, description: "steps per t_c of the oblique reference (Verlet)"}
          steps: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0}}
      stability:
        type: object
        additionalProperties: false
        properties:
          kn: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          zeta: {type: array, minItems: 1, items: {type: number, minimum: 0}}
          count: {type: integer, minimum: 2}
          tc: {type: number, exclusiveMinimum: 0, description: "run length in contact times"}
          min_time: {type: number, minimum: 0, description: "s, at least this long (the pile settles)"}
          iters: {type: integer, minimum: 1, description: "bisection steps"}
      result:
        type: object
        additionalProperties: false
        properties:
          scenes: {type: object, minProperties: 1, additionalProperties: {type: string}}
          steps_per_tc: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
          default: {type: number, exclusiveMinimum: 0, description: "the steps per t_c whose bias is quoted"}
          reference: {type: number, exclusiveMinimum: 0, description: "the fine-dt reference"}
          seeds: {type: integer, minimum: 1}
          transient: {type: number, minimum: 0}
          window: {type: number, exclusiveMinimum: 0}
          blocks: {type: integer, minimum: 2}
      extreme:
        type: object
        additionalProperties: false
        properties:
          cases: {type: array, items: {type: string, pattern: "^[A-Za-z0-9_]+$"}, description: "scenes/numerics/<case>.yaml"}
          transient: {type: number, minimum: 0}
          window: {type: number, exclusiveMinimum: 0}
      timestep:
        type: object
        description: "each flow-rate experiment's steps per t_c from the time-step study (issue 14; workflow/scripts/timestep_choice.py, timestep_plan.py)"
        additionalProperties: false
        required: [steps_per_tc, default, seeds, transient, window, blocks, fraction, floor, models]
        properties:
          mode: {enum: [auto, fixed], default: auto, description: "auto: the mapped experiments run at the chosen step; fixed: every run at the engine's default (the study still runs and is reported)"}
          steps_per_tc: {type: array, minItems: 1, items: {type: number, minimum: 1}, description: "candidate steps per t_c (Verlet), the default among them"}
          default: {type: number, minimum: 1, description: "steps per t_c kept when no coarser step is established (the engine's, params.hpp)"}
          reference: {type: number, minimum: 1, description: "the fine reference, finer than every candidate; may be left out (~) where extrapolate is given: then only the fit can establish a step"}
          seeds: {type: integer, minimum: 1, description: "runs per model, width and step"}
          transient: {type: number, minimum: 0, description: "s after the exit opens, before the window"}
          window: {type: number, exclusiveMinimum: 0, description: "s, the measurement window of a study run"}
          blocks: {type: integer, minimum: 2, description: "block averages per window (the block error)"}
          fraction: {type: number, exclusiveMinimum: 0, description: "tolerance = fraction x the experiment's predicted statistical error (of beta for fitted sweeps, of Q otherwise)"}
          extrapolate:
            type: object
            description: "Richardson-style: Q = a + b h^order fitted over every step (h = 1/steps per t_c), the candidates' biases from the fit where it describes the data (workflow/scripts/timestep_choice.py); absent: the direct biases against the reference"
            additionalProperties: false
            required: [order, ladder, seeds]
            properties:
              order: {type: number, exclusiveMinimum: 0, description: "the integrator's order in h (Verlet with damping: 1, the numerics study's Table of orders)"}
              ladder: {type: array, items: {type: number, minimum: 1}, description: "coarse steps per t_c run only for the fit, coarser than the default; never chosen"}
              seeds: {type: integer, minimum: 1, description: "runs per model, width and ladder step (at least the study's seeds)"}
          floor:
            type: object
            additionalProperties: false
            required: [safety, cases]
            properties:
              safety: {type: number, minimum: 1, description: "the floor is safety / (smallest stable dt/t_c of the settling boxes, data/numerics_stability.csv)"}
              cases: {type: array, items: {type: string, pattern: "^[A-Za-z0-9_]+$"}, description: "dense extreme scenes (scenes/numerics/<case>.yaml) that must stay stable at the chosen step and every finer one"}
          models:
            type: object
            minProperties: 1
            description: "study model name -> the scene (and overrides) that stands for the experiments mapped to it"
            propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9._-]*$"}
            additionalProperties:
              type: object
              additionalProperties: false
              required: [scene]
              properties:
                scene: {type: string}
                set: {$ref: "#/definitions/overrides"}
          experiments:
            type: object
            description: "experiment -> study model, or value -> study model; experiments not named run at the engine's default"
            additionalProperties:
              anyOf:
                - {type: string}
                - {type: object, additionalProperties: {type: string}}
  crosscheck:
    type: object
    description: "the Box2D cross-check (workflow/studies/crosscheck.py, issue 4)"
    additionalProperties: false
    default:
      cases: scenes/crosscheck
      scene: scenes/crosscheck/silo.yaml
      d: 0.36
      D_over_d: [5, 6, 8]
      seeds: 1
      set: {measure.transient: 2.0, measure.window: 5.0, measure.blocks: 4}
      box2d: {dt: 0.01, velocity_iterations: 8, position_iterations: 3}
      tolerance: 0.1
      probe: {set: {contact.k_t: 1.0e+6}, D_over_d: [6]}
    properties:
      cases: {type: string, description: "directory of the simple-case scenes"}
      scene: {type: string, description: "the disk-silo scene that both engines run"}
      d: {type: number, exclusiveMinimum: 0, description: "disk diameter d (m): exit width = D/d * d"}
      D_over_d: {type: array, minItems: 3, items: {type: number, exclusiveMinimum: 0}}
      seeds:
        description: "N (seeds 1..N) or an explicit list of seeds, the same for both engines"
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      set: {$ref: "#/definitions/overrides"}
      box2d:
        type: object
        additionalProperties: false
        properties:
          dt: {type: number, exclusiveMinimum: 0, description: "s, Box2D time step"}
          velocity_iterations: {type: integer, minimum: 1}
          position_iterations: {type: integer, minimum: 0}
      tolerance: {type: number, exclusiveMinimum: 0, description: "relative difference of Q the engines should meet"}
      probe:
        type: object
        additionalProperties: false
        description: "extra exitflow runs with these overrides (e.g. a stiffer k_t) at these widths, same seeds"
        properties:
          set: {$ref: "#/definitions/overrides"}
          D_over_d: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
  movies:
    type: object
    description: "movies of the flow (workflow/studies/movies.py): one short run with frames per movie, drawn by exitflow-render"
    additionalProperties: false
    default:
      table1: [granular-2.0, pedestrian-2.0]
      helbing: {v0: 5.0}
      seed: 1
      duration: 1.5
      fps: 10
      paraview: []
      size: 160
      color: speed
      poster: 0.5
      gif: {frames: 5, size: 96, fps: 5}
    properties:
      table1:
        type: array
        uniqueItems: true
        items: {type: string}
        description: "variants of the table1 experiment to film (its scene, exit width and the config's defaults)"
      helbing:
        description: "Helbing's room (the helbing block's scene and set) at desired speed v0, driving.g = v0 / tau; null for none"
        oneOf:
          - {type: "null"}
          - type: object
            additionalProperties: false
            required: [v0]
            properties:
              v0: {type: number, exclusiveMinimum: 0, description: "m/s"}
      seed: {type: integer, minimum: 0, default: 1}
      duration: {type: number, exclusiveMinimum: 0, description: "s of simulated time shown, from 0.5 s before the first exit"}
      fps: {type: number, exclusiveMinimum: 0, description: "frames per second; the runs write a frame every 1/fps s (real time)"}
      paraview:
        type: array
        uniqueItems: true
        items: {type: string}
        default: []
        description: "movies whose runs also write ParaView frames (vtk: frames.pvd, frames/*.vtp) beside the csv frames the renderer reads"
      size: {type: integer, minimum: 16, description: "px, the longer side of the MP4 and the poster"}
      color: {enum: [speed, force], default: speed, description: "particle colour: speed, or the sum of its contact-force magnitudes"}
      poster: {type: number, minimum: 0, maximum: 1, default: 0.5, description: "the poster frame, as a fraction of the movie"}
      gif:
        type: object
        additionalProperties: false
        properties:
          frames: {type: integer, minimum: 1, description: "frames spread over the movie"}
          size: {type: integer, minimum: 16, description: "px, the longer side"}
          fps: {type: number, exclusiveMinimum: 0}
  helbing:
    type: object
    description: "Helbing, Farkas & Vicsek's escape-panic room (workflow/rules/helbing.smk): escape time vs desired speed"
    additionalProperties: false
    required: [scene, v0, seeds, tau]
    default:
      scene: scenes/helbing_room.yaml
      v0: [0.8, 1.5, 5]
      seeds: 2
      tau: 0.5
      minimum: {neighbours: 1, replicates: 2000, seed: 2000}
      set: {particles.count: 40, bunker.width: 6.0, bunker.height: 6.0}
    properties:
      scene: {type: string, description: "the room's scene file, relative to the repository root"}
      v0:
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        description: "desired speeds (m/s); each run sets driving.v0 = v0 and driving.g = v0 / tau"
      tau: {type: number, exclusiveMinimum: 0, description: "s, relaxation time, fixed as in Helbing's model"}
      seeds:
        description: "N (seeds 1..N) or an explicit list of seeds, the same at every v0"
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      fraction:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.9
        description: "T_k is the time of the k-th exit, k = ceil(fraction N) (Helbing's first 180 of 200)"
      alpha:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.05
        description: "significance level of the one-sided Welch test of the verdict"
      minimum:
        type: object
        description: "the position of the minimum: a parabola in ln v0 over a window of the grid, bootstrap over the seeds"
        additionalProperties: false
        required: [neighbours, replicates, seed]
        properties:
          neighbours: {type: integer, minimum: 1, description: "grid points on each side of the smallest mean in the fit's window"}
          replicates: {type: integer, minimum: 100, description: "bootstrap replicates (the runs resampled within each v0)"}
          seed: {type: integer, minimum: 0, description: "seed of numpy's random Generator for the bootstrap"}
      set: {$ref: "#/definitions/overrides"}
  flowrates:
    type: object
    description: "why the flow rates are what they are (workflow/studies/flowrates.py): the exit's profiles and Janda's Q(D)"
    additionalProperties: false
    required: [fitted, profiles]
    properties:
      fitted:
        type: array
        items: {type: string}
        description: "experiments whose Q(D) fits (data/<exp>_fit.json) the three forms are compared on"
      profiles:
        type: array
        items: {type: string}
        description: "experiments whose runs' exit-line fields (measure.fields: exit, in the config's defaults) are read"
      tolerance: {type: number, exclusiveMinimum: 0, default: 0.03, description: "|Q_CG / Q - 1| allowed (dimensionless)"}
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: "a form fits when P(chi2 >= its chi2) >= alpha"}
  obstacles:
    type: object
    description: "obstacles before the exit (workflow/studies/obstacles/): Q, phi_c, v_c and clogging against a disk obstacle's height and size; claims C9, C10"
    additionalProperties: false
    required: [models, D_over_d, sizes, heights, seeds, clogging, loads]
    properties:
      models:
        type: object
        minProperties: 1
        description: "model name -> a value of a sweep experiment, its overrides, optionally its own grid"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [experiment, value]
          properties:
            experiment: {type: string, description: "a sweep experiment (experiments:)"}
            value: {type: [string, number], description: "one of its values (as in its run paths)"}
            set:                 # as definitions/overrides, but a key may name a capital symbol (social.A, social.B)
              type: object
              propertyNames: {pattern: "^[a-z_]+(\\.[A-Za-z_0-9]+)*$"}
              additionalProperties: {type: [number, string, boolean, array]}
            D_over_d: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
            sizes: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
            heights: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
            seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}]}
      D_over_d: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "exit widths in the experiment's d"}
      sizes: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "obstacle diameter / D"}
      heights: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "h / D, the obstacle's centre above the exit line"}
      seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}], description: "n (1..n) or a list"}
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: "level of the one-sided tests, Holm over each family"}
      delta: {type: number, exclusiveMinimum: 0, default: 0.05, description: "relative change of Q sized for (power) and C9's margin"}
      power: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.8}
      level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.95, description: "level of the intervals"}
      clogging:
        type: object
        additionalProperties: false
        required: [model, D_over_d]
        properties:
          model: {type: string, description: "a model of models: (with the clog breaker on)"}
          D_over_d: {type: number, exclusiveMinimum: 0, description: "one of its exit widths"}
          tmin_factor: {type: number, exclusiveMinimum: 0, default: 5, description: "lapse tail fit above this x the median lapse"}
          burst_factor: {type: number, exclusiveMinimum: 0, default: 5, description: "a burst ends at a lapse longer than this x the median lapse"}
      loads:
        type: object
        description: "forces on people with and without a column (workflow/studies/obstacles/loads.py)"
        additionalProperties: false
        required: [models, D_over_d, column, seeds, snapshots, door, helbing]
        properties:
          models: {type: array, items: {type: string}, description: "pedestrian models of models: (those absent in a profile are left out)"}
          D_over_d: {type: number, exclusiveMinimum: 0, description: "their exit width, in the experiment's d"}
          column:
            type: object
            additionalProperties: false
            required: [size, h]
            properties:
              size: {type: number, exclusiveMinimum: 0, description: "diameter / D"}
              h: {type: number, exclusiveMinimum: 0, description: "centre above the exit line / D"}
              offset: {type: number, default: 0, description: "lateral offset of the centre / D"}
          seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}]}
          snapshots: {type: integer, minimum: 1, description: "force snapshots per pedestrian run, evenly over its window"}
          door: {type: number, exclusiveMinimum: 0, description: "the door: centres within door x D of the exit's centre"}
          helbing:
            type: object
            additionalProperties: false
            required: [v0, seeds, times]
            properties:
              v0: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "m/s, in the helbing block's room"}
              seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}]}
              times: {type: array, minItems: 1, items: {type: number, minimum: 0}, description: "s after the door opened"}
              set: {type: object, description: "overrides of these runs, after the helbing block's (both arms)"}
  avalanches:
    type: object
    description: "avalanches and clogs (workflow/studies/avalanches.py): avalanche sizes, <s>(D/d), the lapse tail, the sizing for target_clogs"
    additionalProperties: false
    required: [models, D_over_d, seeds, set, target_clogs, budget_core_min, level, alpha, replicates, seed, tmin_factor, burst_factor]
    properties:
      models:
        type: object
        minProperties: 1
        description: "model name -> a value of a sweep experiment with the clog breaker on, its label and macro tag"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [experiment, value, label, tag]
          properties:
            experiment: {type: string, description: "a sweep experiment (experiments:)"}
            value: {type: [string, number], description: "one of its values (as in its run paths)"}
            label: {type: string, description: "the model in the paper's table and the figure"}
            tag: {type: string, pattern: "^[A-Za-z]+$", description: "letters of its macros (\\Av<tag>S, ...)"}
            set: {$ref: "#/definitions/overrides"}
            D_over_d: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
            seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}]}
      D_over_d: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}, description: "exit widths in the experiment's d"}
      seeds: {oneOf: [{type: integer, minimum: 1}, {type: array, minItems: 1, items: {type: integer}}], description: "n (1..n) or a list"}
      set:
        allOf: [{$ref: "#/definitions/overrides"}, {required: [measure.window]}]
        description: "overrides of every run, after the experiment's (measure.window: s of window per run)"
      target_clogs: {type: integer, minimum: 1, description: "clogs per width the statistics aim at; the sizing says what it costs"}
      budget_core_min: {type: number, exclusiveMinimum: 0, description: "core-minutes per model and width beyond which the paper states the cost instead of the statistics"}
      level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "the exponential form fits when p >= alpha"}
      replicates: {type: integer, minimum: 99, description: "parametric-bootstrap samples of the goodness-of-fit test"}
      seed: {type: integer, minimum: 0}
      tmin_factor: {type: number, exclusiveMinimum: 0}
      burst_factor: {type: number, exclusiveMinimum: 0}
  social:
    type: object
    description: "the paper's model with social repulsion, clogging statistics, claim C8 (workflow/rules/social.smk; run paths: workflow/scripts/social_design.py)"
    additionalProperties: false
    required: [scene, d, aspects, mu, repulsion, desire, g, tau, D_over_d, v0, seeds, steady, evacuation, silo, clogging]
    properties:
      scene: {type: string, description: "the room's scene file (pedestrian model, forces: [social])"}
      d: {type: number, exclusiveMinimum: 0, description: "m, reference diameter: exit width = D/d * d"}
      aspects: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 1}, description: "stadium aspect ratios"}
      mu: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0}, description: "Coulomb friction values"}
      repulsion:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [none, social]}
        description: "none: forces: []; social: forces: [social] with the scene's A, B"
      desire:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [paper, helbing]}
        description: "paper: driving.g = g fixed, drag g/v0; helbing: tau fixed, driving.g = v0/tau"
      g: {type: number, exclusiveMinimum: 0, description: "m/s^2, the fixed desired acceleration of desire paper"}
      tau: {type: number, exclusiveMinimum: 0, description: "s, the fixed relaxation time of desire helbing"}
      D_over_d: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0}}
      v0: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0}, description: "m/s"}
      seeds:
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      alpha: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05, description: "level of the faster-is-slower tests (Bonferroni over neighbouring pairs)"}
      fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.9, description: "T_k: k = ceil(fraction N)"}
      steady:
        type: object
        additionalProperties: false
        properties: {set: {$ref: "#/definitions/overrides"}}
      evacuation:
        type: object
        additionalProperties: false
        properties: {set: {$ref: "#/definitions/overrides"}}
      silo:
        type: object
        additionalProperties: false
        required: [scene, mu, D_over_d, seeds]
        description: "the granular silo at narrow exits, for the clogging statistics"
        properties:
          scene: {type: string}
          mu: {type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0}}
          D_over_d: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0}}
          seeds:
            oneOf:
              - {type: integer, minimum: 1}
              - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
          set: {$ref: "#/definitions/overrides"}
      clogging:
        type: object
        additionalProperties: false
        required: [tmin_factor, burst_factor, level, fig2a]
        properties:
          tmin_factor: {type: number, exclusiveMinimum: 0, description: "the tail fit starts at this multiple of the set's median lapse"}
          burst_factor: {type: number, exclusiveMinimum: 0, description: "a burst ends at a lapse longer than this multiple of the median lapse"}
          level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "level of the interval of alpha"}
          fig2a:
            type: object
            additionalProperties: false
            required: [experiment, D_over_d]
            properties:
              experiment: {type: string, description: "the experiment whose runs at D_over_d are analysed"}
              D_over_d: {type: array, items: {type: number, exclusiveMinimum: 0}}
  bunker_size:
    type: object
    description: "the bunker-size study (workflow/studies/fidelity/): Q against particles.count and bunker.width per model"
    additionalProperties: false
    required: [models, counts, widths, seeds, headroom, tolerance]
    properties:
      models:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*(\\.[0-9]+)?$"}
        description: "name -> a value or variant of an experiment at one of exit_width (m) or D_over_d (-)"
        additionalProperties:
          type: object
          additionalProperties: false
          required: [experiment, value]
          properties:
            experiment: {type: string, description: "an experiment of the config"}
            value: {type: [string, number], description: "one of its values or variants"}
            exit_width: {type: number, exclusiveMinimum: 0, description: "m"}
            D_over_d: {type: number, exclusiveMinimum: 0, description: "-, exit width / the experiment's d"}
          oneOf:
            - required: [exit_width]
            - required: [D_over_d]
      counts: {type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}, description: "particles.count of the count series (at the model's bunker.width)"}
      widths: {type: array, minItems: 1, uniqueItems: true, items: {type: number, exclusiveMinimum: 0}, description: "m, bunker.width of the width series (count scaled with the width)"}
      seeds:
        description: "N (seeds 1..N) or an explicit list of seeds"
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      headroom: {type: number, minimum: 0, description: "m, added to the height the fill and re-injection band need where the scene's bunker.height is too low"}
      tolerance: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "-, Q within this fraction of its fitted deep/wide limit"}
      set: {$ref: "#/definitions/overrides"}
  sensitivity:
    type: object
    description: "the sensitivity of Table 1 to the open choices (workflow/studies/fidelity/): one row per choice"
    additionalProperties: false
    required: [models, seeds, headroom, choices]
    properties:
      models: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "variants of the table1 experiment"}
      seeds:
        description: "N (seeds 1..N) or an explicit list of seeds"
        oneOf:
          - {type: integer, minimum: 1}
          - {type: array, minItems: 1, items: {type: integer, minimum: 0}}
      headroom: {type: number, minimum: 0, description: "m, as bunker_size.headroom"}
      set: {$ref: "#/definitions/overrides"}
      choices:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$", not: {const: default}}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [set]
          properties:
            set: {$ref: "#/definitions/overrides"}
            models: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "the models it applies to (default: all)"}
  experiments:
    type: object
    minProperties: 1
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_]*$"}
    additionalProperties: {$ref: "#/definitions/experiment"}
  pedflow:
    type: object
    description: "the pedestrian model against bottleneck experiments with people (workflow/rules/pedflow.smk, workflow/scripts/pedflow.py)"
    additionalProperties: false
    default: {reference: reference/bottleneck_experiments.yaml, experiment: pedexp, level: 0.95}
    required: [reference, experiment, level]
    properties:
      reference: {type: string, description: "the published experiments (sources, widths in m, flows in 1/s, how read), relative to the repository root"}
      experiment: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_]*$", description: "an experiment of `experiments` with the pedestrian model, widths as D_over_d or exit_width (m)"}
      level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "two-sided level of the intervals and of the band comparison"}
