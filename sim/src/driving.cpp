// Stage 3, driving forces. See driving.hpp.
#include "exitflow/driving.hpp"

#include <algorithm>
#include <cmath>

#include "exitflow/parallel.hpp"
#include "exitflow/random.hpp"
#include "exitflow/registries.hpp"
#include "exitflow/trig.hpp"

namespace exitflow {
namespace {

// Bodies [i0, i1) as a kernel over raw arrays (parallel.hpp, for_each_block: no reloads of g and gamma
// after each store, and the loop vectorises).
void drive_granular_block(int i0, int i1, double g, double gamma, const double* __restrict m,
                          const double* __restrict vx, const double* __restrict vy, double* __restrict fx,
                          double* __restrict fy) {
  for (int i = i0; i < i1; ++i) {
    fx[i] -= m[i] * gamma * vx[i];
    fy[i] -= m[i] * (g + gamma * vy[i]);
  }
}

void drive_granular(const Drive& d, Bodies& b) {
  for_each_block(d.threads, b.size(), [&](int i0, int i1) {
    drive_granular_block(i0, i1, d.g, d.gamma, b.m.data(), b.vx.data(), b.vy.data(), b.fx.data(), b.fy.data());
  });
}

// By blocks of bodies, in two passes: first each body's direction e and the angle it should face (the
// atan2 calls one after the other, none waiting on a force), then the forces and torques, in the same
// operations as one pass would do them.
void drive_pedestrian(const Drive& d, Bodies& b) {
  const double w0 = d.ped.omega_rot, c = 2 * d.ped.zeta * d.ped.omega_rot;
  for_each_block(d.threads, b.size(), [&](int i0, int i1) {
    constexpr int kBlock = 256;
    Vec2 e[kBlock];
    double wanted[kBlock];
    for (int k0 = i0; k0 < i1; k0 += kBlock) {
      const int k1 = std::min(i1, k0 + kBlock);
      for (int i = k0; i < k1; ++i) {
        if (!b.active[i]) continue;
        e[i - k0] = pedestrian_direction(d, b, i);
        if (b.inv_I[i] != 0) wanted[i - k0] = atan2_plain(e[i - k0].y, e[i - k0].x) + 0.5 * M_PI;
      }
      for (int i = k0; i < k1; ++i) {
        if (!b.active[i]) continue;
        b.fx[i] += b.m[i] * (d.g * e[i - k0].x - d.gamma * b.vx[i]);
        b.fy[i] += b.m[i] * (d.g * e[i - k0].y - d.gamma * b.vy[i]);
        if (b.inv_I[i] == 0) continue;
        const double err = wrap_half_turn(b.th[i] - wanted[i - k0]);
        b.tq[i] += b.I[i] * (-w0 * w0 * err - c * b.w[i]);
      }
    }
  });
}

}  // namespace

Noise::Noise(const DrivingParams& d, std::uint64_t seed)
    : sigma_(d.noise), time_(d.noise_time), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}

void Noise::apply(Bodies& b, double dt) {
  const double amp = sigma_ * std::sqrt(time_ / dt);
  for (int i = 0; i < b.size(); ++i) {
    if (!b.active[i]) continue;
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform01(rng_))), a = 2 * M_PI * uniform01(rng_);  // 1 - u in (0, 1]
    b.fx[i] += amp * r * std::cos(a);
    b.fy[i] += amp * r * std::sin(a);
  }
}

double wrap_half_turn(double a) { return a - M_PI * std::floor(a / M_PI + 0.5); }

Vec2 pedestrian_direction(const Drive& d, const Bodies& b, int i) {
  if (b.y[i] < 0) return {0, -1};  // through the exit: keep walking out
  const double reach = std::max(0.0, d.half_exit - b.r[i] - b.h[i]);
  const Vec2 target{std::clamp(b.x[i], -reach, reach), -d.ped.target_depth};
  const Vec2 to{target.x - b.x[i], target.y - b.y[i]};
  const double len = norm(to);
  return len > 0 ? (1.0 / len) * to : Vec2{0, -1};
}

namespace {
Vec2 granular_direction(const Drive&, const Bodies&, int) { return {0, -1}; }
}  // namespace

const Registry<Model>& models() {
  static const Registry<Model> r{
      {"granular", {drive_granular, granular_direction}, "gravity along -y with drag g/v0, Eq. (3)"},
      {"pedestrian", {drive_pedestrian, pedestrian_direction}, "Eq. (3) towards the exit, shoulder torque"},
  };
  return r;
}
const Names& model_names() { return models(); }

}  // namespace exitflow
