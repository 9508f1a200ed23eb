// Running a scene to the end and writing its results (docs/outputs.md lists every file).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exitflow/measure.hpp"
#include "exitflow/params.hpp"

namespace exitflow {

struct RunOptions {
  std::string out_dir;
  bool progress = false;  // progress line on stderr
};

// Runs the scene and writes DIR/summary.json last. Returns the process exit code: 0 for a finished
// run (clogged or not), 3 when the run went unstable (summary.json then has status "unstable").
// Scene errors (SceneError) propagate to the caller.
int run_scene(const Params& p, const RunOptions& opt);

// The flow keys of summary.json (flow_rate, flow_rate_stderr, clogged, exits, exits_in_window,
// window_start, window_end, block_rates) for a run that stopped at time t: the window is
// [exit_open + transient, min(exit_open + transient + window, t)]. Both engines write them with this.
nlohmann::json flow_summary(const Params& p, const std::vector<ExitEvent>& exits, double exit_open, double t,
                            bool has_exit, bool clogged);

// Writes `text` to `path` through `path.tmp` and a rename: a file that exists is complete.
void write_atomic(const std::string& path, const std::string& text);

// git describe of the build (set by CMake).
const char* version();

}  // namespace exitflow
