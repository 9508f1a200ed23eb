// Checkpoints (checkpoint.hpp): a run stopped at a checkpoint and resumed, also with another thread
// count, writes the same files and summary and ends in the same state as the run that never stopped.
// And a checkpoint from another scene or another version, or a damaged one, is refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "exitflow/checkpoint.hpp"
#include "exitflow/measure.hpp"
#include "exitflow/output.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace exitflow {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  const char* name;
  const char* scene;
  std::vector<std::string> sets;
};

// Small scenes that between them use every part of a checkpoint: friction history, re-injection and the
// lid (disk silo, with energies and frames in both formats); the pedestrian torque, the random force and
// an evacuation with trajectories (stadium room); polygons with the Gear scheme's private state; the clog
// breaker's clogs (narrow silo); the sums of coarse-grained fields (the disk silo's exit line, the
// polygons' grid); obstacles.
const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"disk_silo", "scenes/granular_silo.yaml",
       {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "measure.transient=0.4", "measure.window=0.8", "measure.blocks=2", "measure.energy_interval=0.1",
        "measure.frame_interval=0.25", "measure.frame_formats=[vtk, csv]", "measure.force_times=[0.5, 1.4]",
        "measure.fields=exit", "measure.fields_interval=0.02"}},
      {"stadium_room", "scenes/pedestrian_room.yaml",
       {"particles.count=120", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "bunker.reinject=false", "driving.noise=20", "measure.transient=0", "measure.window=1.2",
        "measure.trajectory_rate=10"}},
      {"polygons_gear", "scenes/granular_silo_squares.yaml",
       {"particles.count=60", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "measure.transient=0.3", "measure.window=0.6", "measure.blocks=2", "integration.scheme=gear5",
        "measure.fields=grid", "measure.fields_interval=0.05"}},
      // the clog breaker: a narrow exit (D/d = 2, mu = 0.5) clogs and is broken three times, the second stop
      // falling between breaks (the clogs live in the engine; removed bodies wait in the parked queue), and
      // the run goes on past t_end to decide the last lapse
      {"clog_breaker", "scenes/granular_silo.yaml",
       {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=0.72", "bunker.settle_time=0.3",
        "contact.mu=0.5", "measure.transient=0.3", "measure.window=6", "measure.blocks=2", "measure.clog_break=1.0",
        "measure.clog_time=6"}},
      // obstacles (obstacles.hpp): a disk and a pentagon of its own friction in the pile, with the social
      // repulsion from walls, so that their walls' contacts, springs and repulsion resume too
      {"obstacles", "scenes/granular_silo_obstacle.yaml",
       {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "measure.transient=0.4", "measure.window=0.8", "measure.blocks=2", "forces=[social]",
        "social={A: 20, B: 0.05, range: 0.3}",
        "obstacles=[{shape: disk, h: 1.2, radius: 0.5}, {shape: polygon, sides: 5, radius: 0.45, rounding: 0.05, "
        "h: 2.2, offset: 1.5, angle: 0.3, mu: 0.6}]"}},
      // renumbered by cell (contact.sort_every): the ids in every file, the parked queue, the springs, and
      // Gear's private state move with the bodies, and the checkpoint keeps the order
      {"disk_silo_sorted", "scenes/granular_silo.yaml",
       {"particles.count=150", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "measure.transient=0.4", "measure.window=0.8", "measure.blocks=2", "measure.frame_interval=0.25",
        "measure.frame_formats=[vtk, csv]", "measure.force_times=[0.5, 1.4]", "measure.trajectory_rate=10",
        "contact.sort_every=1"}},
      {"polygons_gear_sorted", "scenes/granular_silo_squares.yaml",
       {"particles.count=60", "bunker.width=6", "bunker.height=8", "bunker.exit_width=1.5", "bunker.settle_time=0.3",
        "measure.transient=0.3", "measure.window=0.6", "measure.blocks=2", "integration.scheme=gear5",
        "contact.sort_every=3"}},
  };
  return c;
}

struct Outcome {
  RunResult result;
  std::uint64_t hash;
};

Outcome run_in(const Params& p, const fs::path& dir, bool resume, long stop_after = -1) {
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.resume = resume;
  opt.stop_after_steps = stop_after;
  if (resume) {  // as run_scene: check the checkpoint before touching the folder
    CheckpointIn in = read_checkpoint(opt.out_dir);
    check_header(in, p);
  }
  begin_output(p, opt.out_dir);
  World w(p);
  RunResult r = run(w, p, opt);
  return {r, state_hash(w.bodies())};
}

Params with(const Case& c, std::vector<std::string> more) {
  std::vector<std::string> sets = c.sets;
  sets.insert(sets.end(), more.begin(), more.end());
  return load_scene(c.scene, sets);
}

// Every file the uninterrupted run wrote, byte for byte, except the keys of summary.json that measure
// the machine (wall time) or name the resolved scene (it differs in contact.threads).
void expect_same_outputs(const fs::path& a, const fs::path& b, const char* name) {
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    ASSERT_TRUE(fs::exists(b / rel)) << name << ": " << rel << " missing after resume";
    if (rel == "summary.json" || rel == "scene.yaml") continue;
    EXPECT_EQ(slurp(e.path()), slurp(b / rel)) << name << ": " << rel << " differs";
  }
  EXPECT_FALSE(fs::exists(b / "checkpoint.bin")) << name << ": a finished run keeps no checkpoint";
  nlohmann::json sa = nlohmann::json::parse(slurp(a / "summary.json")), sb = nlohmann::json::parse(slurp(b / "summary.json"));
  for (const char* k : {"wall_seconds", "particle_steps_per_second", "stage_seconds", "scene_sha256", "checkpoints"}) {
    sa.erase(k);
    sb.erase(k);
  }
  EXPECT_EQ(sa.dump(1), sb.dump(1)) << name;
}

TEST(Checkpoint, ResumedRunIsBitIdenticalAlsoWithAnotherThreadCount) {
  const fs::path root = fs::temp_directory_path() / "exitflow_test_checkpoint";
  fs::remove_all(root);
  for (const Case& c : cases()) {
    const Params p1 = with(c, {"contact.threads=1"});
    const Outcome whole = run_in(p1, root / c.name / "whole", false);
    ASSERT_NE(whole.result.status, RunStatus::unstable) << c.name << ": " << whole.result.error;
    const long steps = whole.result.summary["steps"].get<long>();
    ASSERT_GT(steps, 100) << c.name;
    ASSERT_GT(whole.result.summary["exits"].get<long>(), 0) << c.name << ": the case should reach the first exits";
    if (std::string(c.name) == "clog_breaker") {
      ASSERT_GE(whole.result.summary["clogs_broken"].get<long>(), 3) << c.name << ": the case should break clogs";
    }

    // Stopped once in the middle (with periodic checkpoints before it, so the last one is what resumes),
    // resumed with 2 threads and the scalar contact loops, stopped again and resumed with 1.
    const fs::path dir = root / c.name / "split";
    const Params p2 = with(c, {"contact.threads=2", "contact.simd=false", "measure.checkpoint_interval=0.2"});
    const Outcome first = run_in(p1, dir, false, steps / 3);
    ASSERT_EQ(first.result.status, RunStatus::interrupted) << c.name;
    EXPECT_FALSE(fs::exists(dir / "summary.json")) << c.name << ": an interrupted run is not a result";
    ASSERT_TRUE(fs::exists(dir / "checkpoint.bin")) << c.name;
    const Outcome second = run_in(p2, dir, true, (2 * steps) / 3);
    ASSERT_EQ(second.result.status, RunStatus::interrupted) << c.name;
    const Outcome last = run_in(p1, dir, true);
    EXPECT_EQ(last.hash, whole.hash) << c.name << ": final state differs";
    expect_same_outputs(root / c.name / "whole", dir, c.name);
  }
  fs::remove_all(root);
}

// A checkpoint written at step `steps` of the disk silo, in a fresh folder.
fs::path checkpoint_of(const Case& c, const fs::path& dir) {
  fs::remove_all(dir);
  const Outcome o = run_in(with(c, {}), dir, false, 500);
  EXPECT_EQ(o.result.status, RunStatus::interrupted);
  return dir / "checkpoint.bin";
}

std::string error_of(const Params& p, const fs::path& dir) {
  try {
    run_in(p, dir, true);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, AnotherSceneIsRefused) {
  const Case& c = cases()[0];
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_checkpoint_scene";
  checkpoint_of(c, dir);
  const std::string e = error_of(with(c, {"contact.mu=0.5"}), dir);
  EXPECT_NE(e.find("another scene"), std::string::npos) << e;
  EXPECT_NE(e.find("checkpoint.bin"), std::string::npos) << e;
  EXPECT_EQ(error_of(with(c, {"seed=2"}), dir).empty(), false) << "another seed is another scene";
  // The refusal left the folder as it was: the checkpoint is still there to resume with the right scene.
  EXPECT_EQ(error_of(with(c, {"contact.threads=2"}), dir), "");
  checkpoint_of(c, dir);
  EXPECT_EQ(error_of(with(c, {"contact.simd=false"}), dir), "");
  fs::remove_all(dir);
}

TEST(Checkpoint, AnotherVersionOrADamagedFileIsRefused) {
  const Case& c = cases()[0];
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_checkpoint_version";
  const fs::path file = checkpoint_of(c, dir);
  const std::string good = slurp(file);
  const auto write = [&](const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; };

  std::string other = good;
  const size_t at = other.find(version());
  ASSERT_NE(at, std::string::npos);
  other[at] = other[at] == 'X' ? 'Y' : 'X';  // the same length, another version string
  write(other);
  std::string e = error_of(with(c, {}), dir);
  EXPECT_NE(e.find("written by exitflow"), std::string::npos) << e;

  write(good.substr(0, good.size() / 2));
  e = error_of(with(c, {}), dir);
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;

  write(good + "x");
  e = error_of(with(c, {}), dir);
  EXPECT_NE(e.find("bytes left"), std::string::npos) << e;

  write("not a checkpoint at all");
  EXPECT_NE(error_of(with(c, {}), dir), "");

  fs::remove(file);
  e = error_of(with(c, {}), dir);
  EXPECT_NE(e.find("no checkpoint"), std::string::npos) << e;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace exitflow
