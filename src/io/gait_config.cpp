// SPDX-License-Identifier: MIT
#include "crawlsim/io/gait_config.hpp"

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {


GaitParams parse_gait(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.allow_only({"$schema", "mode", "control_period", "tie_break", "disk_vertices", "lift_samples",
                   "wave_lookahead", "area_o_transfer", "area_o", "o_rings", "next_lift_check", "next_lift_fraction", "strict_wave_nlt", "duty_factor", "min_piece_area", "arc_sample_step", "km_tolerance", "nominal", "side_clearance"});
  if (root.has("$schema")) root.string("$schema");
  GaitParams g;
  g.mode = *parse_gait_mode(root.one_of("mode", {"wave", "random", "periodic"}, std::string("wave")));
  if (root.has("duty_factor")) {
    const JsonNode b = root.at("duty_factor");
    const double beta = b.as_number();
    if (beta < 0.75 || beta >= 1.0) b.fail("duty factor must be in [0.75, 1) for a statically stable wave gait");
    g.duty_factor = beta;
  }
  g.control_period = root.number_in_or("control_period", g.control_period, limits::kMinPeriod, limits::kMaxControlPeriod);
  g.tie_break = root.one_of("tie_break", {"nearest-nominal", "lexicographic"}, std::string("nearest-nominal")) ==
                        "nearest-nominal"
                    ? TieBreak::NearestNominal
                    : TieBreak::Lexicographic;
  g.disk_vertices = root.integer_in_or("disk_vertices", g.disk_vertices, 3, limits::kMaxDiskVertices);
  g.lift_samples = root.integer_in_or("lift_samples", g.lift_samples, 1, limits::kMaxLiftSamples);
  g.wave_lookahead = root.integer_in_or("wave_lookahead", g.wave_lookahead, 1, limits::kMaxLookahead);
  g.area_o_transfer =
      root.one_of("area_o_transfer", {"largest", "minimal"}, std::string("largest")) == "largest"
          ? AreaOTransfer::Largest
          : AreaOTransfer::Minimal;
  g.area_o = root.one_of("area_o", {"soft", "strict"}, std::string("soft")) == "soft" ? AreaOMode::Soft : AreaOMode::Strict;
  g.o_rings = root.integer_in_or("o_rings", g.o_rings, 1, limits::kMaxORings);
  if (g.lift_samples * g.o_rings > limits::kMaxLiftRingWork)
    root.at(root.has("o_rings") ? "o_rings" : "lift_samples")
        .fail("lift_samples × o_rings = " + std::to_string(g.lift_samples * g.o_rings) + " exceeds " +
              std::to_string(limits::kMaxLiftRingWork) + " (work per decision)");
  g.next_lift_check = root.boolean_or("next_lift_check", g.next_lift_check);
  if (root.has("next_lift_fraction")) {
    const JsonNode f = root.at("next_lift_fraction");
    const double v = f.as_number(NumberRule::NonNegative);
    if (v > 1.0) f.fail("must be between 0 and 1");
    g.next_lift_fraction = v;
  }
  g.strict_wave_nlt = root.boolean_or("strict_wave_nlt", g.strict_wave_nlt);
  g.min_piece_area = root.number_in_or("min_piece_area", g.min_piece_area, 0.0, limits::kMaxPieceArea);
  g.arc_sample_step = root.number_in_or("arc_sample_step", g.arc_sample_step, limits::kMinArcStep, limits::kMaxArcStep);
  g.nominal_stroke_front = root.one_of("nominal", {"centre", "stroke-front"}, std::string(g.nominal_stroke_front ? "stroke-front" : "centre")) == "stroke-front";
  g.km_tolerance = root.number_in_or("km_tolerance", g.km_tolerance, 0.0, 0.1);
  g.side_clearance = root.number_in_or("side_clearance", g.side_clearance, 0.0, 0.5);
  return g;
}

GaitParams load_gait_file(const std::string& path) { return parse_gait(load_json_file(path, kMaxConfigBytes), path); }

nlohmann::json gait_to_json(const GaitParams& g, bool resolved) {
  nlohmann::json j = {{"mode", gait_mode_name(g.mode)},
          {"control_period", g.control_period},
          {"tie_break", tie_break_name(g.tie_break)},
          {"km_tolerance", g.km_tolerance},
          {"nominal", g.nominal_stroke_front ? "stroke-front" : "centre"},
          {"side_clearance", g.side_clearance},
          {"disk_vertices", g.disk_vertices},
          {"lift_samples", g.lift_samples},
          {"wave_lookahead", g.wave_lookahead},
          {"area_o_transfer", g.area_o_transfer == AreaOTransfer::Largest ? "largest" : "minimal"},
          {"area_o", g.area_o == AreaOMode::Soft ? "soft" : "strict"},
          {"o_rings", g.o_rings},
          {"next_lift_check", g.next_lift_check},
          {"strict_wave_nlt", g.strict_wave_nlt},
          {"min_piece_area", g.min_piece_area},
          {"arc_sample_step", g.arc_sample_step}};
  if (g.duty_factor) j["duty_factor"] = *g.duty_factor;
  if (g.next_lift_fraction || (resolved && g.mode != GaitMode::Periodic))
    j["next_lift_fraction"] = g.next_lift_fraction_or_default();
  return j;
}

}  // namespace crawlsim
