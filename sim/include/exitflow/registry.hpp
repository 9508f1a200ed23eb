// One registry per kind of name: scene kinds (bunker.cpp), models (driving.cpp), contact laws
// (contact_laws.cpp), integration schemes (integrate.cpp), forces at a distance (distance_forces.cpp)
// and frame formats (output.cpp).
// The scene reader's allowed values (scene.cpp) and the dispatch read the same list, so adding a
// model, a law, a scheme or a force is one line in its registry; an unknown name is an error that
// lists the allowed names. The scene reader sees only the names and docs (Names, registries.hpp), not
// the stages' types.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace exitflow {

// The names of a registry, each with one line saying what it is (exitflow show --json lists them).
class Names {
 public:
  struct Name {
    std::string name;
    std::string doc;
  };
  const std::vector<Name>& named() const { return names_; }
  std::vector<std::string> names() const {
    std::vector<std::string> v;
    for (const Name& n : names_) v.push_back(n.name);
    return v;
  }
  // The index of `name`, or -1.
  int index(const std::string& name) const {
    for (size_t k = 0; k < names_.size(); ++k)
      if (names_[k].name == name) return static_cast<int>(k);
    return -1;
  }
  // The index of `name`; `what` names the kind in the error ("integration scheme").
  int at(const std::string& name, const std::string& what) const {
    const int k = index(name);
    if (k >= 0) return k;
    std::string allowed;
    for (const Name& n : names_) allowed += (allowed.empty() ? "" : ", ") + n.name;
    throw std::invalid_argument("unknown " + what + " '" + name + "'; allowed: " + allowed);
  }

 protected:
  std::vector<Name> names_;
};

template <class T>
class Registry : public Names {
 public:
  struct Entry {
    std::string name;
    T value;
    std::string doc;  // one line: what it is
  };
  explicit Registry(std::initializer_list<Entry> entries) : Registry(std::vector<Entry>(entries)) {}
  explicit Registry(const std::vector<Entry>& entries) {
    for (const Entry& e : entries) {
      names_.push_back({e.name, e.doc});
      values_.push_back(e.value);
    }
  }

  const T* find(const std::string& name) const {
    const int k = index(name);
    return k < 0 ? nullptr : &values_[k];
  }
  // The value named `name`; `what` names the kind in the error ("integration scheme").
  const T& at(const std::string& name, const std::string& what) const { return values_[Names::at(name, what)]; }

 private:
  std::vector<T> values_;
};

}  // namespace exitflow
