// Scene files: the keys of params.hpp and of the contact laws (keys.hpp: name, unit, range, meaning)
// drive parsing, validation, writing and describing.
#include "exitflow/scene.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <variant>

#include <fmt/format.h>

#include "exitflow/contact_laws.hpp"
#include "exitflow/registries.hpp"

namespace exitflow {

namespace {

std::string fmt_num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::string describe(const Range& r, const std::string& unit) {
  return fmt::format("{}{}, {}{}{}", r.lo_open ? "(" : "[", fmt_num(r.lo), fmt_num(r.hi),
                     r.hi_open ? ")" : "]", unit.empty() ? "" : " " + unit);
}

const Names& names_of(Registered r) {
  switch (r) {
    case Registered::scene_kind: return scene_kinds();
    case Registered::model: return model_names();
    case Registered::contact_law: return contact_law_names();
    case Registered::scheme: return scheme_names();
    case Registered::distance_force: return distance_force_names();
    case Registered::frame_format: return frame_format_names();
    case Registered::none: break;
  }
  static const Names none;
  return none;
}

// The keys of `item` (Params, BodyParams, WallParams: params.hpp; the contact laws' keys, laws/*.hpp),
// bound to its members, with the names of the registries as their choices.
template <class T>
std::vector<Key> fields(T& item) {
  KeyTable t;
  t.law_keys = add_law_keys;
  item.keys(t);
  for (Key& k : t.keys)
    if (k.names != Registered::none) k.choices = names_of(k.names).names();
  return t.keys;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// The key that `k` is given instead of (Key::instead_of), in k's section: contact.gamma_n.
std::string replaced_key(const Key& k) { return k.key.substr(0, k.key.rfind('.') + 1) + k.instead_of; }

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // The entries of map `n` (at key `where`; "" at the top level) in file order. A key must be a plain
  // name (yaml-cpp would throw a bad-conversion error for `[1]: 2`) and come once: yaml-cpp keeps both
  // of two equal keys, so the second would silently win over the first, and over a --set of the key.
  std::vector<std::pair<std::string, YAML::Node>> entries(const YAML::Node& n, const std::string& where) const {
    std::vector<std::pair<std::string, YAML::Node>> out;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw SceneError(file_, where.empty() ? "(top level)" : where, scalar_text(kv.first),
                         "is used as a key; a key must be a plain name");
      const std::string key = kv.first.Scalar();
      for (const auto& seen : out)
        if (seen.first == key)
          throw SceneError(file_, where.empty() ? key : where + "." + key, "", "is given twice");
      out.emplace_back(key, kv.second);
    }
    return out;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) throw SceneError(file_, key, scalar_text(n), "must be a number");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw SceneError(file_, key, n.Scalar(), "must be a number");
    }
  }
  void check(double v, const Range& r, const std::string& key, const std::string& unit) const {
    const bool bad = std::isnan(v) || v < r.lo || v > r.hi || (r.lo_open && v == r.lo) ||
                     (r.hi_open && v == r.hi);
    if (bad) throw SceneError(file_, key, v, "must be in " + describe(r, unit));
  }
  void read(const Key& f, const YAML::Node& n) const {
    const std::string& key = f.key;
    std::visit(
        [&](auto* ptr) {
          using T = std::remove_pointer_t<decltype(ptr)>;
          if constexpr (std::is_same_v<T, double>) {
            if (!f.instead_of.empty() && n.IsNull()) {  // not given (keys.hpp)
              *ptr = NAN;
              return;
            }
            *ptr = number(n, key);
            check(*ptr, f.range, key, f.unit);
          } else if constexpr (std::is_same_v<T, std::uint64_t>) {
            // Read as an integer, exactly (a double would round seeds above 2^53 and wrap negative ones).
            const std::string text = n.IsScalar() ? n.Scalar() : scalar_text(n);
            const std::string rule = "must be a whole number in [0, 18446744073709551615]";
            if (!n.IsScalar() || text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
              throw SceneError(file_, key, text, rule);
            errno = 0;
            const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
            if (errno == ERANGE) throw SceneError(file_, key, text, rule);
            *ptr = v;
          } else if constexpr (std::is_same_v<T, int>) {
            const double v = number(n, key);
            check(v, f.range, key, f.unit);
            if (v != std::floor(v)) throw SceneError(file_, key, n.Scalar(), "must be a whole number");
            *ptr = static_cast<T>(v);
          } else if constexpr (std::is_same_v<T, bool>) {
            try {
              if (!n.IsScalar()) throw YAML::Exception({}, "");
              *ptr = n.as<bool>();
            } catch (const YAML::Exception&) {
              throw SceneError(file_, key, scalar_text(n), "must be true or false");
            }
          } else if constexpr (std::is_same_v<T, std::string>) {
            if (!n.IsScalar()) throw SceneError(file_, key, scalar_text(n), "must be one of " + join(f.choices));
            *ptr = n.Scalar();
            bool ok = false;
            for (const auto& c : f.choices) ok = ok || c == *ptr;
            if (!ok) throw SceneError(file_, key, *ptr, "must be one of " + join(f.choices));
          } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {  // list of names
            if (!n.IsSequence())
              throw SceneError(file_, key, scalar_text(n), "must be a list of names from " + join(f.choices));
            ptr->clear();
            for (size_t i = 0; i < n.size(); ++i) {
              const std::string k = fmt::format("{}[{}]", key, i);
              if (!n[i].IsScalar()) throw SceneError(file_, k, scalar_text(n[i]), "must be one of " + join(f.choices));
              const std::string v = n[i].Scalar();
              if (std::find(f.choices.begin(), f.choices.end(), v) == f.choices.end())
                throw SceneError(file_, k, v, "must be one of " + join(f.choices));
              if (std::find(ptr->begin(), ptr->end(), v) != ptr->end())
                throw SceneError(file_, k, v, "is named twice");
              ptr->push_back(v);
            }
          } else {  // list of times
            if (!n.IsSequence()) throw SceneError(file_, key, scalar_text(n), "must be a list of numbers");
            ptr->clear();
            for (size_t i = 0; i < n.size(); ++i) {
              const std::string k = fmt::format("{}[{}]", key, i);
              ptr->push_back(number(n[i], k));
              check(ptr->back(), f.range, k, f.unit);
            }
          }
        },
        f.ptr);
  }
  // A list of maps (`bodies:`, `walls:`, `obstacles:`), each entry's keys those of T (params.hpp).
  template <class T>
  void read_list(const YAML::Node& n, const std::string& key, std::vector<T>& out) const {
    if (!n.IsSequence()) throw SceneError(file_, key, scalar_text(n), "must be a list of maps");
    out.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      T item;
      const std::vector<Key> keys = fields(item);
      std::vector<std::string> allowed;
      for (const Key& k : keys) allowed.push_back(k.key);
      const std::string base = fmt::format("{}[{}]", key, i);
      if (!n[i].IsMap()) throw SceneError(file_, base, scalar_text(n[i]), "must be a map");
      for (const auto& [name, value] : entries(n[i], base)) {
        const Key* f = nullptr;
        for (const Key& k : keys) f = k.key == name ? &k : f;
        if (!f) throw SceneError(file_, base + "." + name, scalar_text(value), "unknown key; allowed: " + join(allowed));
        Key full = *f;
        full.key = base + "." + name;
        read(full, value);
      }
      out.push_back(item);
    }
  }

 private:
  std::string file_;
};

void apply_override(YAML::Node& root, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set", text, "", "must look like key.path=value");
  const std::string path = text.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw SceneError("--set", path, text.substr(eq + 1), std::string("is not valid YAML: ") + e.what());
  }
  YAML::Node node = root;
  std::stringstream ss(path);
  std::string part, last;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  // Assigning to node[key] would write into the node itself, which an alias (`k_t: *k`) shares with
  // other keys: remove the entry and add a new one, so that the override changes its own key only.
  const auto replace = [](YAML::Node& map, const std::string& key, const YAML::Node& v) {
    map.remove(key);
    map[key] = v;
  };
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = node[parts[i]];
    if (!next.IsDefined() || next.IsNull()) replace(node, parts[i], YAML::Node(YAML::NodeType::Map));
    node.reset(node[parts[i]]);
    if (!node.IsMap())
      throw SceneError("--set", path, text.substr(eq + 1), "'" + parts[i] + "' is not a section");
  }
  replace(node, parts.back(), value);
}

}  // namespace

SceneError::SceneError(const std::string& file, const std::string& key, const std::string& value,
                       const std::string& rule)
    : std::runtime_error(fmt::format("{}: {}{}: {}", file, key, value.empty() ? "" : " = " + value, rule)) {}

SceneError::SceneError(const std::string& file, const std::string& key, double value, const std::string& rule)
    : SceneError(file, key, fmt_num(value), rule) {}

Params parse_scene(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source, "(file)", "", std::string("is not valid YAML: ") + e.what());
  }
  if (!root.IsNull() && !root.IsMap()) throw SceneError(source, "(top level)", "", "must be a map of sections");
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // An empty file (and no --set) would silently run the whole default scene: say so instead.
  if ((root.IsNull() || root.size() == 0) && overrides.empty())
    throw SceneError(source, "(file)", "", "sets no key, so every value would be a default; to run the default scene "
                                           "say so with at least one key, e.g. `kind: bunker`");
  // The file's own keys first: a --set of a key given twice would replace one of the two and hide the
  // other, and a key that is no name would be reported against "(with --set)".
  const Reader file_reader(source);
  for (const auto& [key, value] : file_reader.entries(root, "")) {
    if (value.IsMap()) file_reader.entries(value, key);
    if (value.IsSequence())
      for (size_t i = 0; i < value.size(); ++i)
        if (value[i].IsMap()) file_reader.entries(value[i], fmt::format("{}[{}]", key, i));
  }
  // A --set of a key given instead of another (Key::instead_of) replaces that other where the file
  // gives it: `--set contact.restitution=0.3` on a scene with contact.gamma_n, and back (a null, which
  // unsets the key, replaces nothing). Both in the file, or both by --set, is an error (below).
  Params blank;
  for (const Key& k : fields(blank)) {
    if (k.instead_of.empty()) continue;
    for (const auto& o : overrides) {
      const auto eq = o.find('=');
      const std::string path = o.substr(0, eq), other = path == k.key ? replaced_key(k) : k.key;
      if (eq == std::string::npos || (path != k.key && path != replaced_key(k))) continue;
      bool unset = false;
      try {
        unset = YAML::Load(o.substr(eq + 1)).IsNull();
      } catch (const YAML::Exception&) {  // apply_override says so
      }
      YAML::Node section = root[other.substr(0, other.find('.'))];
      if (!unset && section.IsDefined() && section.IsMap()) section.remove(other.substr(other.find('.') + 1));
    }
  }
  for (const auto& o : overrides) apply_override(root, o);
  const std::string where = overrides.empty() ? source : source + " (with --set)";

  Params p;
  p.source = where;
  const Reader reader(where);
  const std::vector<Key> table = fields(p);
  std::vector<std::string> sections, top;
  for (const auto& f : table) {
    const auto dot = f.key.find('.');
    const std::string s = dot == std::string::npos ? f.key : f.key.substr(0, dot);
    if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
  }
  sections.push_back("bodies");
  sections.push_back("walls");
  sections.push_back("obstacles");
  std::vector<std::string> given;  // the keys the file and --set give (of the sections)
  for (const auto& [key, value] : reader.entries(root, "")) {
    if (key == "bodies") {
      reader.read_list(value, key, p.bodies);
      continue;
    }
    if (key == "walls") {
      reader.read_list(value, key, p.walls);
      continue;
    }
    if (key == "obstacles") {
      reader.read_list(value, key, p.obstacles);
      continue;
    }
    const Key* direct = nullptr;
    for (const auto& f : table) direct = f.key == key ? &f : direct;
    if (direct) {
      reader.read(*direct, value);
      continue;
    }
    if (std::find(sections.begin(), sections.end(), key) == sections.end())
      throw SceneError(where, key, "", "unknown key; allowed: " + join(sections));
    if (!value.IsMap()) throw SceneError(where, key, scalar_text(value), "must be a map");
    std::vector<std::string> allowed;
    for (const auto& f : table)
      if (f.key.rfind(key + ".", 0) == 0) allowed.push_back(f.key.substr(key.size() + 1));
    for (const auto& [name, sub] : reader.entries(value, key)) {
      const std::string full = key + "." + name;
      const Key* f = nullptr;
      for (const auto& c : table) f = c.key == full ? &c : f;
      if (!f) throw SceneError(where, full, scalar_text(sub), "unknown key; allowed in '" + key + "': " + join(allowed));
      reader.read(*f, sub);
      given.push_back(full);
    }
  }
  // A key given instead of another (Key::instead_of) and that other: not both.
  for (const auto& f : table) {
    if (f.instead_of.empty() || std::isnan(*std::get<double*>(f.ptr))) continue;
    const std::string other = replaced_key(f);
    if (std::find(given.begin(), given.end(), other) != given.end())
      throw SceneError(where, f.key, *std::get<double*>(f.ptr),
                       "is given together with " + other + ": give one of the two (" + f.key + " is instead of " +
                           other + ")");
  }
  validate(p);
  return p;
}

Params load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw SceneError(path, "(file)", "", "cannot be read");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path, overrides);
}

namespace {
std::string list_text(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + fmt_num(x);
  return "[" + s + "]";
}

// measure.fields (FieldsParams, params.hpp): the region its keys describe must have points.
void validate_fields(const Params& p, const SceneKind& kind) {
  const FieldsParams& fp = p.measure.fields;
  const std::string& f = p.source;
  if (fp.region == "none") return;
  // A range [lo, hi] with hi > lo, or [] where an automatic one exists.
  const auto range = [&](const std::vector<double>& v, const char* key, const char* unit, bool auto_ok) {
    if (v.empty() && auto_ok) return;
    if (v.size() != 2 || !(v[1] > v[0]))
      throw SceneError(f, key, list_text(v),
                       fmt::format("must be [lo, hi] with hi > lo ({}){}", unit, auto_ok ? ", or []" : ""));
  };
  range(fp.window, "measure.fields_window", "s", true);
  if (fp.region == "grid") {
    range(fp.x, "measure.fields_x", "m", kind.container);
    range(fp.y, "measure.fields_y", "m", kind.container);
  } else if (fp.region == "line") {
    const auto point = [&](const std::vector<double>& v, const char* key) {
      if (v.size() != 2) throw SceneError(f, key, list_text(v), "must be a point [x, y] (m)");
    };
    point(fp.from, "measure.fields_from");
    point(fp.to, "measure.fields_to");
    if (fp.from == fp.to)
      throw SceneError(f, "measure.fields_to", list_text(fp.to),
                       "must differ from measure.fields_from (a line of length > 0)");
  } else if (fp.region == "exit" && !kind.exit) {
    throw SceneError(f, "measure.fields", fp.region,
                     "must be none, grid or line for kind: " + p.kind + " (no exit)");
  }
}
}  // namespace

void validate(const Params& p) {
  const std::string& f = p.source;
  const auto& pp = p.particles;
  const auto& b = p.bunker;
  if (pp.diameter_max > 0 || pp.diameter_min > 0) {
    if (pp.diameter_min <= 0)
      throw SceneError(f, "particles.diameter_min", pp.diameter_min, "must be > 0 when diameter_max is set");
    if (pp.diameter_max < pp.diameter_min)
      throw SceneError(f, "particles.diameter_max", pp.diameter_max,
                       fmt::format("must be in [diameter_min = {}, 100] m", pp.diameter_min));
  }
  auto check_shape = [&](int sides, double aspect, const std::string& key) {
    if (sides == 1 || sides == 2)
      throw SceneError(f, key + "sides", sides, "must be 0 (disk or stadium) or in [3, 64] (polygon)");
    if (sides >= 3 && aspect != 1.0)
      throw SceneError(f, key + "aspect_ratio", aspect,
                       "must be 1 for a polygon (sides >= 3): its shape is sides + rounding");
  };
  check_shape(pp.sides, pp.aspect_ratio, "particles.");
  for (size_t i = 0; i < p.bodies.size(); ++i)
    check_shape(p.bodies[i].sides, p.bodies[i].aspect_ratio, fmt::format("bodies[{}].", i));
  // Each obstacle's size keys are those of its shape (params.hpp, ObstacleParams); where it lies is
  // checked when the scene is built (obstacles.cpp).
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const ObstacleParams& o = p.obstacles[i];
    const std::string key = fmt::format("obstacles[{}].", i);
    const bool polygon = o.shape == "polygon", long_shape = o.shape == "stadium" || o.shape == "segment";
    if (o.radius <= 0 && o.shape != "segment")
      throw SceneError(f, key + "radius", o.radius, "must be in (0, 1000] m for shape " + o.shape);
    if (long_shape && o.length <= 0)
      throw SceneError(f, key + "length", o.length, "must be in (0, 1000] m for shape " + o.shape);
    if (!long_shape && o.length != 0)
      throw SceneError(f, key + "length", o.length, "must be 0 for shape " + o.shape + " (only stadia and segments have a length)");
    if (polygon && o.sides < 3)
      throw SceneError(f, key + "sides", o.sides, "must be in [3, 64] for shape polygon");
    if (!polygon && o.sides != 0)
      throw SceneError(f, key + "sides", o.sides, "must be 0 for shape " + o.shape + " (only polygons have sides)");
    if (!polygon && o.rounding != 0)
      throw SceneError(f, key + "rounding", o.rounding, "must be 0 for shape " + o.shape + " (only polygons have it; the others' is radius)");
  }
  const SceneKind& kind = scene_kinds().at(p.kind, "scene kind");
  if (kind.exit) {
    if (b.exit_width <= 0 || b.exit_width >= b.width)
      throw SceneError(f, "bunker.exit_width", b.exit_width, fmt::format("must be in (0, bunker.width = {}) m", b.width));
  }
  if (p.measure.clog_break > 0) {
    if (!kind.exit)
      throw SceneError(f, "measure.clog_break", p.measure.clog_break, "must be 0 for kind: " + p.kind + " (no exit)");
    if (!b.reinject)
      throw SceneError(f, "measure.clog_break", p.measure.clog_break,
                       "must be 0 with bunker.reinject: false (the removed bodies are re-injected)");
    if (p.measure.clog_break >= p.measure.clog_time)
      throw SceneError(f, "measure.clog_break", p.measure.clog_break,
                       fmt::format("must be in [0, measure.clog_time = {}) s", p.measure.clog_time));
  }
  if (kind.container && b.reinject_height >= b.height)
    throw SceneError(f, "bunker.reinject_height", b.reinject_height,
                     fmt::format("must be in [0, bunker.height = {}) m", b.height));
  if (p.social.range < 3 * p.social.B)
    throw SceneError(f, "social.range", p.social.range,
                     fmt::format("must be >= 3 social.B = {} m (the force is cut off at range: its relative truncation "
                                 "error is exp(-range/B) = {:.3g})",
                                 3 * p.social.B, std::exp(-p.social.range / p.social.B)));
  if (!kind.container && p.bodies.empty())
    throw SceneError(f, "bodies", "[]", "kind: explicit needs at least one body");
  validate_fields(p, kind);
  if (p.contact.damping_mass != "reduced" && p.contact.law == HelbingContact::kName)
    throw SceneError(f, "contact.damping_mass", p.contact.damping_mass,
                     "must be reduced for contact.law: helbing (it has no dashpot whose mass it could set)");
  const auto e = p.contact.coefficients.find("restitution");
  if (e != p.contact.coefficients.end() && !std::isnan(e->second)) {  // given (laws/spring_dashpot.hpp)
    const std::string key = "contact.restitution";
    if (p.contact.law != SpringDashpot::kName)
      throw SceneError(f, key, e->second,
                       "applies to contact.law: spring_dashpot only, not " + p.contact.law +
                           (p.contact.law == HertzMindlin::kName ? " (its restitution depends on the impact speed: give "
                                                                   "contact.hertz_gamma_n)"
                                                                 : ""));
    if (p.contact.damping_mass != "reduced")
      throw SceneError(f, key, e->second,
                       "needs contact.damping_mass: reduced (the damping then follows from e for each pair's m_ij)");
    if (p.contact.clamp_normal && !(e->second > SpringDashpot::kClampedRestitutionMin))
      throw SceneError(f, key, e->second,
                       fmt::format("must be in ({:.6f}, 1] with contact.clamp_normal: true (e^-2, the clamped law's "
                                   "restitution at critical damping; a lower one needs an overdamped contact)",
                                   SpringDashpot::kClampedRestitutionMin));
  }
}

namespace {
void emit(YAML::Emitter& e, const Key& k) {
  std::visit(
      [&](auto* ptr) {
        using T = std::remove_pointer_t<decltype(ptr)>;
        if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
          e << YAML::Flow << YAML::BeginSeq;
          for (const auto& v : *ptr) e << v;
          e << YAML::EndSeq;
        } else {
          e << *ptr;
        }
      },
      k.ptr);
}
// A list of maps (`bodies:`, `walls:`, `obstacles:`), one flow map per entry.
template <class T>
void emit_list(YAML::Emitter& e, const std::string& name, std::vector<T> items) {
  e << YAML::Key << name << YAML::Value << YAML::BeginSeq;
  for (T& item : items) {
    e << YAML::Flow << YAML::BeginMap;
    for (const Key& k : fields(item)) {
      e << YAML::Key << k.key << YAML::Value;
      emit(e, k);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}
}  // namespace

std::string to_yaml(const Params& const_p) {
  Params p = const_p;
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  std::string open;
  // Of a key and the one given instead of it (Key::instead_of), the resolved scene has the one in use.
  const std::vector<Key> keys = fields(p);
  std::vector<std::string> unused;
  for (const Key& k : keys)
    if (!k.instead_of.empty()) unused.push_back(std::isnan(*std::get<double*>(k.ptr)) ? k.key : replaced_key(k));
  for (const Key& k : keys) {
    if (std::find(unused.begin(), unused.end(), k.key) != unused.end()) continue;
    const auto dot = k.key.find('.');
    const std::string section = dot == std::string::npos ? "" : k.key.substr(0, dot);
    const std::string name = dot == std::string::npos ? k.key : k.key.substr(dot + 1);
    if (section != open) {
      if (!open.empty()) e << YAML::EndMap;
      if (!section.empty()) e << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open = section;
    }
    e << YAML::Key << name << YAML::Value;
    emit(e, k);
  }
  if (!open.empty()) e << YAML::EndMap;
  emit_list(e, "bodies", p.bodies);
  emit_list(e, "walls", p.walls);
  emit_list(e, "obstacles", p.obstacles);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

namespace {
// "name: what it is; ..." for the keys whose values are registry names (registry.hpp).
std::string docs_of(const Names& r) {
  std::string s;
  for (const auto& e : r.named()) s += (s.empty() ? "" : "; ") + e.name + ": " + e.doc;
  return s;
}

}  // namespace

nlohmann::json describe_parameters(const Params& const_p) {
  Params p = const_p, d;
  const std::vector<Key> now = fields(p), defaults = fields(d);
  const auto value = [](const Key& f) {
    return std::visit(
        [](auto* ptr) {
          using T = std::remove_pointer_t<decltype(ptr)>;
          if constexpr (std::is_same_v<T, double>) {
            return std::isinf(*ptr) ? nlohmann::json(*ptr > 0 ? ".inf" : "-.inf") : nlohmann::json(*ptr);
          } else {
            return nlohmann::json(*ptr);
          }
        },
        f.ptr);
  };
  nlohmann::json out = nlohmann::json::array();
  for (size_t k = 0; k < now.size(); ++k) {
    const Key& f = now[k];
    nlohmann::json j;
    j["key"] = f.key;
    j["value"] = value(f);
    j["default"] = value(defaults[k]);
    j["unit"] = f.unit;
    const bool numeric = std::holds_alternative<double*>(f.ptr) || std::holds_alternative<int*>(f.ptr) ||
                         std::holds_alternative<std::uint64_t*>(f.ptr) ||
                         std::holds_alternative<std::vector<double>*>(f.ptr);
    j["allowed"] = !f.choices.empty()                         ? "one of " + join(f.choices)
                   : std::holds_alternative<std::uint64_t*>(f.ptr) ? std::string("whole number in [0, 18446744073709551615]")
                   : numeric          ? describe(f.range, f.unit)
                   : std::holds_alternative<bool*>(f.ptr) ? std::string("true or false")
                                                           : std::string();
    const std::string names = f.names == Registered::none ? "" : docs_of(names_of(f.names));
    j["doc"] = names.empty() ? f.doc : f.doc + " (" + names + ")";
    out.push_back(j);
  }
  return out;
}

std::string sha256_hex(const std::string& text) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(text.data(), text.size(), digest, &len, EVP_sha256(), nullptr);
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

}  // namespace exitflow
