// The outputs of a run (docs/outputs.md lists every file), one small writer each. A writer hears of
// every step and of the end of the run; every file goes through write_atomic (a temporary name, then
// a rename), and summary.json is written last, so a folder without it is not a result.
//
// A new output format = one new Writer class in output.cpp and one line in make_writers().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "exitflow/engine.hpp"
#include "exitflow/params.hpp"
#include "exitflow/registry.hpp"

namespace exitflow {

struct RunResult;

class Writer {
 public:
  virtual ~Writer() = default;
  // Must the step that reaches time t (s) record the contacts (force outputs)?
  virtual bool wants_contacts(double t) const {
    (void)t;
    return false;
  }
  // After every step; `contacts` is the step's record when some writer asked for it, else nullptr.
  virtual void after_step(const Engine& e, const std::vector<ContactRecord>* contacts) {
    (void)e;
    (void)contacts;
  }
  // At the end of the run (finished, clogged or unstable), in the order of make_writers().
  virtual void finish(const Engine& e, const RunResult& r) {
    (void)e;
    (void)r;
  }
  // Keys of summary.json that this writer adds (its files, what it measured), before finish().
  virtual void describe(nlohmann::json& summary) const { (void)summary; }
  // Checkpoints (checkpoint.hpp): what the writer has recorded so far (its next scheduled time, the
  // rows it keeps for the end), so that a resumed run writes the same files. Stateless writers: none.
  virtual void save(CheckpointOut& out) const { (void)out; }
  virtual void load(CheckpointIn& in) { (void)in; }
};

// Before the engine is built: removes a stale summary.json and writes the resolved scene.yaml.
void begin_output(const Params& p, const std::string& dir);
// The writers the scene asks for, summary.json last. Force and contact files only for an engine that
// records contacts, energy.csv only for one that has energies.
std::vector<std::unique_ptr<Writer>> make_writers(const Params& p, Engine& e, const std::string& dir);

// The formats of measure.frame_formats: each makes the writer of its frames (output.cpp).
struct FrameFormat {
  std::unique_ptr<Writer> (*make)(const Params& p, const Engine& e, const std::string& dir);
};
const Registry<FrameFormat>& frame_formats();  // vtk, csv

// The outline of body i as a closed polygon (true shape: caps of a stadium, rounded corners of a
// polygon), `per_arc` points per half circle (disks: 2 per_arc points).
std::vector<Vec2> outline(const Bodies& b, int i, int per_arc = 12);

// Writes `text` to `path` through `path.tmp` and a rename: a file that exists is complete.
void write_atomic(const std::string& path, const std::string& text);

}  // namespace exitflow
