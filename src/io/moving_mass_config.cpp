// SPDX-License-Identifier: MIT
#include "crawlsim/io/moving_mass_config.hpp"

#include "crawlsim/core/errors.hpp"

namespace crawlsim {

namespace {
/// ω·T above which the zero-order-held impedance loop is refused (it is stable to ω·T ≈ 1).
constexpr double kMaxControllerStep = 0.5;
constexpr double kMaxDampingStep = 1.0;
}  // namespace

void read_moving_mass(const JsonNode& root, RobotModel& r) {
  if (root.has("moving_mass")) {
    const JsonNode m = root.at("moving_mass");
    m.allow_only({"mass", "yaw_inertia", "damping", "yaw_damping"});
    if (m.has("mass")) r.moving_mass.mass_kg = m.number_in("mass", 1e-6, 1e6);
    if (m.has("yaw_inertia")) r.moving_mass.yaw_inertia_kgm2 = m.number_in("yaw_inertia", 1e-9, 1e6);
    r.moving_mass.damping_Ns_per_m = m.number_in_or("damping", r.moving_mass.damping_Ns_per_m, 0.0, 1e6);
    r.moving_mass.yaw_damping_Nms_per_rad = m.number_in_or("yaw_damping", r.moving_mass.yaw_damping_Nms_per_rad, 0.0, 1e6);
  }
  if (root.has("controller")) {
    const JsonNode c = root.at("controller");
    c.allow_only({"natural_frequency", "damping_ratio", "max_acceleration", "max_yaw_acceleration", "period"});
    ImpedanceParams& p = r.controller;
    p.natural_frequency_rad_s = c.number_in_or("natural_frequency", p.natural_frequency_rad_s, 0.1, 100.0);
    p.damping_ratio = c.number_in_or("damping_ratio", p.damping_ratio, 0.05, 10.0);
    p.max_acceleration_mps2 = c.number_in_or("max_acceleration", p.max_acceleration_mps2, 0.01, 100.0);
    p.max_yaw_acceleration_rad_s2 = c.number_in_or("max_yaw_acceleration", p.max_yaw_acceleration_rad_s2, 0.01, 1000.0);
    p.period_s = c.number_in_or("period", p.period_s, 1e-4, 1.0);
    if (p.natural_frequency_rad_s * p.period_s > kMaxControllerStep)
      throw ConfigError(c.file(), c.pointer() + (c.has("period") ? "/period" : "/natural_frequency"),
                        "natural_frequency × period must be at most 0.5: the force is held for one period, and a "
                        "stiffer loop sampled this slowly oscillates or diverges");
    if (2.0 * p.damping_ratio * p.natural_frequency_rad_s * p.period_s > kMaxDampingStep)
      throw ConfigError(c.file(), c.pointer() + (c.has("damping_ratio") ? "/damping_ratio" : "/period"),
                        "2 × damping_ratio × natural_frequency × period must be at most 1: the damper's force is held "
                        "for one period, and a stronger one sampled this slowly overshoots the velocity it damps");
  }
  if (!(r.moving_mass_yaw_inertia() > 0.0))
    throw ConfigError(root.file(), root.pointer() + "/moving_mass/yaw_inertia",
                      "missing: the legs' pivots are at the CoM, so the default yaw inertia would be 0; give it");
}

}  // namespace crawlsim
