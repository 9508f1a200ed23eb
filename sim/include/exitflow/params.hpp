// Every parameter of a scene, with its unit, default and the paper's symbol.
//
// This file is the one place where parameters are documented. A scene file (YAML) mirrors this
// structure key by key: `contact.k_n` in a scene sets `Params::contact.k_n` here. Ranges are
// enforced in scene.cpp (`validate`), which names the file, key, value and allowed range.
//
// Paper: "Scaling Laws in Granular Flow and Pedestrian Flow", Powders & Grains 2013.
// Coordinates: x horizontal, y up; the exit is centred at x = 0 in the floor at y = 0.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace exitflow {

// Contact law, Eqs. (4)-(6).
struct ContactParams {
  std::string law = "spring_dashpot";  // contact law (laws/*.hpp, contact_laws() in contacts.cpp)
  double k_n = 1.0e6;       // N/m, normal stiffness k_n, Eq. (5)
  double k_t = 1.0e5;       // N/m, tangential stiffness k_t, Eq. (5)
  double mu = 0.3;          // -, Coulomb friction mu: |k_t xi| <= mu F_n
  double mu_wall = -1.0;    // -, friction against walls; < 0 means "same as mu"
  double gamma_n = 40.0;    // 1/s, normal viscous coefficient gamma_n, Eq. (6)
  double gamma_t = 0.0;     // 1/s, tangential viscous coefficient gamma_t, Eq. (6)
  // The paper's linear dashpot makes the normal force slightly attractive just before separation.
  // false: F_n is used as written (Eq. 4-6); true: F_n = max(0, F_n) in the force itself.
  // The friction cap always uses max(0, F_n).
  bool clamp_normal = false;
  // contact.law: helbing (laws/helbing.hpp, Helbing, Farkas & Vicsek 2000) uses these two instead:
  double k_body = 1.2e5;    // N/m (kg/s^2), body force k delta
  double kappa = 2.4e5;     // kg/(m s), sliding friction kappa delta v_t
  // -, OpenMP threads of the step's loops: contacts, driving, integration, the list's displacement
  // check (performance only: results are bit-identical for any value, tests/test_scene.cpp; the
  // workflow runs one single-threaded simulation per core). Pays for large scenes only: 2 threads give
  // 1.34-1.38x on 10^5 disks (exitflow-bench --only wide_silo_1e5 --threads 2, docs/performance.md,
  // round two, part four, 56e35e5).
  int threads = 1;
  // -, vector instructions for the contacts of disk and stadium scenes with the spring_dashpot law, for
  // the segment tests of polygons' edge pairs (any law), and for the closest points of stadium pairs
  // and of stadia against walls in the forces at a distance (Google Highway, the best
  // instruction set of the CPU chosen at run time: contacts_simd.hpp). Performance only: the results
  // are bit-identical to the scalar loops (false), tests/test_simd.cpp.
  bool simd = true;
  // -, renumber the bodies by cell at every sort_every-th build of the neighbour list, the first build
  // included (0: never, the default). Performance only, for large scenes whose filling order leaves
  // partners far apart in memory (neighbours.hpp). Every output names the scene's ids (bodies.hpp), but
  // each force then receives its terms in another order, so a run is not bit-identical to one with
  // sort_every = 0: the same physics up to round-off (tests/test_sort.cpp).
  int sort_every = 0;
};

// Driving force, Eq. (3): F0 = m (v0 e - v) / tau, i.e. g = v0/tau and drag gamma = g/v0.
struct DrivingParams {
  double g = 1.0;   // m/s^2, desired acceleration / gravity g = v0/tau
  double v0 = 6.0;  // m/s, desired / terminal speed v0 (may be .inf: no drag)
  // The random force the paper's outlook asks for (driving.hpp, Noise): on every active particle, every
  // step, F = noise sqrt(noise_time / dt) (xi_x, xi_y), xi independent standard Gaussians. Its impulse
  // over a time T has variance noise^2 noise_time T whatever dt is (white noise of intensity
  // noise^2 noise_time): a free particle with drag gamma reaches <v_x^2> = noise^2 noise_time / (2 gamma m^2).
  double noise = 0.0;       // N, amplitude sigma (0: off)
  double noise_time = 1.0;  // s, the time over which sigma is the root-mean-square force
};

// Pedestrian model: the desired direction e points at the exit and a torque turns the shoulder line
// (the stadium's long axis) perpendicular to e. Torque law (a damped angular spring):
//   T = I * ( -omega_rot^2 * wrap(theta - theta_desired) - 2 * zeta * omega_rot * omega )
// with wrap() into [-pi/2, pi/2) since a stadium is symmetric under a half turn.
struct PedestrianParams {
  double omega_rot = 4.0;  // 1/s, natural angular frequency of the orientation spring
  double zeta = 1.0;       // -, damping ratio of the orientation spring (1 = critical)
  // Target of e: the nearest point of the exit opening (shrunk by the particle radius at each side),
  // moved `target_depth` behind the exit line. Once past the exit line, e = -y.
  double target_depth = 0.5;  // m
};

// Forces at a distance (stage 3, distance_forces.hpp): the kinds named in Params::forces act between
// particles (and between a particle and a wall) whose surfaces are closer than the kind's range.
// Social repulsion (Helbing, Farkas & Vicsek, Nature 407, 487 (2000)), at surface gap s (skeleton
// distance minus both radii; s < 0 when overlapping), on i from j, along n_ij (from j to i):
//   f_ij = A exp(-s/B) w(phi) n_ij,  w = lambda + (1 - lambda) (1 + cos phi)/2,
// phi the angle between i's desired direction e_i and -n_ij (lambda = 1: isotropic). Cut off at s = range:
// the force jumps from A exp(-range/B) to 0 there (relative truncation error exp(-range/B), reported by
// `exitflow show`; range >= 3 B is enforced).
struct SocialParams {
  double A = 2000.0;       // N, strength A
  double B = 0.08;         // m, range B
  double anisotropy = 1.0; // -, lambda in [0, 1] (1: isotropic)
  double range = 0.8;      // m, cut-off gap (10 B: truncation exp(-10) = 4.5e-5 of A)
  bool walls = true;       // walls repel too (same A, B; lambda with the wall's normal)
};

// The population of moving particles: disks (aspect_ratio = 1), stadia ("spherocylinders") or regular
// sphero-polygons (sides >= 3).
struct ParticleParams {
  int count = 600;               // -, number of particles N in the bunker
  double diameter = 0.36;        // m, diameter d of the equal-area disk (monodisperse)
  double diameter_min = 0.0;     // m, polydisperse lower bound; 0 = monodisperse
  double diameter_max = 0.0;     // m, polydisperse upper bound (equal-area diameters, uniform)
  double aspect_ratio = 1.0;     // -, alpha = (L + 2r) / (2r) for a stadium of skeleton length L
  int sides = 0;                 // -, 0: disk or stadium (aspect_ratio); >= 3: regular sphero-polygon
  double rounding = 0.5;         // -, polygons: sweeping radius / bounding radius, r / (h + r), in (0, 1]
  std::string size_rule = "equal_area";  // equal_area (area of a disk of diameter d) | equal_width (2r = d)
  double density = 1.0e3;        // kg/m^2, surface density rho, m = rho A
  double mass = 0.0;             // kg, every particle's mass whatever its size (0: m = rho A); Helbing's 80 kg
  bool fixed_rotation = false;   // true: the particles do not rotate (Helbing's point-like pedestrians)
  double initial_speed = 0.0;    // m/s, random initial speed (random direction); used by kind: box
};

// The bunker (silo / room). The floor is at y = 0 with a centred exit of width D.
struct BunkerParams {
  double width = 12.0;          // m, inner width W
  double height = 14.0;         // m, height of the side walls
  double exit_width = 2.73;     // m, exit width D
  double hopper_angle = 0.0;    // deg, floor inclination (0 = flat floor)
  double settle_time = 3.0;     // s, exit closed by a lid while the initial filling settles
  double reinject_height = 0.0; // m, bottom of the re-injection band (up to the ceiling); 0 = auto (above the fill)
  double remove_depth = 1.0;    // m, a particle below y = -remove_depth is removed and re-injected
  bool reinject = true;         // re-inject particles that left (steady discharge); false: an evacuation,
                                // the run ends when the last particle has left
};

// An explicit body, for simple scenes (kind: explicit), e.g. collisions and inclines.
struct BodyParams {
  double x = 0, y = 0;          // m, centre
  double theta = 0;             // rad, orientation of the skeleton
  double vx = 0, vy = 0;        // m/s
  double omega = 0;             // rad/s
  double diameter = 0.36;       // m, equal-area (or equal-width) diameter as in ParticleParams
  double aspect_ratio = 1.0;    // -
  int sides = 0;                // -, as ParticleParams::sides
  double rounding = 0.5;        // -, as ParticleParams::rounding
  bool fixed_rotation = false;  // true: infinite moment of inertia
};

// A fixed wall: a sphero-segment from (x1,y1) to (x2,y2) with rounding radius r (m).
struct WallParams {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // m
  double radius = 0.0;                    // m
};

struct IntegrationParams {
  std::string scheme = "verlet";  // verlet | euler (semi-implicit) | gear5 (Gear predictor-corrector)
  double dt = 0.0;                // s, time step; 0 = auto: dt = t_c / steps_per_tc
  double steps_per_tc = 70.0;     // -, steps per contact duration t_c of the stiffest, lightest contact
  double t_end = 0.0;             // s, simulated time limit; 0 = auto: settle + transient + window
};

struct MeasureParams {
  double transient = 10.0;      // s, after the exit opens, ignored before measuring Q
  double window = 40.0;         // s, measurement window for the flow rate Q
  int blocks = 8;               // -, number of blocks for the block-average standard error of Q
  double clog_time = 15.0;      // s, no exit for this long (exit open) = clogged; the run stops
  // The clog breaker (bunker.hpp, break_clog; docs/outputs.md, "Clogs"): no exit for clog_break s (exit
  // open, counted from the last exit or the last break) is a clog: the bodies whose centres lie within
  // clog_break_radius of the exit centre are removed and re-injected like bodies that left (not counted
  // as exits), the clog goes to clogs.csv, and the run goes on; the flowing-state Q (summary.json
  // flow_rate_flowing) leaves out each arrest, from a clog's start to the first exit after its break. The
  // run then ends at the first exit or break after the window's end, so that a lapse there is judged like
  // any other. clog_time still stops a run whose breaks do not restart the flow. 0 = off: a clog stops the
  // run. clog_break must exceed the flow's longest lapses and its restart from rest (about 1 s at g = 1).
  double clog_break = 0.0;         // s, 0 = off; < clog_time
  double clog_break_radius = 0.0;  // m, 0 = auto: exit_width / 2 + the largest body's bounding diameter
  double max_overlap = 0.5;     // -, an overlap beyond this fraction of the smaller radius stops the run
  std::vector<double> force_times;     // s, times at which contact forces are written
  std::vector<double> snapshot_times;  // s, times at which snapshots (shapes + forces) are written
  double energy_interval = 0.0; // s, interval for energy.csv (kinetic + elastic); 0 = off
  // Frames (docs/outputs.md): the state every frame_interval s in each of frame_formats: vtk (ParaView:
  // frames.pvd + frames/*.vtp, true shapes, contacts as lines), csv (frames/frame_K.csv + _contacts.csv).
  double frame_interval = 0.0;  // s, 0 = no frames
  std::vector<std::string> frame_formats = {"vtk", "csv"};  // output_formats() in output.cpp
  // Trajectories in the PeTrack text format that PedPy reads (trajectories.txt, ids from 1, metres),
  // plus the walls and the exit line as WKT (geometry.wkt); 0 = off.
  double trajectory_rate = 0.0;  // frames/s
  // Checkpoints (docs/outputs.md, "Checkpoints"): the complete state every checkpoint_interval s of
  // simulated time, to DIR/checkpoint.bin; `exitflow run --resume DIR` continues bit-identically.
  double checkpoint_interval = 0.0;  // s, 0 = only when stopped by SIGTERM/SIGINT
};

struct Params {
  // bunker: silo/room with an exit and re-injection; box: closed box W x H filled like the bunker
  // (no exit; for energy and stability studies); explicit: only the listed bodies and walls.
  std::string kind = "bunker";
  std::string model = "granular";  // granular (gravity -y) | pedestrian (target = exit, torque)
  std::uint64_t seed = 1;       // random seed (filling, polydispersity, re-injection)
  std::string source = "<scene>";  // the scene file's name, for error messages (not a parameter)
  ContactParams contact;
  std::vector<std::string> forces;  // forces at a distance (distance_forces.cpp registry), e.g. [social]; [] = none
  SocialParams social;
  DrivingParams driving;
  PedestrianParams pedestrian;
  ParticleParams particles;
  BunkerParams bunker;
  IntegrationParams integration;
  MeasureParams measure;
  std::vector<BodyParams> bodies;  // kind: explicit
  std::vector<WallParams> walls;   // extra walls (any kind)
};

}  // namespace exitflow
