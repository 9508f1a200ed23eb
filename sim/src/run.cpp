// The run loop, for any engine (engine.hpp): steps the engine, serves the writers (output.hpp), stops
// on clogging or instability, builds summary.json and hands it to the writers (it is written last).
#include "exitflow/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "exitflow/checkpoint.hpp"
#include "exitflow/output.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

#include "exitflow_version.hpp"  // EXITFLOW_VERSION, written at build time (cmake/version.cmake)

namespace exitflow {

const char* version() { return EXITFLOW_VERSION; }

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::clogged: return "clogged";
    case RunStatus::unstable: return "unstable";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

nlohmann::json flow_summary(const Params& p, const std::vector<ExitEvent>& exits, double exit_open, double t,
                            bool has_exit, bool clogged, const std::vector<Clog>& clogs) {
  const double w0 = exit_open + p.measure.transient;
  const double w1 = std::min(w0 + p.measure.window, t);
  const FlowRate q = has_exit ? flow_rate(exits, w0, w1, p.measure.blocks) : FlowRate{};
  nlohmann::json j;
  // Flowing state (measure.clog_break): the arrests' seconds of the window left out (measure.hpp).
  const std::vector<Arrest> arrested = arrests(exits, clogs, t);
  const FlowRate qf = has_exit ? flow_rate_flowing(exits, arrested, w0, w1, p.measure.blocks) : FlowRate{};
  const double clogged_s = w1 > w0 ? arrested_time(arrested, w0, w1) : 0.0;
  j["flow_rate_flowing"] = qf.q;
  j["flow_rate_flowing_stderr"] = qf.stderr_;
  j["block_rates_flowing"] = qf.block_rates;
  j["clogs_broken"] = clogs.size();
  j["clogs_in_window"] = std::count_if(clogs.begin(), clogs.end(), [&](const Clog& c) { return c.end > w0 && c.start < w1; });
  j["clogged_time"] = clogged_s;
  j["flowing_time"] = std::max(0.0, w1 - w0) - clogged_s;
  j["exits_flowing"] = qf.exits;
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

nlohmann::json show_json(const std::string& scene, const Params& p, const World& w) {
  const auto& ts = w.timestep();
  nlohmann::json j;
  j["scene"] = scene;
  j["version"] = version();
  j["parameters"] = describe_parameters(p);
  j["derived"] = {{"particles", w.bodies().size()}, {"dt", w.dt()},
                  {"dt_limit", ts.dt_limit},        {"t_c", ts.t_c},
                  {"omega_max", ts.omega_max},      {"restitution", ts.restitution},
                  {"m_pair", ts.m_pair},            {"contact_law", w.contact_law().name()},
                  {"contact_path", w.contact_path()},
                  {"neighbour_extra_range", w.neighbours().extra_range()}};
  const CollisionSpread s = collision_spread(p, w.contact_law(), w.bodies());
  j["derived"]["collisions"] = {
      {"pairs", {{"m_ij", s.m_ij}, {"gamma_n", s.gamma_n}, {"restitution", s.restitution}}},
      {"walls", {{"m", s.wall_m}, {"gamma_n", s.wall_gamma_n}, {"restitution", s.wall_restitution}}}};
  if (std::find(p.forces.begin(), p.forces.end(), "social") != p.forces.end())
    j["derived"]["social_truncation"] = std::exp(-p.social.range / p.social.B);
  return j;
}

RunResult run(Engine& engine, const Params& p, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double open = engine.exit_open_time();
  const double t_end = p.integration.t_end > 0 ? p.integration.t_end : open + p.measure.transient + p.measure.window;
  const long max_steps = static_cast<long>(std::ceil(t_end / engine.dt() - 1e-9));
  const bool has_exit = engine.scene().has_exit;
  // The clog breaker (measure.clog_break, params.hpp): after the window's end (w_end) the run goes on to
  // the first exit or break, so that the lapse in progress there is a clog or not by the same rule.
  const bool breaker = has_exit && p.measure.clog_break > 0;
  if (breaker && !engine.breaks_clogs())
    throw SceneError(p.source, "measure.clog_break", p.measure.clog_break, "must be 0 for this engine (it breaks no clogs)");
  const double w_end = std::min(open + p.measure.transient + p.measure.window, max_steps * engine.dt());
  const auto last_break = [&] { return engine.clogs().empty() ? -INFINITY : engine.clogs().back().end; };
  const auto lapse_start = [&] { return std::max(engine.last_exit_time(), last_break()); };
  const auto deciding = [&] { return breaker && engine.exit_open() && w_end > open + p.measure.transient && lapse_start() < w_end; };
  std::vector<std::unique_ptr<Writer>> writers = make_writers(p, engine, opt.out_dir);
  Energy e0 = engine.has_energy() ? engine.energy() : Energy{kinetic_energy(engine.bodies()), NAN};

  // A short energy history is always kept (about 200 points) for the instability report.
  const long history_stride = std::max(1L, max_steps / 200);
  nlohmann::json history = nlohmann::json::array();
  RunResult r;
  nlohmann::json evacuation = nullptr;  // s from the exit opening to the last exit, once all have left
  double last_progress = 0;
  std::vector<ContactRecord> rec;

  // Checkpoints: the engine, then the run loop's own records, then each writer's (checkpoint.hpp).
  double wall_before = 0;  // s, stepping time before the checkpoint this run resumed from
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  if ((opt.resume || p.measure.checkpoint_interval > 0) && !engine.has_checkpoints())
    throw CheckpointError("this engine writes no checkpoints (measure.checkpoint_interval must be 0, no --resume)");
  long checkpoint_writes = 0;  // summary.json: how many, how large, how long (the cost of checkpoints)
  size_t checkpoint_bytes = 0;
  double checkpoint_seconds = 0;
  const auto save = [&] {
    const double t0 = elapsed();
    CheckpointOut out;
    put_header(out, p);
    engine.save(out);
    out.put(e0);
    out.put(history.dump());
    out.put(wall_before + elapsed());
    out.put(static_cast<std::uint64_t>(writers.size()));
    for (const auto& w : writers) w->save(out);
    write_atomic(checkpoint_path(opt.out_dir), out.bytes());
    ++checkpoint_writes;
    checkpoint_bytes = out.bytes().size();
    checkpoint_seconds += elapsed() - t0;
  };
  if (opt.resume) {
    CheckpointIn in = read_checkpoint(opt.out_dir);
    check_header(in, p);
    engine.load(in);
    in.get(e0);
    std::string h;
    in.get(h);
    history = nlohmann::json::parse(h);
    in.get(wall_before);
    std::uint64_t n = 0;
    in.get(n);
    in.expect(n, writers.size(), "writers");
    for (const auto& w : writers) w->load(in);
    if (!in.at_end()) in.fail("bytes left after the last part");
  }
  const long checkpoint_stride =
      p.measure.checkpoint_interval > 0 ? std::max(1L, std::lround(p.measure.checkpoint_interval / engine.dt())) : 0;
  try {
    while (engine.steps() < max_steps || deciding()) {
      const double t_next = (engine.steps() + 1) * engine.dt();
      const bool record = std::any_of(writers.begin(), writers.end(), [&](const auto& w) { return w->wants_contacts(t_next); });
      if (record)
        engine.step_recording(rec);
      else
        engine.step();
      for (const auto& w : writers) w->after_step(engine, record ? &rec : nullptr);
      const long s = engine.steps();
      if (s % history_stride == 0) history.push_back({engine.time(), kinetic_energy(engine.bodies())});
      // An evacuation (no re-injection) ends when the last particle has left.
      if (has_exit && !p.bunker.reinject && engine.exits().size() == static_cast<size_t>(engine.bodies().size())) {
        evacuation = engine.exits().back().t - open;
        break;
      }
      if (breaker && engine.exit_open() && engine.time() - lapse_start() > p.measure.clog_break)
        engine.break_clog(lapse_start());
      if (has_exit && engine.exit_open() && engine.time() - engine.last_exit_time() > p.measure.clog_time) {
        r.status = RunStatus::clogged;
        break;
      }
      if (checkpoint_stride > 0 && s % checkpoint_stride == 0) save();
      if (stop_requested() || s == opt.stop_after_steps) {  // a signal: stop here, resumable
        if (engine.has_checkpoints()) save();
        r.status = RunStatus::interrupted;
        break;
      }
      if (opt.progress && s % 2000 == 0) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        if (el - last_progress > 0.5) {
          last_progress = el;
          std::fprintf(stderr, "\r  t = %8.2f / %.2f s   exits %6zu   %5.1f s wall", engine.time(), t_end,
                       engine.exits().size(), el);
        }
      }
    }
  } catch (const InstabilityError& e) {
    r.status = RunStatus::unstable;
    r.error = e.what();
  }
  if (opt.progress) std::fprintf(stderr, "\n");
  const double wall = wall_before + elapsed();
  if (r.status == RunStatus::interrupted) {  // no summary.json: not a result; the checkpoint continues it
    r.summary = {{"status", to_string(r.status)}, {"sim_time", engine.time()}, {"steps", engine.steps()},
                 {"checkpoint", engine.has_checkpoints() ? nlohmann::json(checkpoint_path(opt.out_dir)) : nullptr}};
    r.exits = engine.exits();
    return r;
  }

  // The flow rate over the measurement window (cut short by a clog or an instability).
  nlohmann::json& j = r.summary;
  j = flow_summary(p, engine.exits(), open, breaker ? std::min(engine.time(), w_end) : engine.time(), has_exit,
                   r.status == RunStatus::clogged, engine.clogs());
  if (has_exit && !p.bunker.reinject) j["evacuation_time"] = evacuation;  // s after the exit opened; null: not all left
  j["status"] = to_string(r.status);
  if (!r.error.empty()) {
    j["error"] = r.error;
    j["energy_history"] = history;  // [t, kinetic] pairs before the failure
  }
  j["sim_time"] = engine.time();
  j["dt"] = engine.dt();
  j["steps"] = engine.steps();
  j["particles"] = engine.bodies().size();
  j["wall_seconds"] = wall;
  j["particle_steps_per_second"] = wall > 0 ? engine.bodies().size() * static_cast<double>(engine.steps()) / wall : 0.0;
  if (engine.has_energy()) {
    j["energy_initial"] = e0.total();
    j["energy_final"] = r.status == RunStatus::unstable ? nlohmann::json(nullptr) : nlohmann::json(engine.energy().total());
  }
  if (checkpoint_writes > 0)
    j["checkpoints"] = {{"writes", checkpoint_writes}, {"bytes", checkpoint_bytes}, {"seconds", checkpoint_seconds}};
  engine.describe(j);
  j["seed"] = p.seed;
  j["scene_sha256"] = sha256_hex(to_yaml(p));
  j["version"] = version();
  r.exits = engine.exits();
  for (const auto& w : writers) w->describe(j);
  for (const auto& w : writers) w->finish(engine, r);  // summary.json last
  std::filesystem::remove(checkpoint_path(opt.out_dir));  // a finished run is its summary.json
  return r;
}

RunResult run_scene(const Params& p, const RunOptions& opt) {
  if (opt.resume) {  // refuse before begin_output touches the folder (a finished run keeps its summary)
    CheckpointIn in = read_checkpoint(opt.out_dir);
    check_header(in, p);
  }
  begin_output(p, opt.out_dir);
  World world(p);
  return run(world, p, opt);
}

}  // namespace exitflow
