// SPDX-License-Identifier: MIT
// The records of the output files (timeline.csv, events.jsonl, max_velocity.csv): what a writer
// writes its reader reads back, every double bit for bit, and a malformed line or row is
// refused naming file:line and the column or field.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "crawlsim/experiment/max_velocity_record.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/run_reader.hpp"
#include "crawlsim/sim/recorders.hpp"
#include "crawlsim/statics/actuator_peaks.hpp"

using namespace crawlsim;

namespace {

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
bool same(double a, double b) { return bits(a) == bits(b); }
bool same(const Vec2& a, const Vec2& b) { return same(a.x(), b.x()) && same(a.y(), b.y()); }
bool same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || same(*a, *b));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// `text` with the cell of `column` on 1-based `line` replaced by `value`.
std::string with_cell(const std::string& text, std::size_t line, const std::string& column, const std::string& value) {
  std::vector<std::string> lines = lines_of(text);
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells(1);
    for (char c : l) {
      if (c == ',') cells.emplace_back();
      else cells.back().push_back(c);
    }
    return cells;
  };
  const std::vector<std::string> header = split(lines.at(0));
  const auto col = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  std::vector<std::string> cells = split(lines.at(line - 1));
  cells.at(col) = value;
  std::string joined, out;
  for (std::size_t k = 0; k < cells.size(); ++k) joined += (k ? "," : "") + cells[k];
  lines[line - 1] = joined;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

std::string golden(const std::string& rel) { return std::string(CRAWLSIM_SOURCE_DIR) + "/tests/data/golden/files/" + rel; }

std::vector<std::string> golden_files(const std::string& under, const std::string& name) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(golden(under)))
    if (e.path().filename() == name) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// ---- timeline.csv ----
// (CSV cells are read by parse_number, which takes subnormal numbers too: b has one.)

std::vector<TimelineRow> awkward_rows() {
  TimelineRow a;
  a.t = 0.0;
  a.transfer_leg = LegId::LF;
  a.com_W = Vec2(-0.1, 5.5511151231257827e-17);
  a.yaw = -0.0;
  a.feet_W = std::array<Vec2, kLegCount>{Vec2(0.1 + 0.2, 1.0 / 3.0), Vec2(-2.2250738585072014e-308, -0.0),
                                         Vec2(-99999.999999999985, 2.2250738585072014e-308), Vec2(-0.5, 0.55)};
  a.contact = std::array<bool, kLegCount>{false, true, true, true};
  a.stability_margin = 0.073994007339594353;
  a.km = std::array<std::optional<double>, kLegCount>{std::nullopt, 0.255, -1e-300, 0.25500000000000006};
  TimelineRow b = a;
  b.t = std::nextafter(0.01, 1.0);
  b.transfer_leg.reset();
  b.yaw = -3.0 * kPi;
  b.contact = std::array<bool, kLegCount>{true, true, true, true};
  b.stability_margin = -1e-17;
  b.km = std::array<std::optional<double>, kLegCount>{0.1, -4.9406564584124654e-324, 0.30000000000000004, 99999.999999999985};
  return {a, b};
}

std::string timeline_text(const std::vector<TimelineRow>& rows, const std::string& statics_header = "",
                          const std::vector<std::string>& statics_cells = {}) {
  std::string text = timeline_header() + statics_header + "\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    append_timeline_row(text, rows[k]);
    if (k < statics_cells.size()) text += statics_cells[k];
    text += "\n";
  }
  return text;
}

void check_same(const TimelineRow& a, const TimelineRow& b) {
  CHECK(same(a.t, b.t));
  CHECK(a.transfer_leg == b.transfer_leg);
  CHECK(same(a.com_W, b.com_W));
  CHECK(same(a.yaw, b.yaw));
  CHECK(same(a.stability_margin, b.stability_margin));
  for (LegId l : kAllLegs) {
    INFO(leg_name(l));
    CHECK(same(a.feet_W[l], b.feet_W[l]));
    CHECK(a.contact[l] == b.contact[l]);
    CHECK(same(a.km[l], b.km[l]));
  }
}

}  // namespace

TEST_CASE("timeline.csv: a TimelineRow written and read back is the same row, bit for bit", "[records]") {
  const std::vector<TimelineRow> rows = awkward_rows();
  const RunTimeline tl = read_timeline(timeline_text(rows), "t.csv");
  REQUIRE(tl.samples.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) check_same(tl.samples[k].row, rows[k]);
  CHECK_FALSE(tl.forces);
  CHECK_FALSE(tl.torques);
  CHECK(tl.joints == 0);
  for (const TimelineSample& s : tl.samples)
    for (LegId l : kAllLegs) CHECK_FALSE(s.fz[l].has_value());
}

TEST_CASE("timeline.csv: the statics layer's normal forces and torques are read by column name", "[records]") {
  std::string header;
  for (LegId l : kAllLegs) header += "," + std::string(leg_name(l)) + "_fx," + std::string(leg_name(l)) + "_fy," + std::string(leg_name(l)) + "_fz";
  header += ",LF_z,LF_q1,LF_q2,LF_qd1,LF_qd2,LF_tau1,LF_tau2";
  const std::vector<TimelineRow> rows = awkward_rows();
  const RunTimeline tl = read_timeline(
      timeline_text(rows, header, {",0,0,0,1,2,-3.5,0,0,0,0,0,1e-300,0.1,0.2,0.3,,,-7.25,1e12",
                                   ",0,0,,0,0,51.739153470000003,0,0,0,0,0,0,0.1,0.2,0.3,0,0,,-0"}),
      "t.csv");
  CHECK(tl.forces);
  CHECK(tl.torques);
  REQUIRE(tl.joints == 2);
  const TimelineSample& a = tl.samples[0];
  const TimelineSample& b = tl.samples[1];
  CHECK(same(a.fz[LegId::RF], -3.5));
  CHECK(same(a.fz[LegId::LR], 1e-300));
  CHECK_FALSE(b.fz[LegId::LF].has_value());
  CHECK(same(b.fz[LegId::RF], 51.739153470000003));
  CHECK(same(a.tau[LegId::LF][0], -7.25));
  CHECK(same(a.tau[LegId::LF][1], 1e12));
  CHECK_FALSE(b.tau[LegId::LF][0].has_value());
  CHECK(same(b.tau[LegId::LF][1], -0.0));
  REQUIRE(a.tau[LegId::RR].size() == 2);  // a leg without torque columns has none in every slot
  CHECK_FALSE(a.tau[LegId::RR][0].has_value());
  for (std::size_t k = 0; k < rows.size(); ++k) check_same(tl.samples[k].row, rows[k]);
}

TEST_CASE("timeline.csv: the reader names file:line and the column of a malformed row", "[records]") {
  const std::string text = timeline_text(awkward_rows());
  const auto refused = [](const std::string& t) { return read_timeline(t, "t.csv"); };
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "state", "S1")), Catch::Contains("t.csv:3: column state: expected S0 or S2, found \"S1\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "transfer_leg", "XX")),
                    Catch::Contains("t.csv:2: column transfer_leg: expected the leg in the air (LF, RF, RR or LR) in state S2, found \"XX\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "transfer_leg", "RR")),
                    Catch::Contains("t.csv:3: column transfer_leg: expected no leg in state S0, found \"RR\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "LR_contact", "yes")), Catch::Contains("t.csv:2: column LR_contact: expected 0 or 1, found \"yes\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "yaw", "inf")), Catch::Contains("t.csv:3: column yaw: expected a finite number, found \"inf\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "com_x", "abc")), Catch::Contains("t.csv:3: column com_x: expected a finite number, found \"abc\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "KM_RF", "1e6")),
                    Catch::Contains("t.csv:2: column KM_RF: must be between -100000 and 100000 m, found 1e6"));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "stability_margin", "")), Catch::Contains("t.csv:2: column stability_margin: expected a finite number"));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "t", "-0.5")), Catch::Contains("t.csv:3: column t: must be between 0 and 3600 s, found -0.5"));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "t", "1")), Catch::Contains("t.csv:3: column t: times must not decrease (the row before has 1)"));
  CHECK_THROWS_WITH(refused(with_cell(text, 1, "yaw", "heading")), Catch::Contains("t.csv:1: no column \"yaw\""));
  CHECK_THROWS_WITH(refused(timeline_header() + "\n"), Catch::Contains("t.csv: no samples (only a header)"));
  CHECK_THROWS_WITH(refused(""), Catch::Contains("t.csv: empty file"));
}

TEST_CASE("timeline.csv: every row of the golden timelines is its TimelineRow as append_timeline_row writes it", "[records]") {
  const std::vector<std::string> files = golden_files("runs", "timeline.csv");
  REQUIRE(files.size() >= 3);
  for (const std::string& f : files) {
    INFO(f);
    const std::string text = read_input_file(f);
    const RunTimeline tl = read_timeline(text, f);
    const std::vector<std::string> lines = lines_of(text);
    REQUIRE(lines.size() == tl.samples.size() + 1);
    for (std::size_t k = 0; k < tl.samples.size(); ++k) {
      std::string row;
      append_timeline_row(row, tl.samples[k].row);
      const std::string& line = lines[k + 1];
      CHECK(line.compare(0, row.size(), row) == 0);
      CHECK((line.size() == row.size() || line[row.size()] == ','));
    }
  }
}

// ---- events.jsonl ----

namespace {

std::vector<RunEvent> awkward_events(FootholdDecision& found, FootholdDecision& none) {
  found.t = 0.1 + 0.2;
  found.lt = LegId::RF;
  found.found = true;
  found.nlt = LegId::LR;
  found.foothold_W = Vec2(0.89449999999984433, -0.55000000000001814);
  found.km_lt = 0.52199999999984437;
  found.km_min = 0.1275;
  found.td_min = 0.012;
  found.td_d = 0.11062499999999745;
  found.exit_sp = 1e-310;
  found.o_vertices = 4;
  found.d_vertices = 16;
  found.od_vertices = 18;
  found.o_relaxed = true;
  found.attempts = {{LegId::RR, 7, 0, 0, "no piece of A, B, C, O and D"}, {LegId::LR, 7, 4, 19, ""}};
  none = found;
  none.found = false;
  none.nlt.reset();
  none.o_relaxed = false;
  none.attempts.clear();
  none.reason = "no foothold: \"O ∩ D\" is empty";
  return {LiftEvent{0.335, LegId::RR, Vec2(-0.5, -0.54999999999999993), Vec2(1.0 / 3.0, -0.0), 0.42197857834529951},
          TouchdownEvent{0.42197857834529951, LegId::RR, Vec2(-99999.999999999985, 4.9406564584124654e-324)},
          DecisionEvent{&found},
          DecisionEvent{&none},
          JointLimitEvent{1.25, LegId::LF, "hip_pitch", -2.5000000000000004, true},
          JointLimitEvent{1.2500000000000002, LegId::RR, kReachExcursion, std::nullopt, false},
          NegativeNormalForceEvent{3599.9999999999995, LegId::LR, -1e-12},
          PlannerEvent{0.30000000000000004, PlannerAction::Stop, "the KM of LF (0.024 m) is within \"the\" stopping distance"},
          PlannerEvent{0.5, PlannerAction::Shift, ""},
          PlannerEvent{0.625, PlannerAction::SpeedUp, "a rehearsal holds"},
          EndEvent{4.0, false, "stance foot left its reachable area", LegId::RF},
          EndEvent{4.0, false, "the CoM left the support pattern", std::nullopt},
          EndEvent{25.0, true, {}, std::nullopt}};
}

std::vector<std::pair<RunEvent, std::string>> read_all(const std::string& text) {
  std::vector<std::pair<RunEvent, std::string>> out;
  for_each_event(text, "e.jsonl", [&](const RunEvent& e, const std::string& where) {
    out.emplace_back(e, where);
    return true;
  });
  return out;
}

void check_same(const FootholdDecision& a, const FootholdDecision& b) {
  CHECK(same(a.t, b.t));
  CHECK(a.lt == b.lt);
  CHECK(a.found == b.found);
  CHECK(a.reason == b.reason);
  CHECK(a.nlt == b.nlt);
  if (a.found) {
    CHECK(same(a.foothold_W, b.foothold_W));
    CHECK(same(a.km_lt, b.km_lt));
  }
  CHECK(same(a.km_min, b.km_min));
  CHECK(same(a.td_min, b.td_min));
  CHECK(same(a.td_d, b.td_d));
  CHECK(same(a.exit_sp, b.exit_sp));
  CHECK(a.o_vertices == b.o_vertices);
  CHECK(a.d_vertices == b.d_vertices);
  CHECK(a.od_vertices == b.od_vertices);
  CHECK(a.o_relaxed == b.o_relaxed);
  REQUIRE(a.attempts.size() == b.attempts.size());
  for (std::size_t k = 0; k < a.attempts.size(); ++k) {
    CHECK(a.attempts[k].nlt == b.attempts[k].nlt);
    CHECK(a.attempts[k].lift_samples == b.attempts[k].lift_samples);
    CHECK(a.attempts[k].pieces == b.attempts[k].pieces);
    CHECK(a.attempts[k].vertices == b.attempts[k].vertices);
    CHECK(a.attempts[k].rejected == b.attempts[k].rejected);
  }
}

void check_same(const RunEvent& a, const RunEvent& b) {
  REQUIRE(a.index() == b.index());
  CHECK(same(event_time(a), event_time(b)));
  if (const auto* l = std::get_if<LiftEvent>(&a)) {
    const auto& m = std::get<LiftEvent>(b);
    CHECK(l->leg == m.leg);
    CHECK(same(l->from_W, m.from_W));
    CHECK(same(l->to_W, m.to_W));
    CHECK(same(l->touchdown_t, m.touchdown_t));
  } else if (const auto* d = std::get_if<TouchdownEvent>(&a)) {
    CHECK(d->leg == std::get<TouchdownEvent>(b).leg);
    CHECK(same(d->at_W, std::get<TouchdownEvent>(b).at_W));
  } else if (const auto* s = std::get_if<DecisionEvent>(&a)) {
    check_same(*s->decision, *std::get<DecisionEvent>(b).decision);
  } else if (const auto* e = std::get_if<EndEvent>(&a)) {
    const auto& f = std::get<EndEvent>(b);
    CHECK(e->success == f.success);
    CHECK(e->reason == f.reason);
    CHECK(e->leg == f.leg);
  } else if (const auto* j = std::get_if<JointLimitEvent>(&a)) {
    const auto& k = std::get<JointLimitEvent>(b);
    CHECK(j->leg == k.leg);
    CHECK(j->joint == k.joint);
    CHECK(same(j->q, k.q));
    CHECK(j->swing == k.swing);
  } else if (const auto* p = std::get_if<PlannerEvent>(&a)) {
    CHECK(p->action == std::get<PlannerEvent>(b).action);
    CHECK(p->reason == std::get<PlannerEvent>(b).reason);
  } else {
    const auto& n = std::get<NegativeNormalForceEvent>(a);
    CHECK(n.leg == std::get<NegativeNormalForceEvent>(b).leg);
    CHECK(same(n.fz, std::get<NegativeNormalForceEvent>(b).fz));
  }
}

}  // namespace

TEST_CASE("events.jsonl: every kind of event written and read back is the same event, bit for bit", "[records]") {
  FootholdDecision found, none;
  const std::vector<RunEvent> events = awkward_events(found, none);
  std::string text;
  for (const RunEvent& e : events) text += event_line(e) + "\n";
  text.insert(text.find('\n') + 1, "  \r\n");  // a blank line is skipped, and counted
  const auto read = read_all(text);
  REQUIRE(read.size() == events.size());
  for (std::size_t k = 0; k < events.size(); ++k) {
    INFO(event_line(events[k]));
    check_same(read[k].first, events[k]);
    CHECK(event_line(read[k].first) == event_line(events[k]));
    CHECK(read[k].second == "e.jsonl:" + std::to_string(k == 0 ? 1 : k + 2));
  }
  const auto& d = std::get<DecisionEvent>(read[2].first);
  CHECK(d.owned.get() == d.decision);
  CHECK_FALSE(d.decision->blocked_by_terrain);  // not recorded
}

TEST_CASE("events.jsonl: the reader names file:line and the field of a malformed line", "[records]") {
  const std::string first = event_line(EndEvent{1.0, true, {}, std::nullopt}) + "\n";
  const auto refused = [&](const std::string& line) { return read_all(first + line + "\n"); };
  CHECK_THROWS_WITH(refused(R"({"event":"touchdown","t":0.5,"leg":"XX","at":[0,0]})"),
                    Catch::Contains("e.jsonl:2: /leg: unknown leg name (expected LF, RF, RR or LR)"));
  CHECK_THROWS_WITH(refused(R"({"event":"touchdown","t":0.5,"leg":"LF","at":[1e6,0]})"),
                    Catch::Contains("e.jsonl:2: /at/0: coordinate must be between -100000 and 100000 m"));
  CHECK_THROWS_WITH(refused(R"({"event":"lift","t":0.5,"leg":"LF","from":[0,0],"to":[0,0],"touchdown_t":4000})"),
                    Catch::Contains("e.jsonl:2: /touchdown_t: must be between 0 and 3600, found 4000"));
  CHECK_THROWS_WITH(refused(R"({"event":"hop","t":0.5})"), Catch::Contains("e.jsonl:2: /event: expected one of decision, lift, touchdown"));
  CHECK_THROWS_WITH(refused(R"({"t":0.5})"), Catch::Contains("e.jsonl:2: /event: missing required field"));
  CHECK_THROWS_WITH(refused(R"({"event":"failure","t":0.5,"reason":"x"})"), Catch::Contains("e.jsonl:2: /leg: missing required field"));
  CHECK_THROWS_WITH(refused(R"({"event":"joint_limit","t":0.5,"leg":"LF","joint":"knee","phase":"air"})"),
                    Catch::Contains("e.jsonl:2: /phase: expected one of swing, stance, found \"air\""));
  CHECK_THROWS_WITH(refused(R"({"event":"planner","t":0.5,"action":"halt","reason":"x"})"),
                    Catch::Contains("e.jsonl:2: /action: expected one of stop, resume, slow, speed_up, shift, found \"halt\""));
  CHECK_THROWS_WITH(refused(R"({"event":"planner","t":0.5,"action":"stop"})"), Catch::Contains("e.jsonl:2: /reason: missing required field"));
  CHECK_THROWS_WITH(refused(R"({"event":"negative_normal_force","t":0.5,"leg":"LF","fz":"-1"})"),
                    Catch::Contains("e.jsonl:2: /fz: expected a number, found string"));
  const std::string decision =
      R"({"LT":"LF","NLT":"RR","NLT_tried":[{"NLT":"RR","lift_samples":7,"pieces":12,"rejected":"","vertices":48}],)"
      R"("P":[0.767,0.55],"event":"decision","exit_sp":0.1,"found":true,"km_lt":0.522,"km_min":0.255,"t":0.0,)"
      R"("td_d":0.1,"td_min":0.012,"vertices":{"D":16,"O":4,"OD":16}})";
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string line = decision;
    line.replace(line.find(from), from.size(), to);
    return line;
  };
  CHECK_NOTHROW(refused(decision));  // an older file's decision: no area_o (strict)
  CHECK_FALSE(std::get<DecisionEvent>(refused(decision).back().first).decision->o_relaxed);
  CHECK_THROWS_WITH(refused(edited("\"found\":true", "\"found\":\"yes\"")), Catch::Contains("e.jsonl:2: /found: expected true or false, found string"));
  CHECK_THROWS_WITH(refused(edited("\"lift_samples\":7", "\"lift_samples\":7.5")),
                    Catch::Contains("e.jsonl:2: /NLT_tried/0/lift_samples: expected an integer"));
  CHECK_THROWS_WITH(refused(edited("\"LT\":\"LF\",", "")), Catch::Contains("e.jsonl:2: /LT: missing required field"));
  CHECK_THROWS_WITH(refused(edited("\"P\":[0.767,0.55]", "\"P\":[0.767]")),
                    Catch::Contains("e.jsonl:2: /P: expected a point [x, y], found an array of 1"));
  CHECK_THROWS_WITH(refused(edited("\"OD\":16", "\"OD\":-1")), Catch::Contains("e.jsonl:2: /vertices/OD: expected an integer from 0"));
  CHECK_THROWS_WITH(refused(edited("{\"LT\"", "{\"area_o\":\"soft\",\"LT\"")),
                    Catch::Contains("e.jsonl:2: /area_o: expected one of strict, relaxed, found \"soft\""));
}

TEST_CASE("events.jsonl: every line of the golden runs reads back as an event that writes the same line", "[records]") {
  const std::vector<std::string> files = golden_files("runs", "events.jsonl");
  REQUIRE(files.size() >= 10);
  for (const std::string& f : files) {
    INFO(f);
    const std::vector<std::string> lines = lines_of(read_input_file(f));
    std::size_t k = 0;
    for_each_event(read_input_file(f), f, [&](const RunEvent& e, const std::string&) {
      CHECK(event_line(e) == lines.at(k++));
      return true;
    });
    CHECK(k == lines.size());
  }
}

TEST_CASE("events.jsonl: the statics layer's events are typed and written as the statics layer gives them", "[records]") {
  const RobotConfig robot = load_robot_file(std::string(CRAWLSIM_SOURCE_DIR) + "/configs/robots/three-dof-leg.json");
  const auto model = robot.model.leg(LegId::LF).joint_model();
  REQUIRE(model);
  const auto sample = [&](double t, bool outside) {
    ActuatorSample s;
    s.t = t;
    for (LegId l : kAllLegs) {
      LegSample& leg = s.legs[l];
      leg.force_W = Eigen::Vector3d(1.0, 0.5, l == LegId::RF && outside ? -2.0 : 60.0);
      leg.kinematics = model.get();
      JointState j;
      j.reachable = !(l == LegId::RR && outside);
      j.q = Eigen::Vector3d(0.1, -2.5000000000000004, 1.0 / 3.0);
      j.qd = j.tau = j.excess = Eigen::Vector3d::Zero();
      j.speed_valid = true;
      j.outside_limits = {false, outside && l == LegId::LF, false};
      leg.contact = l != LegId::LF;
      leg.joints = j;
    }
    return s;
  };
  ActuatorPeaks direct(true, true, 12.0, 0.3, 0.01);
  std::vector<std::string> lines;
  ActuatorRecorder recorder(ActuatorPeaks(true, true, 12.0, 0.3, 0.01), [&](const RunEvent& e) { lines.push_back(event_line(e)); });
  const SimState state;
  std::vector<std::string> expected;
  for (const auto& [t, outside] : std::vector<std::pair<double, bool>>{{0.0, false}, {0.1 + 0.2, true}, {0.4, true}}) {
    const ActuatorSample s = sample(t, outside);
    for (const nlohmann::json& e : direct.add(s)) expected.push_back(e.dump());
    recorder.on_sample(RunSample{t, state, &s});
  }
  REQUIRE(expected.size() == 3);  // LF's pitch, RR's reach, RF's negative force: once each
  CHECK(lines == expected);
  const auto read = read_all(expected[0] + "\n" + expected[1] + "\n" + expected[2] + "\n");
  REQUIRE(read.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) CHECK(event_line(read[k].first) == expected[k]);
  CHECK(std::holds_alternative<NegativeNormalForceEvent>(read[0].first));
  CHECK(std::get<JointLimitEvent>(read[1].first).joint == model->joint_names()[1]);
  CHECK(same(std::get<JointLimitEvent>(read[1].first).q, -2.5000000000000004));
  CHECK(std::get<JointLimitEvent>(read[1].first).swing);
  CHECK(std::get<JointLimitEvent>(read[2].first).joint == kReachExcursion);
  CHECK_FALSE(std::get<JointLimitEvent>(read[2].first).q.has_value());
}

// ---- max_velocity.csv ----

namespace {

MaxVelocityTable crab_table() {
  MaxVelocityTable t;
  t.crab = true;
  t.vmax_alpha = true;
  t.spread = true;
  t.torque_joints = {"hip_yaw", "hip_pitch", "knee"};
  MaxVelocityRow a;
  a.motion = "crab";
  a.gait = "wave";
  a.direction = "left";
  a.param = 0.7853981634;
  a.crab_angle_deg = 45;
  a.max_success = 0.3;
  a.max_contiguous = 0.25;
  a.first_failure_speed = 0.35;
  a.first_failure_reason = "stance foot left its reachable area, \"again\" (RF)";
  a.ratio_to_vmax = 0.4627487207;
  a.vmax = 1.020408163;
  a.vmax_alpha = 0.6483000094;
  a.torque_joints = t.torque_joints;
  a.actuators = {58.99184929, 3.274178776e-13, kNoActuatorValue, kNoActuatorValue, kNoActuatorValue, 2.5e-308, 0.0};
  a.starts = 4;
  a.spread = std::array<double, 5>{0.0, 0.0, 0.15, 0.3, 0.3};
  MaxVelocityRow b = a;
  b.gait = "random";
  b.param = -3.141592654;
  b.crab_angle_deg = -180;
  b.first_failure_speed.reset();
  b.first_failure_reason.clear();
  b.ratio_to_vmax.reset();
  b.vmax = 0.0;
  b.vmax_alpha.reset();
  b.actuators.assign(7, kNoActuatorValue);
  t.rows = {a, b};
  return t;
}

void check_same(const MaxVelocityRow& a, const MaxVelocityRow& b, bool crab) {
  CHECK(a.motion == b.motion);
  CHECK(a.gait == b.gait);
  CHECK(a.direction == b.direction);
  CHECK(same(a.param, b.param));
  if (crab) CHECK(same(a.crab_angle_deg, b.crab_angle_deg));
  CHECK(same(a.density, b.density));
  CHECK(same(a.max_success, b.max_success));
  CHECK(same(a.max_contiguous, b.max_contiguous));
  CHECK(same(a.first_failure_speed, b.first_failure_speed));
  CHECK(a.first_failure_reason == b.first_failure_reason);
  CHECK(same(a.ratio_to_vmax, b.ratio_to_vmax));
  CHECK(same(a.vmax, b.vmax));
  CHECK(same(a.vmax_alpha, b.vmax_alpha));
  CHECK(a.torque_joints == b.torque_joints);
  REQUIRE(a.actuators.size() == b.actuators.size());
  for (std::size_t k = 0; k < a.actuators.size(); ++k) CHECK((same(a.actuators[k], b.actuators[k]) || (std::isnan(a.actuators[k]) && std::isnan(b.actuators[k]))));
  CHECK(a.starts == b.starts);
  CHECK(a.spread.has_value() == b.spread.has_value());
  if (a.spread && b.spread)
    for (std::size_t k = 0; k < 5; ++k) CHECK(same((*a.spread)[k], (*b.spread)[k]));
}

}  // namespace

TEST_CASE("max_velocity.csv: a table written and read back is the same table, bit for bit", "[records]") {
  MaxVelocityTable turn;
  turn.crab = false;
  turn.density = true;
  MaxVelocityRow r;
  r.motion = "turn";
  r.gait = "periodic";
  r.direction = "right";
  r.param = 0.75;
  r.density = 0.1;
  r.max_success = 0.2;
  r.max_contiguous = 0.2;
  r.vmax = 1.020408163;
  r.ratio_to_vmax = 0.196;
  turn.torque_joints = r.torque_joints = {"swivel", "lift"};
  r.actuators = {12.5, 0.25, 1.5, kNoActuatorValue, 0.75, 2.0};
  turn.rows = {r};
  for (const MaxVelocityTable& table : {crab_table(), turn}) {
    const std::string text = max_velocity_text(table);
    INFO(text);
    const MaxVelocityTable back = parse_max_velocity(text, "m.csv");
    CHECK(back.crab == table.crab);
    CHECK(back.density == table.density);
    CHECK(back.vmax_alpha == table.vmax_alpha);
    CHECK(back.spread == table.spread);
    CHECK(back.torque_joints == table.torque_joints);
    REQUIRE(back.rows.size() == table.rows.size());
    for (std::size_t k = 0; k < table.rows.size(); ++k) check_same(back.rows[k], table.rows[k], table.crab);
    CHECK(max_velocity_text(back) == text);
  }
  CHECK_THAT(max_velocity_text(crab_table()), Catch::Contains(",\"stance foot left its reachable area, \"\"again\"\" (RF)\","));
}

TEST_CASE("max_velocity.csv: the golden sweeps' tables read back and write the same bytes", "[records]") {
  const std::vector<std::string> files = golden_files("", "max_velocity.csv");
  REQUIRE(files.size() >= 8);
  for (const std::string& f : files) {
    INFO(f);
    const std::string text = read_input_file(f);
    CHECK(max_velocity_text(parse_max_velocity(text, f)) == text);
  }
}

TEST_CASE("max_velocity.csv: the reader names file:line and the column of a malformed row", "[records]") {
  const std::string text = max_velocity_text(crab_table());
  const auto refused = [](const std::string& t) { return parse_max_velocity(t, "m.csv", "crab"); };
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "crab_angle_deg", "400")),
                    Catch::Contains("m.csv:2: column crab_angle_deg: must be between -360 and 360, found 400"));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "first_failure_speed_mps", "x")),
                    Catch::Contains("m.csv:3: column first_failure_speed_mps: expected a finite number, found \"x\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "ratio_to_vmax", "-1")),
                    Catch::Contains("m.csv:3: column ratio_to_vmax: must be between 0 and 1e+12, found -1"));
  CHECK_THROWS_WITH(refused(with_cell(text, 2, "gait", "trot")), Catch::Contains("m.csv:2: column gait: expected wave, random or periodic, found \"trot\""));
  CHECK_THROWS_WITH(refused(with_cell(text, 3, "motion", "turn")),
                    Catch::Contains("m.csv:3: column motion: expected motion crab (the folder's name), found \"turn\""));
  CHECK_THROWS_WITH(refused(with_cell(with_cell(text, 3, "gait", "wave"), 3, "crab_angle_rad", "0.7853981634")),
                    Catch::Contains("m.csv:3: column crab_angle_rad: repeats the row of line 2"));
  CHECK_THROWS_WITH(refused(with_cell(text, 1, "ratio_to_vmax", "ratio")), Catch::Contains("m.csv:1: no column \"ratio_to_vmax\""));
  CHECK_THROWS_WITH(refused(lines_of(text)[0] + "\n"), Catch::Contains("m.csv: no rows after the header"));
}
