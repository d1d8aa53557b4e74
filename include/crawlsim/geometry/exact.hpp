// SPDX-License-Identifier: MIT
#pragma once

// CGAL's exact kernel. Include only from .cpp files and from the few geometry headers that
// need exact types: CGAL headers are heavy and must stay out of the widely included ones.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <stdexcept>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim::exact {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_2;
using Vector = Kernel::Vector_2;
using Line = Kernel::Line_2;

/// @brief A non-finite double reached an exact conversion (GMP would raise SIGFPE on it). Input
/// validation (io/limits.hpp) keeps every derived quantity finite, so this is an internal error.
class NonFiniteError : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

/// Throws NonFiniteError unless both values are finite.
void require_finite(double x, double y, const char* what);

/// Doubles are dyadic rationals: this conversion is exact; non-finite values throw NonFiniteError.
inline Point to_exact(const Vec2& p) {
  require_finite(p.x(), p.y(), "point");
  return Point(p.x(), p.y());
}
inline Vector to_exact_vector(const Vec2& v) {
  require_finite(v.x(), v.y(), "vector");
  return Vector(v.x(), v.y());
}
Vec2 to_double(const Point& p);
double to_double(const FT& x);

/// Intersection of two non-parallel lines, computed directly from their coefficients so that
/// the construction depth stays one (docs/model.md, "Performance notes").
Point intersect(const Line& l1, const Line& l2);

/// A rational number not smaller than the non-negative double `x` times (1 + rel) — used where
/// a conservative upper bound of an inexact quantity (a norm, a rotation error) is needed.
FT upper_bound(double x, double rel = 1e-12);
/// A rational number not larger than `x`, shrunk by `rel` relative (x ≥ 0).
FT lower_bound(double x, double rel = 1e-12);

/// The exact rational as a string "p/q" (for reports that must show exact values).
std::string to_rational_string(const FT& x);

}  // namespace crawlsim::exact
