// The scene-parser fuzz harness: one input (bytes) -> one outcome. Shared by the libFuzzer entry point
// (fuzz_scene.cpp) and the regression test (test_fuzz_inputs.cpp), so a kept input is replayed exactly
// as it was fuzzed.
#pragma once

#include <string>
#include <vector>

namespace exitflow::fuzz {

// An input is a scene text, then optionally a line that is exactly "--set", then one --set string
// (key.path=value) per line.
struct Input {
  std::string scene;
  std::vector<std::string> sets;
};
Input split_input(const std::string& bytes);

enum class Verdict {
  accepted,  // parse_scene and validate took it, and the resolved scene reads back the same
  rejected,  // a SceneError: what `exitflow run` reports as "bad scene" (exit code 2)
  finding,   // anything else: another exception, a resolved scene that does not read back the same, ...
};
struct Outcome {
  Verdict verdict;
  std::string what;  // the SceneError's message, or what the finding is
};

// Crashes, aborts, undefined behaviour and hangs are not returned: the sanitizers and libFuzzer
// (or, in the regression test, the test runner) see them.
Outcome check_scene_input(const std::string& bytes);

}  // namespace exitflow::fuzz
