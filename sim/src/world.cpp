// The time step. See world.hpp for the stage list.
#include "exitflow/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "exitflow/parallel.hpp"
#include "exitflow/scene_error.hpp"

namespace exitflow {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double smallest_radius(const Bodies& b) {
  double rmin = 1e300;
  for (double r : b.r) rmin = std::min(rmin, r);
  return rmin;
}

// Verlet skin: a quarter of the smallest particle diameter.
double skin_for(const Bodies& b) { return b.size() ? 0.5 * smallest_radius(b) : 0.01; }

}  // namespace

TimeStepInfo timestep_info(const Params& p, const ContactLaw& law, const Bodies& b, const Integrator& scheme) {
  // Inverse effective masses of a body pushed along the normal (lever arm at most h for a stadium)
  // and along the tangent (lever arm at most h + r).
  double inv_n = 0, inv_t = 0, inv_m = 0;
  for (int i = 0; i < b.size(); ++i) {
    const double R = b.h[i] + b.r[i];
    inv_n = std::max(inv_n, b.inv_m[i] + b.h[i] * b.h[i] * b.inv_I[i]);
    inv_t = std::max(inv_t, b.inv_m[i] + R * R * b.inv_I[i]);
    inv_m = std::max(inv_m, b.inv_m[i]);
  }
  const double pair = b.size() > 1 ? 2.0 : 1.0;  // two of the lightest bodies, or one against a wall
  const bool mean = p.contact.damping_mass == "particle";
  TimeStepInfo ts{};
  const double omega_n = law.omega_normal(pair * inv_n), omega_t = law.omega_tangential(pair * inv_t);
  ts.omega_max = std::max(omega_n, omega_t);
  ts.t_c = law.contact_time(ts.omega_max);
  ts.dt_auto = ts.t_c / p.integration.steps_per_tc;
  // The scheme's limit for each spring with its own dashpot, from the spectral radius of one step
  // (integrate.hpp). The dashpot acts on the relative velocity with its mass m_d (contact.damping_mass),
  // so its rate is gamma m_d / m_ij: gamma with m_d = m_ij; with the mean mass at most
  // (m_lo + m_hi)^2 / (2 m_lo m_hi) times gamma, for the lightest body against the heaviest (2 for equal ones).
  const double delta_max = b.size() ? p.measure.max_overlap * smallest_radius(b) : 0.0;  // larger overlaps stop the run
  double ratio = 1.0;
  if (mean && b.size() > 1) {
    const auto [lo, hi] = std::minmax_element(b.m.begin(), b.m.end());
    ratio = dashpot_mass(true, *lo, *hi) / dashpot_mass(false, *lo, *hi);
  }
  ts.dt_limit = std::min(scheme.stable_dt(omega_n, ratio * law.damping_normal(pair * inv_n, delta_max)),
                         scheme.stable_dt(omega_t, ratio * law.damping_tangential(pair * inv_t, delta_max)));
  // The automatic step never exceeds 0.4 of that limit: in a dense pile contacts act together and the
  // measured limit is 0.44-0.8 of the one-contact limit (study/stability_map). Matters only for gear5
  // with strong damping; Verlet's default (t_c/70) is 0.04 of its limit.
  ts.dt_auto = std::min(ts.dt_auto, 0.4 * ts.dt_limit);
  ts.m_pair = 1.0 / (pair * inv_m);
  ts.restitution = law.collision(ts.m_pair, mean && pair == 2 ? 2 * ts.m_pair : ts.m_pair, law.clamped()).restitution;
  return ts;
}

CollisionSpread collision_spread(const Params& p, const ContactLaw& law, const Bodies& b) {
  CollisionSpread s{};
  if (b.size() == 0) return s;
  const bool mean = p.contact.damping_mass == "particle";
  const auto [lo, hi] = std::minmax_element(b.m.begin(), b.m.end());
  const auto widen = [](std::array<double, 2>& r, double v, bool first) {
    r = first ? std::array<double, 2>{v, v} : std::array<double, 2>{std::min(r[0], v), std::max(r[1], v)};
  };
  const double pairs[3][2] = {{*lo, *lo}, {*hi, *hi}, {*lo, *hi}};
  for (int k = 0; k < 3; ++k) {
    const double m_i = pairs[k][0], m_j = pairs[k][1], m_ij = dashpot_mass(false, m_i, m_j);
    const Collision c = law.collision(m_ij, dashpot_mass(mean, m_i, m_j), law.clamped());
    widen(s.m_ij, m_ij, k == 0);
    widen(s.gamma_n, c.gamma_n, k == 0);
    widen(s.restitution, c.restitution, k == 0);
  }
  for (const double m : {*lo, *hi}) {
    const Collision c = law.collision(m, m, law.clamped());
    widen(s.wall_m, m, m == *lo);
    widen(s.wall_gamma_n, c.gamma_n, m == *lo);
    widen(s.wall_restitution, c.restitution, m == *lo);
  }
  return s;
}

World::World(const Params& p)
    : p_(p),
      rng_(p.seed),
      scene_(build_scene(p_, rng_)),
      contacts_(p.contact, p.measure.max_overlap, scene_.bodies, scene_.walls),
      neighbours_(skin_for(scene_.bodies), contacts_.friction(), DistanceForces::range_of(p_)),
      distance_(p_, scene_.bodies),
      noise_(p.driving, p.seed) {
  drive_.g = p.driving.g;
  drive_.gamma = std::isinf(p.driving.v0) ? 0.0 : p.driving.g / p.driving.v0;
  drive_.half_exit = scene_.half_exit;
  drive_.ped = p.pedestrian;
  drive_.threads = contacts_.threads();
  model_ = models().at(p.model, "model");
  integrator_ = make_integrator(p.integration.scheme, scene_.bodies);
  integrator_->threads = contacts_.threads();
  neighbours_.threads = contacts_.threads();
  neighbours_.mean_mass = p.contact.damping_mass == "particle";
  ts_ = timestep_info(p_, contacts_.law(), scene_.bodies, *integrator_);
  dt_ = p.integration.dt > 0 ? p.integration.dt : ts_.dt_auto;
  if (dt_ > ts_.dt_limit)
    throw SceneError(p.source, "integration.dt", dt_,
                     fmt::format("is above the stability limit of '{}' for this scene: must be <= {:.4g} s "
                                 "(omega_max = {:.4g} 1/s, t_c = {:.4g} s)",
                                 p.integration.scheme, ts_.dt_limit, ts_.omega_max, ts_.t_c));
  // Forces of the initial state, so the first step starts from a(0) (springs are not advanced).
  Bodies& b = scene_.bodies;
  neighbour_search(true);
  contacts_.compute(b, scene_.walls, neighbours_.list(), 0.0, nullptr);
  if (!distance_.empty()) distance_.compute(b, scene_.walls, neighbours_.list(), drive_, model_);
  model_.drive(drive_, b);
}

void World::step() { advance(nullptr); }

void World::step_recording(std::vector<ContactRecord>& contacts) { advance(&contacts); }

bool World::bookkeeping() {
  bool changed = parked_now_;
  parked_now_ = false;
  if (scene_.lid >= 0 && scene_.walls[scene_.lid].enabled && t_ >= p_.bunker.settle_time) {
    scene_.walls[scene_.lid].enabled = false;
    changed = true;
  }
  Bodies& b = scene_.bodies;
  for (auto it = parked_.begin(); it != parked_.end();) {
    if (reinject(p_, scene_, b, *it, rng_)) {
      integrator_->reset_body(b, *it);
      it = parked_.erase(it);
      changed = true;
    } else {
      ++it;
    }
  }
  return changed;
}

void World::advance(std::vector<ContactRecord>* record) {
  Bodies& b = scene_.bodies;
  const auto t0 = Clock::now();
  integrator_->before_forces(b, dt_);
  const bool changed = bookkeeping();
  const auto t1 = Clock::now();
  neighbour_search(changed);  // 1. neighbour search
  const auto t2 = Clock::now();
  contacts_.compute(b, scene_.walls, neighbours_.list(), dt_, record);  // 2. contacts
  const auto t3 = Clock::now();
  if (!distance_.empty()) distance_.compute(b, scene_.walls, neighbours_.list(), drive_, model_);  // 3. at a distance
  const auto t4 = Clock::now();
  model_.drive(drive_, b);  // 4. driving forces
  if (noise_.active()) noise_.apply(b, dt_);
  const auto t5 = Clock::now();
  integrator_->after_forces(b, dt_);  // 5. integration
  t_ = (steps_ + 1) * dt_;
  ++steps_;
  const auto t6 = Clock::now();
  check(steps_);  // 6. measurement
  const auto t7 = Clock::now();
  times_.integrate += seconds(t0, t1) + seconds(t5, t6);
  times_.neighbours += seconds(t1, t2);
  times_.contacts += seconds(t2, t3);
  times_.distance += seconds(t3, t4);
  times_.driving += seconds(t4, t5);
  times_.measure += seconds(t6, t7);
}

void World::neighbour_search(bool force) {
  Bodies& b = scene_.bodies;
  if (!neighbours_.needs_rebuild(b, force)) return;
  const int every = p_.contact.sort_every;
  if (every > 0 && neighbours_.rebuilds() % every == 0) renumber(neighbours_.cell_order(b));
  neighbours_.build(b, scene_.walls);
}

// Everything that holds a body index moves with the bodies: their arrays, the integrator's state, the
// queue of parked bodies and the list's springs. Exit events hold ids; the per-step stages (contacts,
// forces at a distance) rebuild what they derive from the list when its version changes, at the build.
void World::renumber(const std::vector<int>& order) {
  const int n = static_cast<int>(order.size());
  std::vector<int> new_index(n);
  for (int k = 0; k < n; ++k) new_index[order[k]] = k;
  permute(scene_.bodies, order);
  integrator_->permute(order);
  for (int& i : parked_) i = new_index[i];
  neighbours_.renumber(new_index);
}

void World::reorder(const std::vector<int>& order) {
  if (static_cast<int>(order.size()) != scene_.bodies.size())
    throw std::invalid_argument(fmt::format("reorder: {} indices for {} bodies", order.size(), scene_.bodies.size()));
  std::vector<bool> seen(order.size(), false);
  for (int i : order) {
    if (i < 0 || i >= static_cast<int>(order.size()) || seen[i])
      throw std::invalid_argument("reorder: the order is not a permutation of the bodies' indices");
    seen[i] = true;
  }
  renumber(order);
  neighbours_.build(scene_.bodies, scene_.walls);
}

void World::check(long step) {
  const OverlapViolation& v = contacts_.violation();
  if (v.found)
    throw InstabilityError(fmt::format("overlap of particle {} with {} {} reached {:.3g} of the smaller radius "
                                       "(limit measure.max_overlap = {}) at step {}, t = {:.6g} s",
                                       scene_.bodies.id[v.i], v.j < 0 ? "wall" : "particle",
                                       v.j < 0 ? -1 - v.j : scene_.bodies.id[v.j], v.ratio, p_.measure.max_overlap,
                                       step, t_),
                           scene_.bodies.id[v.i], step, t_);
  Bodies& b = scene_.bodies;
  const int n = b.size(), T = contacts_.threads();
  // By blocks, one per thread, two loops each: whether every state is finite (x - x is 0 for every
  // finite x, NaN otherwise), and the active bodies below the exit line, in index order. Only when
  // the state is not finite, a second pass names the first active particle at fault (parked ones do
  // not move); the exits are then counted in index order, as by one serial loop. (A serial scan, even
  // a read of y alone, sent each thread's half of the arrays to the other core at every step:
  // docs/performance.md, round two, part six.)
  auto state_sum = [&b](int i) { return b.x[i] + b.y[i] + b.th[i] + b.vx[i] + b.vy[i] + b.w[i]; };
  scan_.resize(T);
  const bool exits = scene_.has_exit;
  for_each_part(T, n, [&](int t, int i0, int i1) {
    bool bad = false;
    for (int i = i0; i < i1; ++i) {  // no branch (the common answer is "none"): vectorised
      const double s = state_sum(i);
      bad = bad | !(s - s == 0.0);
    }
    scan_[t].bad = bad;
    std::vector<int>& below = scan_[t].below;
    below.clear();
    if (exits)
      for (int i = i0; i < i1; ++i)
        if (b.y[i] < 0 && b.active[i]) below.push_back(i);
  });
  if (std::any_of(scan_.begin(), scan_.end(), [](const Scan& s) { return s.bad; }))
    for (int i = 0; i < n; ++i)
      if (b.active[i] && !std::isfinite(state_sum(i)))
        throw InstabilityError(
            fmt::format("particle {} has a non-finite position or velocity at step {}, t = {:.6g} s", b.id[i], step,
                        t_),
            b.id[i], step, t_);
  const double remove_depth = p_.bunker.remove_depth;
  for (const Scan& s : scan_)
    for (int i : s.below)
      if (count_exit(b, i, t_, remove_depth, p_.bunker.reinject, exits_, parked_)) parked_now_ = true;
}

void World::break_clog(double start) {
  const int removed = exitflow::break_clog(scene_.bodies, clog_break_radius(p_, scene_.bodies), parked_);
  if (removed > 0) parked_now_ = true;  // rebuild the list at the next step, after their re-injection
  clogs_.push_back({start, t_, removed});
}

std::vector<ContactRecord> World::contacts_now() {
  Bodies& b = scene_.bodies;
  PairList& list = neighbours_.list();
  const std::vector<double> fx = b.fx, fy = b.fy, tq = b.tq, xi = list.xi;
  std::vector<ContactRecord> rec;
  contacts_.compute(b, scene_.walls, list, 0.0, &rec);
  b.fx = fx;
  b.fy = fy;
  b.tq = tq;
  list.xi = xi;
  return rec;
}

// The order of the parts is the file's layout (checkpoint.hpp); load() reads it back the same way.
void World::save(CheckpointOut& out) const {
  out.put(t_);
  out.put(steps_);
  out.put(rng_);
  for_each_array(scene_.bodies, [&out](const auto& v) { out.put(v); });
  std::vector<std::uint8_t> enabled;
  for (const Wall& w : scene_.walls) enabled.push_back(w.enabled);
  out.put(enabled);
  out.put(exits_);
  out.put(parked_);
  out.put(parked_now_);
  out.put(clogs_);
  out.put(times_);
  neighbours_.save(out);
  integrator_->save(out);
  noise_.save(out);
}

void World::load(CheckpointIn& in) {
  in.get(t_);
  in.get(steps_);
  in.get(rng_);
  const size_t n = scene_.bodies.x.size();
  for_each_array(scene_.bodies, [&in, n](auto& v) {
    in.get(v);
    in.expect(v.size(), n, "bodies");
  });
  std::vector<std::uint8_t> enabled;
  in.get(enabled);
  in.expect(enabled.size(), scene_.walls.size(), "walls");
  for (size_t k = 0; k < enabled.size(); ++k) scene_.walls[k].enabled = enabled[k] != 0;
  in.get(exits_);
  in.get(parked_);
  in.get(parked_now_);
  in.get(clogs_);
  in.get(times_);
  neighbours_.load(in);
  integrator_->load(in);
  noise_.load(in);
}

void World::describe(nlohmann::json& j) const {
  j["t_c"] = ts_.t_c;
  j["dt_limit"] = ts_.dt_limit;
  j["restitution"] = ts_.restitution;
  j["m_pair"] = ts_.m_pair;
  j["contact_law"] = contacts_.law().name();
  j["contact_path"] = contacts_.path();
  j["neighbour_rebuilds"] = neighbours_.rebuilds();
  const StageTimes& st = times_;
  j["stage_seconds"] = {{"neighbours", st.neighbours}, {"contacts", st.contacts}, {"distance", st.distance},
                        {"driving", st.driving},       {"integrate", st.integrate}, {"measure", st.measure}};
}

Energy World::energy() {
  Energy e;
  e.kinetic = kinetic_energy(scene_.bodies);
  e.elastic = elastic_energy(contacts_now(), contacts_.law());
  return e;
}

}  // namespace exitflow
