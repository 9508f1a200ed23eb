// The Box2D run loop: same stopping rules (t_end, clogging) and the same outputs as run.cpp.
#include "crosscheck/run_box2d.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <box2d/box2d.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exitflow/measure.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"

namespace crosscheck {

int run_box2d(const exitflow::Params& p, const Box2DOptions& opt, const std::string& out_dir) {
  namespace fs = std::filesystem;
  fs::create_directories(out_dir);
  const auto path = [&](const std::string& name) { return (fs::path(out_dir) / name).string(); };
  fs::remove(path("summary.json"));
  const std::string scene_text = exitflow::to_yaml(p);
  exitflow::write_atomic(path("scene.yaml"), scene_text);

  const auto wall0 = std::chrono::steady_clock::now();
  Box2DWorld world(p, opt);
  const double open = world.exit_open_time();
  const double t_end = p.integration.t_end > 0 ? p.integration.t_end : open + p.measure.transient + p.measure.window;
  const long max_steps = static_cast<long>(std::ceil(t_end / world.dt() - 1e-9));
  const bool has_exit = world.scene().has_exit;

  std::string status = "ok", error;
  int code = 0;
  bool clogged = false;
  try {
    while (world.steps() < max_steps) {
      world.step();
      if (has_exit && world.exit_open() && world.time() - world.last_exit_time() > p.measure.clog_time) {
        clogged = true;
        status = "clogged";
        break;
      }
    }
  } catch (const std::runtime_error& e) {
    status = "unstable";
    error = e.what();
    code = 3;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  std::string exits_csv = "t,id,x\n";
  for (const auto& e : world.exits()) exits_csv += fmt::format("{},{},{}\n", e.t, e.id, e.x);
  exitflow::write_atomic(path("exits.csv"), exits_csv);
  std::string walls_csv = "x1,y1,x2,y2,r\n";  // the scene's walls (Box2D's are shifted by the skin)
  for (const auto& w : world.scene().walls)
    if (w.enabled) walls_csv += fmt::format("{},{},{},{},{}\n", w.a.x, w.a.y, w.b.x, w.b.y, w.r);
  exitflow::write_atomic(path("walls.csv"), walls_csv);

  nlohmann::json j = exitflow::flow_summary(p, world.exits(), open, world.time(), has_exit, clogged);
  j["engine"] = "box2d";
  j["status"] = status;
  if (!error.empty()) j["error"] = error;
  j["sim_time"] = world.time();
  j["dt"] = world.dt();
  j["steps"] = world.steps();
  j["particles"] = world.bodies().size();
  j["t_c"] = nullptr;  // rigid contacts: no contact duration
  j["restitution"] = world.restitution_pair();
  j["restitution_wall"] = world.restitution_wall();
  j["wall_seconds"] = wall;
  j["particle_steps_per_second"] =
      wall > 0 ? world.bodies().size() * static_cast<double>(world.steps()) / wall : 0.0;
  j["box2d"] = {{"version", fmt::format("{}.{}.{}", b2_version.major, b2_version.minor, b2_version.revision)},
                {"velocity_iterations", opt.velocity_iterations},
                {"position_iterations", opt.position_iterations},
                {"restitution_threshold", world.restitution_threshold()},
                {"skin", b2_polygonRadius},
                {"walls_shifted", opt.shift_walls}};
  j["seed"] = p.seed;
  j["scene_sha256"] = exitflow::sha256_hex(scene_text);
  j["version"] = exitflow::version();
  exitflow::write_atomic(path("summary.json"), j.dump(2) + "\n");
  return code;
}

}  // namespace crosscheck
