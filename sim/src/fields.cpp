// Stage 6, coarse-grained fields (measure.fields). See fields.hpp for the definitions.
#include "exitflow/fields.hpp"

#include <algorithm>

namespace exitflow {
namespace {

// The sums of a point, in this order.
enum Sum { kPhi, kRho, kN, kPx, kPy, kJx, kJy, kKxx, kKxy, kKyy, kCxx, kCxy, kCyx, kCyy, kSums };

// 3-point Gauss-Legendre on [0, 1]: nodes and weights.
constexpr double kNode[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};  // 0.5 -+ sqrt(3/5)/2
constexpr double kWeight[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};

}  // namespace

Kernel::Kernel(const std::string& name, double width) : gaussian_(name == "gaussian") {
  if (gaussian_) {
    a_ = 1.0 / (2 * M_PI * width * width * (1 - std::exp(-4.5)));
    b_ = -0.5 / (width * width);
    cutoff_ = 3 * width;
    sigma_ = width;  // of the uncut Gaussian (the cut at 3 w takes 1 % of it away)
  } else {
    a_ = 5.0 / (M_PI * width * width);
    b_ = 1.0 / width;
    cutoff_ = width;
    sigma_ = width * std::sqrt(5.0 / 56);  // <r^2> = 5 c^2 / 28
  }
}

FieldPoints field_points(const Params& p, double half_exit) {
  const FieldsParams& f = p.measure.fields;
  FieldPoints pts;
  if (f.region == "grid") {
    const double hw = 0.5 * p.bunker.width;
    const double x0 = f.x.empty() ? -hw : f.x[0], x1 = f.x.empty() ? hw : f.x[1];
    const double y0 = f.y.empty() ? 0.0 : f.y[0], y1 = f.y.empty() ? p.bunker.height : f.y[1];
    const double cell = Kernel(f.kernel, f.width).sigma();  // the automatic cell size
    pts.grid = true;
    pts.nx = f.nx > 0 ? f.nx : std::max(1, static_cast<int>(std::lround((x1 - x0) / cell)));
    pts.ny = f.ny > 0 ? f.ny : std::max(1, static_cast<int>(std::lround((y1 - y0) / cell)));
    pts.step = {(x1 - x0) / pts.nx, (y1 - y0) / pts.ny};
    pts.origin = {x0 + 0.5 * pts.step.x, y0 + 0.5 * pts.step.y};
    return pts;
  }
  const bool exit = f.region == "exit";
  const Vec2 a = exit ? Vec2{-half_exit - f.margin, 0.0} : Vec2{f.from[0], f.from[1]};
  const Vec2 b = exit ? Vec2{half_exit + f.margin, 0.0} : Vec2{f.to[0], f.to[1]};
  pts.nx = f.points;
  pts.origin = a;
  pts.step = (1.0 / (f.points - 1)) * (b - a);
  return pts;
}

CoarseGraining::CoarseGraining(const Kernel& w, const FieldPoints& points)
    : w_(w), points_(points), sum_(static_cast<size_t>(kSums) * points.size(), 0.0) {}

// The points within the cut-off of c: on a grid the rows and columns of the square around c, on a line
// the chord of the cut-off disc that it crosses; a body far from the points costs one test. The
// Gaussian, the product of a factor per row and one per column, costs an exp per row and column on a
// grid, and two on a line: along it r^2 = perp^2 + L^2 (k - t)^2, and the factor exp(b L^2 (k - t)^2)
// of point k + 1 is that of k times exp(b L^2 (2 (k - t) + 1)), a ratio that itself changes by
// exp(2 b L^2) from one point to the next. (The exps were half of the cost of a sample.)
template <class Add>
void CoarseGraining::deposit(Vec2 c, Add&& add) {
  const double R = w_.cutoff(), R2 = R * R, a = w_.a(), b = w_.b();
  const bool gauss = w_.gaussian();
  const FieldPoints& p = points_;
  if (p.grid) {
    const double i0 = std::max(0.0, std::ceil((c.x - R - p.origin.x) / p.step.x));
    const double i1 = std::min(p.nx - 1.0, std::floor((c.x + R - p.origin.x) / p.step.x));
    const double j0 = std::max(0.0, std::ceil((c.y - R - p.origin.y) / p.step.y));
    const double j1 = std::min(p.ny - 1.0, std::floor((c.y + R - p.origin.y) / p.step.y));
    if (i0 > i1 || j0 > j1) return;
    const int first = static_cast<int>(i0), last = static_cast<int>(i1);
    column_.resize(last - first + 1);
    for (int i = first; gauss && i <= last; ++i) {
      const double dx = p.origin.x + i * p.step.x - c.x;
      column_[i - first] = std::exp(b * dx * dx);
    }
    for (int j = static_cast<int>(j0); j <= j1; ++j) {
      const double dy = p.origin.y + j * p.step.y - c.y, row = gauss ? a * std::exp(b * dy * dy) : 0.0;
      for (int i = first; i <= last; ++i) {
        const double dx = p.origin.x + i * p.step.x - c.x, r2 = dx * dx + dy * dy;
        if (r2 < R2) add(j * p.nx + i, gauss ? row * column_[i - first] : w_(r2));
      }
    }
    return;
  }
  const Vec2 d = c - p.origin;
  const double L2 = dot(p.step, p.step), t = dot(d, p.step) / L2;  // c's foot on the line, in steps
  const double perp2 = std::max(0.0, dot(d, d) - t * t * L2);
  if (perp2 >= R2) return;
  const double half = std::sqrt((R2 - perp2) / L2);
  const double k0 = std::max(0.0, std::ceil(t - half)), k1 = std::min(p.nx - 1.0, std::floor(t + half));
  if (k0 > k1) return;
  const double u0 = k0 - t;
  double factor = gauss ? a * std::exp(b * (perp2 + L2 * u0 * u0)) : 0.0;
  double ratio = gauss ? std::exp(b * L2 * (2 * u0 + 1)) : 0.0;
  const double step = gauss ? std::exp(2 * b * L2) : 0.0;
  for (int k = static_cast<int>(k0); k <= k1; ++k) {
    const double u = k - t, r2 = perp2 + L2 * u * u;
    if (r2 < R2) add(k, gauss ? factor : w_(r2));
    factor *= ratio;
    ratio *= step;
  }
}

// f (x) a int_0^1 W(r - centre + s a) ds, a = centre - contact, by 3-point Gauss-Legendre.
void CoarseGraining::branch(Vec2 centre, Vec2 contact, Vec2 f) {
  const Vec2 a = centre - contact;
  const double xx = f.x * a.x, xy = f.x * a.y, yx = f.y * a.x, yy = f.y * a.y;
  for (int q = 0; q < 3; ++q)
    deposit(centre - kNode[q] * a, [&](int k, double W) {
      double* s = &sum_[static_cast<size_t>(kSums) * k];
      const double g = kWeight[q] * W;
      s[kCxx] += xx * g;
      s[kCxy] += xy * g;
      s[kCyx] += yx * g;
      s[kCyy] += yy * g;
    });
}

void CoarseGraining::sample(const Bodies& b, const std::vector<ContactRecord>& contacts) {
  // The bodies that can reach a point: within the cut-off (and their own bounding radius, for their
  // branches) of the points' bounding box. On a line across the exit most of a silo is not.
  const Vec2 last = points_.at(points_.size() - 1), half = points_.grid ? 0.5 * points_.step : Vec2{};
  const double x0 = std::min(points_.origin.x, last.x) - half.x, x1 = std::max(points_.origin.x, last.x) + half.x;
  const double y0 = std::min(points_.origin.y, last.y) - half.y, y1 = std::max(points_.origin.y, last.y) + half.y;
  near_.resize(b.size());
  for (int i = 0; i < b.size(); ++i) {
    const double reach = w_.cutoff() + b.h[i] + b.r[i];
    near_[i] = b.active[i] && b.x[i] > x0 - reach && b.x[i] < x1 + reach && b.y[i] > y0 - reach && b.y[i] < y1 + reach;
  }
  for (int i = 0; i < b.size(); ++i) {
    if (!near_[i]) continue;
    const double A = area(b.shape(i)), m = b.m[i], vx = b.vx[i], vy = b.vy[i];
    deposit({b.x[i], b.y[i]}, [&](int k, double W) {
      double* s = &sum_[static_cast<size_t>(kSums) * k];
      const double mW = m * W;
      s[kPhi] += A * W;
      s[kRho] += mW;
      s[kN] += W;
      s[kPx] += mW * vx;
      s[kPy] += mW * vy;
      s[kJx] += vx * W;
      s[kJy] += vy * W;
      s[kKxx] += mW * vx * vx;
      s[kKxy] += mW * vx * vy;
      s[kKyy] += mW * vy * vy;
    });
  }
  // The force on i: fn along the normal (from j to i), ft along the tangent (-ny, nx) (contact_record.hpp).
  for (const ContactRecord& c : contacts) {
    const Vec2 f{c.fn * c.nx - c.ft * c.ny, c.fn * c.ny + c.ft * c.nx}, at{c.cx, c.cy};
    if (near_[c.i]) branch({b.x[c.i], b.y[c.i]}, at, f);
    if (c.j >= 0 && near_[c.j]) branch({b.x[c.j], b.y[c.j]}, at, -1.0 * f);
  }
  ++samples_;
}

std::vector<FieldValues> CoarseGraining::averages() const {
  std::vector<FieldValues> out(points_.size(), FieldValues{});
  if (samples_ == 0) return out;
  for (int k = 0; k < points_.size(); ++k) {
    double s[kSums];
    for (int q = 0; q < kSums; ++q) s[q] = sum_[static_cast<size_t>(kSums) * k + q] / samples_;
    const double rho = s[kRho], inv = rho > 0 ? 1 / rho : 0.0;
    FieldValues& v = out[k];
    v.phi = s[kPhi];
    v.rho = rho;
    v.n = s[kN];
    v.vx = s[kPx] * inv;
    v.vy = s[kPy] * inv;
    v.jx = s[kJx];
    v.jy = s[kJy];
    v.sk_xx = s[kKxx] - s[kPx] * s[kPx] * inv;
    v.sk_xy = s[kKxy] - s[kPx] * s[kPy] * inv;
    v.sk_yy = s[kKyy] - s[kPy] * s[kPy] * inv;
    v.sc_xx = s[kCxx];
    v.sc_xy = s[kCxy];
    v.sc_yx = s[kCyx];
    v.sc_yy = s[kCyy];
  }
  return out;
}

void CoarseGraining::save(CheckpointOut& out) const {
  out.put(samples_);
  out.put(sum_);
}

void CoarseGraining::load(CheckpointIn& in) {
  in.get(samples_);
  const size_t n = sum_.size();
  in.get(sum_);
  in.expect(sum_.size(), n, "field sums");
}

}  // namespace exitflow
