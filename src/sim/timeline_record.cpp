// SPDX-License-Identifier: MIT
#include "crawlsim/sim/timeline_record.hpp"

#include <algorithm>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/format.hpp"

namespace crawlsim {

std::string timeline_header() {
  std::string h = "t,state,transfer_leg,com_x,com_y,yaw";
  for (LegId leg : kAllLegs) {
    const std::string n(leg_name(leg));
    h += "," + n + "_x," + n + "_y," + n + "_contact";
  }
  h += ",stability_margin";
  for (LegId leg : kAllLegs) h += ",KM_" + std::string(leg_name(leg));
  return h;
}

void append_timeline_row(std::string& out, const TimelineRow& row) {
  const auto cell = [&out](double v) {
    out += ',';
    append_g17(out, v);
  };
  append_g17(out, row.t);
  out += row.transfer_leg ? ",S2," : ",S0,";
  if (row.transfer_leg) out += leg_name(*row.transfer_leg);
  cell(row.com_W.x());
  cell(row.com_W.y());
  cell(row.yaw);
  for (LegId leg : kAllLegs) {
    cell(row.feet_W[leg].x());
    cell(row.feet_W[leg].y());
    out += row.contact[leg] ? ",1" : ",0";
  }
  cell(row.stability_margin);
  for (const std::optional<double>& km : row.km) {
    if (km) cell(*km);
    else out += ',';
  }
}

namespace {

constexpr double kMaxLoad = 1e12;  ///< |force| [N] and |torque| [N·m] read back

/// The columns of a timeline.csv. They are looked up in this order (the positions, the margins,
/// the statics layer's, then the state machine's and the contacts), so that of several missing
/// columns the message names the one that earlier readers named.
struct Columns {
  std::size_t t = 0, com_x = 0, com_y = 0, margin = 0, state = 0, transfer = 0, yaw = 0;
  PerLeg<std::size_t> x, y, km, contact;
  PerLeg<std::optional<std::size_t>> fz;
  PerLeg<std::vector<std::size_t>> tau;
  std::optional<std::size_t> ref_x, ref_y;
};

Columns columns_of(const TimelineCells& c, RunTimeline& out) {
  Columns k;
  k.t = c.column("t");
  k.com_x = c.column("com_x");
  k.com_y = c.column("com_y");
  k.margin = c.column("stability_margin");
  for (LegId l : kAllLegs) {
    const std::string n(leg_name(l));
    k.x[l] = c.column(n + "_x");
    k.y[l] = c.column(n + "_y");
    k.km[l] = c.column("KM_" + n);
    k.fz[l] = c.find(n + "_fz");
    out.forces = out.forces || k.fz[l].has_value();
    while (const auto col = c.find(n + "_tau" + std::to_string(k.tau[l].size() + 1))) k.tau[l].push_back(*col);
    out.joints = std::max(out.joints, k.tau[l].size());
  }
  out.torques = out.joints > 0;
  if (const auto ref_x = c.find("ref_x"), ref_y = c.find("ref_y"); ref_x && ref_y) {
    k.ref_x = ref_x;
    k.ref_y = ref_y;
    out.reference = true;
  }
  k.state = c.column("state");
  k.transfer = c.column("transfer_leg");
  k.yaw = c.column("yaw");
  for (LegId l : kAllLegs) k.contact[l] = c.column(std::string(leg_name(l)) + "_contact");
  return k;
}

/// The state machine's cells of row r: S0 with no leg, or S2 with the leg in the air.
std::optional<LegId> transfer_leg(const TimelineCells& c, const Columns& k, std::size_t r) {
  const std::string state = c.text(r, k.state), leg = c.text(r, k.transfer);
  if (state != "S0" && state != "S2") c.fail(r, k.state, "expected S0 or S2, found \"" + state + "\"");
  if (state == "S0") {
    if (!leg.empty()) c.fail(r, k.transfer, "expected no leg in state S0, found \"" + leg + "\"");
    return std::nullopt;
  }
  const auto l = parse_leg(leg);
  if (!l) c.fail(r, k.transfer, "expected the leg in the air (LF, RF, RR or LR) in state S2, found \"" + leg + "\"");
  return l;
}

TimelineSample sample_of(const TimelineCells& c, const Columns& k, std::size_t r, std::size_t joints) {
  TimelineSample s;
  TimelineRow& row = s.row;
  row.t = c.time(r, k.t);
  const double com_x = c.coordinate(r, k.com_x);
  row.com_W = Vec2(com_x, c.coordinate(r, k.com_y));
  row.stability_margin = c.coordinate(r, k.margin);
  for (LegId l : kAllLegs) {
    const double x = c.coordinate(r, k.x[l]);
    row.feet_W[l] = Vec2(x, c.coordinate(r, k.y[l]));
    row.km[l] = c.coordinate_or_empty(r, k.km[l]);
    if (k.fz[l]) s.fz[l] = c.number_in_or_empty(r, *k.fz[l], -kMaxLoad, kMaxLoad, "N");
    s.tau[l].assign(joints, std::nullopt);
    for (std::size_t j = 0; j < k.tau[l].size(); ++j) s.tau[l][j] = c.number_in_or_empty(r, k.tau[l][j], -kMaxLoad, kMaxLoad, "N m");
  }
  if (k.ref_x) {
    const double ref_x = c.coordinate(r, *k.ref_x);
    s.ref_W = Vec2(ref_x, c.coordinate(r, *k.ref_y));
  }
  row.transfer_leg = transfer_leg(c, k, r);
  row.yaw = c.number(r, k.yaw);
  for (LegId l : kAllLegs) {
    const std::string contact = c.text(r, k.contact[l]);
    if (contact != "0" && contact != "1") c.fail(r, k.contact[l], "expected 0 or 1, found \"" + contact + "\"");
    row.contact[l] = contact == "1";
  }
  return s;
}

}  // namespace

RunTimeline read_timeline(const TimelineCells& cells) {
  RunTimeline out;
  const Columns k = columns_of(cells, out);
  out.samples.reserve(cells.rows());
  for (std::size_t r = 0; r < cells.rows(); ++r) {
    TimelineSample s = sample_of(cells, k, r, out.joints);
    if (!out.samples.empty() && s.row.t < out.samples.back().row.t)
      cells.fail(r, k.t, "times must not decrease (the row before has " + cells.text(r - 1, k.t) + ")");
    out.samples.push_back(std::move(s));
  }
  if (out.samples.empty()) throw ConfigError(cells.file(), "", "no samples (only a header)");
  return out;
}

}  // namespace crawlsim
