// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <stdexcept>

namespace crawlsim {

/// @brief A comparison or rounding the filtered kernel cannot certify: the caller recomputes
/// the whole decision with the exact kernel (docs/performance.md).
class UncertainDecision : public std::runtime_error {
 public:
  UncertainDecision() : std::runtime_error("undecidable in the filtered kernel") {}
};

/// @brief A double m with a certified error radius r: the exact value of the quantity lies in
/// [m − r, m + r]. Arithmetic runs in round-to-nearest double precision and bounds its own
/// rounding (unit roundoff u = 2⁻⁵³) — no change of the FPU rounding mode, so it mixes freely
/// with ordinary double code. Every bound below is the textbook first-order bound plus the
/// rounding of its own evaluation (≤ 7 roundings, covered by the factor 1 + 2⁻⁴⁹) and an
/// absolute 2⁻¹⁰⁶⁰ for underflow. Operations on two exact doubles carry their exact rounding
/// error (TwoSum, and an FMA for products), so an exact result stays exact (radius 0): zero
/// coefficients, differences of coordinates and sums of settled values decide their comparisons
/// and settle without the exact kernel. A comparison is certain when the difference of the midpoints
/// exceeds the combined radius; otherwise it throws UncertainDecision.
class CertifiedDouble {
 public:
  CertifiedDouble() = default;
  CertifiedDouble(double x) : m_(x), r_(0.0) {}  // NOLINT: exact conversion, like a number type
  CertifiedDouble(int x) : m_(x), r_(0.0) {}     // NOLINT
  static CertifiedDouble with_radius(double m, double r) { return CertifiedDouble(m, r); }

  double mid() const { return m_; }
  double radius() const { return r_; }
  /// Certified lower and upper bounds of the exact value.
  double inf() const { return r_ == 0.0 ? m_ : std::nextafter(m_ - r_, -HUGE_VAL); }
  double sup() const { return r_ == 0.0 ? m_ : std::nextafter(m_ + r_, HUGE_VAL); }

  friend CertifiedDouble operator+(const CertifiedDouble& a, const CertifiedDouble& b) {
    const double m = a.m_ + b.m_;
    if (a.r_ == 0.0 && b.r_ == 0.0) return {m, std::abs(two_sum_error(a.m_, b.m_, m))};
    return {m, bound(a.r_ + b.r_ + kU * std::abs(m))};
  }
  friend CertifiedDouble operator-(const CertifiedDouble& a, const CertifiedDouble& b) { return a + (-b); }
  friend CertifiedDouble operator*(const CertifiedDouble& a, const CertifiedDouble& b) {
    if (a.exact_zero() || b.exact_zero()) return {};
    const double m = a.m_ * b.m_;
    if (a.r_ == 0.0 && b.r_ == 0.0)
      return {m, std::abs(std::fma(a.m_, b.m_, -m)) + (std::abs(m) < 0x1p-960 ? kTiny : 0.0)};
    return {m, bound(std::abs(a.m_) * b.r_ + std::abs(b.m_) * a.r_ + a.r_ * b.r_ + kU * std::abs(m)) + kTiny};
  }
  friend CertifiedDouble operator/(const CertifiedDouble& a, const CertifiedDouble& b) {
    const double gap = std::abs(b.m_) - b.r_ * (1.0 + 4 * kU);
    if (!(gap > 0.0)) throw UncertainDecision();
    if (a.exact_zero()) return {};
    const double m = a.m_ / b.m_;
    const double q = std::abs(m) * (1.0 + 4 * kU);
    return {m, bound((a.r_ + q * b.r_) / (gap * (1.0 - 4 * kU)) + kU * std::abs(m)) + kTiny};
  }
  CertifiedDouble operator-() const { return {-m_, r_}; }
  CertifiedDouble& operator+=(const CertifiedDouble& o) { return *this = *this + o; }
  CertifiedDouble& operator-=(const CertifiedDouble& o) { return *this = *this - o; }
  CertifiedDouble& operator*=(const CertifiedDouble& o) { return *this = *this * o; }

  /// −1, 0 or +1 for a < b, a = b, a > b; throws UncertainDecision when the enclosures overlap
  /// (0 only for two exact, equal doubles).
  friend int compare(const CertifiedDouble& a, const CertifiedDouble& b) {
    const int c = order(a, b);
    if (c == 0 && (a.r_ != 0.0 || b.r_ != 0.0)) throw UncertainDecision();
    return c;
  }
  friend bool operator<(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) < 0; }
  friend bool operator>(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) > 0; }
  friend bool operator<=(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) <= 0; }
  friend bool operator>=(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) >= 0; }
  friend bool operator==(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) == 0; }
  friend bool operator!=(const CertifiedDouble& a, const CertifiedDouble& b) { return compare(a, b) != 0; }

  /// The enclosure of min(a, b) / max(a, b): a value, not a decision (never throws).
  friend CertifiedDouble min_of(const CertifiedDouble& a, const CertifiedDouble& b) {
    const int c = order(a, b);
    if (c != 0) return c < 0 ? a : b;
    return hull(std::fmin(a.m_ - a.r_, b.m_ - b.r_), std::fmin(a.m_ + a.r_, b.m_ + b.r_));
  }
  friend CertifiedDouble max_of(const CertifiedDouble& a, const CertifiedDouble& b) {
    const int c = order(a, b);
    if (c != 0) return c > 0 ? a : b;
    return hull(std::fmax(a.m_ - a.r_, b.m_ - b.r_), std::fmax(a.m_ + a.r_, b.m_ + b.r_));
  }

 private:
  static constexpr double kU = 0x1p-53;
  CertifiedDouble(double m, double r) : m_(m), r_(r) {}
  static constexpr double kTiny = 0x1p-1060;
  /// Knuth's TwoSum: the exact rounding error of m = fl(a + b) (round to nearest, no overflow).
  static double two_sum_error(double a, double b, double m) {
    const double bb = m - a;
    return (a - (m - bb)) + (b - bb);
  }
  bool exact_zero() const { return m_ == 0.0 && r_ == 0.0; }
  static double bound(double r) { return r > 0.0 ? r * (1.0 + 0x1p-49) + kTiny : 0.0; }
  /// compare() that answers 0 instead of throwing when undecided (or exactly equal).
  static int order(const CertifiedDouble& a, const CertifiedDouble& b) {
    const double d = a.m_ - b.m_;
    if (a.r_ == 0.0 && b.r_ == 0.0) return d > 0.0 ? 1 : d < 0.0 ? -1 : 0;
    const double e = bound(a.r_ + b.r_ + kU * std::abs(d));
    return d > e ? 1 : d < -e ? -1 : 0;
  }
  /// An enclosure of [lo, hi], lo and hi computed (each within one rounding) from bounds.
  static CertifiedDouble hull(double lo, double hi) {
    const double m = 0.5 * (lo + hi);
    return {m, bound(0.5 * (hi - lo) + 2 * kU * (std::abs(lo) + std::abs(hi)) + kU * std::abs(m))};
  }

  double m_ = 0.0;
  double r_ = 0.0;
};

}  // namespace crawlsim
