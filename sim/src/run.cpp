// The run loop: steps the world, records what the scene asks for, stops on clogging or instability,
// and writes the outputs (each through a temporary file; summary.json last).
#include "exitflow/run.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

#ifndef EXITFLOW_VERSION
#define EXITFLOW_VERSION "unknown"
#endif

namespace exitflow {

const char* version() { return EXITFLOW_VERSION; }

void write_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

nlohmann::json flow_summary(const Params& p, const std::vector<ExitEvent>& exits, double exit_open, double t,
                            bool has_exit, bool clogged) {
  const double w0 = exit_open + p.measure.transient;
  const double w1 = std::min(w0 + p.measure.window, t);
  const FlowRate q = has_exit ? flow_rate(exits, w0, w1, p.measure.blocks) : FlowRate{};
  nlohmann::json j;
  j["flow_rate"] = q.q;
  j["flow_rate_stderr"] = q.stderr_;
  j["clogged"] = clogged;
  j["exits"] = exits.size();
  j["exits_in_window"] = q.exits;
  j["window_start"] = w0;
  j["window_end"] = std::max(w0, w1);
  j["block_rates"] = q.block_rates;
  return j;
}

namespace {

std::string contacts_csv(const std::vector<ContactRecord>& contacts, double t) {
  std::string s = "t,i,j,cx,cy,nx,ny,fn,ft,f\n";
  for (const auto& c : contacts)
    s += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", t, c.i, c.j, c.cx, c.cy, c.nx, c.ny, c.fn, c.ft,
                     std::hypot(c.fn, c.ft));
  return s;
}

std::string particle_forces_csv(const World& w, const std::vector<ContactRecord>& contacts, double t) {
  const Bodies& b = w.bodies();
  std::vector<double> sum(b.size(), 0.0), fx(b.size(), 0.0), fy(b.size(), 0.0);
  for (const auto& c : contacts) {
    const double f = std::hypot(c.fn, c.ft);
    const double Fx = c.fn * c.nx - c.ft * c.ny, Fy = c.fn * c.ny + c.ft * c.nx;
    sum[c.i] += f;
    fx[c.i] += Fx;
    fy[c.i] += Fy;
    if (c.j >= 0) {
      sum[c.j] += f;
      fx[c.j] -= Fx;
      fy[c.j] -= Fy;
    }
  }
  std::string s = "t,id,f_sum,f_net\n";
  for (int i = 0; i < b.size(); ++i)
    if (b.active[i]) s += fmt::format("{},{},{},{}\n", t, i, sum[i], std::hypot(fx[i], fy[i]));
  return s;
}

std::string snapshot_csv(const World& w, double t) {
  const Bodies& b = w.bodies();
  std::string s = "t,id,x,y,theta,r,half_length,sides\n";
  for (int i = 0; i < b.size(); ++i)
    if (b.active[i])
      s += fmt::format("{},{},{},{},{},{},{},{}\n", t, i, b.x[i], b.y[i], b.th[i], b.r[i], b.h[i], b.sides[i]);
  return s;
}

std::string walls_csv(const World& w) {
  std::string s = "x1,y1,x2,y2,r\n";
  for (const auto& wl : w.walls())
    if (wl.enabled) s += fmt::format("{},{},{},{},{}\n", wl.a.x, wl.a.y, wl.b.x, wl.b.y, wl.r);
  return s;
}

// Next index k with times[k] in (t - dt, t]: a time is served by the first step that reaches it.
struct Schedule {
  std::vector<double> times;
  size_t next = 0;
  bool due(double t) const { return next < times.size() && t + 1e-12 >= times[next]; }
};

}  // namespace

int run_scene(const Params& p, const RunOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(opt.out_dir);
  const auto path = [&](const std::string& name) { return (fs::path(opt.out_dir) / name).string(); };
  // A stale summary must never stand for this run.
  fs::remove(path("summary.json"));
  const std::string scene_text = to_yaml(p);
  write_atomic(path("scene.yaml"), scene_text);

  const auto wall0 = std::chrono::steady_clock::now();
  World world(p);
  const double open = world.exit_open_time();
  const double t_end = p.integration.t_end > 0 ? p.integration.t_end
                                               : open + p.measure.transient + p.measure.window;
  const long max_steps = static_cast<long>(std::ceil(t_end / world.dt() - 1e-9));
  const bool has_exit = world.scene().has_exit;

  Schedule forces{p.measure.force_times}, snaps{p.measure.snapshot_times};
  std::sort(forces.times.begin(), forces.times.end());
  std::sort(snaps.times.begin(), snaps.times.end());
  const long energy_stride = p.measure.energy_interval > 0
                                 ? std::max(1L, std::lround(p.measure.energy_interval / world.dt()))
                                 : 0;
  // A short energy history is always kept (about 200 points) for the instability report.
  const long history_stride = std::max(1L, max_steps / 200);
  nlohmann::json history = nlohmann::json::array();
  std::string energy_csv = "t,kinetic,elastic,total\n";
  const Energy e0 = world.energy();
  if (energy_stride) energy_csv += fmt::format("0,{},{},{}\n", e0.kinetic, e0.elastic, e0.total());

  std::string status = "ok", error;
  int code = 0;
  bool clogged = false;
  double last_progress = 0;
  std::vector<ContactRecord> rec;
  try {
    while (world.steps() < max_steps) {
      const double t_next = (world.steps() + 1) * world.dt();
      if (forces.due(t_next) || snaps.due(t_next)) {
        world.step_recording(rec);
        const double t = world.time();
        while (forces.due(t)) {
          write_atomic(path(fmt::format("forces_{}.csv", forces.next)), contacts_csv(rec, t));
          write_atomic(path(fmt::format("particle_forces_{}.csv", forces.next)), particle_forces_csv(world, rec, t));
          ++forces.next;
        }
        while (snaps.due(t)) {
          write_atomic(path(fmt::format("snapshot_{}.csv", snaps.next)), snapshot_csv(world, t));
          write_atomic(path(fmt::format("snapshot_{}_contacts.csv", snaps.next)), contacts_csv(rec, t));
          ++snaps.next;
        }
      } else {
        world.step();
      }
      const long s = world.steps();
      if (energy_stride && s % energy_stride == 0) {
        const Energy e = world.energy();
        energy_csv += fmt::format("{},{},{},{}\n", world.time(), e.kinetic, e.elastic, e.total());
      }
      if (s % history_stride == 0) history.push_back({world.time(), kinetic_energy(world.bodies())});
      if (has_exit && world.exit_open() && world.time() - world.last_exit_time() > p.measure.clog_time) {
        clogged = true;
        status = "clogged";
        break;
      }
      if (opt.progress && s % 2000 == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        if (el - last_progress > 0.5) {
          last_progress = el;
          std::fprintf(stderr, "\r  t = %8.2f / %.2f s   exits %6zu   %5.1f s wall", world.time(), t_end,
                       world.exits().size(), el);
        }
      }
    }
  } catch (const InstabilityError& e) {
    status = "unstable";
    error = e.what();
    code = 3;
  }
  if (opt.progress) std::fprintf(stderr, "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  // Exits and the flow rate over the measurement window (cut short by a clog or an instability).
  std::string exits_csv = "t,id,x\n";
  for (const auto& e : world.exits()) exits_csv += fmt::format("{},{},{}\n", e.t, e.id, e.x);
  write_atomic(path("exits.csv"), exits_csv);
  write_atomic(path("walls.csv"), walls_csv(world));
  if (energy_stride) write_atomic(path("energy.csv"), energy_csv);
  const Energy e1 = status == "unstable" ? Energy{kinetic_energy(world.bodies()), NAN} : world.energy();
  const StageTimes& st = world.stage_times();
  const TimeStepInfo& ts = world.timestep();

  nlohmann::json j = flow_summary(p, world.exits(), open, world.time(), has_exit, clogged);
  j["status"] = status;
  if (!error.empty()) {
    j["error"] = error;
    j["energy_history"] = history;  // [t, kinetic] pairs before the failure
  }
  j["sim_time"] = world.time();
  j["dt"] = world.dt();
  j["steps"] = world.steps();
  j["particles"] = world.bodies().size();
  j["t_c"] = ts.t_c;
  j["dt_limit"] = ts.dt_limit;
  j["restitution"] = ts.restitution;
  j["m_pair"] = ts.m_pair;
  j["neighbour_rebuilds"] = world.neighbour_rebuilds();
  j["wall_seconds"] = wall;
  j["particle_steps_per_second"] = wall > 0 ? world.bodies().size() * static_cast<double>(world.steps()) / wall : 0.0;
  j["stage_seconds"] = {{"neighbours", st.neighbours}, {"contacts", st.contacts}, {"driving", st.driving},
                        {"integrate", st.integrate}, {"measure", st.measure}};
  j["energy_initial"] = e0.total();
  j["energy_final"] = std::isnan(e1.elastic) ? nlohmann::json(nullptr) : nlohmann::json(e1.total());
  j["seed"] = p.seed;
  j["scene_sha256"] = sha256_hex(scene_text);
  j["version"] = version();
  write_atomic(path("summary.json"), j.dump(2) + "\n");
  return code;
}

}  // namespace exitflow
