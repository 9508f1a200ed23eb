// The run loop, written once for every engine (engine.hpp): steps to t_end, serves the writers
// (output.hpp), stops on clogging (no exit for measure.clog_time with the exit open) or instability,
// breaks clogs with measure.clog_break > 0 (engine.hpp, break_clog),
// and returns what happened. Only main() turns a RunResult into a printed line and an exit code.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exitflow/engine.hpp"
#include "exitflow/measure.hpp"
#include "exitflow/params.hpp"
#include "exitflow/version.hpp"  // version(), which run.cpp defines

namespace exitflow {

struct RunOptions {
  std::string out_dir;
  bool progress = false;  // progress line on stderr
  bool resume = false;    // continue from out_dir/checkpoint.bin (checkpoint.hpp) instead of the start
  long stop_after_steps = -1;  // stop after this step as a signal would (tests); -1: never
};

// interrupted: stopped by a signal (checkpoint.hpp, request_stop) with a checkpoint written and no
// summary.json: not a result yet; `exitflow run --resume DIR` continues it.
enum class RunStatus { ok, clogged, unstable, interrupted };
const char* to_string(RunStatus s);  // "ok", "clogged", "unstable", "interrupted" (summary.json's status)

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string error;         // the instability, when unstable
  nlohmann::json summary;    // summary.json, as written
  std::vector<ExitEvent> exits;  // exits.csv's rows, as the engine counted them (the Python module reads them here)
};

// Runs `engine` for the scene `p` (built from it) and writes its outputs to opt.out_dir; with
// measure.checkpoint_interval > 0 also DIR/checkpoint.bin (removed once summary.json is written).
RunResult run(Engine& engine, const Params& p, const RunOptions& opt);
// exitflow's own engine: begin_output, World, run. Scene errors (SceneError) propagate.
RunResult run_scene(const Params& p, const RunOptions& opt);

// The flow keys of summary.json (flow_rate, flow_rate_stderr, clogged, exits, exits_in_window,
// window_start, window_end, block_rates; and of the flowing state: flow_rate_flowing, its stderr and
// block rates, clogs_broken, clogs_in_window, clogged_time, flowing_time) for a run that stopped at
// time t: the window is [exit_open + transient, min(exit_open + transient + window, t)].
nlohmann::json flow_summary(const Params& p, const std::vector<ExitEvent>& exits, double exit_open, double t,
                            bool has_exit, bool clogged, const std::vector<Clog>& clogs = {});

class World;
// What `exitflow show --json` prints: the scene's name, the version, every key of the resolved scene
// (describe_parameters: value, default, unit, allowed values, meaning) and what the engine derives from
// them (dt, t_c, restitution, ...). Here, not in main(), so that the Python module's show() is the same.
nlohmann::json show_json(const std::string& scene, const Params& p, const World& w);

}  // namespace exitflow
