// SPDX-License-Identifier: MIT
#pragma once

#include <utility>

namespace crawlsim {

/// @brief A 2-D vector over a number type FT (exact rationals or certified intervals). The
/// geometry of the gait generator is written once over FT, CGAL-traits style, and instantiated
/// for both kernels (geometry/number_types.hpp): `exact` and `filtered`.
template <class FT>
class BasicVector {
 public:
  BasicVector() = default;
  BasicVector(FT x, FT y) : x_(std::move(x)), y_(std::move(y)) {}
  const FT& x() const { return x_; }
  const FT& y() const { return y_; }
  BasicVector operator+(const BasicVector& o) const { return {x_ + o.x_, y_ + o.y_}; }
  BasicVector operator-(const BasicVector& o) const { return {x_ - o.x_, y_ - o.y_}; }
  BasicVector operator-() const { return {-x_, -y_}; }
  BasicVector operator*(const FT& k) const { return {x_ * k, y_ * k}; }
  /// Dot product (CGAL's convention for `Vector * Vector`).
  FT operator*(const BasicVector& o) const { return x_ * o.x_ + y_ * o.y_; }
  FT squared_length() const { return x_ * x_ + y_ * y_; }

 private:
  FT x_{0}, y_{0};
};

/// @brief A 2-D point over FT.
template <class FT>
class BasicPoint {
 public:
  BasicPoint() = default;
  BasicPoint(FT x, FT y) : x_(std::move(x)), y_(std::move(y)) {}
  const FT& x() const { return x_; }
  const FT& y() const { return y_; }
  BasicVector<FT> operator-(const BasicPoint& o) const { return {x_ - o.x_, y_ - o.y_}; }
  BasicPoint operator+(const BasicVector<FT>& v) const { return {x_ + v.x(), y_ + v.y()}; }
  BasicPoint operator-(const BasicVector<FT>& v) const { return {x_ - v.x(), y_ - v.y()}; }

 private:
  FT x_{0}, y_{0};
};

/// Sign of x: −1, 0 or +1. For the filtered kernel an undecidable sign throws (the caller then
/// falls back to the exact kernel).
template <class FT>
int sign_of(const FT& x) {
  if (x > 0) return 1;
  if (x < 0) return -1;
  return 0;
}

/// @brief The oriented line a·x + b·y + c = 0; its positive side (a·x + b·y + c > 0) is on the
/// left of its direction (b, −a).
template <class FT>
class BasicLine {
 public:
  BasicLine() = default;
  BasicLine(FT a, FT b, FT c) : a_(std::move(a)), b_(std::move(b)), c_(std::move(c)) {}
  /// Through p and q, directed from p to q.
  BasicLine(const BasicPoint<FT>& p, const BasicPoint<FT>& q)
      : a_(p.y() - q.y()), b_(q.x() - p.x()), c_(p.x() * q.y() - p.y() * q.x()) {}
  /// Through p, directed along d.
  BasicLine(const BasicPoint<FT>& p, const BasicVector<FT>& d)
      : a_(-d.y()), b_(d.x()), c_(p.x() * d.y() - p.y() * d.x()) {}
  const FT& a() const { return a_; }
  const FT& b() const { return b_; }
  const FT& c() const { return c_; }
  FT value(const BasicPoint<FT>& p) const { return a_ * p.x() + b_ * p.y() + c_; }
  /// +1 on the positive (left) side, 0 on the line, −1 on the right.
  int side(const BasicPoint<FT>& p) const { return sign_of(value(p)); }

 private:
  FT a_{0}, b_{0}, c_{0};
};

/// Sign of the cross product u × w: +1 for a left turn from u to w.
template <class FT>
int orientation(const BasicVector<FT>& u, const BasicVector<FT>& w) {
  return sign_of(u.x() * w.y() - u.y() * w.x());
}

/// Intersection of two non-parallel lines, from their coefficients (construction depth one).
template <class FT>
BasicPoint<FT> intersect(const BasicLine<FT>& l1, const BasicLine<FT>& l2) {
  const FT det = l1.a() * l2.b() - l2.a() * l1.b();
  return {(l1.b() * l2.c() - l2.b() * l1.c()) / det, (l2.a() * l1.c() - l1.a() * l2.c()) / det};
}

}  // namespace crawlsim
