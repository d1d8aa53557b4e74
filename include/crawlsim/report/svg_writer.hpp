// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace crawlsim {

/// @brief crawlsim's small SVG writer: one style for every figure (fonts, colours, strokes),
/// layers as <g id=...> groups so tests and users can find them.
class SvgWriter {
 public:
  SvgWriter(double width, double height, const std::string& title);

  void begin_group(const std::string& id);
  void end_group();
  void line(double x1, double y1, double x2, double y2, const std::string& stroke, double width = 1.0,
            const std::string& dash = "");
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& stroke, double width,
                bool closed = false, const std::string& fill = "none", const std::string& dash = "", double opacity = 1.0);
  /// A filled region bounded by closed rings under the even-odd rule (an annulus from two rings).
  void band(const std::vector<std::vector<std::pair<double, double>>>& rings, const std::string& fill, double opacity);
  void circle(double cx, double cy, double r, const std::string& stroke, const std::string& fill, double width = 1.0,
              const std::string& dash = "");
  void rect(double x, double y, double w, double h, const std::string& stroke, const std::string& fill);
  void text(double x, double y, const std::string& s, double size = 12.0, const std::string& anchor = "start",
            const std::string& fill = "#222", bool bold = false);
  /// Text turned 90° counter-clockwise about (x, y) (vertical axis labels).
  void vertical_text(double x, double y, const std::string& s, double size = 12.0);
  std::string str() const;

  /// Colours of the figures: wave gait, random gait, theory, paper values, grid.
  static constexpr const char* kWave = "#1f5fbf";
  static constexpr const char* kRandom = "#c0392b";
  static constexpr const char* kPeriodic = "#27ae60";
  static constexpr const char* kTheory = "#555555";
  static constexpr const char* kPaper = "#111111";
  static constexpr const char* kGrid = "#d5d5d5";

 private:
  std::string body_;
  double width_, height_;
  std::string title_;
  int open_groups_ = 0;
};

/// Escapes &, <, >, " for XML text and attributes.
std::string xml_escape(const std::string& s);

}  // namespace crawlsim
