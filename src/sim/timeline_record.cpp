// SPDX-License-Identifier: MIT
#include "crawlsim/sim/timeline_record.hpp"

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

}  // namespace crawlsim
