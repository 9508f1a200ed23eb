// Every parameter of a scene: its default here, and its key, unit, allowed values and meaning in the
// keys() of its struct, once (keys.hpp). A scene file (YAML) mirrors this structure key by key:
// `bunker.exit_width` in a scene sets `Params::bunker.exit_width` here; `exitflow show SCENE --json`
// lists every key with its unit, default, allowed values and meaning. The contact laws' own keys
// (contact.k_n, ...) are declared by the laws (laws/*.hpp) and kept in ContactParams::coefficients.
// The scene reader (scene.cpp) enforces the ranges, and the rules between keys (`validate`), naming the
// file, key, value and allowed range.
//
// Paper: "Scaling Laws in Granular Flow and Pedestrian Flow", Powders & Grains 2013.
// Coordinates: x horizontal, y up; the exit is centred at x = 0 in the floor at y = 0.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "exitflow/keys.hpp"

namespace exitflow {

// The contacts: the law (its own keys: laws/*.hpp) and what every law shares.
struct ContactParams {
  std::string law = "spring_dashpot";
  double mu = 0.3;
  double mu_wall = -1.0;
  // The paper's linear dashpot makes the normal force slightly attractive just before separation.
  // false: F_n is used as written (Eq. 4-6); true: F_n = max(0, F_n) in the force itself.
  // The friction cap always uses max(0, F_n).
  bool clamp_normal = false;
  // The mass of the dashpots' m_ij gamma v (laws/spring_dashpot.hpp, hertz_mindlin.hpp; the springs and
  // the inertia keep the reduced mass): "reduced", m_ij = m_i m_j / (m_i + m_j) as the paper's Eq. (6)
  // is written; "particle", the reading that the dashpot uses the particle's mass: for a pair their mean
  // mass (m_i + m_j) / 2, the same on both bodies so that Newton's third law holds, m for equal masses
  // (twice m_ij: twice the damping); against a wall both are m_i. A law without a dashpot (helbing)
  // ignores it.
  std::string damping_mass = "reduced";
  // The laws' own keys that the scene sets (contact.NAME -> value; laws/*.hpp declare them with their
  // unit, default and range, and read them: a key not here has its default).
  std::map<std::string, double> coefficients;
  // Threads of the step's loops: contacts, driving, integration, the list's displacement check.
  // Performance only: results bit-identical for any value (tests/test_scene.cpp); the workflow runs
  // one single-threaded simulation per core. Pays for large scenes only: 2 threads give
  // 1.34-1.38x on 10^5 disks (exitflow-bench --only wide_silo_1e5 --threads 2, docs/performance.md,
  // round two, part four, 56e35e5).
  int threads = 1;
  // Vector instructions (Google Highway, the best instruction set of the CPU chosen at run time:
  // contacts_simd.hpp) for the contacts of disks and stadia, the segment tests of polygons' edge pairs
  // (any law), and the closest points of stadium pairs and of stadia against walls in the forces at a
  // distance. Performance only: the results are bit-identical to the scalar loops (false),
  // tests/test_simd.cpp.
  bool simd = true;
  // Renumbering by cell, the first build included (0: never, the default). Performance only, for large
  // scenes whose filling order leaves partners far apart in memory (neighbours.hpp). Every output names
  // the scene's ids (bodies.hpp), but each force then receives its terms in another order, so a run is
  // not bit-identical to one with sort_every = 0: the same physics up to round-off (tests/test_sort.cpp).
  int sort_every = 0;

  void keys(KeyTable& t) {
    t.add({"law", "", &law, {}, {}, "contact law", Registered::contact_law});
    if (t.law_keys) t.law_keys(coefficients, t);
    t.add({"mu", "", &mu, closed(0, 10), {}, "Coulomb friction mu: |k_t xi| <= mu F_n"});
    t.add({"mu_wall", "(< 0: same as mu)", &mu_wall, closed(-1, 10), {}, "friction against walls; < 0 means \"same as mu\""});
    t.add({"clamp_normal", "", &clamp_normal, {}, {}, "true: F_n = max(0, F_n) in the force itself (the friction cap always clamps)"});
    t.add({"damping_mass", "", &damping_mass, {}, {"reduced", "particle"},
           "mass of the dashpots m gamma v: reduced, m_ij (Eq. 6 as written); particle, the mean mass (m_i + m_j)/2 "
           "of the pair (m for equal masses; m_i against a wall)"});
    t.add({"threads", "", &threads, closed(1, 256), {}, "OpenMP threads of the step's loops (results bit-identical for any value)"});
    t.add({"simd", "", &simd, {}, {}, "vector instructions for disk and stadium contacts, polygons' segment tests and stadia's forces at a distance (results bit-identical to false)"});
    t.add({"sort_every", "rebuilds (0: off)", &sort_every, closed(0, 1e9), {}, "renumber the bodies by cell at every this many list builds (performance; ids in outputs unchanged; not bit-identical to 0)"});
  }
};

// Driving force, Eq. (3): F0 = m (v0 e - v) / tau, i.e. g = v0/tau and drag gamma = g/v0.
// The random force the paper's outlook asks for (driving.hpp, Noise): on every active particle, every
// step, F = noise sqrt(noise_time / dt) (xi_x, xi_y), xi independent standard Gaussians. Its impulse
// over a time T has variance noise^2 noise_time T whatever dt is (white noise of intensity
// noise^2 noise_time): a free particle with drag gamma reaches <v_x^2> = noise^2 noise_time / (2 gamma m^2).
struct DrivingParams {
  double g = 1.0;
  double v0 = 6.0;
  double noise = 0.0;
  double noise_time = 1.0;

  void keys(KeyTable& t) {
    t.add({"g", "m/s^2", &g, closed(0, 1e3), {}, "desired acceleration / gravity g = v0/tau"});
    t.add({"v0", "m/s", &v0, {0, kInf, true, false}, {}, "desired / terminal speed v0 (.inf: no drag)"});
    t.add({"noise", "N (0: off)", &noise, closed(0, 1e9), {}, "amplitude sigma (0: off)"});
    t.add({"noise_time", "s", &noise_time, open_lo(0, 1e6), {}, "the time over which sigma is the root-mean-square force"});
  }
};

// Pedestrian model: the desired direction e points at the exit and a torque turns the shoulder line
// (the stadium's long axis) perpendicular to e. Torque law (a damped angular spring):
//   T = I * ( -omega_rot^2 * wrap(theta - theta_desired) - 2 * zeta * omega_rot * omega )
// with wrap() into [-pi/2, pi/2) since a stadium is symmetric under a half turn.
// Target of e: the nearest point of the exit opening (shrunk by the particle radius at each side),
// moved `target_depth` behind the exit line. Once past the exit line, e = -y.
struct PedestrianParams {
  double omega_rot = 4.0;
  double zeta = 1.0;
  double target_depth = 0.5;

  void keys(KeyTable& t) {
    t.add({"omega_rot", "1/s", &omega_rot, closed(0, 1e3), {}, "natural angular frequency of the orientation spring"});
    t.add({"zeta", "", &zeta, closed(0, 100), {}, "damping ratio of the orientation spring (1 = critical)"});
    t.add({"target_depth", "m", &target_depth, closed(0, 1e3), {}, "target of e: this far behind the nearest point of the exit opening"});
  }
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
  double A = 2000.0;
  double B = 0.08;
  double anisotropy = 1.0;
  double range = 0.8;
  bool walls = true;

  void keys(KeyTable& t) {
    t.add({"A", "N", &A, nonnegative(), {}, "social repulsion strength A"});
    t.add({"B", "m", &B, positive(), {}, "social repulsion range B"});
    t.add({"anisotropy", "", &anisotropy, closed(0, 1), {}, "lambda in [0, 1] (1: isotropic)"});
    t.add({"range", "m (>= 3 social.B)", &range, positive(), {}, "cut-off gap (10 B: truncation exp(-10) = 4.5e-5 of A)"});
    t.add({"walls", "", &walls, {}, {}, "walls repel too"});
  }
};

// The population of moving particles: disks (aspect_ratio = 1), stadia ("spherocylinders") or regular
// sphero-polygons (sides >= 3).
struct ParticleParams {
  int count = 600;
  double diameter = 0.36;
  double diameter_min = 0.0;
  double diameter_max = 0.0;
  double aspect_ratio = 1.0;
  int sides = 0;
  double rounding = 0.5;
  std::string size_rule = "equal_area";
  double density = 1.0e3;
  double mass = 0.0;
  bool fixed_rotation = false;
  double initial_speed = 0.0;

  void keys(KeyTable& t) {
    t.add({"count", "", &count, closed(1, 1e8), {}, "number of particles N in the bunker"});
    t.add({"diameter", "m", &diameter, open_lo(0, 100), {}, "diameter d of the equal-area disk (monodisperse)"});
    t.add({"diameter_min", "m", &diameter_min, closed(0, 100), {}, "polydisperse lower bound; 0 = monodisperse"});
    t.add({"diameter_max", "m", &diameter_max, closed(0, 100), {}, "polydisperse upper bound (equal-area diameters, uniform)"});
    t.add({"aspect_ratio", "", &aspect_ratio, closed(1, 20), {}, "alpha = (L + 2r) / (2r) for a stadium of skeleton length L"});
    t.add({"sides", "(0: disk/stadium)", &sides, closed(0, 64), {}, "0: disk or stadium (aspect_ratio); >= 3: regular sphero-polygon"});
    t.add({"rounding", "(r / bounding radius)", &rounding, open_lo(0, 1), {}, "polygons: sweeping radius / bounding radius, r / (h + r), in (0, 1]"});
    t.add({"size_rule", "", &size_rule, {}, {"equal_area", "equal_width"}, "equal_area: area of a disk of diameter d; equal_width: 2r = d"});
    t.add({"density", "kg/m^2", &density, positive(), {}, "surface density rho, m = rho A"});
    t.add({"mass", "kg (0: density * area)", &mass, closed(0, 1e9), {}, "every particle's mass whatever its size (0: m = rho A); Helbing's 80 kg"});
    t.add({"fixed_rotation", "", &fixed_rotation, {}, {}, "true: the particles do not rotate (Helbing's point-like pedestrians)"});
    t.add({"initial_speed", "m/s", &initial_speed, closed(0, 1e4), {}, "random initial speed (random direction); used by kind: box"});
  }
};

// The bunker (silo / room). The floor is at y = 0 with a centred exit of width D. bunker.reinject =
// false is an evacuation: the run ends when the last particle has left.
struct BunkerParams {
  double width = 12.0;
  double height = 14.0;
  double exit_width = 2.73;
  double hopper_angle = 0.0;
  double settle_time = 3.0;
  double reinject_height = 0.0;
  double remove_depth = 1.0;
  bool reinject = true;

  void keys(KeyTable& t) {
    t.add({"width", "m", &width, open_lo(0, 1e6), {}, "inner width W"});
    t.add({"height", "m", &height, open_lo(0, 1e6), {}, "height of the side walls"});
    t.add({"exit_width", "m", &exit_width, closed(0, 1e6), {}, "exit width D"});
    t.add({"hopper_angle", "deg", &hopper_angle, {0, 80, false, true}, {}, "floor inclination (0 = flat floor)"});
    t.add({"settle_time", "s", &settle_time, closed(0, 1e6), {}, "exit closed by a lid while the initial filling settles"});
    t.add({"reinject_height", "m (0: auto)", &reinject_height, closed(0, 1e6), {}, "bottom of the re-injection band (up to the ceiling); 0 = auto (above the fill)"});
    t.add({"remove_depth", "m", &remove_depth, open_lo(0, 1e3), {}, "a particle below y = -remove_depth is removed and re-injected"});
    t.add({"reinject", "", &reinject, {}, {}, "re-inject particles that left (steady discharge)"});
  }
};

// An explicit body, for simple scenes (kind: explicit), e.g. collisions and inclines; a scene lists
// them under `bodies:`, each a map of these keys.
struct BodyParams {
  double x = 0, y = 0;
  double theta = 0;
  double vx = 0, vy = 0;
  double omega = 0;
  double diameter = 0.36;
  double aspect_ratio = 1.0;
  int sides = 0;
  double rounding = 0.5;
  bool fixed_rotation = false;

  void keys(KeyTable& t) {
    t.add({"x", "m", &x, {}, {}, "centre"});
    t.add({"y", "m", &y, {}, {}, "centre"});
    t.add({"theta", "rad", &theta, {}, {}, "orientation of the skeleton"});
    t.add({"vx", "m/s", &vx, {}, {}, "velocity"});
    t.add({"vy", "m/s", &vy, {}, {}, "velocity"});
    t.add({"omega", "rad/s", &omega, {}, {}, "angular velocity"});
    t.add({"diameter", "m", &diameter, open_lo(0, 100), {}, "equal-area (or equal-width) diameter, as particles.diameter"});
    t.add({"aspect_ratio", "", &aspect_ratio, closed(1, 20), {}, "as particles.aspect_ratio"});
    t.add({"sides", "(0: disk/stadium)", &sides, closed(0, 64), {}, "as particles.sides"});
    t.add({"rounding", "(r / bounding radius)", &rounding, open_lo(0, 1), {}, "as particles.rounding"});
    t.add({"fixed_rotation", "(bool)", &fixed_rotation, {}, {}, "true: infinite moment of inertia"});
  }
};

// A fixed wall: a sphero-segment from (x1, y1) to (x2, y2) with a rounding radius; a scene lists them
// under `walls:`, each a map of these keys.
struct WallParams {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double radius = 0.0;

  void keys(KeyTable& t) {
    t.add({"x1", "m", &x1, {}, {}, "one end"});
    t.add({"y1", "m", &y1, {}, {}, "one end"});
    t.add({"x2", "m", &x2, {}, {}, "the other end"});
    t.add({"y2", "m", &y2, {}, {}, "the other end"});
    t.add({"radius", "m", &radius, closed(0, 100), {}, "rounding radius"});
  }
};

// A fixed obstacle in the bunker (bunker.hpp, obstacles.hpp), placed relative to the exit centre (0, 0):
// its centre at (offset, h), h above the exit line into the bunker (the particles are at y > 0). A scene
// lists them under `obstacles:`, each a map of these keys. It becomes walls (Wall, bodies.hpp): a disk is
// one wall of length 0, a stadium or a segment one wall, a polygon one wall per edge; so it takes the
// walls' friction (contact.mu_wall, or its own mu) and, with social.walls, repels as a wall does.
struct ObstacleParams {
  std::string shape = "disk";
  double h = 1.0;
  double offset = 0.0;
  double radius = 0.5;
  double length = 0.0;
  int sides = 0;
  double rounding = 0.0;
  double angle = 0.0;
  double mu = -1.0;

  void keys(KeyTable& t) {
    t.add({"shape", "", &shape, {}, {"disk", "stadium", "segment", "polygon"}, "disk, stadium (spherocylinder), segment (a stadium of radius >= 0) or regular polygon"});
    t.add({"h", "m", &h, {}, {}, "height of the centre above the exit line (into the bunker)"});
    t.add({"offset", "m", &offset, {}, {}, "lateral position of the centre (x; the exit centre is at 0)"});
    t.add({"radius", "m", &radius, closed(0, 1e3), {}, "disk: radius; stadium, segment: sweeping radius; polygon: circumradius of its corners"});
    t.add({"length", "m", &length, closed(0, 1e3), {}, "stadium, segment: length of the skeleton (the caps' centres apart)"});
    t.add({"sides", "(polygon)", &sides, closed(0, 64), {}, "polygon: number of sides, >= 3"});
    t.add({"rounding", "m", &rounding, closed(0, 1e3), {}, "polygon: sweeping radius of its edges (0: sharp corners)"});
    t.add({"angle", "rad", &angle, {}, {}, "orientation: the skeleton's direction (stadium, segment) or its first corner's (polygon), from +x, counter-clockwise"});
    t.add({"mu", "(< 0: contact.mu_wall)", &mu, closed(-1, 10), {}, "its own Coulomb friction; < 0 means that of the walls"});
  }
};

struct IntegrationParams {
  std::string scheme = "verlet";
  double dt = 0.0;
  double steps_per_tc = 70.0;
  double t_end = 0.0;

  void keys(KeyTable& t) {
    t.add({"scheme", "", &scheme, {}, {}, "time integration scheme", Registered::scheme});
    t.add({"dt", "s (0: auto)", &dt, closed(0, 1), {}, "time step; 0 = auto: dt = t_c / steps_per_tc"});
    t.add({"steps_per_tc", "", &steps_per_tc, closed(1, 1e6), {}, "steps per contact duration t_c of the stiffest, lightest contact"});
    t.add({"t_end", "s (0: auto)", &t_end, closed(0, 1e7), {}, "simulated time limit; 0 = auto: settle + transient + window"});
  }
};

// Coarse-grained fields (measure.fields; fields.hpp; docs/outputs.md, "Fields"): the continuum fields of
// Weinhart, Thornton, Luding & Bokhove, Granular Matter 14, 289 (2012), averaged over the samples taken
// every fields_interval s in fields_window, at the points of a region: a grid of cell centres, a line,
// or the exit line y = 0 across the exit. The kernel W: gaussian, exp(-r^2 / 2 w^2) cut off at r = 3 w
// and normalised over that disc; lucy, the 2D Lucy polynomial of support c = w (MercuryCG's width of a
// polynomial is its cut-off; the smoothing of a Gaussian of width w is that of c = 3.35 w).
struct FieldsParams {
  std::string region = "none";
  std::string kernel = "gaussian";
  double width = 0.36;
  double interval = 0.01;
  std::vector<double> window;  // [] = the flow rate's window
  std::vector<double> x, y;    // grid; [] = the container
  int nx = 0, ny = 0;          // grid; 0 = auto
  std::vector<double> from = {0, 0}, to = {1, 0};  // line
  int points = 50;             // line, exit
  double margin = 0.0;         // exit
  bool stress = true;          // the contact stress (a sample step then records the contacts)

  void keys(KeyTable& t) {
    t.add({"fields", "", &region, {}, {"none", "grid", "line", "exit"}, "coarse-grained fields (fields.csv; a grid also fields.vti): none (off), a grid, a line, or the exit line y = 0 from -D/2 - fields_margin to D/2 + fields_margin"});
    t.add({"fields_kernel", "", &kernel, {}, {"gaussian", "lucy"}, "gaussian: standard deviation w, cut off at 3 w; lucy: 2D Lucy polynomial of support w"});
    t.add({"fields_width", "m", &width, open_lo(0, 1e3), {}, "kernel width w: the Gaussian's standard deviation, the Lucy polynomial's support"});
    t.add({"fields_interval", "s (0: every step)", &interval, closed(0, 1e7), {}, "a sample every this many seconds (rounded to whole steps)"});
    t.add({"fields_window", "s ([]: the flow rate's)", &window, nonnegative(), {}, "[t0, t1], the times sampled; [] = the flow rate's window [exit opening + transient, + window]"});
    t.add({"fields_x", "m ([]: the container)", &x, {}, {}, "grid: [x0, x1]; [] = the container's inner width"});
    t.add({"fields_y", "m ([]: the container)", &y, {}, {}, "grid: [y0, y1]; [] = from the floor, y = 0, to bunker.height"});
    t.add({"fields_nx", "cells (0: auto)", &nx, closed(0, 1e5), {}, "grid: cells along x, a point at each centre; 0 = cells as wide as the kernel's standard deviation (gaussian: w, lucy: 0.3 w)"});
    t.add({"fields_ny", "cells (0: auto)", &ny, closed(0, 1e5), {}, "grid: cells along y; 0 = as for fields_nx"});
    t.add({"fields_from", "m", &from, {}, {}, "line: [x, y] of its first point"});
    t.add({"fields_to", "m", &to, {}, {}, "line: [x, y] of its last point"});
    t.add({"fields_points", "", &points, closed(2, 1e6), {}, "line, exit: points, evenly spaced, both ends included"});
    t.add({"fields_margin", "m", &margin, closed(0, 1e3), {}, "exit: the line reaches this far beyond each edge of the exit (3 fields_width takes in all of the flux)"});
    t.add({"fields_stress", "", &stress, {}, {}, "the contact stress: a sample step records the contacts (the scalar contact loop; false: sc_* are nan, the vector path every step)"});
  }
};

// The clog breaker (measure.clog_break; bunker.hpp, break_clog; docs/outputs.md, "Clogs"): no exit for
// clog_break s (exit open, counted from the last exit or the last break) is a clog: the bodies whose
// centres lie within clog_break_radius of the exit centre are removed and re-injected like bodies that
// left (not counted as exits), the clog goes to clogs.csv, and the run goes on; the flowing-state Q
// (summary.json flow_rate_flowing) leaves out each arrest, from a clog's start to the first exit after
// its break. The run then ends at the first exit or break after the window's end, so that a lapse there
// is judged like any other. clog_time still stops a run whose breaks do not restart the flow.
// clog_break must be below clog_time, and exceed the flow's longest lapses and its restart from rest
// (about 1 s at g = 1).
// Frames (docs/outputs.md): the state every frame_interval s in each of frame_formats: vtk (ParaView:
// frames.pvd + frames/*.vtp, true shapes, contacts as lines), csv (frames/frame_K.csv + _contacts.csv).
// Trajectories in the PeTrack text format that PedPy reads (trajectories.txt, ids from 1, metres),
// plus the walls and the exit line as WKT (geometry.wkt).
// Checkpoints (docs/outputs.md, "Checkpoints"): the complete state every checkpoint_interval s of
// simulated time, to DIR/checkpoint.bin; `exitflow run --resume DIR` continues bit-identically.
struct MeasureParams {
  double transient = 10.0;
  double window = 40.0;
  int blocks = 8;
  double clog_time = 15.0;
  double clog_break = 0.0;
  double clog_break_radius = 0.0;
  double max_overlap = 0.5;
  std::vector<double> force_times;
  std::vector<double> snapshot_times;
  double energy_interval = 0.0;
  double frame_interval = 0.0;
  std::vector<std::string> frame_formats = {"vtk", "csv"};
  double trajectory_rate = 0.0;
  double checkpoint_interval = 0.0;
  FieldsParams fields;

  void keys(KeyTable& t) {
    t.add({"transient", "s", &transient, closed(0, 1e7), {}, "after the exit opens, ignored before measuring Q"});
    t.add({"window", "s", &window, open_lo(0, 1e7), {}, "measurement window for the flow rate Q"});
    t.add({"blocks", "", &blocks, closed(1, 1000), {}, "number of blocks for the block-average standard error of Q"});
    t.add({"clog_time", "s", &clog_time, open_lo(0, 1e7), {}, "no exit for this long (exit open) = clogged; the run stops"});
    t.add({"clog_break", "s (0: off)", &clog_break, closed(0, 1e7), {}, "clog breaker: no exit for this long = a clog, broken by removing the bodies at the exit; 0 = off (a clog stops the run)"});
    t.add({"clog_break_radius", "m (0: auto)", &clog_break_radius, closed(0, 1e6), {}, "the break removes the bodies whose centres lie this close to the exit centre; 0 = auto: exit_width/2 + the largest bounding diameter"});
    t.add({"max_overlap", "(fraction of the smaller radius)", &max_overlap, open_lo(0, 1), {}, "an overlap beyond this fraction of the smaller radius stops the run"});
    t.add({"force_times", "s", &force_times, nonnegative(), {}, "times at which contact forces are written"});
    t.add({"snapshot_times", "s", &snapshot_times, nonnegative(), {}, "times at which snapshots (shapes + forces) are written"});
    t.add({"energy_interval", "s (0: off)", &energy_interval, nonnegative(), {}, "interval for energy.csv (kinetic + elastic); 0 = off"});
    t.add({"frame_interval", "s (0: off)", &frame_interval, nonnegative(), {}, "interval of the frames (ParaView, movies)"});
    t.add({"frame_formats", "", &frame_formats, {}, {}, "formats of the frames", Registered::frame_format});
    t.add({"trajectory_rate", "1/s (0: off)", &trajectory_rate, closed(0, 1e4), {}, "frame rate of trajectories.txt (PeTrack text, for PedPy)"});
    t.add({"checkpoint_interval", "s (0: on a signal only)", &checkpoint_interval, nonnegative(), {}, "interval of checkpoint.bin (exitflow run --resume DIR)"});
    fields.keys(t);
  }
};

struct Params {
  std::string kind = "bunker";
  std::string model = "granular";
  std::uint64_t seed = 1;
  std::string source = "<scene>";  // the scene file's name, for error messages (not a parameter)
  ContactParams contact;
  std::vector<std::string> forces;  // [] = none
  SocialParams social;
  DrivingParams driving;
  PedestrianParams pedestrian;
  ParticleParams particles;
  BunkerParams bunker;
  IntegrationParams integration;
  MeasureParams measure;
  std::vector<BodyParams> bodies;  // kind: explicit
  std::vector<WallParams> walls;   // extra walls (any kind)
  std::vector<ObstacleParams> obstacles;  // fixed obstacles (any kind; obstacles.hpp)

  // Every key but those of bodies, walls and obstacles (BodyParams, WallParams, ObstacleParams), in the
  // order of the resolved scene.
  void keys(KeyTable& t) {
    t.add({"kind", "", &kind, {}, {}, "what the scene is", Registered::scene_kind});
    t.add({"model", "", &model, {}, {}, "what drives the particles", Registered::model});
    t.add({"seed", "", &seed, closed(0, 18446744073709551615.0), {}, "random seed (filling, polydispersity, re-injection)"});
    t.section("contact");
    contact.keys(t);
    t.section("");
    t.add({"forces", "", &forces, {}, {}, "forces at a distance that act (a list of names; [] = none)", Registered::distance_force});
    t.section("social");
    social.keys(t);
    t.section("driving");
    driving.keys(t);
    t.section("pedestrian");
    pedestrian.keys(t);
    t.section("particles");
    particles.keys(t);
    t.section("bunker");
    bunker.keys(t);
    t.section("integration");
    integration.keys(t);
    t.section("measure");
    measure.keys(t);
  }
};

}  // namespace exitflow
