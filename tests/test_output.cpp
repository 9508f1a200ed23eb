// Frames, ParaView files and trajectories (output.cpp): the true-shape outlines, the PeTrack text
// read back by that format's rules (as PedPy reads it) against the CSV frames of the same steps, and
// the VTK PolyData files and their .pvd collection against the same frames.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "exitflow/output.hpp"
#include "exitflow/run.hpp"
#include "helpers.hpp"

using namespace exitflow;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Distance from point q to the skeleton of body i.
double to_skeleton(const Bodies& b, int i, Vec2 q) {
  Vec2 v[64];
  const int n = skeleton_vertices(b.shape(i), b.x[i], b.y[i], b.th[i], v);
  double d = 1e300;
  if (n == 1) return norm(q - v[0]);
  for (int k = 0; k < (n == 2 ? 1 : n); ++k) d = std::min(d, closest_point_segment(q, v[k], v[(k + 1) % n]).distance);
  return d;
}

struct CsvRow {
  double x, y;
};

// id -> (x, y) of frames/frame_K.csv
std::map<int, CsvRow> csv_frame(const std::filesystem::path& p) {
  std::map<int, CsvRow> rows;
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) v.push_back(std::stod(cell));
    rows[static_cast<int>(v[1])] = {v[2], v[3]};
  }
  return rows;
}

}  // namespace

TEST(Outline, PointsLieOnTheTrueShape) {
  const Params p = test::scene(R"(
kind: explicit
bodies:
  - {x: 0, y: 0, diameter: 0.36}
  - {x: 2, y: 0, theta: 0.7, diameter: 0.36, aspect_ratio: 2.0}
  - {x: 4, y: 0, theta: 0.3, diameter: 0.36, sides: 4, rounding: 0.25}
)");
  World w(p);
  const Bodies& b = w.bodies();
  for (int i = 0; i < b.size(); ++i) {
    const std::vector<Vec2> pts = outline(b, i);
    EXPECT_GE(pts.size(), 12u);
    for (Vec2 q : pts) EXPECT_NEAR(to_skeleton(b, i, q), b.r[i], 1e-12) << "body " << i;
  }
}

TEST(Frames, TrajectoriesAndParaViewFilesMatchTheCsvFrames) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "exitflow_test_frames";
  fs::remove_all(dir);
  const Params p = parse_scene(R"(
kind: bunker
model: pedestrian
particles: {count: 60, diameter: 0.36, aspect_ratio: 2.0}
bunker: {width: 4.0, height: 8.0, exit_width: 1.2, settle_time: 0.5}
measure: {transient: 0.5, window: 1.5, blocks: 2, frame_interval: 0.25, frame_formats: [vtk, csv],
          trajectory_rate: 4}
)",
                               "frames.yaml");
  run_scene(p, {dir.string(), false});

  // PeTrack text by its rules: '#' header lines; the first with "framerate" gives the rate; "x/m" says metres;
  // then whitespace-separated id frame x y.
  std::istringstream in(slurp(dir / "trajectories.txt"));
  std::string line;
  double rate = 0;
  bool metres = false, header = true;
  std::map<long, std::map<int, CsvRow>> frames;  // frame -> id -> (x, y)
  while (std::getline(in, line)) {
    if (header && line.rfind("#", 0) == 0) {
      std::smatch m;
      if (rate == 0 && std::regex_search(line, m, std::regex("framerate\\D*([0-9.]+)"))) rate = std::stod(m[1]);
      metres = metres || line.find("x/m") != std::string::npos;
      continue;
    }
    header = false;
    std::istringstream ls(line);
    int id;
    long frame;
    double x, y;
    ASSERT_TRUE(ls >> id >> frame >> x >> y) << line;
    ASSERT_GE(id, 1);
    frames[frame][id] = {x, y};
  }
  EXPECT_EQ(rate, 4.0);
  EXPECT_TRUE(metres);
  ASSERT_GE(frames.size(), 9u);  // 2.5 s at 4 fps

  const std::string pvd = slurp(dir / "frames.pvd");
  for (const auto& [k, ids] : frames) {
    // Trajectory frame k and CSV frame k are the same step (both every 0.25 s): same bodies, same places.
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06ld.csv", k);
    const auto csv = csv_frame(dir / "frames" / name);
    ASSERT_EQ(csv.size(), ids.size()) << "frame " << k;
    for (const auto& [id, row] : csv) {
      ASSERT_TRUE(ids.count(id + 1)) << "frame " << k << " body " << id;
      EXPECT_NEAR(ids.at(id + 1).x, row.x, 1e-6);
      EXPECT_NEAR(ids.at(id + 1).y, row.y, 1e-6);
    }
    // The ParaView frame: one polygon per body, its id array, its outline around the CSV position.
    std::snprintf(name, sizeof name, "particles_%06ld.vtp", k);
    EXPECT_NE(pvd.find(std::string("file=\"frames/") + name + "\""), std::string::npos) << name;
    const std::string vtp = slurp(dir / "frames" / name);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(vtp, m, std::regex("NumberOfPolys=\"(\\d+)\"")));
    EXPECT_EQ(std::stoul(m[1]), csv.size());
    ASSERT_TRUE(std::regex_search(vtp, m, std::regex("Name=\"id\"[^>]*>\\s*([^<]*)<")));
    std::istringstream ids_in(m[1].str());
    int id, count = 0;
    while (ids_in >> id) {
      EXPECT_TRUE(csv.count(id)) << id;
      ++count;
    }
    EXPECT_EQ(static_cast<size_t>(count), csv.size());
  }
  // Every frame names a walls file (written at the first frame, and again once the lid has opened).
  EXPECT_NE(pvd.find("file=\"frames/walls_000000.vtp\""), std::string::npos);
  const auto count = [&](const std::string& what) {
    const std::regex re(what);
    return std::distance(std::sregex_iterator(pvd.begin(), pvd.end(), re), std::sregex_iterator());
  };
  EXPECT_EQ(count("part=\"2\" file=\"frames/walls_\\d+\\.vtp\""), count("part=\"0\""));
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  const std::string wkt = slurp(dir / "geometry.wkt");
  EXPECT_NE(wkt.find("LINESTRING (-0.6 0, 0.6 0)"), std::string::npos) << wkt;
  fs::remove_all(dir);
}
