// The kinds of scene (`kind:`), the registry of bunker.cpp: what each builds (bunker.hpp, build_scene).
// Apart from bunker.hpp because the scene's checks (scene.cpp, validate) read the flags too.
#pragma once

#include "exitflow/registry.hpp"

namespace exitflow {

// A scene kind of the registry: whether it has the container (walls and lattice filling) and an exit.
struct SceneKind {
  bool container;  // side walls, ceiling, floor, lattice filling of particles.count bodies
  bool exit;       // the floor has the exit (lid, exit counting, re-injection)
};
const Registry<SceneKind>& scene_kinds();  // bunker, box, explicit (bunker.cpp)

}  // namespace exitflow
