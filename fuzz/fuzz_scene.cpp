// libFuzzer entry point: a finding that is not a crash of its own (an exception of the wrong type, a
// scene that does not round-trip) aborts, so that libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scene_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const exitflow::fuzz::Outcome o = exitflow::fuzz::check_scene_input(bytes);
  if (o.verdict == exitflow::fuzz::Verdict::finding) {
    std::fprintf(stderr, "FINDING: %s\n", o.what.c_str());
    std::abort();
  }
  return 0;
}
