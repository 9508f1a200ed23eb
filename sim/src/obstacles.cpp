// Obstacles: shapes, walls, placement checks. See obstacles.hpp.
#include "exitflow/obstacles.hpp"

#include <cmath>

#include <fmt/format.h>

#include "exitflow/scene_error.hpp"

namespace exitflow {

ObstacleShape obstacle_shape(const ObstacleParams& o) {
  Shape s;  // as a body's (bodies.hpp): sweeping radius, skeleton half-length or circumradius, sides
  if (o.shape == "disk") s = {o.radius, 0.0, 0};
  else if (o.shape == "polygon") s = {o.rounding, o.radius, o.sides};
  else s = {o.radius, 0.5 * o.length, 0};  // stadium, segment
  ObstacleShape out;
  out.skeleton.resize(s.sides >= 3 ? s.sides : 2);
  out.skeleton.resize(skeleton_vertices(s, o.offset, o.h, o.angle, out.skeleton.data()));
  out.r = s.r;
  return out;
}

namespace {
// Whether p lies inside the skeleton polygon v[0, n) (counter-clockwise; never for a point or a segment).
bool inside(const Vec2* v, int n, Vec2 p) {
  if (n < 3) return false;
  for (int k = 0; k < n; ++k)
    if (cross(v[(k + 1) % n] - v[k], p - v[k]) < 0) return false;
  return true;
}

// The skeleton distance of the obstacle from a skeleton of nb vertices (0 when one lies in the other).
double distance(const ObstacleShape& o, const Vec2* b, int nb) {
  const int n = static_cast<int>(o.skeleton.size());
  if (inside(o.skeleton.data(), n, b[0]) || inside(b, nb, o.skeleton[0])) return 0;
  const Closest c = closest_skeletons(o.skeleton.data(), n, b, nb);
  return c.crossed ? 0.0 : c.distance;
}
}  // namespace

double gap(const ObstacleShape& o, Vec2 p) {
  const int n = static_cast<int>(o.skeleton.size());
  const double d = closest_skeletons(&p, 1, o.skeleton.data(), n).distance;
  return (inside(o.skeleton.data(), n, p) ? -d : d) - o.r;
}

std::vector<Vec2> outline(const ObstacleShape& o, int directions) {
  std::vector<Vec2> out;
  for (int k = 0; k < directions; ++k) {
    const double a = 2 * M_PI * k / directions;
    const Vec2 u{std::cos(a), std::sin(a)};
    Vec2 best = o.skeleton[0];
    for (const Vec2& v : o.skeleton) best = dot(v, u) > dot(best, u) ? v : best;
    const Vec2 q = best + o.r * u;
    if (out.empty() || norm(q - out.back()) > 1e-12) out.push_back(q);
  }
  while (out.size() > 1 && norm(out.front() - out.back()) <= 1e-12) out.pop_back();
  return out;
}

void add_walls(const ObstacleShape& o, double mu, std::vector<Wall>& walls) {
  const std::vector<Vec2>& v = o.skeleton;
  const int n = static_cast<int>(v.size());
  if (n < 3) {
    walls.push_back({v.front(), v.back(), o.r, true, mu});
    return;
  }
  const int base = static_cast<int>(walls.size());
  for (int k = 0; k < n; ++k) walls.push_back({v[k], v[(k + 1) % n], o.r, true, mu, base + (k + n - 1) % n, base + (k + 1) % n});
}

void check_obstacles(const Params& p, const std::vector<ObstacleShape>& obstacles, const std::vector<Wall>* container,
                     double half_exit, const Bodies& given, int first_given) {
  const std::string& file = p.source;
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const ObstacleShape& o = obstacles[k];
    const ObstacleParams& op = p.obstacles[k];
    const std::string key = fmt::format("obstacles[{}]", k);
    if (container) {
      // The centre inside the container: between the side walls, below the ceiling, above the floor
      // (flat, or the hopper's, rising from the exit's edges to the side walls).
      const BunkerParams& bp = p.bunker;
      const double hw = 0.5 * bp.width;
      const double rise = (hw - half_exit) * std::tan(bp.hopper_angle * M_PI / 180.0);
      const double ax = std::abs(op.offset);
      const double floor = ax <= half_exit ? 0.0 : rise * (ax - half_exit) / (hw - half_exit);
      if (ax >= hw)
        throw SceneError(file, key + ".offset", op.offset,
                         fmt::format("puts the obstacle outside the bunker: |offset| must be below bunker.width / 2 = {} m", hw));
      if (op.h <= floor || op.h >= bp.height)
        throw SceneError(file, key + ".h", op.h,
                         fmt::format("puts the obstacle outside the bunker: at offset {} m, h must be in ({}, bunker.height = {}) m",
                                     op.offset, floor, bp.height));
      // Clear of every wall of the container, and of the exit line.
      std::vector<Wall> lines = *container;
      if (half_exit > 0) lines.push_back({{-half_exit, 0}, {half_exit, 0}});
      for (size_t w = 0; w < lines.size(); ++w) {
        const Vec2 ends[2] = {lines[w].a, lines[w].b};
        if (distance(o, ends, 2) - o.r - lines[w].r > 0) continue;
        const bool exit = half_exit > 0 && w + 1 == lines.size();
        throw SceneError(file, key, "",
                         fmt::format("overlaps {} from ({}, {}) to ({}, {}): move it (h, offset) or make it smaller",
                                     exit ? "the exit line" : "the wall", ends[0].x, ends[0].y, ends[1].x, ends[1].y));
      }
    }
    // Clear of the bodies the scene lists (`bodies:`, stored from index first_given; the lattice's
    // filling keeps out of the obstacles by itself). A body may start touching one, as a contact at
    // rest does, by up to 1 % of its radius.
    for (int i = first_given; i < given.size(); ++i) {
      Vec2 v[kMaxEdges];
      const int nv = skeleton_vertices(given.shape(i), given.x[i], given.y[i], given.th[i], v);
      if (distance(o, v, nv) - o.r - given.r[i] < -0.01 * given.r[i])
        throw SceneError(file, key, "", fmt::format("overlaps bodies[{}] at ({}, {}): move one of them", i - first_given,
                                                    given.x[i], given.y[i]));
    }
  }
}

}  // namespace exitflow
