// `exitflow-box2d run`: the Box2D twin of exitflow::run_scene. It writes the same files with the same
// keys (docs/outputs.md: scene.yaml, exits.csv, walls.csv, summary.json last), so the workflow reads
// both engines alike; summary.json also says "engine": "box2d" and gives the Box2D settings.
#pragma once

#include <string>

#include "crosscheck/box2d_world.hpp"
#include "exitflow/params.hpp"

namespace crosscheck {

// Returns 0 for a finished run (clogged or not), 3 when the state went non-finite.
int run_box2d(const exitflow::Params& p, const Box2DOptions& opt, const std::string& out_dir);

}  // namespace crosscheck
