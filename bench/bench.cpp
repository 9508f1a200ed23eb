// exitflow-bench: the performance suite of issue 6. Prints a table and appends one CSV row per case.
//
//   build/exitflow-bench [--quick] [--only SUBSTRING] [--csv FILE] [--commit ID] [--threads N] [--repeat R]
//                        [--set KEY=VALUE ...]
//   (normally through `bash bench/run.sh`, which writes bench/results/<host>.csv)
//
// Each case builds a World from a scene file plus overrides, steps it through a warm-up (so that the
// silo is discharging, or the wide silo has settled into contact), then times `steps` further steps.
// Reported: particle-steps per second by wall clock AND by process CPU time (the development machine is
// shared; CPU time is the steadier number), the World's per-stage wall times (neighbours, contacts,
// forces at a distance, driving, integrate incl. bunker bookkeeping, measure) as fractions, contacts per particle at the end,
// and the resident memory added by the case per particle (VmRSS after warm-up minus before the World).
// --repeat R runs each case R times and reports the run with the least CPU time (the development
// machines are shared virtual machines: the same binary varies by 10-30 % from run to run).
// --set KEY=VALUE (repeatable) adds a scene override to every case, e.g. --set contact.sort_every=1 (the
// renumbering by cell); the CSV's case name then carries it in brackets: wide_silo_1e6[contact.sort_every=1].
//
// Suite (issue 6, item 1):
//   (a) silo_disks         Table 1 granular silo, 600 disks
//   (b) silo_stadia_1.1/2  the same with aspect-1.1 and aspect-2.0 stadia
//   (c) room_stadia_1.1/2  pedestrian room: stadia with orientation torque
//   (d) silo_disks_mu0     mu = 0: no friction history (specialised path); and, to show the other
//       specialisations' gain: silo_disks_general (disks through the stadium kernel, aspect 1 + 1e-9),
//       silo_disks_record (force recording on every step)
//   (f) silo_disks_social, room_stadia_1.1_social: the same with social repulsion (forces at a
//       distance, range 0.8 m), to state its cost against contacts only
//   (g) room_stadia_2_frames: room_stadia_2 writing frames every 0.04 s in vtk and csv (as `exitflow run`
//       does with measure.frame_interval, into a temporary folder, writers from t = 0), and _vtk, _csv
//       each alone: the cost of frames against room_stadia_2 without them
//   (e) wide_silo_N        N = 1e3 .. 1e6 disks in a silo 25 rows high and N/25 columns wide (g = 10 m/s^2
//       so the rows settle into contact within the 0.3 s warm-up; then 300 timed steps for every N, so
//       every N is timed in the same state and time per particle-step must stay flat: O(N)).
//   (i) silo_disks_fields_exit, _grid: silo_disks with coarse-grained fields (measure.fields) sampled every
//       10 steps, as `exitflow run` samples them (its writers): on the exit line (50 points, w = 0.36 m,
//       margin 3 w) and on the default grid over the silo (33 x 39 cells, w = 0.36 m); and _grid_100,
//       the grid every 100 steps: the cost of fields against silo_disks; _exit_pipeline: the exit line as
//       the pipeline's sweeps measure it (w = 0.18 m, margin 6 w, 61 points, measure.fields_stress false:
//       no contact records, so the vector contact path every step).
//   (h) wide_silo_1e5_shuffled, _1e6_shuffled: the same with the bodies stored in a random order, as a
//       long discharge with re-injection leaves them; run with --set contact.sort_every=K to renumber them
//       by cell (docs/performance.md, round two, part six).
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "exitflow/contacts_simd.hpp"
#include "exitflow/output.hpp"
#include "exitflow/run.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

#ifndef EXITFLOW_COMPILER
#define EXITFLOW_COMPILER "unknown"
#endif
#ifndef EXITFLOW_SOURCE_DIR
#define EXITFLOW_SOURCE_DIR "."
#endif

namespace {

struct Case {
  std::string name, scene;
  std::vector<std::string> sets;
  double warmup_time;  // s of simulated time before timing
  long steps;          // timed steps
  bool record = false; // use step_recording on every step
  std::vector<std::string> frames = {};  // measure.frame_formats written by the run loop's writers
  bool shuffled = false;  // store the bodies in a random order (World::reorder) before the warm-up
  long fields_every = 0;  // steps between samples of measure.fields (the scene's writers, from t = 0); 0: none
};

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

long rss_bytes() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE);
}

struct Result {
  int n = 0;
  long steps = 0;
  double wall = 0, cpu = 0, contacts_per_particle = 0, bytes_per_particle = 0;
  exitflow::StageTimes st;
  long frames = 0, frame_bytes = 0;  // frames written in the timed steps; bytes of the last one
};

// The size of every file of frame k (frame_K.csv, particles_K.vtp, ...) in dir/frames.
long frame_size(const std::string& dir, long k) {
  long bytes = 0;
  const std::string key = fmt::format("_{:06d}", k);
  for (const auto& e : std::filesystem::directory_iterator(dir + "/frames"))
    if (e.path().filename().string().find(key) != std::string::npos) bytes += e.file_size();
  return bytes;
}

long frames_in(const std::string& dir) {
  if (!std::filesystem::exists(dir + "/frames")) return 0;
  long k = 0;
  while (frame_size(dir, k) > 0) ++k;
  return k;
}

Result run_case(const Case& c, int threads, const std::vector<std::string>& extra) {
  std::vector<std::string> sets = c.sets;
  sets.insert(sets.end(), extra.begin(), extra.end());
  sets.push_back("measure.clog_time=1e6");
  if (threads > 0) sets.push_back(fmt::format("contact.threads={}", threads));
  const exitflow::Params p = exitflow::load_scene(std::string(EXITFLOW_SOURCE_DIR) + "/" + c.scene, sets);
  const long rss0 = rss_bytes();
  auto wp = std::make_unique<exitflow::World>(p);  // on the heap: timings do not depend on the stack layout
  exitflow::World& w = *wp;
  if (c.shuffled) {
    std::vector<int> order(w.bodies().size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(42);
    std::shuffle(order.begin(), order.end(), rng);
    w.reorder(order);
  }
  std::vector<exitflow::ContactRecord> rec;
  // Frame writers, as the run loop (run.cpp) serves them: a step records contacts when one asks.
  std::string dir;
  std::vector<std::unique_ptr<exitflow::Writer>> writers;
  if (!c.frames.empty() || c.fields_every > 0) {
    char tmpl[] = "/tmp/exitflow-bench-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("cannot make a temporary folder");
    dir = tmpl;
    for (const std::string& f : c.frames) writers.push_back(exitflow::frame_formats().at(f, "frame format").make(p, w, dir));
  }
  if (c.fields_every > 0) {  // the run's writers (only the fields' act at every step), the interval in steps
    exitflow::Params q = p;
    q.measure.fields.interval = c.fields_every * w.dt();
    writers = exitflow::make_writers(q, w, dir);
  }
  const auto step = [&] {
    const double t_next = (w.steps() + 1) * w.dt();
    const bool record = c.record || std::any_of(writers.begin(), writers.end(),
                                                 [&](const auto& wr) { return wr->wants_contacts(t_next); });
    if (record)
      w.step_recording(rec);
    else
      w.step();
    for (const auto& wr : writers) wr->after_step(w, record ? &rec : nullptr);
  };
  const long warm = static_cast<long>(std::ceil(c.warmup_time / w.dt()));
  for (long s = 0; s < warm; ++s) step();
  const long rss1 = rss_bytes();
  const long frames0 = frames_in(dir);
  const exitflow::StageTimes before = w.stage_times();
  const double cpu0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < c.steps; ++s) step();
  Result r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu = cpu_seconds() - cpu0;
  r.n = w.bodies().size();
  r.steps = c.steps;
  const exitflow::StageTimes& a = w.stage_times();
  r.st.neighbours = a.neighbours - before.neighbours;
  r.st.contacts = a.contacts - before.contacts;
  r.st.distance = a.distance - before.distance;
  r.st.driving = a.driving - before.driving;
  r.st.integrate = a.integrate - before.integrate;
  r.st.measure = a.measure - before.measure;
  r.contacts_per_particle = static_cast<double>(w.contacts_now().size()) / r.n;
  r.bytes_per_particle = static_cast<double>(rss1 - rss0) / r.n;
  if (!dir.empty()) {
    r.frames = frames_in(dir) - frames0;
    r.frame_bytes = r.frames > 0 ? frame_size(dir, frames0 + r.frames - 1) : 0;
    std::filesystem::remove_all(dir);
  }
  return r;
}

std::vector<Case> suite(bool quick) {
  const double warm = 5.0;  // s: the lid opens at 3 s; at 5 s the silo discharges steadily
  const long steps = quick ? 4000 : 20000;
  std::vector<Case> v = {
      {"silo_disks", "scenes/granular_silo.yaml", {}, warm, steps},
      {"silo_disks_mu0", "scenes/granular_silo.yaml", {"contact.mu=0"}, warm, steps},
      {"silo_disks_general", "scenes/granular_silo.yaml", {"particles.aspect_ratio=1.000000001"}, warm, steps},
      {"silo_disks_record", "scenes/granular_silo.yaml", {}, warm, steps / 4, true},
      {"silo_stadia_1.1", "scenes/granular_silo_aspect1.1.yaml", {}, warm, steps},
      {"silo_stadia_2", "scenes/granular_silo_aspect2.yaml", {}, warm, steps},
      {"room_stadia_1.1", "scenes/pedestrian_room_aspect1.1.yaml", {}, warm, steps},
      {"room_stadia_2", "scenes/pedestrian_room_aspect2.yaml", {}, warm, steps},
      // Forces at a distance: social repulsion (range 0.8 m = 10 B; A of the order of the driving force).
      {"silo_disks_social", "scenes/granular_silo.yaml", {"forces=[social]", "social.A=50"}, warm, steps},
      {"room_stadia_1.1_social", "scenes/pedestrian_room_aspect1.1.yaml", {"forces=[social]", "social.A=50"}, warm,
       steps},
      // Frames every 0.04 s (25 per second, the movies' rate), both formats and each alone.
      {"room_stadia_2_frames", "scenes/pedestrian_room_aspect2.yaml", {"measure.frame_interval=0.04"}, warm, steps,
       false, {"vtk", "csv"}},
      {"room_stadia_2_vtk", "scenes/pedestrian_room_aspect2.yaml", {"measure.frame_interval=0.04"}, warm, steps,
       false, {"vtk"}},
      {"room_stadia_2_csv", "scenes/pedestrian_room_aspect2.yaml", {"measure.frame_interval=0.04"}, warm, steps,
       false, {"csv"}},
      // Coarse-grained fields every 10 steps (and the grid every 100), from t = 0.
      {"silo_disks_fields_exit", "scenes/granular_silo.yaml",
       {"measure.fields=exit", "measure.fields_margin=1.08", "measure.fields_window=[0, 1e6]"}, warm, steps, false,
       {}, false, 10},
      {"silo_disks_fields_exit_pipeline", "scenes/granular_silo.yaml",
       {"measure.fields=exit", "measure.fields_width=0.18", "measure.fields_margin=1.08", "measure.fields_points=61",
        "measure.fields_stress=false", "measure.fields_window=[0, 1e6]"}, warm, steps, false, {}, false, 10},
      {"silo_disks_fields_grid", "scenes/granular_silo.yaml", {"measure.fields=grid", "measure.fields_window=[0, 1e6]"},
       warm, steps, false, {}, false, 10},
      {"silo_disks_fields_grid_100", "scenes/granular_silo.yaml",
       {"measure.fields=grid", "measure.fields_window=[0, 1e6]"}, warm, steps, false, {}, false, 100},
  };
  // (e) wide silo: 25 rows of pitch 1.05 d, N/25 columns.
  const double pitch = 1.05 * 0.36;
  for (int e = 3; e <= (quick ? 5 : 6); ++e) {
    const long n = std::lround(std::pow(10.0, e));
    const long cols = n / 25;
    const double width = (cols + 0.5) * pitch;
    v.push_back({fmt::format("wide_silo_1e{}", e),
                 "scenes/granular_silo.yaml",
                 {fmt::format("particles.count={}", n), fmt::format("bunker.width={}", width),
                  "bunker.height=12", "driving.g=10", "bunker.settle_time=100"},
                 0.3,
                 quick ? 100L : 300L});  // the same steps for every N: the same state, comparable costs
  }
  // (h) wide_silo_1e5/1e6 with the bodies stored in a random order: the order a long discharge leaves,
  // whose re-injected bodies land at random places. The case for contact.sort_every (--set).
  const size_t first = v.size() - (quick ? 1 : 2);  // wide_silo_1e5
  for (int e = 5; e <= (quick ? 5 : 6); ++e) {
    Case c = v[first + (e - 5)];
    c.name += "_shuffled";
    c.shuffled = true;
    v.push_back(c);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string only, csv, commit = exitflow::version();  // the build's git describe (run.hpp)
  int threads = 0, repeat = 1;
  std::vector<std::string> extra;  // --set
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    auto next = [&]() -> std::string {
      if (a + 1 >= argc) throw std::invalid_argument(s + " needs a value");
      return argv[++a];
    };
    if (s == "--quick") quick = true;
    else if (s == "--only") only = next();
    else if (s == "--csv") csv = next();
    else if (s == "--commit") commit = next();
    else if (s == "--threads") threads = std::stoi(next());
    else if (s == "--repeat") repeat = std::max(1, std::stoi(next()));
    else if (s == "--set") extra.push_back(next());
    else {
      std::cerr << "usage: exitflow-bench [--quick] [--only SUBSTRING] [--csv FILE] [--commit ID] [--threads N]"
                   " [--repeat R] [--set KEY=VALUE ...]\n";
      return 2;
    }
  }
  char host[256] = "unknown";
  gethostname(host, sizeof host);
  std::FILE* out = nullptr;
  if (!csv.empty()) {
    const bool fresh = !std::ifstream(csv).good();
    out = std::fopen(csv.c_str(), "a");
    if (!out) {
      std::cerr << "cannot write " << csv << "\n";
      return 1;
    }
    if (fresh)
      std::fprintf(out,
                   "date,host,commit,compiler,threads,case,particles,steps,wall_s,cpu_s,psteps_per_s_wall,"
                   "psteps_per_s_cpu,ns_per_pstep_cpu,frac_neighbours,frac_contacts,frac_driving,"
                   "frac_integrate,frac_measure,contacts_per_particle,rss_bytes_per_particle,frac_distance\n");
  }
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%S", std::localtime(&now));
  fmt::print("exitflow-bench  commit {}  compiler {}  host {}  threads {}  vector kernels {}\n", commit,
             EXITFLOW_COMPILER, host, threads > 0 ? threads : 1, exitflow::simd::target());
  if (!extra.empty()) fmt::print("overrides of every case: {}\n", fmt::join(extra, " "));
  fmt::print("{:<22} {:>8} {:>7} {:>10} {:>10} {:>8}  {:>5} {:>5} {:>5} {:>5} {:>5} {:>5}  {:>6} {:>7}\n", "case",
             "N", "steps", "M ps/s", "M ps/s", "ns/ps", "neigh", "cont", "dist", "drive", "integ", "meas", "cont/N",
             "B/part");
  fmt::print("{:<22} {:>8} {:>7} {:>10} {:>10} {:>8}  {:^35}\n", "", "", "", "(wall)", "(cpu)", "(cpu)",
             "stage fractions (wall)");
  // --only NAME: the case of that name if there is one, else every case whose name contains NAME.
  const std::vector<Case> cases = suite(quick);
  const bool exact = std::any_of(cases.begin(), cases.end(), [&](const Case& c) { return c.name == only; });
  for (const Case& c : cases) {
    if (!only.empty() && (exact ? c.name != only : c.name.find(only) == std::string::npos)) continue;
    Result r = run_case(c, threads, extra);
    for (int k = 1; k < repeat; ++k) {
      const Result again = run_case(c, threads, extra);
      if (again.cpu < r.cpu) r = again;
    }
    const double ps = static_cast<double>(r.n) * r.steps;
    const double tot = r.st.neighbours + r.st.contacts + r.st.distance + r.st.driving + r.st.integrate + r.st.measure;
    const double f[5] = {r.st.neighbours / tot, r.st.contacts / tot, r.st.driving / tot, r.st.integrate / tot,
                         r.st.measure / tot};
    const double f_dist = r.st.distance / tot;
    fmt::print("{:<22} {:>8} {:>7} {:>10.2f} {:>10.2f} {:>8.1f}  {:>5.2f} {:>5.2f} {:>5.2f} {:>5.2f} {:>5.2f} {:>5.2f}  {:>6.2f} "
               "{:>7.0f}\n",
               c.name, r.n, r.steps, ps / r.wall / 1e6, ps / r.cpu / 1e6, 1e9 * r.cpu / ps, f[0], f[1], f_dist, f[2],
               f[3], f[4], r.contacts_per_particle, r.bytes_per_particle);
    if (!c.frames.empty())
      fmt::print("{:<22} {} frames ({}) in the timed steps, {:.0f} kB per frame\n", "", r.frames,
                 fmt::join(c.frames, " + "), r.frame_bytes / 1e3);
    std::fflush(stdout);
    if (out) {
      std::fprintf(out, "%s,%s,%s,%s,%d,%s,%d,%ld,%.4f,%.4f,%.0f,%.0f,%.2f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.0f,%.4f\n",
                   date, host, commit.c_str(), EXITFLOW_COMPILER, threads > 0 ? threads : 1,
                   (extra.empty() ? c.name : fmt::format("{}[{}]", c.name, fmt::join(extra, ";"))).c_str(),
                   r.n, r.steps, r.wall, r.cpu, ps / r.wall, ps / r.cpu, 1e9 * r.cpu / ps, f[0], f[1], f[2], f[3],
                   f[4], r.contacts_per_particle, r.bytes_per_particle, f_dist);
      std::fflush(out);
    }
  }
  if (out) std::fclose(out);
  return 0;
}
