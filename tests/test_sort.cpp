// Renumbering the bodies by cell (contact.sort_every, neighbours.hpp): every per-body array moves
// together, a renumbered run follows the same trajectories by id as the run that never renumbers (up to
// round-off: each force receives its terms in another order), two threads give one thread's bits, and
// the outputs name the scene's ids in id order. The checkpoint tests (test_checkpoint.cpp) resume
// renumbered runs too.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "exitflow/measure.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace exitflow {
namespace {

TEST(Sort, PermuteMovesEveryArrayAndKeepsTheIds) {
  Bodies b;
  for (int i = 0; i < 7; ++i) b.add(polygon_from_diameter(0.1 + 0.01 * i, 3 + i % 3, 0.5, true), 1000, i, 2 * i, 0.1 * i, i == 3);
  for (int i = 0; i < 7; ++i) {  // a value of its own in every array
    b.vx[i] = 10 + i, b.vy[i] = 20 + i, b.w[i] = 30 + i, b.fx[i] = 40 + i, b.fy[i] = 50 + i, b.tq[i] = 60 + i;
    b.active[i] = i % 2, b.exited[i] = i % 3 == 0;
  }
  const Bodies a = b;
  const std::vector<int> order = {4, 0, 6, 2, 1, 5, 3};
  permute(b, order);
  for (int k = 0; k < 7; ++k) {
    const int o = order[k];
    EXPECT_EQ(b.id[k], o);
    for (const auto& [moved, before] : {std::pair{&b.x, &a.x}, {&b.y, &a.y}, {&b.th, &a.th}, {&b.vx, &a.vx},
                                        {&b.vy, &a.vy}, {&b.w, &a.w}, {&b.fx, &a.fx}, {&b.fy, &a.fy},
                                        {&b.tq, &a.tq}, {&b.m, &a.m}, {&b.inv_m, &a.inv_m}, {&b.inv_I, &a.inv_I},
                                        {&b.r, &a.r}, {&b.h, &a.h}, {&b.I, &a.I}})
      EXPECT_EQ((*moved)[k], (*before)[o]);
    EXPECT_EQ(b.sides[k], a.sides[o]);
    EXPECT_EQ(b.active[k], a.active[o]);
    EXPECT_EQ(b.exited[k], a.exited[o]);
  }
  const std::vector<int> index = b.by_id();
  for (int id = 0; id < 7; ++id) EXPECT_EQ(b.id[index[id]], id);
}

const std::vector<std::string> kSmall = {"particles.count=150", "bunker.width=6", "bunker.height=8",
                                         "bunker.exit_width=1.5", "bunker.settle_time=0.3"};

Params small(const char* scene, std::vector<std::string> more) {
  std::vector<std::string> sets = kSmall;
  sets.insert(sets.end(), more.begin(), more.end());
  return load_scene(scene, sets);
}

// Largest difference, body by body (matched by id), of the positions and velocities of two runs.
double largest_difference(const Bodies& a, const Bodies& b) {
  const std::vector<int> ia = a.by_id(), ib = b.by_id();
  double d = 0;
  for (size_t id = 0; id < ia.size(); ++id) {
    const int i = ia[id], j = ib[id];
    for (const auto& [u, v] : {std::pair{&a.x, &b.x}, {&a.y, &b.y}, {&a.th, &b.th}, {&a.vx, &b.vx},
                               {&a.vy, &b.vy}, {&a.w, &b.w}})
      d = std::max(d, std::abs((*u)[i] - (*v)[j]));
  }
  return d;
}

int moved_bodies(const Bodies& b) {
  int moved = 0;
  for (int i = 0; i < b.size(); ++i) moved += b.id[i] != i;
  return moved;
}

// The disk silo with friction (springs carried over every renumbering, while the pile rests on the lid),
// the stadium room (the pedestrian torque) and the rounded squares with Gear's private state. 3000
// steps: several list builds (more than 3, asserted), before round-off has grown (measured: at most
// 2e-12 m or m/s). Dropping the springs at a renumbering (0.2-1.3) or leaving Gear's state where it
// was (4.4) fails by far.
TEST(Sort, RenumberedRunsFollowTheSameTrajectoriesById) {
  struct Case {
    const char* scene;
    std::vector<std::string> sets;
  };
  for (const Case& c : {Case{"scenes/granular_silo.yaml", {}}, Case{"scenes/pedestrian_room.yaml", {}},
                        Case{"scenes/granular_silo_squares.yaml", {"particles.count=80", "integration.scheme=gear5"}}}) {
    std::vector<std::string> on = c.sets, off = c.sets;
    on.push_back("contact.sort_every=1");
    World plain(small(c.scene, off)), sorted(small(c.scene, on));
    for (int s = 0; s < 3000; ++s) {
      plain.step();
      sorted.step();
    }
    EXPECT_GT(sorted.neighbour_rebuilds(), 3) << c.scene;
    EXPECT_GT(moved_bodies(sorted.bodies()), sorted.bodies().size() / 5) << c.scene << ": the order should change";
    EXPECT_EQ(moved_bodies(plain.bodies()), 0) << c.scene;
    EXPECT_LT(largest_difference(plain.bodies(), sorted.bodies()), 1e-9) << c.scene;
  }
}

// Any storage order (World::reorder, as the benchmark's shuffled cases use it): the same trajectories by
// id. An order that is not a permutation is refused.
TEST(Sort, AnyStorageOrderFollowsTheSameTrajectoriesById) {
  World plain(small("scenes/granular_silo.yaml", {})), shuffled(small("scenes/granular_silo.yaml", {}));
  std::vector<int> order(shuffled.bodies().size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(7);
  std::shuffle(order.begin(), order.end(), rng);
  shuffled.reorder(order);
  EXPECT_GT(moved_bodies(shuffled.bodies()), shuffled.bodies().size() / 2);
  for (int s = 0; s < 3000; ++s) {
    plain.step();
    shuffled.step();
  }
  EXPECT_LT(largest_difference(plain.bodies(), shuffled.bodies()), 1e-9);
  std::vector<int> twice = order;
  twice[0] = twice[1];
  EXPECT_THROW(shuffled.reorder(twice), std::invalid_argument);
  EXPECT_THROW(shuffled.reorder({0, 1}), std::invalid_argument);
}

// Through the exits and re-injection (parked bodies are queued by index): the same exits by id and
// time, and the same flow, to the point where round-off has grown to whole collisions.
TEST(Sort, ExitsNameTheSameBodies) {
  World plain(small("scenes/granular_silo.yaml", {})), sorted(small("scenes/granular_silo.yaml", {"contact.sort_every=2"}));
  while (plain.exits().size() < 12) {
    plain.step();
    sorted.step();
  }
  ASSERT_GE(sorted.exits().size(), 12u);
  for (size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(sorted.exits()[k].id, plain.exits()[k].id) << k;
    EXPECT_NEAR(sorted.exits()[k].t, plain.exits()[k].t, 1e-9) << k;
  }
}

TEST(Sort, TwoThreadsGiveOneThreadsBits) {
  World one(small("scenes/granular_silo.yaml", {"contact.sort_every=1", "contact.threads=1"}));
  World two(small("scenes/granular_silo.yaml", {"contact.sort_every=1", "contact.threads=2"}));
  for (int s = 0; s < 4000; ++s) {
    one.step();
    two.step();
  }
  EXPECT_EQ(state_hash(one.bodies()), state_hash(two.bodies()));
  EXPECT_EQ(one.bodies().id, two.bodies().id);
}

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first two columns (t, id) of every row of a CSV file, and the largest difference of the others.
struct Csv {
  std::vector<std::pair<double, int>> keys;
  std::vector<std::vector<double>> values;
};
Csv read_csv(const std::filesystem::path& f) {
  Csv c;
  std::istringstream in(slurp(f));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) v.push_back(std::stod(cell));
    c.keys.push_back({v[0], static_cast<int>(v[1])});
    c.values.push_back(std::vector<double>(v.begin() + 2, v.end()));
  }
  return c;
}

// Snapshots, force sums, CSV frames and trajectories of a renumbered run: the same rows (ids, in id order)
// as the run that never renumbers, with the same values up to round-off.
TEST(Sort, OutputsNameTheScenesIdsInIdOrder) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "exitflow_test_sort";
  fs::remove_all(root);
  const std::vector<std::string> outputs = {"measure.transient=0", "measure.window=0.35", "measure.blocks=1",
                                            "measure.force_times=[0.32]", "measure.snapshot_times=[0.33]",
                                            "measure.frame_interval=0.1", "measure.frame_formats=[csv]",
                                            "measure.trajectory_rate=20"};
  std::vector<std::string> on = outputs;
  on.push_back("contact.sort_every=1");
  run_scene(small("scenes/granular_silo.yaml", outputs), {(root / "plain").string(), false});
  run_scene(small("scenes/granular_silo.yaml", on), {(root / "sorted").string(), false});
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(root / "plain")) {
    const fs::path rel = fs::relative(e.path(), root / "plain");
    const std::string name = rel.filename().string();
    if (rel.extension() != ".csv" || name.find("contacts") != std::string::npos || name.rfind("forces_", 0) == 0 ||
        name == "exits.csv" || name == "walls.csv" || name == "energy.csv")
      continue;
    ++files;
    const Csv a = read_csv(e.path()), b = read_csv(root / "sorted" / rel);
    ASSERT_EQ(a.keys, b.keys) << rel;  // the same ids in the same order
    ASSERT_FALSE(a.keys.empty()) << rel;
    for (size_t r = 0; r < a.values.size(); ++r)
      for (size_t k = 0; k < a.values[r].size(); ++k) EXPECT_NEAR(a.values[r][k], b.values[r][k], 1e-6) << rel;
  }
  EXPECT_GE(files, 4);  // snapshot, particle forces, frames
  // The contacts name the same pairs of ids (the pair's order within a row may swap, and so may the rows).
  auto pairs = [&](const fs::path& f) {
    std::vector<std::pair<int, int>> p;
    for (const auto& [key, v] : [&] {
           std::vector<std::pair<std::pair<double, int>, std::vector<double>>> rows;
           const Csv c = read_csv(f);
           for (size_t r = 0; r < c.keys.size(); ++r) rows.push_back({c.keys[r], c.values[r]});
           return rows;
         }()) {
      const int i = key.second, j = static_cast<int>(v[0]);
      p.push_back(j < 0 ? std::pair{i, j} : std::pair{std::min(i, j), std::max(i, j)});
    }
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto pa = pairs(root / "plain" / "forces_0.csv");
  ASSERT_FALSE(pa.empty());
  EXPECT_EQ(pa, pairs(root / "sorted" / "forces_0.csv"));
  // The trajectories (PeTrack text: id frame x y) name the same ids in the same order.
  auto trajectories = [&](const fs::path& f) {
    std::vector<std::array<double, 4>> rows;
    std::istringstream in(slurp(f));
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("#", 0) == 0) continue;
      std::array<double, 4> r{};
      std::istringstream(line) >> r[0] >> r[1] >> r[2] >> r[3];
      rows.push_back(r);
    }
    return rows;
  };
  const auto ta = trajectories(root / "plain" / "trajectories.txt"), tb = trajectories(root / "sorted" / "trajectories.txt");
  ASSERT_EQ(ta.size(), tb.size());
  ASSERT_GT(ta.size(), 150u);
  for (size_t r = 0; r < ta.size(); ++r) {
    EXPECT_EQ(ta[r][0], tb[r][0]) << r;
    EXPECT_EQ(ta[r][1], tb[r][1]) << r;
    EXPECT_NEAR(ta[r][2], tb[r][2], 2e-6) << r;
    EXPECT_NEAR(ta[r][3], tb[r][3], 2e-6) << r;
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace exitflow
