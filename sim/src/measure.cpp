// Stage 5, measurement. See measure.hpp.
#include "exitflow/measure.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "exitflow/contact_law.hpp"

namespace exitflow {

FlowRate flow_rate(const std::vector<ExitEvent>& exits, double t0, double t1, int blocks) {
  FlowRate f;
  if (t1 <= t0 || blocks < 1) return f;
  std::vector<int> count(blocks, 0);
  const double len = (t1 - t0) / blocks;
  for (const ExitEvent& e : exits) {
    if (e.t < t0 || e.t >= t1) continue;
    ++f.exits;
    ++count[std::min(blocks - 1, static_cast<int>((e.t - t0) / len))];
  }
  f.q = f.exits / (t1 - t0);
  double sum2 = 0;
  for (int c : count) {
    f.block_rates.push_back(c / len);
    sum2 += (c / len - f.q) * (c / len - f.q);
  }
  f.stderr_ = blocks > 1 ? std::sqrt(sum2 / (blocks - 1) / blocks) : 0.0;
  return f;
}

std::vector<Arrest> arrests(const std::vector<ExitEvent>& exits, const std::vector<Clog>& clogs, double t_end) {
  std::vector<Arrest> out;
  for (const Clog& c : clogs) {
    // exits are in time order; the first one after the break restarts the flow
    const auto next = std::upper_bound(exits.begin(), exits.end(), c.end, [](double t, const ExitEvent& e) { return t < e.t; });
    const double restart = next == exits.end() ? std::max(t_end, c.end) : next->t;
    if (!out.empty() && c.start <= out.back().restart)  // broken again before any exit: the same arrest
      out.back().restart = std::max(out.back().restart, restart);
    else
      out.push_back({c.start, restart});
  }
  return out;
}

double arrested_time(const std::vector<Arrest>& arrests, double t0, double t1) {
  double s = 0;
  for (const Arrest& a : arrests) s += std::max(0.0, std::min(a.restart, t1) - std::max(a.start, t0));
  return s;
}

FlowRate flow_rate_flowing(const std::vector<ExitEvent>& exits, const std::vector<Arrest>& arrests, double t0,
                           double t1, int blocks) {
  const double arrested = arrested_time(arrests, t0, t1);
  if (arrested == 0) return flow_rate(exits, t0, t1, blocks);
  // Each exit of the window at its flowing time tau = t - t0 - (arrested time in [t0, t]); no exit lies
  // inside an arrest, so tau grows with t. The exit that ends an arrest is not counted.
  const double tau1 = (t1 - t0) - arrested;
  const double last = std::nextafter(tau1, 0.0);  // rounding never moves an exit of the window out of it
  std::vector<ExitEvent> flowing;
  auto a = arrests.begin();
  for (const ExitEvent& e : exits) {
    while (a != arrests.end() && a->restart < e.t) ++a;
    if (a != arrests.end() && a->restart == e.t && e.t > a->start) {  // the exit that ends arrest a
      ++a;
      continue;
    }
    if (e.t >= t0 && e.t < t1) flowing.push_back({std::min(last, e.t - t0 - arrested_time(arrests, t0, e.t)), e.id, e.x});
  }
  return flow_rate(flowing, 0.0, tau1, blocks);
}

bool count_exit(Bodies& b, int i, double t, double remove_depth, bool reinject, std::vector<ExitEvent>& exits,
                std::vector<int>& parked) {
  if (b.y[i] >= 0) return false;
  if (!b.exited[i]) {
    exits.push_back({t, b.id[i], b.x[i]});
    b.exited[i] = 1;
  }
  if (b.y[i] >= -remove_depth) return false;
  b.active[i] = 0;
  if (reinject) parked.push_back(i);
  return true;
}

double kinetic_energy(const Bodies& b) {
  double e = 0;
  for (int i = 0; i < b.size(); ++i) {
    if (!b.active[i]) continue;
    e += 0.5 * b.m[i] * (b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i]);
    if (b.inv_I[i] > 0) e += 0.5 * b.I[i] * b.w[i] * b.w[i];
  }
  return e;
}

double elastic_energy(const std::vector<ContactRecord>& contacts, const ContactLaw& law) {
  double e = 0;
  for (const ContactRecord& c : contacts) e += law.energy(c.delta, c.xi);
  return e;
}

std::uint64_t state_hash(const Bodies& b) {
  std::uint64_t h = 1469598103934665603ULL;
  auto eat = [&h](const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ULL;
  };
  for (int i = 0; i < b.size(); ++i) {
    const double s[6] = {b.x[i], b.y[i], b.th[i], b.vx[i], b.vy[i], b.w[i]};
    eat(s, sizeof s);
    eat(&b.active[i], 1);
  }
  return h;
}

}  // namespace exitflow
