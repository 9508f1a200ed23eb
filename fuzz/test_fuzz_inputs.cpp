// Every input the fuzzer ever found (fuzz/regressions/) and the seed corpus (fuzz/corpus/) go through
// the fuzz harness under the normal build: each must end accepted or in a SceneError, and a kept input
// whose name starts with "reject-" (one that was accepted with a silently wrong value) in a SceneError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_harness.hpp"

namespace {

using exitflow::fuzz::Verdict;

// Replays every file of `dir` (relative to the source tree); returns how many there were.
int replay(const std::string& dir) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(EXITFLOW_FUZZ_DIR) / dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const auto o = exitflow::fuzz::check_scene_input(ss.str());
    EXPECT_NE(o.verdict, Verdict::finding) << entry.path() << ": " << o.what;
    if (entry.path().filename().string().rfind("reject-", 0) == 0) {  // (braces: EXPECT_* is an if/else)
      EXPECT_EQ(o.verdict, Verdict::rejected) << entry.path() << " must be refused";
    }
    ++n;
  }
  return n;
}

}  // namespace

TEST(FuzzRegressions, EveryKeptInputEndsCleanly) { EXPECT_GT(replay("regressions"), 0); }

TEST(FuzzCorpus, EverySeedEndsCleanly) { EXPECT_GT(replay("corpus"), 0); }

// The split the fuzzer and the corpus rely on: scene text, a "--set" line, one override per line.
TEST(FuzzHarness, SplitsSceneAndSetStrings) {
  const auto in = exitflow::fuzz::split_input("kind: bunker\nseed: 3\n--set\ncontact.mu=0.5\nseed=4\n");
  EXPECT_EQ(in.scene, "kind: bunker\nseed: 3\n");
  ASSERT_EQ(in.sets.size(), 2u);
  EXPECT_EQ(in.sets[0], "contact.mu=0.5");
  EXPECT_EQ(in.sets[1], "seed=4");
  EXPECT_TRUE(exitflow::fuzz::split_input("seed: 3").sets.empty());
}

TEST(FuzzHarness, ValidScenesAreAcceptedAndBadOnesRejected) {
  EXPECT_EQ(exitflow::fuzz::check_scene_input("kind: bunker\n--set\nbunker.exit_width=2.0\n").verdict, Verdict::accepted);
  EXPECT_EQ(exitflow::fuzz::check_scene_input("contact: {k_n: -5}\n").verdict, Verdict::rejected);
}
