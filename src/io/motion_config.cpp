// SPDX-License-Identifier: MIT
#include "crawlsim/io/motion_config.hpp"

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {

MotionSpec parse_motion(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.allow_only({"$schema", "type", "speed", "crab_angle", "radius", "direction", "duration"});
  if (root.has("$schema")) root.string("$schema");
  MotionSpec m;
  const std::string type = root.one_of("type", {"crab", "turn", "crab-turn"});
  m.type = *parse_motion_type(type);
  if (m.type == MotionType::Crab)
    for (const char* key : {"radius", "direction"})
      if (root.has(key)) root.at(key).fail(std::string("applies to turns (turn, crab-turn); a crab motion has no ") + key);
  m.speed = root.number_in_or("speed", m.speed, limits::kMinSpeed, limits::kMaxSpeed);
  m.crab_angle = root.angle_in_or("crab_angle", m.crab_angle, limits::kMaxAngle);
  m.radius = root.number_in_or("radius", m.radius, limits::kMinRadius, limits::kMaxRadius);
  m.direction = root.one_of("direction", {"left", "right"}, std::string("left")) == "left" ? 1 : -1;
  if (root.has("duration")) {
    m.duration = root.number("duration", NumberRule::Positive);
    if (!(m.duration >= limits::kMinDuration && m.duration <= limits::kMaxDuration))
      root.at("duration").fail("must be " + limits::range_text(limits::kMinDuration, limits::kMaxDuration) + " s");
  }
  return m;
}

MotionSpec load_motion_file(const std::string& path) { return parse_motion(load_json_file(path, kMaxConfigBytes), path); }

nlohmann::json motion_to_json(const MotionSpec& m) {
  nlohmann::json j;
  j["type"] = motion_type_name(m.type);
  j["speed"] = m.speed;
  j["crab_angle"] = m.crab_angle;
  if (m.type != MotionType::Crab) {
    j["radius"] = m.radius;
    j["direction"] = m.direction > 0 ? "left" : "right";
  }
  j["duration"] = m.duration;
  return j;
}

}  // namespace crawlsim
