// SPDX-License-Identifier: MIT
// The filtered kernel's number type against exact rationals: every result encloses the exact
// value, every comparison it decides is the exact one, and settled doubles agree bit for bit.
#include <catch2/catch.hpp>

#include <random>

#include "crawlsim/geometry/exact.hpp"

using namespace crawlsim;
using Fd = CertifiedDouble;
using Ex = exact::FT;

namespace {
/// x ∈ [inf, sup] of f, decided with exact rationals.
bool encloses(const Fd& f, const Ex& x) { return Ex(f.inf()) <= x && x <= Ex(f.sup()); }

/// Random doubles over many magnitudes (coordinates, margins, products of them).
double draw(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp(-30, 10);
  return std::ldexp(mant(rng), exp(rng));
}

std::array<double, 6> draw6(std::mt19937_64& rng) {
  std::array<double, 6> v;
  for (double& x : v) x = draw(rng);
  return v;
}

/// One random expression of the shapes the geometry evaluates (line values, intersections).
template <class FT>
FT expression(int kind, const std::array<double, 6>& v) {
  const FT a(v[0]), b(v[1]), c(v[2]), d(v[3]), e(v[4]), f(v[5]);
  switch (kind) {
    case 0: return a * b - c * d;
    case 1: return (a * b - c * d) / (e + f + FT(3));
    case 2: return (a - b) * (c - d) + e * f;
    case 3: return ((a * d - b * c) * e - f) / (a * a + b * b + FT(1));
    default: return a + b + c + d - e - f;
  }
}
}  // namespace

TEST_CASE("certified doubles enclose the exact value of random expressions", "[certified]") {
  std::mt19937_64 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::array<double, 6> v = draw6(rng);
    const int kind = trial % 5;
    Fd f;
    try {
      f = expression<Fd>(kind, v);
    } catch (const UncertainDecision&) {
      continue;  // a divisor whose sign is undecided: refused, never guessed
    }
    const Ex x = expression<Ex>(kind, v);
    INFO("kind " << kind << " trial " << trial);
    CHECK(encloses(f, x));
    ++checked;
  }
  CHECK(checked > 3900);
}

TEST_CASE("a certified comparison is the exact one, and a near tie is refused", "[certified]") {
  std::mt19937_64 rng(12);
  int decided = 0, refused = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::array<double, 6> v = draw6(rng);
    // The second operand equals the first up to a tiny or exactly zero perturbation.
    std::array<double, 6> w = v;
    const double eps = trial % 3 == 0 ? 0.0 : std::ldexp(1.0, -20 - trial % 40);
    w[4] = v[4] + eps;
    const int kind = trial % 5;
    try {
      const int c = compare(expression<Fd>(kind, v), expression<Fd>(kind, w));
      const Ex x = expression<Ex>(kind, v), y = expression<Ex>(kind, w);
      CHECK(c == (x < y ? -1 : x > y ? 1 : 0));
      ++decided;
    } catch (const UncertainDecision&) {
      ++refused;
    }
  }
  CHECK(decided > 1000);
  CHECK(refused > 1000);  // exact ties of computed values cannot be certified: they must be refused
}

TEST_CASE("exact zeros stay exact: 0 times anything and x minus x", "[certified]") {
  const Fd third = Fd(1) / Fd(3);
  CHECK(third.radius() > 0.0);
  const Fd zero = Fd(0.25) - Fd(0.25);
  CHECK(compare(zero * third, Fd(0)) == 0);
  CHECK(compare(Fd(0) * third + Fd(0) * third, Fd(0)) == 0);
  CHECK_THROWS_AS(compare(third * Fd(3), Fd(1)), UncertainDecision);
  CHECK(compare(third, Fd(0.3)) > 0);
}

TEST_CASE("settled doubles of both kernels agree bit for bit", "[certified]") {
  std::mt19937_64 rng(13);
  int agreed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::array<double, 6> v = draw6(rng);
    const int kind = trial % 5;
    try {
      const double f = settle(expression<Fd>(kind, v));
      CHECK(f == settle(expression<Ex>(kind, v)));
      ++agreed;
    } catch (const UncertainDecision&) {
    }
  }
  CHECK(agreed > 3900);
  // A value zero by symmetry settles to 0 without an exact evaluation; the flush boundary is 2^-40.
  CHECK(settle(Fd(0.1) * Fd(0.3) - Fd(0.3) * Fd(0.1)) == 0.0);
  CHECK(settle(Ex(std::ldexp(1.0, -40))) == std::ldexp(1.0, -40));
  CHECK(settle(Ex(std::ldexp(1.0, -40)) - Ex(std::ldexp(1.0, -90))) == 0.0);
  CHECK(settle(Ex(1) / Ex(3)) == std::ldexp(std::nearbyint(std::ldexp(1.0 / 3.0, 33)), -33));
}

TEST_CASE("min_of and max_of enclose the exact extremum without deciding", "[certified]") {
  const Fd a = Fd(1) / Fd(3), b = Fd(2) / Fd(6);  // equal exact values, overlapping enclosures
  const Fd lo = min_of(a, b), hi = max_of(a, b);
  CHECK(encloses(lo, Ex(1) / Ex(3)));
  CHECK(encloses(hi, Ex(1) / Ex(3)));
  CHECK(compare(min_of(Fd(1), Fd(2)), Fd(1)) == 0);
}
