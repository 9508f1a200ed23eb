// exitflow: command-line front end. Only here do errors become exit codes:
// 0 finished (clogged or not), 2 bad scene or command line, 3 the run went unstable, 1 anything else.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

int main(int argc, char** argv) {
  CLI::App app{"exitflow: 2D sphero-polygon DEM of granular and pedestrian flow through a bunker exit"};
  app.set_version_flag("--version", exitflow::version());
  app.require_subcommand(1);

  std::string scene, out;
  std::vector<std::string> sets;
  std::uint64_t seed = 0;
  bool quiet = false;

  auto* run = app.add_subcommand("run", "run a scene and write DIR/summary.json, exits.csv, ...");
  run->add_option("scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out, "output directory")->required();
  run->add_option("--set", sets, "override a key: key.path=value (YAML value), repeatable");
  run->add_option("--seed", seed, "random seed (overrides the scene's seed)");
  run->add_flag("--quiet", quiet, "no progress line even on a terminal");

  auto* show = app.add_subcommand("show", "validate a scene and print it resolved, with dt, t_c and restitution");
  show->add_option("scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  show->add_option("--set", sets, "override a key: key.path=value, repeatable");
  show->add_option("--seed", seed, "random seed");

  CLI11_PARSE(app, argc, argv);
  try {
    if (seed) sets.push_back(fmt::format("seed={}", seed));
    const exitflow::Params p = exitflow::load_scene(scene, sets);
    if (*show) {
      exitflow::World w(p);
      const auto& ts = w.timestep();
      std::cout << exitflow::to_yaml(p)
                << fmt::format("# particles {}  dt {:.6g} s  dt_limit {:.6g} s  t_c {:.6g} s  restitution {:.4f} "
                               "(m_ij {:.4g} kg)\n",
                               w.bodies().size(), w.dt(), ts.dt_limit, ts.t_c, ts.restitution, ts.m_pair);
      return 0;
    }
    exitflow::RunOptions opt;
    opt.out_dir = out;
    opt.progress = !quiet && isatty(2);
    const int code = exitflow::run_scene(p, opt);
    std::ifstream in(out + "/summary.json");
    const auto j = nlohmann::json::parse(in);
    if (p.kind != "bunker") {
      fmt::print("{}: {} steps to t = {:.4g} s, energy {:.6g} J -> {} J, status {}\n", scene, j["steps"].get<long>(),
                 j["sim_time"].get<double>(), j["energy_initial"].get<double>(), j["energy_final"].dump(),
                 j["status"].get<std::string>());
    } else {
      fmt::print("{}: flow rate Q = {:.4g} +- {:.2g} particles/s ({} exits in [{:.4g}, {:.4g}] s), status {}\n",
               scene, j["flow_rate"].get<double>(), j["flow_rate_stderr"].get<double>(),
               j["exits_in_window"].get<int>(), j["window_start"].get<double>(), j["window_end"].get<double>(),
               j["status"].get<std::string>());
    }
    if (code == 3) std::cerr << "exitflow: " << j["error"].get<std::string>() << "\n";
    return code;
  } catch (const exitflow::SceneError& e) {
    std::cerr << "exitflow: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "exitflow: " << e.what() << "\n";
    return 1;
  }
}
