// exitflow: command-line front end. Only here do errors become exit codes:
// 0 finished (clogged or not), 2 bad scene or command line, 3 the run went unstable, 75 stopped by
// SIGTERM or SIGINT with a checkpoint written (EX_TEMPFAIL: rerun with --resume DIR), 1 anything else.
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exitflow/bunker.hpp"
#include "exitflow/checkpoint.hpp"
#include "exitflow/contacts_simd.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace {

// The line `exitflow run` prints: the flow rate for a bunker, the energy otherwise.
void print_result(const std::string& scene, const exitflow::Params& p, const exitflow::RunResult& r) {
  const nlohmann::json& j = r.summary;
  if (!exitflow::scene_kinds().at(p.kind, "scene kind").exit) {
    fmt::print("{}: {} steps to t = {:.4g} s, energy {:.6g} J -> {} J, status {}\n", scene, j["steps"].get<long>(),
               j["sim_time"].get<double>(), j["energy_initial"].get<double>(), j["energy_final"].dump(),
               exitflow::to_string(r.status));
  } else {
    fmt::print("{}: flow rate Q = {:.4g} +- {:.2g} particles/s ({} exits in [{:.4g}, {:.4g}] s), status {}\n", scene,
               j["flow_rate"].get<double>(), j["flow_rate_stderr"].get<double>(), j["exits_in_window"].get<int>(),
               j["window_start"].get<double>(), j["window_end"].get<double>(), exitflow::to_string(r.status));
  }
}

// SIGTERM (SLURM's time limit, kill) and SIGINT (Ctrl-C): finish the step, write a checkpoint, exit 75.
void on_stop_signal(int) { exitflow::request_stop(); }

constexpr int kExitInterrupted = 75;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"exitflow: 2D sphero-polygon DEM of granular and pedestrian flow through a bunker exit"};
  app.set_version_flag("--version", exitflow::version());
  app.require_subcommand(1);

  std::string scene, out, resume;
  std::vector<std::string> sets;
  std::string seed;  // checked by the scene reader like the scene's own `seed` key (a negative value is an error)
  bool quiet = false, json = false;

  auto* run = app.add_subcommand("run", "run a scene and write DIR/summary.json, exits.csv, ...");
  auto* run_scene = run->add_option("scene", scene, "scene file (YAML); with --resume: default DIR/scene.yaml")
                        ->check(CLI::ExistingFile);
  auto* run_out = run->add_option("--out", out, "output directory");
  run->add_option("--resume", resume,
                  "continue the interrupted run in DIR from DIR/checkpoint.bin (bit-identical; only "
                  "contact.threads, contact.simd and measure.checkpoint_interval may be changed with --set)")
      ->check(CLI::ExistingDirectory);
  run->add_option("--set", sets, "override a key: key.path=value (YAML value), repeatable");
  run->add_option("--seed", seed, "random seed (overrides the scene's seed)");
  run->add_flag("--quiet", quiet, "no progress line even on a terminal");

  auto* show = app.add_subcommand("show", "validate a scene and print it resolved, with dt, t_c and restitution");
  show->add_option("scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  show->add_option("--set", sets, "override a key: key.path=value, repeatable");
  show->add_option("--seed", seed, "random seed");
  show->add_flag("--json", json, "machine-readable: every key with value, default, unit and allowed values");

  CLI11_PARSE(app, argc, argv);
  if (*run && resume.empty() && (!*run_scene || !*run_out)) {
    std::cerr << "exitflow run: needs a scene file and --out DIR (or --resume DIR)\n";
    return 2;
  }
  if (*run && !resume.empty()) {
    if (*run_out && std::filesystem::path(out).lexically_normal() != std::filesystem::path(resume).lexically_normal()) {
      std::cerr << "exitflow run: --resume continues in its own directory: --out must be omitted or the same\n";
      return 2;
    }
    out = resume;
    if (!*run_scene) scene = (std::filesystem::path(resume) / "scene.yaml").string();
  }
  try {
    if (!seed.empty()) sets.push_back("seed=" + seed);
    const exitflow::Params p = exitflow::load_scene(scene, sets);
    if (*show) {
      exitflow::World w(p);
      const auto& ts = w.timestep();
      if (json) {
        std::cout << exitflow::show_json(scene, p, w).dump(2) << "\n";
        return 0;
      }
      std::cout << exitflow::to_yaml(p)
                << fmt::format("# particles {}  dt {:.6g} s  dt_limit {:.6g} s  t_c {:.6g} s  restitution {:.4f} "
                               "(m_ij {:.4g} kg)\n",
                               w.bodies().size(), w.dt(), ts.dt_limit, ts.t_c, ts.restitution, ts.m_pair);
      const exitflow::CollisionSpread s = exitflow::collision_spread(p, w.contact_law(), w.bodies());
      std::cout << fmt::format("# head-on, pairs: m_ij {:.4g}..{:.4g} kg  gamma_n {:.4g}..{:.4g}  restitution "
                               "{:.4f}..{:.4f}\n# head-on, against a wall: m {:.4g}..{:.4g} kg  gamma_n {:.4g}..{:.4g}  "
                               "restitution {:.4f}..{:.4f}\n",
                               s.m_ij[0], s.m_ij[1], s.gamma_n[0], s.gamma_n[1], s.restitution[0], s.restitution[1],
                               s.wall_m[0], s.wall_m[1], s.wall_gamma_n[0], s.wall_gamma_n[1], s.wall_restitution[0],
                               s.wall_restitution[1]);
      const std::string path = w.contact_path();
      std::cout << fmt::format("# contacts: law {}, path {}{}\n", w.contact_law().name(), path,
                               path == "scalar" ? "" : " (" + exitflow::simd::target() + ")");
      if (!p.forces.empty())
        std::cout << fmt::format("# forces at a distance: neighbour cut-off + {:.4g} m\n", w.neighbours().extra_range());
      if (std::find(p.forces.begin(), p.forces.end(), "social") != p.forces.end())
        std::cout << fmt::format("# social repulsion cut off at s = {} m: truncation exp(-range/B) = {:.3g} of A\n",
                                 p.social.range, std::exp(-p.social.range / p.social.B));
      return 0;
    }
    exitflow::RunOptions opt;
    opt.out_dir = out;
    opt.progress = !quiet && isatty(2);
    opt.resume = !resume.empty();
    if (opt.resume) std::cerr << "exitflow: resuming from " << exitflow::checkpoint_path(out) << "\n";
    std::signal(SIGTERM, on_stop_signal);
    std::signal(SIGINT, on_stop_signal);
    const exitflow::RunResult r = exitflow::run_scene(p, opt);
    if (r.status == exitflow::RunStatus::interrupted) {
      std::cerr << fmt::format("exitflow: stopped by a signal at t = {:.6g} s (step {}); checkpoint {}; continue with: "
                               "exitflow run --resume {}\n",
                               r.summary["sim_time"].get<double>(), r.summary["steps"].get<long>(),
                               exitflow::checkpoint_path(out), out);
      return kExitInterrupted;
    }
    print_result(scene, p, r);
    if (r.status == exitflow::RunStatus::unstable) {
      std::cerr << "exitflow: " << r.error << "\n";
      return 3;
    }
    return 0;
  } catch (const exitflow::SceneError& e) {
    std::cerr << "exitflow: " << e.what() << "\n";
    return 2;
  } catch (const exitflow::CheckpointError& e) {
    std::cerr << "exitflow: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "exitflow: " << e.what() << "\n";
    return 1;
  }
}
