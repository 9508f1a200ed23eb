# Copied verbatim from the project's shared/reference/published.yaml (the paper's published values and
# claims C1-C8) so that a clone of this repository runs on its own; configs point here. The additions:
# helbing_escape_panic at the end, another paper's (this project's external anchor), and claims C9, C10 (other papers').
# Values published in the paper (shared/paper/scaling-laws-granular-pedestrian-flow.md).
# The reproduction compares its own measurements against these; it never copies them into results.
source: "Scaling Laws in Granular Flow and Pedestrian Flow (Powders & Grains 2013)"

parameters:            # as stated in the paper's Model section
  k_n: 1.0e6           # N/m, normal stiffness
  k_t: 1.0e5           # N/m, tangential stiffness
  mu: 0.3              # Coulomb friction (Fig. 2a also uses 0, 0.25, 0.5)
  gamma_n: 40.0        # 1/s, normal viscous coefficient
  gamma_t: 0.0         # 1/s, tangential viscous coefficient
  g: 1.0               # m/s^2, desired acceleration (gravity analogue), g = v0/tau
  v0: 6.0              # m/s, terminal / desired speed; drag gamma = g/v0
  rho: 1.0e3           # kg/m^2, surface density, m = rho * area
  d: 0.3               # m, particle diameter (model section)
  d_mono: 0.36         # m, monodisperse diameter (Fig. 2b, 2c)
  d_poly: [0.2, 0.44]  # m, polydisperse diameter range (Fig. 2b)
  restitution_claimed: {normal: 0.3, tangential: 1.0}  # the paper's claim for gamma_n=40, gamma_t=0

table1:                # flow rate, particles crossing the exit per second, exit width 2.73 m
  exit_width: 2.73
  granular:   {aspect_1.1: 26.0046, aspect_2.0: 24.0638}
  pedestrian: {aspect_1.1: 25.7880, aspect_2.0: 19.1925}

power_law:             # Q ~ (D/d)^beta (Beverloo-type)
  granular_beta_range: [1.4, 1.7]   # "between 1.4 and 1.7", theory 3/2
  pedestrian_beta: {value: 1.9, err: 0.1}

force_categories:      # Fig. 2d, force F on a pedestrian, in N
  safe: [0, 1.0e2]
  in_danger: [1.0e2, 1.0e3]
  severely_injured: [1.0e3, 1.0e4]
  dead: [1.0e4, .inf]

claims:                # qualitative results, each to be reproduced or refuted with evidence
  - id: C1
    text: "Flow rate vs normalised exit width follows a power law; granular exponent 1.4-1.7 (Beverloo 3/2)."
  - id: C2
    text: "For mu != 0 the flow rate barely depends on mu (0.25 vs 0.5 similar); mu = 0 gives a clearly higher flow rate."
  - id: C3
    text: "Polydisperse (0.2-0.44 m) flows faster than monodisperse (0.36 m); the gap grows with exit width."
  - id: C4
    text: "Higher desired speed v0 gives a higher flow rate (no faster-is-slower from contact forces alone)."
  - id: C5
    text: "Table 1: aspect ratio 1.1 flows faster than 2.0 in both models; pedestrian flows slower than granular."
  - id: C6
    text: "Contact forces are non-democratic: few particles carry very large forces; the distribution changes with time."
  - id: C7
    text: "Pedestrian-like particles deviate from Beverloo: exponent 1.9 +- 0.1."
  - id: C8
    text: "Future work proposed by the paper: a social repulsive force (Helbing et al.) may produce faster-is-slower."
  # Not from the Powders & Grains paper: the paper's ref. [2] and a silo experiment, added by this project for the
  # obstacles study (workflow/studies/obstacles/), which judges them; workflow/scripts/claims.py judges C1-C8 only.
  - id: C9
    text: "An obstacle before the exit can raise the flow rate."
    source: "F. Alonso-Marroquin, S. I. Azeezullah, S. A. Galindo-Torres and L. M. Olsen-Kettle, Bottlenecks in granular flow: when does an obstacle increase the flow rate in an hourglass?, Phys. Rev. E 85, 020301(R) (2012); the paper's ref. [2]"
  - id: C10
    text: "An obstacle above the outlet reduces clogging (up to about two orders of magnitude fewer clogs) with little change of the flow rate."
    source: "I. Zuriguel, A. Janda, A. Garcimartin, C. Lozano, R. Arevalo and D. Maza, Silo clogging reduction by the presence of an obstacle, Phys. Rev. Lett. 107, 278001 (2011)"

# Not from the Powders & Grains paper: the external anchor of the escape-panic room (scenes/helbing_room.yaml,
# workflow/rules/helbing.smk), added by this project; the rest of this file is the copy of shared/.
helbing_escape_panic:
  source: "D. Helbing, I. Farkas and T. Vicsek, Simulating dynamical features of escape panic, Nature 407, 487-490 (2000); arXiv cond-mat/0009448"
  statement: "The escape time of 200 pedestrians from a 15 m x 15 m room through a 1 m door is smallest near a desired speed v0 of about 1.5 m/s and grows for larger v0 ('faster is slower'), at a fixed relaxation time tau = 0.5 s."
  figure: "Fig. 1c"
  where: "Fig. 1c; approximate: the project's notes (shared/notes/social-force-and-clogging.md) give it as shown only in a figure, recalled and not yet checked against the paper"
  v0_min: 1.5            # m/s, desired speed of the shortest escape time (approximate)
  setup:                 # the setup of the paper and of the authors' supporting page, for the comparison
    pedestrians: 200
    room: 15.0           # m, side of the square room
    door: 1.0            # m
    radius: [0.25, 0.35] # m, uniform
    mass: 80.0           # kg
    tau: 0.5             # s
    A: 2000.0            # N
    B: 0.08              # m
    k: 1.2e+5            # kg/s^2, body force
    kappa: 2.4e+5        # kg/(m s), sliding friction
    start: "at random in the room"
  integration:           # the authors' supporting page (coss.ethz.ch, 'Questions & Answers'): an adaptive step
    default_dt: 0.01     # s, DefaultDeltaT
    velocity_change_limit: 0.01   # VelocChangeLimit
    step_multiplier: 0.95         # TimeStepMultiplier
