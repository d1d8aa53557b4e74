// SPDX-License-Identifier: MIT
#include "crawlsim/report/terrain_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "crawlsim/core/format.hpp"

namespace crawlsim {

namespace {
/// The figure's scale spans at least this [m] along x, so an empty box still has one.
constexpr double kMinTerrainSpan = 1e-9;
}  // namespace

void draw_terrain(SvgWriter& svg, const Terrain& terrain, const Vec2& lo_W, const Vec2& hi_W, const SvgMap& to_svg) {
  std::vector<ForbiddenPart> parts;
  terrain.parts_in_box(lo_W, hi_W, parts);
  svg.begin_group("terrain");
  for (const auto& part : parts) {
    std::vector<std::pair<double, double>> pts;
    for (const Vec2& v : part.vertices_W) pts.push_back(to_svg(v.cwiseMax(lo_W).cwiseMin(hi_W)));
    svg.polyline(pts, "none", 0.0, true, "#5d4037", "", 0.55);
  }
  svg.end_group();
}

std::string terrain_figure(const Terrain& terrain, const Vec2& lo_W, const Vec2& hi_W, const std::string& title) {
  const double W = 1000, margin = 40, top = 50;
  const Vec2 span = hi_W - lo_W;
  const double scale = (W - 2 * margin) / std::max(span.x(), kMinTerrainSpan);
  const double H = top + span.y() * scale + 50;
  const SvgMap map = [&](const Vec2& p) {
    return std::make_pair(margin + (p.x() - lo_W.x()) * scale, top + (hi_W.y() - p.y()) * scale);
  };
  SvgWriter svg(W, H, title);
  svg.text(W / 2, 28, title, 14, "middle", "#222", true);
  svg.begin_group("grid");
  for (double x = std::ceil(lo_W.x()); x <= hi_W.x(); x += 1.0) {
    const auto a = map(Vec2(x, lo_W.y())), b = map(Vec2(x, hi_W.y()));
    svg.line(a.first, a.second, b.first, b.second, SvgWriter::kGrid);
  }
  for (double y = std::ceil(lo_W.y()); y <= hi_W.y(); y += 1.0) {
    const auto a = map(Vec2(lo_W.x(), y)), b = map(Vec2(hi_W.x(), y));
    svg.line(a.first, a.second, b.first, b.second, SvgWriter::kGrid);
  }
  svg.end_group();
  draw_terrain(svg, terrain, lo_W, hi_W, map);
  const auto [forbidden, all] = terrain.cell_count(lo_W, hi_W);
  svg.text(margin, H - 14,
           "grid 1 m; brown: forbidden" +
               (all > 0 ? "; " + std::to_string(forbidden) + " of " + std::to_string(all) + " cells (" +
                              format_double(100.0 * forbidden / all, "%.1f") + " %)"
                        : std::string()),
           11);
  return svg.str();
}

}  // namespace crawlsim
