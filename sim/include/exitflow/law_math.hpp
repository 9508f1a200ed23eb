// The arithmetic a contact law's force is written in, once for every path (HOOMD-blue's pair
// evaluators are the model: one template over the value type). The force is a template over a tag D
// and a value type V:
//   D = Scalar, V = double              the scalar loops (contacts_scalar.cpp), one pair;
//   D, V = the vector kernels' own      contacts_simd.cpp, one pair per lane of a vector.
// The law writes +, -, *, / and <, > on V and calls only the functions below; the vector kernels give
// the same names for their lanes (found by argument-dependent lookup), doing per lane what these do,
// in the same order: the same bits on every path (tests/test_simd.cpp).
//
// The force must be `[[gnu::always_inline]] inline`: the vector kernels are compiled once per
// instruction set and a law's header is not, so its force can use them only once inlined into them.
#pragma once

#include <cmath>

namespace exitflow {

struct Scalar {};  // the tag of the scalar loops
inline double Set(Scalar, double x) { return x; }  // x as a value of the tag's type (every lane)
inline double Neg(double x) { return -x; }
inline double Abs(double x) { return std::abs(x); }
inline double Sqrt(double x) { return std::sqrt(x); }  // correctly rounded, as the vectors' Sqrt
inline double CopySign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
// mask ? yes : no (per lane for vectors; both are computed there).
inline double IfThenElse(bool mask, double yes, double no) { return mask ? yes : no; }

// std::max(0.0, v) exactly: (0 < v) ? v : 0, NaN included.
template <class D, class V>
[[gnu::always_inline]] inline V Max0(D d, V v) {
  const V zero = Set(d, 0.0);
  return IfThenElse(zero < v, v, zero);
}

// The Cundall-Strack tangential spring of a touching pair (laws/spring_dashpot.hpp, hertz_mindlin.hpp):
// xi advanced by v_t dt, its force -stiffness xi, and when that exceeds the Coulomb limit (sliding)
// the force is the limit and xi is cut back to where the spring gives it. Returns the spring's force.
template <class D, class V>
[[gnu::always_inline]] inline V CoulombSpring(D d, V stiffness, V vt, double dt, V limit, V& xi) {
  xi = xi + vt * Set(d, dt);
  const V fe = Neg(stiffness) * xi;
  const auto slip = Abs(fe) > limit;
  const V capped = CopySign(limit, fe);
  xi = IfThenElse(slip, Neg(capped) / stiffness, xi);
  return IfThenElse(slip, capped, fe);
}

}  // namespace exitflow
