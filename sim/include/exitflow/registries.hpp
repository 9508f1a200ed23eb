// The names of every registry (registry.hpp) for the scene reader (scene.cpp), which lists and checks
// them without the headers of the stages that own them. Each is its registry, seen as Names, defined
// beside it.
#pragma once

#include "exitflow/registry.hpp"
#include "exitflow/scene_kind.hpp"

namespace exitflow {

const Names& model_names();           // models(), driving.cpp
const Names& contact_law_names();     // contact_laws(), contact_laws.cpp
const Names& scheme_names();          // schemes(), integrate.cpp
const Names& distance_force_names();  // distance_forces(), distance_forces.cpp
const Names& frame_format_names();    // frame_formats(), output.cpp
// Scene kinds: scene_kinds() (scene_kind.hpp) itself, whose flags the scene's checks read too.

}  // namespace exitflow
