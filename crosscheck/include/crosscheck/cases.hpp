// The simple cases of the cross-check, each with its closed form, exitflow::World and Box2DWorld
// side by side: (a) a fixed-rotation disk on an incline (stick, slide), (b) a free disk rolling
// (without slip, with slip), (c) head-on collisions (pair, wall), (d) the fall under gravity and drag,
// (e) a settled column (the walls carry the weight). The scenes are scenes/crosscheck/*.yaml.
//
// Errors: |engine - closed| / |closed|, except where the closed form is 0 (the sticking disk): there
// the error is |a| / (g sin theta), the acceleration that friction must cancel. Each row carries the
// tolerance it must meet (the tests check them; the reasons are in cases.cpp).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "crosscheck/box2d_world.hpp"

namespace crosscheck {

struct CaseRow {
  std::string id;        // a1, a2, b1, ... (one case may give several rows: b2a, b2w)
  std::string scene;     // scene file name in the scene directory
  std::string title;     // what the case is (plain text)
  std::string quantity;  // symbol and unit, plain text
  double closed = NAN;   // closed form (NaN: none)
  double exitflow = NAN, box2d = NAN;
  double err_exitflow = NAN, err_box2d = NAN;  // see above
  std::string err_basis = "relative";          // relative | per g sin(theta)
  double tol_exitflow = NAN, tol_box2d = NAN;  // NaN: not tested against the closed form
  double box2d_discrete = NAN;  // the closed form of Box2D's own time step, where it differs (d)
  double wall_exitflow = 0, wall_box2d = 0;  // s, wall-clock time of each engine for the case
};

// Runs every case; `only` (if not empty) restricts to cases whose id starts with it; `overrides`
// ("key.path=value") are applied to every case scene. Not thread-safe (the overrides are global).
std::vector<CaseRow> run_cases(const std::string& scene_dir, const Box2DOptions& opt,
                               const std::string& only = "", const std::vector<std::string>& overrides = {});

// CSV with one row per CaseRow (header line first).
std::string cases_csv(const std::vector<CaseRow>& rows);

}  // namespace crosscheck
