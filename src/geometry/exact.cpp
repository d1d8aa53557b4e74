// SPDX-License-Identifier: MIT
#include "crawlsim/geometry/exact.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace crawlsim::exact {

void require_finite(double x, double y, const char* what) {
  if (!std::isfinite(x) || !std::isfinite(y))
    throw NonFiniteError(std::string("non-finite ") + what + " (" + std::to_string(x) + ", " + std::to_string(y) +
                         ") reached an exact conversion");
}

Vec2 to_double(const Point& p) { return Vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y())); }
double to_double(const FT& x) { return CGAL::to_double(x); }

Point intersect(const Line& l1, const Line& l2) {
  const FT det = l1.a() * l2.b() - l2.a() * l1.b();
  return Point((l1.b() * l2.c() - l2.b() * l1.c()) / det, (l2.a() * l1.c() - l1.a() * l2.c()) / det);
}

FT upper_bound(double x, double rel) {
  require_finite(x, rel, "bound");
  const double up = std::nextafter(x * (1.0 + rel), HUGE_VAL) + 1e-300;
  require_finite(up, 0.0, "bound");
  FT r(up);
  while (r < FT(x)) r = r * FT(2);
  return r;
}

FT lower_bound(double x, double rel) {
  require_finite(x, rel, "bound");
  double down = std::nextafter(x * (1.0 - rel), -HUGE_VAL);
  if (down < 0.0) down = 0.0;
  return FT(down);
}

std::string to_rational_string(const FT& x) {
  std::ostringstream os;
  os << CGAL::exact(x);
  return os.str();
}

}  // namespace crawlsim::exact
