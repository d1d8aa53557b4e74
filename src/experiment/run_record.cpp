// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/run_record.hpp"

#include <algorithm>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {

nlohmann::json RunRecord::to_json() const {
  nlohmann::json j{{"id", id},           {"success", success},     {"end_time", end_time},   {"reason", reason},
                   {"leg", leg},         {"transfers", transfers}, {"distance", distance}, {"min_margin", min_margin}};
  if (actuators)
    j["actuators"] = {{"forces", actuators->forces},
                      {"joints", actuators->joints},
                      {"peak_normal_force_N", actuators->peak_normal_force_N},
                      {"max_friction_coefficient", actuators->max_friction_coefficient},
                      {"peak_torque_Nm", actuators->peak_torque_Nm},
                      {"peak_joint_speed_rad_s", actuators->peak_joint_speed_rad_s},
                      {"peak_power_W", actuators->peak_power_W},
                      {"limit_excursions", actuators->limit_excursions}};
  if (!spec.empty()) j["spec"] = spec;
  if (!kernel.empty()) {
    j["kernel"] = kernel;
    j["kernel_decisions"] = kernel_decisions;
    j["kernel_fallbacks"] = kernel_fallbacks;
  }
  return j;
}

nlohmann::json kernel_summary(const std::vector<RunRecord>& records) {
  nlohmann::json out = nlohmann::json::object();
  for (const RunRecord& r : records) {
    const std::string k = r.kernel.empty() ? "unrecorded" : r.kernel;
    nlohmann::json& e = out[k];
    if (e.is_null()) e = {{"runs", 0}, {"decisions", 0}, {"fallbacks", 0}};
    e["runs"] = e["runs"].get<long>() + 1;
    e["decisions"] = e["decisions"].get<long>() + r.kernel_decisions;
    e["fallbacks"] = e["fallbacks"].get<long>() + r.kernel_fallbacks;
  }
  return out;
}

std::optional<RunRecord> RunRecord::from_line(const std::string& line) {
  try {
    const nlohmann::json j = parse_json_text(line, "checkpoint");
    const JsonNode n(j, "checkpoint", "");
    RunRecord r;
    r.id = n.at("id").as_integer_in(0, static_cast<int>(limits::kMaxGridRuns));
    const JsonNode ok = n.at("success");
    if (!ok.raw().is_boolean()) ok.fail("expected true or false");
    r.success = ok.raw().get<bool>();
    r.end_time = n.number_in("end_time", 0.0, limits::kMaxDuration);
    r.reason = n.string("reason");
    if (r.reason.size() > 200 || std::any_of(r.reason.begin(), r.reason.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x20; }))
      n.at("reason").fail("expected a one-line failure reason of at most 200 characters");
    r.leg = n.one_of("leg", {"", "LF", "RF", "RR", "LR"});
    if (r.success && !(r.reason.empty() && r.leg.empty())) n.at("reason").fail("a successful run has no failure reason or leg");
    if (!r.success && r.reason.empty()) n.at("reason").fail("a failed run names its failure reason");
    r.transfers = n.at("transfers").as_integer_in(0, 1 << 30);
    r.distance = n.number_in("distance", 0.0, limits::kMaxSpeed * limits::kMaxDuration);
    r.min_margin = n.number_in("min_margin", -limits::kMaxWorldCoordinate, limits::kMaxWorldCoordinate);
    if (j.contains("actuators")) {
      const JsonNode a = n.at("actuators");
      const auto flag = [&](const char* key) {
        const JsonNode f = a.at(key);
        if (!f.raw().is_boolean()) f.fail("expected true or false");
        return f.raw().get<bool>();
      };
      const double big = 1e12;
      ActuatorEnvelope e;
      e.forces = flag("forces");
      e.joints = flag("joints");
      e.peak_normal_force_N = a.number_in("peak_normal_force_N", 0.0, big);
      e.max_friction_coefficient = a.number_in("max_friction_coefficient", 0.0, big);
      const JsonNode tau = a.at("peak_torque_Nm");
      if (tau.array_size() > static_cast<std::size_t>(limits::kMaxJointNames))
        tau.fail("expected at most " + std::to_string(limits::kMaxJointNames) + " numbers");
      for (std::size_t i = 0; i < tau.array_size(); ++i) e.peak_torque_Nm.push_back(tau.at(i).as_number_in(0.0, big));
      e.peak_joint_speed_rad_s = a.number_in("peak_joint_speed_rad_s", 0.0, big);
      e.peak_power_W = a.number_in("peak_power_W", 0.0, big);
      e.limit_excursions = a.at("limit_excursions").as_integer_in(0, 1 << 30);
      r.actuators = e;
    }
    if (j.contains("spec")) r.spec = n.string("spec");
    if (j.contains("kernel")) {
      r.kernel = n.one_of("kernel", {"filtered", "exact"});
      r.kernel_decisions = n.at("kernel_decisions").as_integer_in(0, 1 << 30);
      r.kernel_fallbacks = n.at("kernel_fallbacks").as_integer_in(0, static_cast<int>(r.kernel_decisions));
    }
    return r;
  } catch (const ConfigError&) {
    return std::nullopt;
  }
}

}  // namespace crawlsim
