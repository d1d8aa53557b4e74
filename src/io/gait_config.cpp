// SPDX-License-Identifier: MIT
#include "crawlsim/io/gait_config.hpp"

#include "crawlsim/io/json_reader.hpp"

namespace crawlsim {

namespace {
int read_count(const JsonNode& root, const std::string& key, int fallback, int minimum) {
  if (!root.has(key)) return fallback;
  const JsonNode n = root.at(key);
  const double v = n.as_number();
  if (v != static_cast<double>(static_cast<int>(v)) || v < minimum || v > 1000)
    n.fail("expected an integer from " + std::to_string(minimum) + " to 1000");
  return static_cast<int>(v);
}
}  // namespace

GaitParams parse_gait(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.allow_only({"$schema", "mode", "control_period", "tie_break", "disk_vertices", "lift_samples",
                   "wave_lookahead", "area_o_transfer", "o_rings", "next_lift_check", "next_lift_fraction", "strict_wave_nlt", "duty_factor", "min_piece_area", "arc_sample_step", "km_tolerance", "nominal"});
  GaitParams g;
  g.mode = *parse_gait_mode(root.one_of("mode", {"wave", "random", "periodic"}, std::string("wave")));
  if (root.has("duty_factor")) {
    const JsonNode b = root.at("duty_factor");
    const double beta = b.as_number();
    if (beta < 0.75 || beta >= 1.0) b.fail("duty factor must be in [0.75, 1) for a statically stable wave gait");
    g.duty_factor = beta;
  }
  g.control_period = root.number_or("control_period", g.control_period, NumberRule::Positive);
  g.tie_break = root.one_of("tie_break", {"nearest-nominal", "lexicographic"}, std::string("nearest-nominal")) ==
                        "nearest-nominal"
                    ? TieBreak::NearestNominal
                    : TieBreak::Lexicographic;
  g.disk_vertices = read_count(root, "disk_vertices", g.disk_vertices, 3);
  g.lift_samples = read_count(root, "lift_samples", g.lift_samples, 1);
  g.wave_lookahead = read_count(root, "wave_lookahead", g.wave_lookahead, 1);
  g.area_o_transfer =
      root.one_of("area_o_transfer", {"largest", "minimal"}, std::string("largest")) == "largest"
          ? AreaOTransfer::Largest
          : AreaOTransfer::Minimal;
  g.o_rings = read_count(root, "o_rings", g.o_rings, 1);
  g.next_lift_check = root.boolean_or("next_lift_check", g.next_lift_check);
  if (root.has("next_lift_fraction")) {
    const JsonNode f = root.at("next_lift_fraction");
    const double v = f.as_number(NumberRule::NonNegative);
    if (v > 1.0) f.fail("must be between 0 and 1");
    g.next_lift_fraction = v;
  }
  g.strict_wave_nlt = root.boolean_or("strict_wave_nlt", g.strict_wave_nlt);
  g.min_piece_area = root.number_or("min_piece_area", g.min_piece_area, NumberRule::NonNegative);
  g.arc_sample_step = root.number_or("arc_sample_step", g.arc_sample_step, NumberRule::Positive);
  g.nominal_stroke_front = root.one_of("nominal", {"centre", "stroke-front"}, std::string(g.nominal_stroke_front ? "stroke-front" : "centre")) == "stroke-front";
  g.km_tolerance = root.number_or("km_tolerance", g.km_tolerance, NumberRule::NonNegative);
  if (g.km_tolerance > 0.1) root.at("km_tolerance").fail("must be at most 0.1 m");
  return g;
}

GaitParams load_gait_file(const std::string& path) { return parse_gait(load_json_file(path), path); }

nlohmann::json gait_to_json(const GaitParams& g) {
  nlohmann::json j = {{"mode", gait_mode_name(g.mode)},
          {"control_period", g.control_period},
          {"tie_break", tie_break_name(g.tie_break)},
          {"km_tolerance", g.km_tolerance},
          {"nominal", g.nominal_stroke_front ? "stroke-front" : "centre"},
          {"disk_vertices", g.disk_vertices},
          {"lift_samples", g.lift_samples},
          {"wave_lookahead", g.wave_lookahead},
          {"area_o_transfer", g.area_o_transfer == AreaOTransfer::Largest ? "largest" : "minimal"},
          {"o_rings", g.o_rings},
          {"next_lift_check", g.next_lift_check},
          {"next_lift_fraction", g.next_lift_fraction},
          {"strict_wave_nlt", g.strict_wave_nlt},
          {"min_piece_area", g.min_piece_area},
          {"arc_sample_step", g.arc_sample_step}};
  if (g.duty_factor) j["duty_factor"] = *g.duty_factor;
  return j;
}

}  // namespace crawlsim
