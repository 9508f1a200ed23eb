// A bad scene: the error that names the file, the key, the value and the rule it breaks. The scene
// reader (scene.cpp) throws it, and so do the stages that find a scene they cannot build (bunker.cpp:
// the population does not fit; world.cpp: dt above the scheme's limit). Only main() turns it into an
// exit code (2).
#pragma once

#include <stdexcept>
#include <string>

namespace exitflow {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& key, const std::string& value,
             const std::string& rule);
  SceneError(const std::string& file, const std::string& key, double value, const std::string& rule);
};

}  // namespace exitflow
