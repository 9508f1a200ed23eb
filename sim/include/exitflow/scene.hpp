// Scene files (YAML): load, apply --set overrides, validate, and write back the resolved scene.
//
// The keys mirror params.hpp (`contact.k_n`, `bunker.exit_width`, ...). Unknown keys, wrong types and
// out-of-range values are errors naming the file, the key, the value and the allowed range.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exitflow/params.hpp"
#include "exitflow/scene_error.hpp"

namespace exitflow {

// `overrides` are "key.path=value" strings (value in YAML syntax); they win over the file.
Params load_scene(const std::string& path, const std::vector<std::string>& overrides = {});
Params parse_scene(const std::string& yaml_text, const std::string& source_name,
                   const std::vector<std::string>& overrides = {});

// Range and cross-field checks; load_scene calls it. Throws SceneError.
void validate(const Params& p);

// The resolved scene as YAML (every key, in the order of params.hpp): it reproduces the run.
std::string to_yaml(const Params& p);
std::string sha256_hex(const std::string& text);

// Every key of the scene table (params.hpp order; not bodies and walls) as JSON objects: key, value,
// default, unit, allowed (range or names) and doc (for keys that name registry entries, what each
// name is; otherwise empty: params.hpp documents the key). `exitflow show --json` prints it.
nlohmann::json describe_parameters(const Params& p);

}  // namespace exitflow
