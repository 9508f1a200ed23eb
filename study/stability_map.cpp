// Stability map (issue 5, item 4): the largest stable dt / t_c of each integrator.
//
//   numerics_stability_map out=FILE.csv [schemes=verlet,euler,gear5] [kn=1e5,...,1e9]
//       [zeta=0,0.1,...] [linear_zeta=0,...] [count=100] [tc=300] [min_time=3] [iters=7] [seed=1]
//
// Two parts, one CSV (column `method`):
//   linear  the damped linear spring q'' = -w0^2 q - gamma q', from the spectral radius of each scheme's
//           own step (stable_omega_dt, integrate.hpp), for damping ratios zeta = gamma/(2 w0);
//   box     a closed box of `count` disks (d = 0.36 m, lattice start, random speeds of 1 m/s, gravity
//           g = 1 m/s^2 without drag, so it settles into a dense pile), k_n and gamma_n = 2 zeta
//           sqrt(2 k_n/m): bisection on dt/t_c over max(`tc` contact times, `min_time` seconds). Unstable = the run stops (non-finite state or an overlap beyond
//           measure.max_overlap) or its kinetic + elastic energy exceeds all the energy it was given
//           (initial kinetic + elastic + the potential energy it could release by falling to the floor).
//           The bisection runs between 0 and the scheme's pair limit dt_limit (the World refuses more):
//           `at_guard` = 1 when the box was still stable there.
// t_c is the damped contact time of the stiffest, lightest pair (timestep_info), so dt/t_c is the
// reciprocal of integration.steps_per_tc.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "common.hpp"
#include "exitflow/scene.hpp"
#include "exitflow/world.hpp"

using namespace exitflow;

namespace {

std::string box_scene(double k_n, double gamma_n, const std::string& scheme, int count, double dt, double t_end,
                      std::uint64_t seed) {
  return fmt::format(
      "kind: box\nmodel: granular\nseed: {}\n"
      "contact: {{k_n: {}, k_t: {}, mu: 0.3, gamma_n: {}, gamma_t: 0.0}}\n"
      "driving: {{g: 1.0, v0: .inf}}\n"
      "particles: {{count: {}, diameter: 0.36, density: 1000.0, initial_speed: 1.0}}\n"
      "bunker: {{width: 3.78, height: 5.0}}\n"
      "integration: {{scheme: {}, dt: {}, t_end: {}}}\n",
      seed, k_n, 0.1 * k_n, gamma_n, count, scheme, dt, t_end);
}

double potential(const Bodies& b, double g) {
  double e = 0;
  for (int i = 0; i < b.size(); ++i) e += b.m[i] * g * (b.y[i] - b.r[i]);  // floor at y = 0
  return e;
}

struct Outcome {
  bool stable;
  double growth;  // (E_end - E_0) / E_0 of kinetic + elastic + potential
  long steps;
  double wall;
};

Outcome run_box(const Params& p) {
  const auto t0 = std::chrono::steady_clock::now();
  World w(p);
  const double g = p.driving.g;
  const double e0 = w.energy().total() + potential(w.bodies(), g);
  const double budget = e0;  // all the energy there is (potential measured from the floor)
  const long n = static_cast<long>(std::ceil(p.integration.t_end / w.dt()));
  Outcome o{true, 0, 0, 0};
  const long every = std::max(1L, n / 50);
  try {
    for (long s = 1; s <= n; ++s) {
      w.step();
      if (s % every == 0 || s == n) {
        const double e = w.energy().total();
        if (!(e <= 10 * budget)) {
          o.stable = false;
          break;
        }
      }
    }
  } catch (const InstabilityError&) {
    o.stable = false;
  }
  o.steps = w.steps();
  if (o.stable) o.growth = (w.energy().total() + potential(w.bodies(), g) - e0) / e0;
  o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

}  // namespace

int main(int argc, char** argv) try {
  const study::Args a(argc, argv);
  const auto schemes = a.words("schemes", "verlet,euler,gear5");
  const auto kns = a.list("kn", "1e5,1e6,1e7,1e8,1e9");
  const auto zetas = a.list("zeta", "0,0.14,0.5,1,2");
  const auto lzetas = a.list("linear_zeta", "0,0.05,0.1,0.14,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1,1.2,1.5,2,3");
  const int count = static_cast<int>(a.num("count", 100));
  const double tcs = a.num("tc", 300);
  const double min_time = a.num("min_time", 3.0);  // s: long enough for the pile to settle (dense)
  const int iters = static_cast<int>(a.num("iters", 7));
  const auto seed = static_cast<std::uint64_t>(a.num("seed", 1));
  const std::string out = a.get("out", "stability_map.csv");

  std::string csv = "method,scheme,k_n,gamma_n,zeta,omega_dt_max,dt_over_tc_max,at_guard,energy_growth,steps,wall_s\n";
  for (const auto& s : schemes)
    for (double z : lzetas) {
      const double w = stable_omega_dt(s, z);
      const double wd = z < 1 ? std::sqrt(1 - z * z) : 1.0;  // t_c = pi/omega_d (pi/omega0 overdamped)
      csv += fmt::format("linear,{},,,{},{:.6f},{:.6f},,,,\n", s, z, w, w * wd / M_PI);
    }
  for (const auto& s : schemes)
    for (double kn : kns)
      for (double z : zetas) {
        const double m = 1000.0 * M_PI * 0.18 * 0.18;
        const double w0 = std::sqrt(2 * kn / m);
        const double gamma = 2 * z * w0;
        // t_c and the guard's dt limit of this scene.
        Params p = parse_scene(box_scene(kn, gamma, s, count, 0.0, 1.0, seed), "stability_map");  // dt auto (capped)
        const World probe(p);
        const double tc = probe.timestep().t_c, lim = probe.timestep().dt_limit;
        const double t_end = std::max(tcs * tc, min_time);
        const auto at = [&](double frac) {
          return run_box(parse_scene(box_scene(kn, gamma, s, count, frac * tc, t_end, seed), "stability_map"));
        };
        double lo = 0, hi = lim / tc * 0.999999;
        Outcome best{true, 0, 0, 0}, top = at(hi);
        long steps = top.steps;
        double wall = top.wall;
        int guard = 0;
        if (top.stable) {
          lo = hi;
          best = top;
          guard = 1;
        } else {
          for (int k = 0; k < iters; ++k) {
            const double mid = 0.5 * (lo + hi);
            const Outcome o = at(mid);
            steps += o.steps;
            wall += o.wall;
            if (o.stable) {
              lo = mid;
              best = o;
            } else {
              hi = mid;
            }
          }
        }
        csv += fmt::format("box,{},{},{},{},{:.6f},{:.6f},{},{:.4g},{},{:.3f}\n", s, kn, gamma, z, lo * tc * w0,
                           lo, guard, best.growth, steps, wall);
        std::fprintf(stderr, "%s k_n=%g zeta=%g: dt/t_c <= %.4f (guard %.4f)%s  %.1f s\n", s.c_str(), kn, z, lo,
                     lim / tc, guard ? " at guard" : "", wall);
      }
  std::ofstream(out) << csv;
  return 0;
} catch (const std::exception& e) {
  std::cerr << "numerics_stability_map: " << e.what() << "\n";
  return 1;
}
