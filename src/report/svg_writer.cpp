// SPDX-License-Identifier: MIT
#include "crawlsim/report/svg_writer.hpp"

#include <cstdio>
#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {
std::string n(double v) { return format_double(v, "%.2f"); }
std::string dash_attr(const std::string& dash) { return dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\""; }
}  // namespace

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(double width, double height, const std::string& title)
    : width_(width), height_(height), title_(title) {}

void SvgWriter::begin_group(const std::string& id) {
  body_ += "<g id=\"" + xml_escape(id) + "\">\n";
  ++open_groups_;
}

void SvgWriter::end_group() {
  if (open_groups_ == 0) return;
  body_ += "</g>\n";
  --open_groups_;
}

void SvgWriter::line(double x1, double y1, double x2, double y2, const std::string& stroke, double width,
                     const std::string& dash) {
  body_ += "<line x1=\"" + n(x1) + "\" y1=\"" + n(y1) + "\" x2=\"" + n(x2) + "\" y2=\"" + n(y2) + "\" stroke=\"" + stroke +
           "\" stroke-width=\"" + n(width) + "\"" + dash_attr(dash) + "/>\n";
}

void SvgWriter::polyline(const std::vector<std::pair<double, double>>& pts, const std::string& stroke, double width,
                         bool closed, const std::string& fill, const std::string& dash, double opacity) {
  if (pts.empty()) return;
  std::string p;
  for (const auto& [x, y] : pts) p += n(x) + "," + n(y) + " ";
  body_ += std::string(closed ? "<polygon" : "<polyline") + " points=\"" + p + "\" stroke=\"" + stroke +
           "\" stroke-width=\"" + n(width) + "\" fill=\"" + fill + "\" fill-opacity=\"" + n(opacity) +
           "\" stroke-linejoin=\"round\"" + dash_attr(dash) + "/>\n";
}

void SvgWriter::band(const std::vector<std::vector<std::pair<double, double>>>& rings, const std::string& fill,
                     double opacity) {
  std::string d;
  for (const auto& ring : rings) {
    if (ring.empty()) continue;
    for (std::size_t i = 0; i < ring.size(); ++i) d += (i == 0 ? "M" : "L") + n(ring[i].first) + "," + n(ring[i].second) + " ";
    d += "Z ";
  }
  if (d.empty()) return;
  body_ += "<path d=\"" + d + "\" fill=\"" + fill + "\" fill-opacity=\"" + n(opacity) +
           "\" fill-rule=\"evenodd\" stroke=\"none\"/>\n";
}

void SvgWriter::circle(double cx, double cy, double r, const std::string& stroke, const std::string& fill, double width,
                       const std::string& dash) {
  body_ += "<circle cx=\"" + n(cx) + "\" cy=\"" + n(cy) + "\" r=\"" + n(r) + "\" stroke=\"" + stroke + "\" fill=\"" +
           fill + "\" stroke-width=\"" + n(width) + "\"" + dash_attr(dash) + "/>\n";
}

void SvgWriter::rect(double x, double y, double w, double h, const std::string& stroke, const std::string& fill) {
  body_ += "<rect x=\"" + n(x) + "\" y=\"" + n(y) + "\" width=\"" + n(w) + "\" height=\"" + n(h) + "\" stroke=\"" +
           stroke + "\" fill=\"" + fill + "\"/>\n";
}

void SvgWriter::text(double x, double y, const std::string& s, double size, const std::string& anchor,
                     const std::string& fill, bool bold) {
  body_ += "<text x=\"" + n(x) + "\" y=\"" + n(y) + "\" font-size=\"" + n(size) + "\" text-anchor=\"" + anchor +
           "\" fill=\"" + fill + "\"" + (bold ? " font-weight=\"bold\"" : "") + ">" + xml_escape(s) + "</text>\n";
}

void SvgWriter::vertical_text(double x, double y, const std::string& s, double size) {
  body_ += "<text x=\"" + n(x) + "\" y=\"" + n(y) + "\" font-size=\"" + n(size) + "\" text-anchor=\"middle\" fill=\"#222\"" +
           " transform=\"rotate(-90 " + n(x) + " " + n(y) + ")\">" + xml_escape(s) + "</text>\n";
}

std::string SvgWriter::str() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    n(width_) + "\" height=\"" + n(height_) + "\" viewBox=\"0 0 " + n(width_) + " " + n(height_) +
                    "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<title>" + xml_escape(title_) +
                    "</title>\n<rect x=\"0\" y=\"0\" width=\"" + n(width_) + "\" height=\"" + n(height_) +
                    "\" fill=\"white\"/>\n" + body_;
  for (int i = 0; i < open_groups_; ++i) out += "</g>\n";
  return out + "</svg>\n";
}

}  // namespace crawlsim
