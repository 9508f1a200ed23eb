// Pinned trajectories: three small scenes (disk silo with friction, stadium pedestrian room,
// rounded-square silo) run for a fixed number of steps, through the lid opening, the first exits and
// re-injection; a hash of the final state (every bit of x, y, theta, v, omega, active) is compared
// with a committed value. Any change to trajectories is then a conscious decision: update the value
// in the same commit and say why in its message. The same hash must hold with 2 threads.
//
// Two values per scene, one per libm: glibc (x86-64) picks its sin, cos and atan2 by the CPU, a variant
// built with fused multiply-adds where the CPU has FMA and AVX2 and one without elsewhere, and the two
// differ in the last bit for some arguments. The squares' vertices use its sincos, so their trajectory
// differs by libm; the disk silo and the stadium room (axes and facing by sim/src/trig.cpp) do not. libm_variant() tells which
// one this process got from one such argument, and the CTest pinned_trajectory_without_fma runs these
// tests with glibc told to ignore FMA and AVX2 (GLIBC_TUNABLES; EXITFLOW_EXPECT_LIBM=no_fma makes sure
// it took), so both values are checked on any x86-64 with FMA.
// (What the engine computes itself is the same on every instruction set: contacts_simd.hpp.)
#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "exitflow/measure.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace exitflow {
namespace {

struct Pinned {
  const char* name;
  const char* scene;
  std::vector<std::string> sets;
  long steps;
  std::uint64_t hash;         // state_hash after `steps` steps, with glibc's FMA variants of sin, cos, atan2
  std::uint64_t hash_no_fma;  // the same with its variants without FMA
  size_t exits;               // exits counted by then
};

// Which of glibc's variants of cos (and with it sin and atan2) this process uses: cos(848 x 0.0137)
// is 0x3fe2a556163cd598 with FMA and ...599 without (one argument of 2000 tried where they differ).
enum class Libm { kFma, kNoFma, kUnknown };
Libm libm_variant(std::uint64_t* bits) {
  volatile double x = 848 * 0.0137;  // volatile: not folded at compile time (GCC's value is MPFR's)
  const double s = std::cos(x);
  std::memcpy(bits, &s, sizeof s);
  return *bits == 0x3fe2a556163cd598ULL ? Libm::kFma : *bits == 0x3fe2a556163cd599ULL ? Libm::kNoFma : Libm::kUnknown;
}

const std::vector<std::string> kSmall = {"particles.count=150", "bunker.width=6",     "bunker.height=8",
                                         "bunker.exit_width=1.5", "bunker.settle_time=0.3"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<Pinned>& pinned() {
  static const std::vector<Pinned> cases = {
      {"disk silo", "scenes/granular_silo.yaml", kSmall, 12000, 0xa12fb8184108457bULL, 0xa12fb8184108457bULL, 26},
      {"stadium room", "scenes/pedestrian_room.yaml", kSmall, 12000, 0xe7dbd3e43c568ab8ULL, 0xe7dbd3e43c568ab8ULL,
       19},
      {"rounded squares", "scenes/granular_silo_squares.yaml", with(kSmall, {"particles.count=80"}), 6000,
       0xf63f0ee98dd7c66eULL, 0x335f665a35ef0a9cULL, 3},
  };
  return cases;
}

void run_pinned(const Pinned& c, int threads) {
  std::uint64_t bits = 0;
  const Libm libm = libm_variant(&bits);
  ASSERT_NE(libm, Libm::kUnknown) << "this libm gives cos(848 x 0.0137) = 0x" << std::hex << bits
                                  << ", neither glibc x86-64 variant: no hashes are pinned for it";
  if (const char* want = std::getenv("EXITFLOW_EXPECT_LIBM")) {  // set by the CTest pinned_trajectory_without_fma
    ASSERT_EQ(std::string(libm == Libm::kFma ? "fma" : "no_fma"), want) << "glibc did not take the variant asked for";
  }
  const Params p = load_scene(c.scene, with(c.sets, {"contact.threads=" + std::to_string(threads)}));
  World w(p);
  for (long s = 0; s < c.steps; ++s) w.step();
  const std::uint64_t h = state_hash(w.bodies());
  EXPECT_EQ(h, libm == Libm::kFma ? c.hash : c.hash_no_fma)
      << c.name << (libm == Libm::kFma ? " (libm with FMA, " : " (libm without FMA, ") << threads
      << " threads): state hash 0x" << std::hex << h << std::dec << ", " << w.exits().size() << " exits after "
      << c.steps << " steps";
  EXPECT_EQ(w.exits().size(), c.exits) << c.name;
}

TEST(PinnedTrajectory, OneThread) {
  for (const Pinned& c : pinned()) run_pinned(c, 1);
}

TEST(PinnedTrajectory, TwoThreads) {
  for (const Pinned& c : pinned()) run_pinned(c, 2);
}

TEST(PinnedTrajectory, HashSeesEveryBit) {
  const Params p = load_scene("scenes/granular_silo.yaml", kSmall);
  World w(p);
  const std::uint64_t h0 = state_hash(w.bodies());
  Bodies b = w.bodies();
  b.w[b.size() - 1] = std::nextafter(b.w[b.size() - 1], 1.0);
  EXPECT_NE(state_hash(b), h0);
  b = w.bodies();
  b.active[0] = 0;
  EXPECT_NE(state_hash(b), h0);
}

}  // namespace
}  // namespace exitflow
