// The scene's geometry and population: walls, initial filling, and re-injection at the top.
//
// bunker: side walls at x = -W/2 and W/2 up to y = H, a ceiling at y = H, and a floor (flat, or a
//   hopper inclined by hopper_angle) with a centred exit of width D at y = 0. A lid closes the exit
//   for settle_time seconds. Particles are placed on a loose square lattice of pitch
//   s = 1.05 * 2 R_max (R = bounding radius) starting just above the floor, each jittered at random
//   within its lattice cell and given a random orientation: no overlaps by construction; they then
//   settle under the driving force with the lid closed. A particle that falls below
//   y = -remove_depth is parked and re-injected, at rest, at a random free position between
//   reinject_height (default: one pitch above the initial filling) and one pitch below the ceiling
//   (8 tries per step; a particle that finds no room waits for the next step).
// box: the same walls without exit (the floor is closed), random velocities of initial_speed.
// explicit: only bodies and walls listed in the scene.
// Obstacles (`obstacles:`, any kind; obstacles.hpp): walls after all others; the lattice leaves out the
// cells they come within half a pitch of, and re-injection the spots they overlap.
// Polydisperse: equal-area diameters uniform in [diameter_min, diameter_max].
#pragma once

#include <random>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/obstacles.hpp"
#include "exitflow/params.hpp"
#include "exitflow/random.hpp"
#include "exitflow/scene_kind.hpp"

namespace exitflow {


struct Scene {
  Bodies bodies;
  std::vector<Wall> walls;
  std::vector<ObstacleShape> obstacles;  // `obstacles:`, whose walls are walls[first_obstacle, end)
  int first_obstacle = 0;
  int lid = -1;               // index of the exit's lid in walls, or -1
  bool has_exit = false;      // bunker: exits are counted and particles re-injected
  double half_exit = 0;       // m
  double fill_top = 0;        // m, top of the initial lattice
  double reinject_y = 0;      // m, bottom of the re-injection band (top: height - pitch)
  double pitch = 0;           // m, lattice pitch s
};

// Builds walls and bodies for p.kind; throws SceneError (scene_error.hpp) when the population cannot fit.
Scene build_scene(const Params& p, std::mt19937_64& rng);

// Tries to place parked body i at a free spot of the re-injection band; returns true on success.
bool reinject(const Params& p, const Scene& s, Bodies& b, int i, std::mt19937_64& rng);

// The clog breaker's action (measure.clog_break; run.cpp decides when): parks every active body that
// has not crossed the exit line and whose centre lies within `radius` of the exit centre (0, 0), and
// queues it in `parked` for re-injection, as if it had left (it is not an exit). Those bodies hold the
// arch that spans the exit. Returns how many it removed.
int break_clog(Bodies& b, double radius, std::vector<int>& parked);
// measure.clog_break_radius, or its auto value: exit_width / 2 + the largest bounding diameter of b.
double clog_break_radius(const Params& p, const Bodies& b);

}  // namespace exitflow
