// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace crawlsim {

/// @brief An axis-aligned box in SVG units (x right, y down).
struct LabelBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const LabelBox& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

/// @brief Where a text label may go: its anchor point and text-anchor ("start", "middle", "end").
struct LabelSpot {
  double x = 0.0, y = 0.0;
  std::string anchor = "start";
};

/// The box a text occupies at font size `size`: as wide as its characters' advance widths in the
/// figures' font, DejaVu Sans (regular or bold; the ASCII widths from the font's hmtx table, in
/// thousandths of an em rounded up; 1 em for any other character), from 0.8 em above the baseline
/// to 0.2 em below it. tests/cli/explain.sh measures labels with the same table.
LabelBox text_box(const LabelSpot& at, const std::string& text, double size, bool bold);

/// @brief Places a figure's labels one after the other so that no two overlap: each goes to the
/// first of its spots (in order of preference) whose box is free of the labels and marks placed
/// before it and inside the frame; when none is free, the spots are tried again moved down and up
/// by one line at a time.
class LabelPlacer {
 public:
  explicit LabelPlacer(const LabelBox& frame) : frame_(frame) {}
  /// A mark (a symbol, or a text placed elsewhere) that labels must not cover.
  void block(const LabelBox& box) { taken_.push_back(box); }
  /// The spot chosen for `text` among `spots` (not empty); its box is then taken.
  LabelSpot place(const std::vector<LabelSpot>& spots, const std::string& text, double size, bool bold);

 private:
  bool free(const LabelBox& box) const;
  LabelBox frame_;
  std::vector<LabelBox> taken_;
};

}  // namespace crawlsim
