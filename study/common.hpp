// Shared bits of the numerics study programs: `key=value` arguments and scene text.
#pragma once

#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace study {

// Arguments `key=value`; `get` returns the default when a key is absent.
class Args {
 public:
  Args(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto eq = a.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("argument '" + a + "' must be key=value");
      kv_[a.substr(0, eq)] = a.substr(eq + 1);
    }
  }
  std::string get(const std::string& k, const std::string& def) const {
    const auto it = kv_.find(k);
    return it == kv_.end() ? def : it->second;
  }
  double num(const std::string& k, double def) const { return std::stod(get(k, std::to_string(def))); }
  // Comma-separated numbers.
  std::vector<double> list(const std::string& k, const std::string& def) const {
    std::vector<double> v;
    std::stringstream ss(get(k, def));
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
    return v;
  }
  std::vector<std::string> words(const std::string& k, const std::string& def) const {
    std::vector<std::string> v;
    std::stringstream ss(get(k, def));
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(item);
    return v;
  }

 private:
  std::map<std::string, std::string> kv_;
};

}  // namespace study
