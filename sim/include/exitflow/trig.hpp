// The engine's trigonometry in the step (the stadia's axes, the pedestrians' facing): the same bits on
// every x86-64. glibc picks its sin, cos and atan2 by the CPU, a variant with fused multiply-adds where the
// CPU has FMA and AVX2 and one without elsewhere, and the two differ in the last bit for some arguments;
// these are plain double arithmetic (no fused multiply-add: -ffp-contract=off, CMakeLists.txt), so a
// trajectory that uses only them is the same on any x86-64 (tests/test_pinned.cpp).
#pragma once

namespace exitflow {

// s[i] = sin x[i], c[i] = cos x[i] for n angles (rad): within 3 ulp of the exact values for |x| <= 4e5 rad,
// libm's beyond (tests/test_geometry.cpp).
void sin_cos(int n, const double* x, double* s, double* c);

// atan2(y, x) (rad, in [-pi, pi]): within 2 ulp of the exact value for finite (y, x) not both zero; libm's
// for zeros, infinities and NaN (exact constants in every variant).
double atan2_plain(double y, double x);

}  // namespace exitflow
