// Checkpoints (checkpoint.hpp): the byte strings, the header and the stop flag.
#include "exitflow/checkpoint.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "exitflow/scene.hpp"
#include "exitflow/version.hpp"

namespace exitflow {

namespace {
constexpr char kMagic[] = "exitflow checkpoint\n";
constexpr std::uint32_t kFormat = 2;  // bump when the layout of any part changes
volatile std::sig_atomic_t g_stop = 0;
}  // namespace

void CheckpointOut::put(const std::string& s) {
  put(static_cast<std::uint64_t>(s.size()));
  bytes_ += s;
}

void CheckpointOut::put(const std::mt19937_64& rng) {
  std::ostringstream text;
  text << rng;
  put(text.str());
}

void CheckpointIn::get(std::string& s) {
  std::uint64_t n = 0;
  get(n);
  need(n);
  s.assign(bytes_, pos_, n);
  pos_ += n;
}

void CheckpointIn::get(std::mt19937_64& rng) {
  std::string text;
  get(text);
  std::istringstream in(text);
  in >> rng;
  if (!in) fail("a random generator's state is malformed");
}

void CheckpointIn::expect(std::uint64_t got, std::uint64_t want, const char* what) const {
  if (got != want) fail(fmt::format("it holds {} {}, this scene has {}", got, what, want));
}

void CheckpointIn::fail(const std::string& why) const {
  throw CheckpointError(fmt::format("{}: not a usable checkpoint: {}", file_, why));
}

std::string checkpoint_path(const std::string& dir) { return (std::filesystem::path(dir) / "checkpoint.bin").string(); }

std::string scene_identity(const Params& p) {
  Params q = p;
  const Params defaults;
  q.contact.threads = defaults.contact.threads;
  q.contact.simd = defaults.contact.simd;
  q.measure.checkpoint_interval = defaults.measure.checkpoint_interval;
  return sha256_hex(to_yaml(q));
}

void put_header(CheckpointOut& out, const Params& p) {
  out.put(std::string(kMagic));
  out.put(kFormat);
  out.put(std::string(version()));
  out.put(scene_identity(p));
}

void check_header(CheckpointIn& in, const Params& p) {
  std::string magic, written_by, identity;
  std::uint32_t format = 0;
  in.get(magic);
  if (magic != kMagic) in.fail("it does not start like an exitflow checkpoint");
  in.get(format);
  if (format != kFormat) in.fail(fmt::format("its format is {}, this exitflow reads format {}", format, kFormat));
  in.get(written_by);
  if (written_by != version())
    throw CheckpointError(fmt::format("{}: written by exitflow {}, this is exitflow {}: a checkpoint resumes only in "
                                      "the version that wrote it (rerun the scene from the start)",
                                      in.file(), written_by, version()));
  in.get(identity);
  if (identity != scene_identity(p))
    throw CheckpointError(fmt::format("{}: written for another scene (identity {}, this scene's {}): resume with the "
                                      "scene and --set values of the interrupted run (its DIR/scene.yaml); only "
                                      "contact.threads, contact.simd and measure.checkpoint_interval may change",
                                      in.file(), identity.substr(0, 12), scene_identity(p).substr(0, 12)));
}

CheckpointIn read_checkpoint(const std::string& dir) {
  const std::string path = checkpoint_path(dir);
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw CheckpointError(fmt::format("{}: no checkpoint to resume from{}", path,
                                      std::filesystem::exists(std::filesystem::path(dir) / "summary.json")
                                          ? " (the run finished: summary.json is there)"
                                          : ""));
  std::ostringstream bytes;
  bytes << f.rdbuf();
  return CheckpointIn(bytes.str(), path);
}

void request_stop() { g_stop = 1; }
bool stop_requested() { return g_stop != 0; }
void clear_stop() { g_stop = 0; }

}  // namespace exitflow
