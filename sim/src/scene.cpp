// Scene files: one table of every key (name, unit, range) drives parsing, validation and writing.
#include "exitflow/scene.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <variant>

#include <fmt/format.h>

#include "exitflow/registries.hpp"

namespace exitflow {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// An infinite end is open (the value must be finite) unless a field says otherwise: `.inf` for a
// stiffness or a position would be accepted and then make the run NaN.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = true, hi_open = true;
};

struct Field {
  std::string key;  // "section.name" or "name"
  std::string unit;
  std::variant<double*, int*, bool*, std::string*, std::uint64_t*, std::vector<double>*, std::vector<std::string>*> ptr;
  Range range;
  std::vector<std::string> choices;
  std::string doc;  // what the key means (params.hpp says the same beside the member)
};

Range closed(double lo, double hi) { return {lo, hi, std::isinf(lo), std::isinf(hi)}; }
Range open_lo(double lo, double hi) { return {lo, hi, true, std::isinf(hi)}; }

std::string fmt_num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::string describe(const Range& r, const std::string& unit) {
  return fmt::format("{}{}, {}{}{}", r.lo_open ? "(" : "[", fmt_num(r.lo), fmt_num(r.hi),
                     r.hi_open ? ")" : "]", unit.empty() ? "" : " " + unit);
}


std::vector<Field> fields(Params& p) {
  const Range pos = open_lo(0, kInf), nonneg = closed(0, kInf);
  auto& c = p.contact;
  auto& d = p.driving;
  auto& ped = p.pedestrian;
  auto& pp = p.particles;
  auto& b = p.bunker;
  auto& in = p.integration;
  auto& m = p.measure;
  return {
      {"kind", "", &p.kind, {}, scene_kinds().names(), "what the scene is"},
      {"model", "", &p.model, {}, model_names().names(), "what drives the particles"},
      {"seed", "", &p.seed, closed(0, 18446744073709551615.0), {}, "random seed (filling, polydispersity, re-injection)"},
      {"contact.law", "", &c.law, {}, contact_law_names().names(), "contact law"},
      {"contact.k_n", "N/m", &c.k_n, pos, {}, "normal stiffness k_n, Eq. (5)"},
      {"contact.k_t", "N/m", &c.k_t, nonneg, {}, "tangential stiffness k_t, Eq. (5)"},
      {"contact.mu", "", &c.mu, closed(0, 10), {}, "Coulomb friction mu: |k_t xi| <= mu F_n"},
      {"contact.mu_wall", "(< 0: same as mu)", &c.mu_wall, closed(-1, 10), {}, "friction against walls; < 0 means \"same as mu\""},
      {"contact.gamma_n", "1/s", &c.gamma_n, nonneg, {}, "normal viscous coefficient gamma_n, Eq. (6)"},
      {"contact.gamma_t", "1/s", &c.gamma_t, nonneg, {}, "tangential viscous coefficient gamma_t, Eq. (6)"},
      {"contact.clamp_normal", "", &c.clamp_normal, {}, {}, "true: F_n = max(0, F_n) in the force itself (the friction cap always clamps)"},
      {"contact.k_body", "N/m (law: helbing)", &c.k_body, pos, {}, "body force k delta"},
      {"contact.kappa", "kg/(m s) (law: helbing)", &c.kappa, nonneg, {}, "sliding friction kappa delta v_t"},
      {"contact.threads", "", &c.threads, closed(1, 256), {}, "OpenMP threads of the step's loops (results bit-identical for any value)"},
      {"contact.simd", "", &c.simd, {}, {}, "vector instructions for disk and stadium contacts, polygons' segment tests and stadia's forces at a distance (results bit-identical to false)"},
      {"contact.sort_every", "rebuilds (0: off)", &c.sort_every, closed(0, 1e9), {}, "renumber the bodies by cell at every this many list builds (performance; ids in outputs unchanged; not bit-identical to 0)"},
      {"forces", "", &p.forces, {}, distance_force_names().names(), "forces at a distance that act (a list of names; [] = none)"},
      {"social.A", "N", &p.social.A, nonneg, {}, "social repulsion strength A"},
      {"social.B", "m", &p.social.B, pos, {}, "social repulsion range B"},
      {"social.anisotropy", "", &p.social.anisotropy, closed(0, 1), {}, "lambda in [0, 1] (1: isotropic)"},
      {"social.range", "m (>= 3 social.B)", &p.social.range, pos, {}, "cut-off gap (10 B: truncation exp(-10) = 4.5e-5 of A)"},
      {"social.walls", "", &p.social.walls, {}, {}, "walls repel too"},
      {"driving.g", "m/s^2", &d.g, closed(0, 1e3), {}, "desired acceleration / gravity g = v0/tau"},
      {"driving.v0", "m/s", &d.v0, {0, kInf, true, false}, {}, "desired / terminal speed v0 (.inf: no drag)"},
      {"driving.noise", "N (0: off)", &d.noise, closed(0, 1e9), {}, "amplitude sigma (0: off)"},
      {"driving.noise_time", "s", &d.noise_time, open_lo(0, 1e6), {}, "the time over which sigma is the root-mean-square force"},
      {"pedestrian.omega_rot", "1/s", &ped.omega_rot, closed(0, 1e3), {}, "natural angular frequency of the orientation spring"},
      {"pedestrian.zeta", "", &ped.zeta, closed(0, 100), {}, "damping ratio of the orientation spring (1 = critical)"},
      {"pedestrian.target_depth", "m", &ped.target_depth, closed(0, 1e3), {}, "target of e: this far behind the nearest point of the exit opening"},
      {"particles.count", "", &pp.count, closed(1, 1e8), {}, "number of particles N in the bunker"},
      {"particles.diameter", "m", &pp.diameter, open_lo(0, 100), {}, "diameter d of the equal-area disk (monodisperse)"},
      {"particles.diameter_min", "m", &pp.diameter_min, closed(0, 100), {}, "polydisperse lower bound; 0 = monodisperse"},
      {"particles.diameter_max", "m", &pp.diameter_max, closed(0, 100), {}, "polydisperse upper bound (equal-area diameters, uniform)"},
      {"particles.aspect_ratio", "", &pp.aspect_ratio, closed(1, 20), {}, "alpha = (L + 2r) / (2r) for a stadium of skeleton length L"},
      {"particles.sides", "(0: disk/stadium)", &pp.sides, closed(0, 64), {}, "0: disk or stadium (aspect_ratio); >= 3: regular sphero-polygon"},
      {"particles.rounding", "(r / bounding radius)", &pp.rounding, open_lo(0, 1), {}, "polygons: sweeping radius / bounding radius, r / (h + r), in (0, 1]"},
      {"particles.size_rule", "", &pp.size_rule, {}, {"equal_area", "equal_width"}, "equal_area: area of a disk of diameter d; equal_width: 2r = d"},
      {"particles.density", "kg/m^2", &pp.density, pos, {}, "surface density rho, m = rho A"},
      {"particles.mass", "kg (0: density * area)", &pp.mass, closed(0, 1e9), {}, "every particle's mass whatever its size (0: m = rho A); Helbing's 80 kg"},
      {"particles.fixed_rotation", "", &pp.fixed_rotation, {}, {}, "true: the particles do not rotate (Helbing's point-like pedestrians)"},
      {"particles.initial_speed", "m/s", &pp.initial_speed, closed(0, 1e4), {}, "random initial speed (random direction); used by kind: box"},
      {"bunker.width", "m", &b.width, open_lo(0, 1e6), {}, "inner width W"},
      {"bunker.height", "m", &b.height, open_lo(0, 1e6), {}, "height of the side walls"},
      {"bunker.exit_width", "m", &b.exit_width, closed(0, 1e6), {}, "exit width D"},
      {"bunker.hopper_angle", "deg", &b.hopper_angle, {0, 80, false, true}, {}, "floor inclination (0 = flat floor)"},
      {"bunker.settle_time", "s", &b.settle_time, closed(0, 1e6), {}, "exit closed by a lid while the initial filling settles"},
      {"bunker.reinject_height", "m (0: auto)", &b.reinject_height, closed(0, 1e6), {}, "bottom of the re-injection band (up to the ceiling); 0 = auto (above the fill)"},
      {"bunker.remove_depth", "m", &b.remove_depth, open_lo(0, 1e3), {}, "a particle below y = -remove_depth is removed and re-injected"},
      {"bunker.reinject", "", &b.reinject, {}, {}, "re-inject particles that left (steady discharge)"},
      {"integration.scheme", "", &in.scheme, {}, scheme_names().names(), "time integration scheme"},
      {"integration.dt", "s (0: auto)", &in.dt, closed(0, 1), {}, "time step; 0 = auto: dt = t_c / steps_per_tc"},
      {"integration.steps_per_tc", "", &in.steps_per_tc, closed(1, 1e6), {}, "steps per contact duration t_c of the stiffest, lightest contact"},
      {"integration.t_end", "s (0: auto)", &in.t_end, closed(0, 1e7), {}, "simulated time limit; 0 = auto: settle + transient + window"},
      {"measure.transient", "s", &m.transient, closed(0, 1e7), {}, "after the exit opens, ignored before measuring Q"},
      {"measure.window", "s", &m.window, open_lo(0, 1e7), {}, "measurement window for the flow rate Q"},
      {"measure.blocks", "", &m.blocks, closed(1, 1000), {}, "number of blocks for the block-average standard error of Q"},
      {"measure.clog_time", "s", &m.clog_time, open_lo(0, 1e7), {}, "no exit for this long (exit open) = clogged; the run stops"},
      {"measure.clog_break", "s (0: off)", &m.clog_break, closed(0, 1e7), {}, "clog breaker: no exit for this long = a clog, broken by removing the bodies at the exit; 0 = off (a clog stops the run)"},
      {"measure.clog_break_radius", "m (0: auto)", &m.clog_break_radius, closed(0, 1e6), {}, "the break removes the bodies whose centres lie this close to the exit centre; 0 = auto: exit_width/2 + the largest bounding diameter"},
      {"measure.max_overlap", "(fraction of the smaller radius)", &m.max_overlap, open_lo(0, 1), {}, "an overlap beyond this fraction of the smaller radius stops the run"},
      {"measure.force_times", "s", &m.force_times, nonneg, {}, "times at which contact forces are written"},
      {"measure.snapshot_times", "s", &m.snapshot_times, nonneg, {}, "times at which snapshots (shapes + forces) are written"},
      {"measure.energy_interval", "s (0: off)", &m.energy_interval, nonneg, {}, "interval for energy.csv (kinetic + elastic); 0 = off"},
      {"measure.frame_interval", "s (0: off)", &m.frame_interval, nonneg, {}, "interval of the frames (ParaView, movies)"},
      {"measure.frame_formats", "", &m.frame_formats, {}, frame_format_names().names(), "formats of the frames"},
      {"measure.trajectory_rate", "1/s (0: off)", &m.trajectory_rate, closed(0, 1e4), {}, "frame rate of trajectories.txt (PeTrack text, for PedPy)"},
      {"measure.checkpoint_interval", "s (0: on a signal only)", &m.checkpoint_interval, nonneg, {}, "interval of checkpoint.bin (exitflow run --resume DIR)"},
  };
}

struct ListField {
  std::string key, unit;
  Range range;
};
// Keys of one entry of `bodies:` and `walls:` (type double unless noted).
const std::vector<ListField> kBodyKeys = {
    {"x", "m", {}}, {"y", "m", {}}, {"theta", "rad", {}}, {"vx", "m/s", {}}, {"vy", "m/s", {}},
    {"omega", "rad/s", {}}, {"diameter", "m", open_lo(0, 100)}, {"aspect_ratio", "", closed(1, 20)},
    {"sides", "(0: disk/stadium)", closed(0, 64)}, {"rounding", "(r / bounding radius)", open_lo(0, 1)},
    {"fixed_rotation", "(bool)", {}}};
const std::vector<ListField> kWallKeys = {
    {"x1", "m", {}}, {"y1", "m", {}}, {"x2", "m", {}}, {"y2", "m", {}}, {"radius", "m", closed(0, 100)}};

double* body_slot(BodyParams& b, const std::string& k) {
  if (k == "x") return &b.x;
  if (k == "y") return &b.y;
  if (k == "theta") return &b.theta;
  if (k == "vx") return &b.vx;
  if (k == "vy") return &b.vy;
  if (k == "omega") return &b.omega;
  if (k == "diameter") return &b.diameter;
  if (k == "aspect_ratio") return &b.aspect_ratio;
  if (k == "rounding") return &b.rounding;
  return nullptr;
}
double* wall_slot(WallParams& w, const std::string& k) {
  if (k == "x1") return &w.x1;
  if (k == "y1") return &w.y1;
  if (k == "x2") return &w.x2;
  if (k == "y2") return &w.y2;
  if (k == "radius") return &w.radius;
  return nullptr;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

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
  void read(const Field& f, const YAML::Node& n) const {
    const std::string& key = f.key;
    std::visit(
        [&](auto* ptr) {
          using T = std::remove_pointer_t<decltype(ptr)>;
          if constexpr (std::is_same_v<T, double>) {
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
  template <class T, class Slot>
  void read_list(const YAML::Node& n, const std::string& key, const std::vector<ListField>& keys,
                 std::vector<T>& out, Slot slot) const {
    if (!n.IsSequence()) throw SceneError(file_, key, scalar_text(n), "must be a list of maps");
    std::vector<std::string> allowed;
    for (const auto& k : keys) allowed.push_back(k.key);
    out.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      T item;
      const std::string base = fmt::format("{}[{}]", key, i);
      if (!n[i].IsMap()) throw SceneError(file_, base, scalar_text(n[i]), "must be a map");
      for (const auto& entry : entries(n[i], base)) {
        const std::string& k = entry.first;
        const YAML::Node& value = entry.second;
        const std::string full = base + "." + k;
        const ListField* lf = nullptr;
        for (const auto& c : keys) lf = c.key == k ? &c : lf;
        if (!lf) throw SceneError(file_, full, scalar_text(value), "unknown key; allowed: " + join(allowed));
        if constexpr (std::is_same_v<T, BodyParams>) {
          if (k == "sides") {
            const double v = number(value, full);
            check(v, lf->range, full, lf->unit);
            if (v != std::floor(v)) throw SceneError(file_, full, value.Scalar(), "must be a whole number");
            item.sides = static_cast<int>(v);
            continue;
          }
          if (k == "fixed_rotation") {
            try {
              item.fixed_rotation = value.as<bool>();
            } catch (const YAML::Exception&) {
              throw SceneError(file_, full, scalar_text(value), "must be true or false");
            }
            continue;
          }
        }
        double* dst = slot(item, k);
        *dst = number(value, full);
        check(*dst, lf->range, full, lf->unit);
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
  for (const auto& o : overrides) apply_override(root, o);
  const std::string where = overrides.empty() ? source : source + " (with --set)";

  Params p;
  p.source = where;
  const Reader reader(where);
  std::vector<Field> table = fields(p);
  std::vector<std::string> sections, top;
  for (const auto& f : table) {
    const auto dot = f.key.find('.');
    const std::string s = dot == std::string::npos ? f.key : f.key.substr(0, dot);
    if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
  }
  sections.push_back("bodies");
  sections.push_back("walls");
  for (const auto& [key, value] : reader.entries(root, "")) {
    if (key == "bodies") {
      reader.read_list(value, key, kBodyKeys, p.bodies, body_slot);
      continue;
    }
    if (key == "walls") {
      reader.read_list(value, key, kWallKeys, p.walls, wall_slot);
      continue;
    }
    const Field* direct = nullptr;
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
      const Field* f = nullptr;
      for (const auto& c : table) f = c.key == full ? &c : f;
      if (!f) throw SceneError(where, full, scalar_text(sub), "unknown key; allowed in '" + key + "': " + join(allowed));
      reader.read(*f, sub);
    }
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
}

std::string to_yaml(const Params& const_p) {
  Params p = const_p;
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  std::string open;
  for (const Field& fd : fields(p)) {
    const auto dot = fd.key.find('.');
    const std::string section = dot == std::string::npos ? "" : fd.key.substr(0, dot);
    const std::string name = dot == std::string::npos ? fd.key : fd.key.substr(dot + 1);
    if (section != open) {
      if (!open.empty()) e << YAML::EndMap;
      if (!section.empty()) e << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open = section;
    }
    e << YAML::Key << name << YAML::Value;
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
        fd.ptr);
  }
  if (!open.empty()) e << YAML::EndMap;
  e << YAML::Key << "bodies" << YAML::Value << YAML::BeginSeq;
  for (const auto& bd : p.bodies)
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << bd.x << YAML::Key << "y" << YAML::Value
      << bd.y << YAML::Key << "theta" << YAML::Value << bd.theta << YAML::Key << "vx" << YAML::Value << bd.vx
      << YAML::Key << "vy" << YAML::Value << bd.vy << YAML::Key << "omega" << YAML::Value << bd.omega << YAML::Key
      << "diameter" << YAML::Value << bd.diameter << YAML::Key << "aspect_ratio" << YAML::Value << bd.aspect_ratio
      << YAML::Key << "sides" << YAML::Value << bd.sides << YAML::Key << "rounding" << YAML::Value << bd.rounding
      << YAML::Key << "fixed_rotation" << YAML::Value << bd.fixed_rotation << YAML::EndMap;
  e << YAML::EndSeq;
  e << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : p.walls)
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "x1" << YAML::Value << w.x1 << YAML::Key << "y1"
      << YAML::Value << w.y1 << YAML::Key << "x2" << YAML::Value << w.x2 << YAML::Key << "y2" << YAML::Value
      << w.y2 << YAML::Key << "radius" << YAML::Value << w.radius << YAML::EndMap;
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

namespace {
// "name: what it is; ..." for the keys whose values are registry names (registry.hpp).
std::string docs_of(const Names& r) {
  std::string s;
  for (const auto& e : r.named()) s += (s.empty() ? "" : "; ") + e.name + ": " + e.doc;
  return s;
}
std::string choice_docs(const std::string& key) {
  if (key == "kind") return docs_of(scene_kinds());
  if (key == "model") return docs_of(model_names());
  if (key == "contact.law") return docs_of(contact_law_names());
  if (key == "integration.scheme") return docs_of(scheme_names());
  if (key == "forces") return docs_of(distance_force_names());
  if (key == "measure.frame_formats") return docs_of(frame_format_names());
  return "";
}
}  // namespace

nlohmann::json describe_parameters(const Params& const_p) {
  Params p = const_p, d;
  const std::vector<Field> now = fields(p), defaults = fields(d);
  const auto value = [](const Field& f) {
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
    const Field& f = now[k];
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
    const std::string names = choice_docs(f.key);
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
