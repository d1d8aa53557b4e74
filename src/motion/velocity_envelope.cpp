// SPDX-License-Identifier: MIT
#include "crawlsim/motion/velocity_envelope.hpp"

#include <algorithm>
#include <cmath>

#include "crawlsim/core/angle.hpp"

namespace crawlsim {

namespace {

double lerp(double a, double b, double t) { return t <= 0.0 ? a : t >= 1.0 ? b : a + t * (b - a); }

double curvature_lookup(const std::vector<double>& c, double k) {
  if ((k < 0.0 && c.front() >= 0.0) || (k > 0.0 && c.back() <= 0.0)) k = -k;
  return std::clamp(k, c.front(), c.back());
}

double row_speed(const std::vector<double>& c, const std::vector<double>& v, double k) {
  const auto it = std::upper_bound(c.begin(), c.end(), k);
  if (it == c.begin()) return v.front();
  if (it == c.end()) return v.back();
  const std::size_t j = static_cast<std::size_t>(it - c.begin());
  return lerp(v[j - 1], v[j], (k - c[j - 1]) / (c[j] - c[j - 1]));
}

}  // namespace

double normalized_degrees(double deg) {
  double a = std::fmod(deg, 360.0);
  if (a < 0.0) a += 360.0;
  return a >= 360.0 ? 0.0 : a;
}

double EnvelopeTable::speed_at(double crab_angle, double curvature) const {
  const double k = curvature_lookup(curvatures, curvature);
  const std::size_t n = crab_angles_deg.size();
  if (n == 1) return row_speed(curvatures, speeds[0], k);
  const double a = normalized_degrees(crab_angle * 180.0 / kPi);
  const auto it = std::upper_bound(crab_angles_deg.begin(), crab_angles_deg.end(), a);
  const std::size_t hi = it == crab_angles_deg.end() ? 0 : static_cast<std::size_t>(it - crab_angles_deg.begin());
  const std::size_t lo = hi == 0 ? n - 1 : hi - 1;
  const double a_lo = lo < hi ? crab_angles_deg[lo] : crab_angles_deg[lo] - (a < crab_angles_deg[0] ? 360.0 : 0.0);
  const double a_hi = lo < hi ? crab_angles_deg[hi] : crab_angles_deg[hi] + (a < crab_angles_deg[0] ? 0.0 : 360.0);
  return lerp(row_speed(curvatures, speeds[lo], k), row_speed(curvatures, speeds[hi], k), (a - a_lo) / (a_hi - a_lo));
}

double EnvelopeTable::min_speed_between(double from, double to, double curvature) const {
  const double k = curvature_lookup(curvatures, curvature);
  const double span = std::abs(to - from) * 180.0 / kPi;
  const double start = normalized_degrees(std::min(from, to) * 180.0 / kPi);
  double v = std::min(speed_at(from, curvature), speed_at(to, curvature));
  for (std::size_t i = 0; i < crab_angles_deg.size(); ++i)
    if (span >= 360.0 || normalized_degrees(crab_angles_deg[i] - start) <= span)
      v = std::min(v, row_speed(curvatures, speeds[i], k));
  return v;
}

const EnvelopeTable* VelocityEnvelope::table_for(const std::string& gait) const {
  for (const EnvelopeTable& t : tables)
    if (t.gait == gait) return &t;
  return nullptr;
}

}  // namespace crawlsim
