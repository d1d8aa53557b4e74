// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {

namespace {
/// An angle STEP up to this much [rad] above a full turn (360 deg converted to rad) is a full turn.
constexpr double kFullTurnSlack = 1e-12;

/// Decimal places of a number's spelling ("0.05" 2, "2.5e-3" 4, "10" 0), at most 20.
int decimals_of(const std::string& text) {
  const auto e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const auto dot = mantissa.find('.');
  const long places = dot == std::string::npos ? 0 : static_cast<long>(mantissa.size() - dot - 1);
  const long exponent = e == std::string::npos ? 0 : std::strtol(text.c_str() + e + 1, nullptr, 10);
  return static_cast<int>(std::clamp(places - exponent, 0L, 20L));
}

/// Whether direction x [rad] repeats one in `seen` (within kGridTolerance [rad], modulo a full turn); adds it if not.
bool repeats_direction(std::set<double>& seen, double x) {
  const double turn = 2.0 * kPi;
  double d = std::fmod(x, turn);
  if (d < 0.0) d += turn;
  const auto near = [&](double y) {
    const auto it = seen.lower_bound(y - kGridTolerance);
    return it != seen.end() && *it <= y + kGridTolerance;
  };
  if (near(d) || near(d - turn) || near(d + turn)) return true;
  seen.insert(d);
  return false;
}
}  // namespace

std::vector<double> Grid::values() const {
  std::vector<double> v;
  std::set<double> directions;
  for (long i = 0;; ++i) {
    double u = from;
    if (i > 0) {
      u = from + static_cast<double>(i) * step;
      if (decimals >= 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.*f", decimals, u);
        u = std::strtod(buf, nullptr);
      }
    }
    if (u > to + kGridTolerance * step) break;
    const double x = in_unit(u);
    if (!angles || !repeats_direction(directions, x)) v.push_back(x);
    if (i + 1 >= limits::kMaxGridValues) break;
  }
  return v;
}

Grid Grid::parse(const std::string& text, bool angles, const std::string& option) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  Grid g;
  g.angles = angles;
  const auto zero = [](const std::string& s) { return parse_number(s) == std::optional<double>(0.0); };
  const auto n_deg = std::count_if(parts.begin(), parts.end(), [](const std::string& s) { return has_degree_suffix(s); });
  const auto n_zero = std::count_if(parts.begin(), parts.end(), zero);
  g.degrees = angles && n_deg > 0 && n_deg + n_zero == static_cast<std::ptrdiff_t>(parts.size());
  const bool snap = !angles || g.degrees || n_deg == 0;
  const bool degrees = g.degrees;
  auto value = [&](const std::string& s) {
    const auto v = degrees ? parse_number(s.substr(0, s.size() - 3)) : angles ? parse_angle(s) : parse_number(s);
    if (!v || !std::isfinite(g.in_unit(*v))) throw UsageError("--" + option + ": '" + s + "' is not a number" + (angles ? " or angle" : ""));
    return *v;
  };
  auto bounded = [&](double v) {
    if (angles && std::abs(g.in_unit(v)) > limits::kMaxAngle)
      throw UsageError("--" + option + ": angles must be " + limits::range_text(-360, 360) + " deg");
    return v;
  };
  if (parts.size() == 1) {
    g.from = g.to = bounded(value(parts[0]));
    g.step = 1.0;
    return g;
  }
  if (parts.size() != 3) throw UsageError("--" + option + ": expected FROM:TO:STEP, got '" + text + "'");
  g.from = bounded(value(parts[0]));
  g.to = bounded(value(parts[1]));
  g.step = value(parts[2]);
  const auto spelling = [&](const std::string& p) { return degrees ? p.substr(0, p.size() - 3) : p; };
  if (snap) g.decimals = std::max(decimals_of(spelling(parts[0])), decimals_of(spelling(parts[2])));
  if (!(g.step > 0.0)) throw UsageError("--" + option + ": STEP must be positive");
  if (angles && g.in_unit(g.step) > 2.0 * kPi + kFullTurnSlack) throw UsageError("--" + option + ": STEP must be at most 360 deg");
  if (g.to < g.from) throw UsageError("--" + option + ": TO must not be below FROM");
  if (!((g.to - g.from) / g.step < static_cast<double>(limits::kMaxGridValues)))
    throw UsageError("--" + option + ": more than " + std::to_string(limits::kMaxGridValues) + " grid values");
  return g;
}

}  // namespace crawlsim
