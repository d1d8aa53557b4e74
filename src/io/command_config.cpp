// SPDX-License-Identifier: MIT
#include "crawlsim/io/command_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"
#include "crawlsim/io/motion_config.hpp"

namespace crawlsim {

namespace {

constexpr double kDeg = kPi / 180.0;

std::size_t item_count(const JsonNode& list, const char* what) {
  const std::size_t n = list.array_size();
  if (n == 0) list.fail(std::string("expected at least one ") + what);
  if (n > limits::kMaxCommandItems)
    list.fail("at most " + std::to_string(limits::kMaxCommandItems) + " " + what + "s, found " + std::to_string(n));
  return n;
}

RampLimits ramp_limits(const JsonNode& root) {
  RampLimits r;
  r.accel = root.number_in_or("accel_mps2", r.accel, limits::kMinCommandAccel, limits::kMaxCommandAccel);
  r.yaw_accel = root.number_in_or("yaw_accel_deg_s2", r.yaw_accel / kDeg, limits::kMinCommandYawAccel / kDeg,
                                  limits::kMaxCommandYawAccel / kDeg) * kDeg;
  return r;
}

double positive_time(const JsonNode& n, const char* unit) {
  const double v = n.as_number(NumberRule::Positive);
  if (v > limits::kMaxDuration)
    n.fail(std::string("must be at most ") + format_shortest(limits::kMaxDuration) + " " + unit + " at full twist, found " +
           n.raw().dump());
  return v;
}

double segment_yaw_rate(const JsonNode& s, double speed) {
  if (s.has("turn_rate_deg_s") && s.has("radius_m")) s.at("radius_m").fail("give turn_rate_deg_s or radius_m, not both");
  if (s.has("direction") && !s.has("radius_m")) s.at("direction").fail("applies to radius_m (give radius_m or drop it)");
  const double max_deg = limits::kMaxCommandYawRate / kDeg;
  if (s.has("turn_rate_deg_s")) return s.number_in("turn_rate_deg_s", -max_deg, max_deg) * kDeg;
  if (!s.has("radius_m")) return 0.0;
  const double radius = s.number_in("radius_m", limits::kMinCommandRadius, limits::kMaxRadius);
  if (!(speed > 0.0)) s.at("radius_m").fail("a turn of given radius needs a speed > 0");
  const double sign = s.one_of("direction", {"left", "right"}, std::string("left")) == "left" ? 1.0 : -1.0;
  const double rate = speed / radius;
  if (rate > limits::kMaxCommandYawRate)
    s.at("radius_m").fail("speed / radius_m = " + format_double(rate, "%.6g") + " rad/s exceeds the yaw rate bound of " +
                          format_shortest(limits::kMaxCommandYawRate) + " rad/s");
  return sign * rate;
}

CommandSegment parse_segment(const JsonNode& s) {
  s.allow_only({"speed", "crab_angle_deg", "turn_rate_deg_s", "radius_m", "direction", "duration_s", "distance_m", "stop_s"});
  CommandSegment seg;
  seg.speed = s.number_in_or("speed", seg.speed, 0.0, limits::kMaxCommandSpeed);
  seg.crab_angle = s.number_in_or("crab_angle_deg", 0.0, -360.0, 360.0) * kDeg;
  seg.yaw_rate = segment_yaw_rate(s, seg.speed);
  if (seg.speed == 0.0 && seg.yaw_rate == 0.0) s.fail("a segment must move: give a speed or a turn rate (a rest is stop_s)");
  if (s.has("duration_s") == s.has("distance_m")) s.fail("give exactly one of duration_s and distance_m");
  if (s.has("duration_s")) {
    seg.duration = positive_time(s.at("duration_s"), "s");
  } else {
    const JsonNode d = s.at("distance_m");
    if (!(seg.speed > 0.0)) d.fail("a distance needs a speed > 0 (turning in place: give duration_s)");
    seg.duration = d.as_number(NumberRule::Positive) / seg.speed;
    if (seg.duration > limits::kMaxDuration)
      d.fail("distance_m / speed must be at most " + format_shortest(limits::kMaxDuration) + " s, found " +
             format_double(seg.duration, "%.6g") + " s");
  }
  seg.stop = s.number_in_or("stop_s", 0.0, 0.0, limits::kMaxDuration);
  return seg;
}

SegmentsCommand parse_segments(const JsonNode& root) {
  root.allow_only({"$schema", "type", "segments", "accel_mps2", "yaw_accel_deg_s2"});
  SegmentsCommand cmd;
  cmd.ramp = ramp_limits(root);
  const JsonNode list = root.at("segments");
  const std::size_t n = item_count(list, "segment");
  for (std::size_t i = 0; i < n; ++i) cmd.segments.push_back(parse_segment(list.at(i)));
  return cmd;
}

PathCommand parse_path(const JsonNode& root) {
  root.allow_only({"$schema", "type", "waypoints", "headings_deg", "speed", "turn_rate_deg_s", "accel_mps2", "yaw_accel_deg_s2"});
  PathCommand cmd;
  cmd.ramp = ramp_limits(root);
  cmd.speed = root.number_in("speed", limits::kMinSpeed, limits::kMaxCommandSpeed);
  const double max_deg = limits::kMaxCommandYawRate / kDeg;
  cmd.turn_rate = root.number_in_or("turn_rate_deg_s", cmd.turn_rate / kDeg, 1e-3, max_deg) * kDeg;
  const JsonNode list = root.at("waypoints");
  const std::size_t n = item_count(list, "waypoint");
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = limits::world_point(list.at(i));
    if (i > 0 && p == cmd.waypoints_W.back()) list.at(i).fail("repeats the waypoint before it (consecutive waypoints must differ)");
    if (i > 0 && (p - cmd.waypoints_W.back()).norm() / cmd.speed > limits::kMaxDuration)
      list.at(i).fail("the leg to this waypoint takes more than " + format_shortest(limits::kMaxDuration) + " s at the speed");
    cmd.waypoints_W.push_back(p);
  }
  if (root.has("headings_deg")) {
    const JsonNode h = root.at("headings_deg");
    if (h.array_size() != n)
      h.fail("expected one heading per waypoint (" + std::to_string(n) + "), found " + std::to_string(h.array_size()));
    for (std::size_t i = 0; i < n; ++i) cmd.headings.push_back(h.at(i).as_number_in(-360.0, 360.0) * kDeg);
  }
  return cmd;
}

bool is_csv_path(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".csv";
}

}  // namespace

CommandSpec parse_command(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  if (root.has("$schema")) root.string("$schema");
  CommandSpec spec;
  spec.file = file;
  spec.source = doc.dump();
  if (root.one_of("type", {"segments", "path"}) == "segments") spec.kind = parse_segments(root);
  else spec.kind = parse_path(root);
  return spec;
}

CommandSpec parse_command_stream(const std::string& text, const std::string& file) {
  const CsvTable csv = CsvTable::parse(text, file);
  const char* names[] = {"t", "vx", "vy", "omega"};
  bool exact = csv.columns() == 4;
  for (std::size_t c = 0; c < 4 && exact; ++c) exact = csv.has_column(names[c]) && csv.column(names[c]) == c;
  if (!exact) throw ConfigError(file + ":1", "", "the header must be exactly t,vx,vy,omega");
  if (csv.rows() == 0) throw ConfigError(file, "", "no command rows after the header");
  if (csv.rows() > limits::kMaxCommandItems)
    csv.fail(limits::kMaxCommandItems, 0, "more than " + std::to_string(limits::kMaxCommandItems) + " command rows");
  StreamCommand stream;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    StreamCommandRow row;
    row.t = csv.number_in(i, 0, 0.0, limits::kMaxDuration, "s");
    if (i == 0 && row.t != 0.0) csv.fail(i, 0, "the first command must be at t = 0, found " + csv.text(i, 0));
    if (i > 0 && !(row.t > stream.rows.back().t))
      csv.fail(i, 0, "t must increase strictly, found " + csv.text(i, 0) + " after " + csv.text(i - 1, 0));
    const double vmax = limits::kMaxCommandSpeed;
    row.v_B = Vec2(csv.number_in(i, 1, -vmax, vmax, "m/s"), csv.number_in(i, 2, -vmax, vmax, "m/s"));
    if (row.v_B.norm() > vmax)
      csv.fail(i, 2, "the speed |(vx, vy)| = " + format_double(row.v_B.norm(), "%.6g") + " m/s exceeds " + format_shortest(vmax) + " m/s");
    row.omega = csv.number_in(i, 3, -limits::kMaxCommandYawRate, limits::kMaxCommandYawRate, "rad/s");
    stream.rows.push_back(row);
  }
  return CommandSpec{stream, file, text};
}

CommandSpec load_command_file(const std::string& path) {
  if (is_csv_path(path)) return parse_command_stream(read_input_file(path, kMaxConfigBytes), path);
  return parse_command(load_json_file(path, kMaxConfigBytes), path);
}

std::variant<MotionSpec, CommandSpec> load_any_motion_file(const std::string& path) {
  if (is_csv_path(path)) return load_command_file(path);
  const nlohmann::json doc = load_json_file(path, kMaxConfigBytes);
  const JsonNode root(doc, path, "");
  const std::string type = root.one_of("type", {"crab", "turn", "crab-turn", "segments", "path"});
  if (type == "segments" || type == "path") return parse_command(doc, path);
  return parse_motion(doc, path);
}

nlohmann::json command_document(const CommandSpec& spec) {
  if (spec.source.empty()) return nullptr;
  if (std::holds_alternative<StreamCommand>(spec.kind)) return spec.source;
  return nlohmann::json::parse(spec.source);
}

std::string command_stream_to_csv(const StreamCommand& stream) {
  std::string out = "t,vx,vy,omega\n";
  for (const StreamCommandRow& r : stream.rows)
    out += format_shortest(r.t) + "," + format_shortest(r.v_B.x()) + "," + format_shortest(r.v_B.y()) + "," +
           format_shortest(r.omega) + "\n";
  return out;
}

}  // namespace crawlsim
