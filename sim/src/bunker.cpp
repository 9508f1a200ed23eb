// Scene construction and re-injection. See bunker.hpp.
#include "exitflow/bunker.hpp"

#include <algorithm>
#include <cmath>

#include "exitflow/obstacles.hpp"
#include "exitflow/scene_error.hpp"

namespace exitflow {
namespace {

double particle_diameter(const ParticleParams& pp, std::mt19937_64& rng) {
  if (pp.diameter_max > 0) return pp.diameter_min + (pp.diameter_max - pp.diameter_min) * uniform01(rng);
  return pp.diameter;
}

Shape make_shape(double d, double aspect_ratio, int sides, double rounding, const std::string& size_rule) {
  const bool equal_area = size_rule == "equal_area";
  return sides >= 3 ? polygon_from_diameter(d, sides, rounding, equal_area)
                    : shape_from_diameter(d, aspect_ratio, equal_area);
}

Shape population_shape(const ParticleParams& pp, double d) {
  return make_shape(d, pp.aspect_ratio, pp.sides, pp.rounding, pp.size_rule);
}

double largest_bounding_radius(const ParticleParams& pp) {
  return bounding_radius(population_shape(pp, pp.diameter_max > 0 ? pp.diameter_max : pp.diameter));
}

void add_wall(Scene& s, Vec2 a, Vec2 b) { s.walls.push_back({a, b, 0.0, true}); }

void build_container(const Params& p, Scene& s, bool with_exit) {
  const BunkerParams& bp = p.bunker;
  const double hw = 0.5 * bp.width, he = with_exit ? 0.5 * bp.exit_width : 0.0;
  const double rise = (hw - he) * std::tan(bp.hopper_angle * M_PI / 180.0);
  add_wall(s, {-hw, rise}, {-hw, bp.height});
  add_wall(s, {hw, rise}, {hw, bp.height});
  add_wall(s, {-hw, bp.height}, {hw, bp.height});
  add_wall(s, {-hw, rise}, {-he, 0});
  add_wall(s, {he, 0}, {hw, rise});
  if (with_exit) {
    s.has_exit = true;
    s.half_exit = he;
    if (bp.settle_time > 0) {
      s.lid = static_cast<int>(s.walls.size());
      add_wall(s, {-he, 0}, {he, 0});
    }
  }
}

void fill_lattice(const Params& p, Scene& s, std::mt19937_64& rng, const std::string& file) {
  const ParticleParams& pp = p.particles;
  const BunkerParams& bp = p.bunker;
  const double pitch = 1.05 * 2.0 * largest_bounding_radius(pp);
  const double hw = 0.5 * bp.width;
  const double rise = (hw - (s.has_exit ? s.half_exit : 0.0)) * std::tan(bp.hopper_angle * M_PI / 180.0);
  const int cols = static_cast<int>(std::floor(bp.width / pitch));
  if (cols < 1)
    throw SceneError(file, "bunker.width", bp.width, "must hold at least one particle: >= " +
                                                          std::to_string(pitch) + " m");
  const double x0 = -hw + 0.5 * (bp.width - cols * pitch);
  const double y0 = rise;
  // Cell c of the lattice (row c / cols, column c % cols) takes a particle unless an obstacle comes within
  // half a pitch of its centre (a particle keeps within that of it); `last` is the last cell filled.
  const auto centre = [&](int c) { return Vec2{x0 + (c % cols + 0.5) * pitch, y0 + (c / cols + 0.5) * pitch}; };
  const auto open_cell = [&](int c) {
    for (const ObstacleShape& o : s.obstacles)
      if (gap(o, centre(c)) <= 0.5 * pitch) return false;
    return true;
  };
  int last = -1;
  for (int placed = 0; placed < pp.count;) placed += open_cell(++last);
  const int rows = last / cols + 1;
  s.pitch = pitch;
  s.fill_top = y0 + rows * pitch;
  s.reinject_y = bp.reinject_height > 0 ? bp.reinject_height : s.fill_top + pitch;
  const double need = std::max(s.fill_top, s.reinject_y + 2 * pitch);  // band >= one pitch
  if (need > bp.height)
    throw SceneError(file, "bunker.height", bp.height,
                     "too low for " + std::to_string(pp.count) + " particles and the re-injection band: >= " +
                         std::to_string(need) + " m (or raise bunker.width, lower particles.count)");
  for (int k = 0; k <= last; ++k) {
    if (!open_cell(k)) continue;
    const Shape sh = population_shape(pp, particle_diameter(pp, rng));
    const double slack = std::max(0.0, 0.5 * pitch - bounding_radius(sh)) * 0.95;
    const double cx = x0 + (k % cols + 0.5) * pitch + slack * (2 * uniform01(rng) - 1);
    const double cy = y0 + (k / cols + 0.5) * pitch + slack * (2 * uniform01(rng) - 1);
    s.bodies.add(sh, pp.mass > 0 ? pp.mass / area(sh) : pp.density, cx, cy, 2 * M_PI * uniform01(rng),
                 pp.fixed_rotation);
    if (pp.initial_speed > 0) {
      const double a = 2 * M_PI * uniform01(rng);
      s.bodies.vx.back() = pp.initial_speed * std::cos(a);
      s.bodies.vy.back() = pp.initial_speed * std::sin(a);
    }
  }
}

}  // namespace

Scene build_scene(const Params& p, std::mt19937_64& rng) {
  Scene s;
  const std::string& file = p.source;
  const SceneKind& kind = scene_kinds().at(p.kind, "scene kind");
  for (const ObstacleParams& o : p.obstacles) s.obstacles.push_back(obstacle_shape(o));
  if (kind.container) {
    build_container(p, s, kind.exit);
    std::vector<Wall> container = s.walls;  // checked against the obstacles without the lid (the exit line)
    if (s.lid >= 0) container.erase(container.begin() + s.lid);
    check_obstacles(p, s.obstacles, &container, s.half_exit, s.bodies, 0);
    fill_lattice(p, s, rng, file);
  }
  const int first_given = s.bodies.size();
  for (const BodyParams& bp : p.bodies) {
    const Shape sh = make_shape(bp.diameter, bp.aspect_ratio, bp.sides, bp.rounding, p.particles.size_rule);
    const double rho = p.particles.mass > 0 ? p.particles.mass / area(sh) : p.particles.density;
    s.bodies.add(sh, rho, bp.x, bp.y, bp.theta, bp.fixed_rotation);
    s.bodies.vx.back() = bp.vx;
    s.bodies.vy.back() = bp.vy;
    s.bodies.w.back() = bp.omega;
  }
  for (const WallParams& w : p.walls) s.walls.push_back({{w.x1, w.y1}, {w.x2, w.y2}, w.radius, true});
  check_obstacles(p, s.obstacles, nullptr, 0, s.bodies, first_given);
  s.first_obstacle = static_cast<int>(s.walls.size());
  for (size_t k = 0; k < s.obstacles.size(); ++k) add_walls(s.obstacles[k], p.obstacles[k].mu, s.walls);
  return s;
}

const Registry<SceneKind>& scene_kinds() {
  static const Registry<SceneKind> r{
      {"bunker", {true, true}, "silo / room with a centred exit, lid and re-injection"},
      {"box", {true, false}, "the same container with a closed floor (energy and stability studies)"},
      {"explicit", {false, false}, "only the bodies and walls listed in the scene"},
  };
  return r;
}

bool reinject(const Params& p, const Scene& s, Bodies& b, int i, std::mt19937_64& rng) {
  const double hw = 0.5 * p.bunker.width;
  const double ri = b.h[i] + b.r[i];
  const int n = b.size();
  const double band = std::max(0.0, p.bunker.height - s.pitch - s.reinject_y - 2 * ri);
  for (int attempt = 0; attempt < 8; ++attempt) {
    const double x = -hw + ri + (2 * hw - 2 * ri) * uniform01(rng);
    const double y = s.reinject_y + ri + band * uniform01(rng);
    bool free = true;
    for (const ObstacleShape& o : s.obstacles) free = free && gap(o, {x, y}) > ri;
    for (int j = 0; j < n && free; ++j) {
      if (!b.active[j] || j == i) continue;
      const double reach = ri + b.h[j] + b.r[j];
      const double dy = b.y[j] - y;
      if (dy >= reach || dy <= -reach) continue;
      const double dx = b.x[j] - x;
      free = dx * dx + dy * dy >= reach * reach;
    }
    if (!free) continue;
    b.x[i] = x;
    b.y[i] = y;
    b.th[i] = 2 * M_PI * uniform01(rng);
    b.vx[i] = b.vy[i] = b.w[i] = 0;
    b.active[i] = 1;
    b.exited[i] = 0;
    return true;
  }
  return false;
}

int break_clog(Bodies& b, double radius, std::vector<int>& parked) {
  int removed = 0;
  for (int i = 0; i < b.size(); ++i) {
    if (!b.active[i] || b.exited[i] || b.x[i] * b.x[i] + b.y[i] * b.y[i] > radius * radius) continue;
    b.active[i] = 0;
    parked.push_back(i);
    ++removed;
  }
  return removed;
}

double clog_break_radius(const Params& p, const Bodies& b) {
  if (p.measure.clog_break_radius > 0) return p.measure.clog_break_radius;
  double rmax = 0;
  for (int i = 0; i < b.size(); ++i) rmax = std::max(rmax, b.h[i] + b.r[i]);
  return 0.5 * p.bunker.exit_width + 2 * rmax;
}

}  // namespace exitflow
