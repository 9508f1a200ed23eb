// The keys of a scene file, described once, where their values live: each struct of params.hpp and
// each contact law's coefficients (laws/*.hpp) list theirs in keys(KeyTable&): the key, its unit, the
// member it sets (with its default), its allowed values and its meaning. The scene reader (scene.cpp)
// parses, checks, writes back and describes (`exitflow show --json`) every key from these lists.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace exitflow {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The allowed values of a number. An infinite end is open (the value must be finite) unless a key
// says otherwise: `.inf` for a stiffness or a position would be accepted and then make the run NaN.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = true, hi_open = true;
};
inline Range closed(double lo, double hi) { return {lo, hi, std::isinf(lo), std::isinf(hi)}; }
inline Range open_lo(double lo, double hi) { return {lo, hi, true, std::isinf(hi)}; }
inline Range positive() { return open_lo(0, kInf); }
inline Range nonnegative() { return closed(0, kInf); }

// A key whose values are the names of a registry (registry.hpp; the scene reader lists them).
enum class Registered { none, scene_kind, model, contact_law, scheme, distance_force, frame_format };

struct Key {
  std::string key;   // "name" in its section (KeyTable::add makes it "section.name")
  std::string unit;  // with a remark where it helps, e.g. "s (0: off)"
  std::variant<double*, int*, bool*, std::string*, std::uint64_t*, std::vector<double>*, std::vector<std::string>*> ptr;
  Range range;                       // numbers
  std::vector<std::string> choices;  // names, where they are fixed here
  std::string doc;                   // what the key means
  Registered names = Registered::none;  // names, where a registry holds them
  // A number given instead of the key `instead_of` of its section (contact.restitution instead of
  // contact.gamma_n): NaN, its default, or null in a scene file, means not given. A scene that gives
  // both is an error, and the resolved scene writes the one in use (scene.cpp).
  std::string instead_of = "";
};

// The keys of one scene, in order: each struct adds its own into the section it is read from.
class KeyTable {
 public:
  void section(const std::string& name) { prefix_ = name.empty() ? "" : name + "."; }
  void add(Key k) {
    k.key = prefix_ + k.key;
    keys.push_back(std::move(k));
  }
  std::vector<Key> keys;
  // Adds the contact laws' own keys (laws/*.hpp), bound to `values` (ContactParams::coefficients): set by
  // the scene reader (scene.cpp, from contact_laws.hpp), which knows the laws; ContactParams calls it.
  void (*law_keys)(std::map<std::string, double>& values, KeyTable& t) = nullptr;

 private:
  std::string prefix_;
};

}  // namespace exitflow
