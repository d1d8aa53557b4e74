// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/exact.hpp"

#include <cmath>
#include <sstream>

namespace crawlsim {

void require_finite(double x, double y, const char* what) {
  if (!std::isfinite(x) || !std::isfinite(y))
    throw NonFiniteError(std::string("non-finite ") + what + " (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") reached an exact conversion");
}

double round_to_settled(double x, int bits) {
  if (std::abs(x) < 0x1p-40) return 0.0;
  if (!std::isfinite(x)) return x;
  int e = 0;
  const double f = std::frexp(x, &e);
  return std::ldexp(std::nearbyint(std::ldexp(f, bits)), e - bits);
}

double settle(const filtered::FT& x, int bits) {
  const double lo = round_to_settled(x.inf(), bits), hi = round_to_settled(x.sup(), bits);
  if (lo != hi || !std::isfinite(lo)) throw UncertainDecision();
  return lo;
}

double settle(const exact::FT& x, int bits) {
  auto [lo, hi] = CGAL::to_interval(x);
  double a = round_to_settled(lo, bits), b = round_to_settled(hi, bits);
  if (a == b) return a;
  const auto& q = CGAL::exact(x);
  std::tie(lo, hi) = CGAL::to_interval(q);
  a = round_to_settled(lo, bits);
  b = round_to_settled(hi, bits);
  if (a == b) return a;
  const double boundary = a == 0.0 ? std::copysign(0x1p-40, b) : b == 0.0 ? std::copysign(0x1p-40, a) : 0.5 * (a + b);
  const auto cmp = CGAL::compare(q, decltype(q)(boundary));
  if (cmp == CGAL::SMALLER) return a;
  if (cmp == CGAL::LARGER) return b;
  return round_to_settled(boundary, bits);  // the boundary itself (|x| = 2^-40 is not flushed)
}

namespace exact {
Vec2 to_double(const Point& p) { return Vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y())); }
double to_double(const FT& x) { return CGAL::to_double(x); }

std::string to_rational_string(const FT& x) {
  std::ostringstream os;
  os << CGAL::exact(x);
  return os.str();
}
}  // namespace exact

}  // namespace crawlsim
