// Fixed obstacles in the bunker (`obstacles:`, params.hpp ObstacleParams): their shapes, the walls that
// make them, and the checks of their placement.
//
// Design: an obstacle is walls (bodies.hpp), so that the contacts (with the walls' friction or its
// own), the forces at a distance (the social repulsion from walls), the checkpoints and every output
// take it as they take walls. A disk is one wall of length 0 and radius r, a stadium or a segment one
// wall, a regular polygon one wall per edge, each swept by the polygon's rounding. The edges of a
// polygon share their corners: each knows its neighbours (Wall::prev, next), and a body touches (and
// is repelled by) an edge only where it is the polygon's closest one (edge_owns), so that the polygon
// acts once, at its closest point, as a sphero-polygon body does. What this leaves out: the spring of
// a contact that slides over a polygon's corner starts again on the next edge.
#pragma once

#include <string>
#include <vector>

#include "exitflow/bodies.hpp"
#include "exitflow/params.hpp"

namespace exitflow {

// An obstacle's geometry: its skeleton (1 point: a disk; 2: a stadium or segment; >= 3: a convex
// polygon, counter-clockwise) swept by a disk of radius r.
struct ObstacleShape {
  std::vector<Vec2> skeleton;  // m
  double r = 0;                // m
};

// The shape of `o`, centred at (o.offset, o.h).
ObstacleShape obstacle_shape(const ObstacleParams& o);
// The distance from point p to the obstacle's surface (m): <= 0 at or inside it.
double gap(const ObstacleShape& o, Vec2 p);
// Its outline, counter-clockwise, not closed: the skeleton's corners pushed out by r along `directions`
// evenly spaced directions (for each, the farthest corner along it); the corners alone when r = 0.
std::vector<Vec2> outline(const ObstacleShape& o, int directions = 32);
// The number of walls add_walls makes of it: 1 (disk, stadium, segment) or one per edge.
inline int wall_count(const ObstacleShape& o) { return o.skeleton.size() >= 3 ? static_cast<int>(o.skeleton.size()) : 1; }
// Appends the walls that make the obstacle (friction mu, < 0: the walls').
void add_walls(const ObstacleShape& o, double mu, std::vector<Wall>& walls);

// The placement checks (SceneError, naming obstacles[k]): with a container (`container`: its walls, the
// exit of half width half_exit, 0 without), an obstacle whose centre lies outside it, or which touches
// one of its walls or the exit line; in any scene, one that overlaps a body of `bodies:` (the bodies of
// `given` from index first_given) by more than 1 % of the body's radius (touching is allowed).
void check_obstacles(const Params& p, const std::vector<ObstacleShape>& obstacles, const std::vector<Wall>* container,
                     double half_exit, const Bodies& given, int first_given);

}  // namespace exitflow
