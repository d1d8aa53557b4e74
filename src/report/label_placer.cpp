// SPDX-License-Identifier: MIT
#include "crawlsim/report/label_placer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>

namespace crawlsim {

namespace {

constexpr double kAscent = 0.8, kDescent = 0.2, kLineGap = 2.0, kPerMille = 1000.0, kOtherWidth = 1.0;
constexpr int kMaxLineShifts = 40;
constexpr unsigned char kFirstAscii = 32, kLastAscii = 126;

constexpr std::array<std::uint16_t, 95> kRegular{
    318, 401, 460, 838, 637, 951, 780, 275, 391, 391, 500, 838, 318, 361, 318, 337,
    637, 637, 637, 637, 637, 637, 637, 637, 637, 637, 337, 337, 838, 838, 838, 531,
    1000, 685, 687, 699, 771, 632, 576, 775, 752, 295, 295, 656, 558, 863, 749, 788,
    604, 788, 695, 635, 611, 732, 685, 989, 686, 611, 686, 391, 337, 391, 838, 500,
    500, 613, 635, 550, 635, 616, 353, 635, 634, 278, 278, 580, 278, 975, 634, 612,
    635, 635, 412, 521, 393, 634, 592, 818, 592, 592, 525, 637, 337, 637, 838
};
constexpr std::array<std::uint16_t, 95> kBold{
    349, 457, 521, 838, 696, 1002, 873, 307, 458, 458, 523, 838, 380, 416, 380, 366,
    696, 696, 696, 696, 696, 696, 696, 696, 696, 696, 400, 400, 838, 838, 838, 581,
    1000, 774, 763, 734, 831, 684, 684, 821, 837, 373, 373, 775, 638, 996, 837, 851,
    733, 851, 771, 721, 683, 813, 774, 1104, 771, 725, 726, 458, 366, 458, 838, 500,
    500, 675, 716, 593, 716, 679, 436, 716, 712, 343, 343, 666, 343, 1042, 712, 688,
    716, 716, 494, 596, 479, 712, 652, 924, 646, 652, 583, 712, 366, 712, 838
};

double text_width_em(const std::string& s, bool bold) {
  double w = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c & 0xC0) == 0x80) continue;
    w += c >= kFirstAscii && c <= kLastAscii ? (bold ? kBold : kRegular)[c - kFirstAscii] / kPerMille : kOtherWidth;
  }
  return w;
}

}  // namespace

LabelBox text_box(const LabelSpot& at, const std::string& text, double size, bool bold) {
  const double w = text_width_em(text, bold) * size;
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
