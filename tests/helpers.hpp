// Small helpers shared by the tests: build a World from YAML text, step it for a while.
#pragma once

#include <string>

#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

namespace exitflow::test {

inline Params scene(const std::string& yaml) { return parse_scene(yaml, "test.yaml"); }

inline void run_for(World& w, double seconds) {
  const long n = static_cast<long>(seconds / w.dt() + 0.5);
  for (long k = 0; k < n; ++k) w.step();
}

}  // namespace exitflow::test
