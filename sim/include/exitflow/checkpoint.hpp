// Checkpoints: the complete state of a run in one file, DIR/checkpoint.bin, from which
// `exitflow run --resume DIR` continues bit-identically (docs/outputs.md, "Checkpoints").
//
// "Complete" means everything a step reads that it did not compute itself this step: the bodies (with
// last step's forces, which the half kick uses), the neighbour list with its contact history and the
// positions of its last build (so the next rebuild happens at the same step and gives the same pair
// order), the scheme's private state, both random streams, the lid, the exits and parked bodies, the
// step counter, and the writers' and run loop's own records. Each owner writes and reads its part
// (World::save, Neighbours::save, Writer::save, ...), in one fixed order; nothing is recomputed.
//
// The file: a header (magic, format number, the exitflow version, the scene's identity), then the
// parts, raw bytes of each value (the machine's own representation: a checkpoint resumes on the
// machine kind that wrote it). A checkpoint from another version or another scene is refused.
#pragma once

#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "exitflow/params.hpp"

namespace exitflow {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends values to a byte string.
class CheckpointOut {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "put() copies raw bytes");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) put(x);
  }
  void put(const std::string& s);
  void put(const std::mt19937_64& rng);  // the generator's state, as the standard's text form
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads them back in the same order; a short or malformed file is a CheckpointError naming it.
class CheckpointIn {
 public:
  CheckpointIn(std::string bytes, std::string file) : bytes_(std::move(bytes)), file_(std::move(file)) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "get() copies raw bytes");
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
  }
  template <class T>
  void get(std::vector<T>& v) {
    std::uint64_t n = 0;
    get(n);
    if (n > (bytes_.size() - pos_) / (sizeof(T) > 0 ? sizeof(T) : 1)) fail("truncated (a list longer than the rest of the file)");
    v.resize(n);
    for (T& x : v) get(x);
  }
  void get(std::string& s);
  void get(std::mt19937_64& rng);
  // A part whose size must equal what this scene built (number of bodies, walls, writers).
  void expect(std::uint64_t got, std::uint64_t want, const char* what) const;
  bool at_end() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const;
  const std::string& file() const { return file_; }

 private:
  void need(size_t n) const {
    if (bytes_.size() - pos_ < n) fail("truncated");
  }
  std::string bytes_, file_;
  size_t pos_ = 0;
};

// DIR/checkpoint.bin.
std::string checkpoint_path(const std::string& dir);
// What a checkpoint must match: the SHA-256 of the resolved scene with the keys that do not change a
// trajectory set to their defaults (contact.threads: results do not depend on it; the checkpoint
// interval).
std::string scene_identity(const Params& p);
// The header: written first, checked first (CheckpointError on another version or scene).
void put_header(CheckpointOut& out, const Params& p);
void check_header(CheckpointIn& in, const Params& p);
// Reads DIR/checkpoint.bin (CheckpointError when there is none).
CheckpointIn read_checkpoint(const std::string& dir);

// A stop asked for by a signal (SIGTERM, SIGINT): the run loop finishes the current step, writes a
// checkpoint and returns RunStatus::interrupted. request_stop() is async-signal-safe.
void request_stop();
bool stop_requested();
void clear_stop();

}  // namespace exitflow
