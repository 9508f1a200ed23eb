// The engine's trigonometry (trig.hpp): fdlibm's algorithms (Sun Microsystems, 1993) in plain double
// arithmetic, for arrays the compiler can keep in registers.
#include "exitflow/trig.hpp"

#include <cmath>

namespace exitflow {
namespace {
// sin_cos: Cody and Waite's reduction to r = x - q pi/2 with pi/2 in three parts of 33 bits (each
// q pi/2_k exact for |q| < 2^20), then fdlibm's kernels of sin and cos on |r| <= pi/4 (k_sin.c, k_cos.c:
// minimax polynomials of degree 13 and 14, error below 2^-58 there) and the quadrant q mod 4.
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPio2_1 = 1.57079632673412561417e+00, kPio2_2 = 6.07710050630396597660e-11,
                 kPio2_3 = 2.02226624871116645580e-21;
constexpr double kRound = 6755399441055744.0;  // 1.5 2^52: (y + kRound) - kRound is y rounded to an integer
constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                 S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                 S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                 C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                 C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
constexpr double kReduced = 4e5;  // rad: |x| up to here is reduced above (|q| < 2^18), beyond by libm
}  // namespace

void sin_cos(int n, const double* x, double* s, double* c) {
  for (int i = 0; i < n; ++i) {
    const double q = (x[i] * kTwoOverPi + kRound) - kRound;
    const double r = ((x[i] - q * kPio2_1) - q * kPio2_2) - q * kPio2_3;
    const double z = r * r;
    const double sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    const double cr = 1.0 - (0.5 * z - z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
    const long k = static_cast<long>(q);
    const double a = (k & 1) ? cr : sr, b = (k & 1) ? sr : cr;
    s[i] = (k & 2) ? -a : a;
    c[i] = ((k + 1) & 2) ? -b : b;
  }
  for (int i = 0; i < n; ++i)
    if (!(std::fabs(x[i]) <= kReduced)) sincos(x[i], &s[i], &c[i]);  // and NaN: libm's NaN
}


namespace {
// atan2_plain: fdlibm's s_atan.c on |y/x| (the argument reduced by atan(0.5), atan(1), atan(1.5) or
// atan(inf); a polynomial of degree 11 in z = t^2, error below 1 ulp) and e_atan2.c's quadrants.
constexpr double kAtanHi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                               1.57079632679489655800e+00};
constexpr double kAtanLo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                               6.12323399573676603587e-17};
constexpr double kAT[11] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                            -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                            6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                            -3.65315727442169155270e-02, 1.62858201153657823623e-02};
constexpr double kPi = 3.1415926535897931160e+00, kPiLo = 1.2246467991473531772e-16;

double atan_nonnegative(double t) {  // t >= 0 or +inf
  int id = -1;
  if (t >= 0.4375) {
    if (t < 0.6875) id = 0, t = (2.0 * t - 1.0) / (2.0 + t);
    else if (t < 1.1875) id = 1, t = (t - 1.0) / (t + 1.0);
    else if (t < 2.4375) id = 2, t = (t - 1.5) / (1.0 + 1.5 * t);
    else id = 3, t = -1.0 / t;
  }
  const double z = t * t, w = z * z;
  const double s1 = z * (kAT[0] + w * (kAT[2] + w * (kAT[4] + w * (kAT[6] + w * (kAT[8] + w * kAT[10])))));
  const double s2 = w * (kAT[1] + w * (kAT[3] + w * (kAT[5] + w * (kAT[7] + w * kAT[9]))));
  if (id < 0) return t - t * (s1 + s2);
  return kAtanHi[id] - ((t * (s1 + s2) - kAtanLo[id]) - t);
}
}  // namespace

double atan2_plain(double y, double x) {
  if ((x == 0 && y == 0) || !std::isfinite(x) || !std::isfinite(y)) return std::atan2(y, x);
  const double z = atan_nonnegative(std::fabs(y) / std::fabs(x));  // |y| / 0 = inf: pi/2
  return std::copysign(std::signbit(x) ? kPi - (z - kPiLo) : z, y);
}

}  // namespace exitflow
