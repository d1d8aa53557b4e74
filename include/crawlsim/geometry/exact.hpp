// SPDX-License-Identifier: MIT
#pragma once

// The two number types the geometry is instantiated for. Include only from .cpp files and from
// the few geometry headers that need them: CGAL headers are heavy and must stay out of the
// widely included ones.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "crawlsim/core/leg_id.hpp"
#include "crawlsim/geometry/certified_double.hpp"
#include "crawlsim/geometry/kernel.hpp"

namespace crawlsim {

/// @brief A non-finite double reached an exact conversion (GMP would raise SIGFPE on it). Input
/// validation (io/limits.hpp) keeps every derived quantity finite, so this is an internal error.
class NonFiniteError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// Throws NonFiniteError unless both values are finite.
void require_finite(double x, double y, const char* what);

namespace exact {
/// The reference kernel: exact rationals (CGAL's lazy exact number type).
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = BasicPoint<FT>;
using Vector = BasicVector<FT>;
using Line = BasicLine<FT>;
using crawlsim::NonFiniteError;
}  // namespace exact

namespace filtered {
/// @brief The fast kernel: every quantity is a double with a certified error radius
/// (geometry/certified_double.hpp). A comparison it cannot decide throws UncertainDecision; the
/// gait generator then recomputes that decision with the exact kernel. Every comparison that
/// does decide gives the exact kernel's answer, so both kernels take the same branches.
using FT = CertifiedDouble;
using Point = BasicPoint<FT>;
using Vector = BasicVector<FT>;
using Line = BasicLine<FT>;
}  // namespace filtered

/// min and max as values, not decisions: the filtered kernel's min_of/max_of (certified_double.hpp)
/// enclose the exact minimum without a comparison, so exactly equal values never make it give up.
inline const exact::FT& min_of(const exact::FT& a, const exact::FT& b) { return b < a ? b : a; }
inline const exact::FT& max_of(const exact::FT& a, const exact::FT& b) { return a < b ? b : a; }

/// Doubles are dyadic rationals: this conversion is exact; non-finite values throw NonFiniteError.
template <class FT>
BasicPoint<FT> point_of(const Vec2& p) {
  require_finite(p.x(), p.y(), "point");
  return {FT(p.x()), FT(p.y())};
}
template <class FT>
BasicVector<FT> vector_of(const Vec2& v) {
  require_finite(v.x(), v.y(), "vector");
  return {FT(v.x()), FT(v.y())};
}

/// @brief The double of an exact quantity used for further work or output: x rounded to 32
/// significant bits (relative error ≤ 2⁻³², ties to even), and 0 when |x| < 2⁻⁴⁰ (≈ 9e-13), so
/// that a quantity that is zero by symmetry settles without an exact evaluation. It is a function of the exact value
/// alone, so both kernels agree on it bit for bit: the exact kernel decides a value within one
/// double of a rounding boundary by an exact comparison; the filtered kernel throws
/// UncertainDecision when its interval straddles one (docs/performance.md, "Settled doubles").
/// `bits` < 32 gives a coarser grid for a quantity known only to a few more digits (a radius
/// after cancellation), so that the filtered kernel rarely needs the exact one to round it.
double settle(const exact::FT& x, int bits = 32);
double settle(const filtered::FT& x, int bits = 32);
template <class FT>
Vec2 settle(const BasicPoint<FT>& p) {
  return Vec2(settle(p.x()), settle(p.y()));
}
/// Rounding of a double to `bits` significant bits, |x| < 2⁻⁴⁰ to 0 (what settle() applies to
/// the exact value).
double round_to_settled(double x, int bits = 32);

/// upper_bound's relative margin unless told: far above a double's rounding (~1e-16), far below
/// any length the gait resolves.
inline constexpr double kUpperBoundMargin = 1e-12;

/// A number not smaller than the non-negative double `x` times (1 + rel) — used where a
/// conservative upper bound of an inexact quantity (a norm, a rotation error) is needed.
template <class FT>
FT upper_bound(double x, double rel = kUpperBoundMargin) {
  require_finite(x, rel, "bound");
  const double up = std::nextafter(x * (1.0 + rel), HUGE_VAL) + 1e-300;
  require_finite(up, 0.0, "bound");
  double r = up;
  while (r < x) r *= 2.0;
  return FT(r);
}

namespace exact {
inline Point to_exact(const Vec2& p) { return point_of<FT>(p); }
inline Vector to_exact_vector(const Vec2& v) { return vector_of<FT>(v); }
/// Nearest-ish doubles, for drawings and reports only (decisions use settle()).
Vec2 to_double(const Point& p);
double to_double(const FT& x);
inline FT upper_bound(double x, double rel = kUpperBoundMargin) { return crawlsim::upper_bound<FT>(x, rel); }
/// The exact rational as a string "p/q" (for reports that must show exact values).
std::string to_rational_string(const FT& x);
}  // namespace exact

}  // namespace crawlsim
