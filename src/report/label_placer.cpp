// SPDX-License-Identifier: MIT
#include "crawlsim/report/label_placer.hpp"

#include <algorithm>

namespace crawlsim {

namespace {

constexpr double kEm = 0.62, kEmBold = 0.68, kAscent = 0.8, kDescent = 0.2, kLineGap = 2.0;
constexpr int kMaxLineShifts = 40;

std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

}  // namespace

LabelBox text_box(const LabelSpot& at, const std::string& text, double size, bool bold) {
  const double w = static_cast<double>(code_points(text)) * size * (bold ? kEmBold : kEm);
  const double x0 = at.anchor == "middle" ? at.x - w / 2 : at.anchor == "end" ? at.x - w : at.x;
  return {x0, at.y - kAscent * size, x0 + w, at.y + kDescent * size};
}

bool LabelPlacer::free(const LabelBox& box) const {
  return box.inside(frame_) && std::none_of(taken_.begin(), taken_.end(), [&](const LabelBox& t) { return t.overlaps(box); });
}

LabelSpot LabelPlacer::place(const std::vector<LabelSpot>& spots, const std::string& text, double size, bool bold) {
  const double line = size + kLineGap;
  for (int shift = 0; shift <= kMaxLineShifts; ++shift)
    for (const double dir : {1.0, -1.0}) {
      if (shift == 0 && dir < 0) continue;
      for (LabelSpot s : spots) {
        s.y += dir * shift * line;
        const LabelBox box = text_box(s, text, size, bold);
        if (free(box)) {
          taken_.push_back(box);
          return s;
        }
      }
    }
  taken_.push_back(text_box(spots.front(), text, size, bold));
  return spots.front();
}

}  // namespace crawlsim
