// SPDX-License-Identifier: MIT
#include "crawlsim/io/envelope_config.hpp"

#include "crawlsim/core/file_bounds.hpp"
#include "crawlsim/core/format.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"

namespace crawlsim {

namespace {

std::vector<double> axis(const JsonNode& list, double lo, double hi, bool half_open) {
  const std::size_t n = list.array_size();
  if (n == 0) list.fail("expected at least one value");
  if (n > limits::kMaxEnvelopeAxis)
    list.fail("at most " + std::to_string(limits::kMaxEnvelopeAxis) + " values, found " + std::to_string(n));
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonNode item = list.at(i);
    const double v = item.as_number_in(lo, hi);
    if (half_open && v >= hi) item.fail("must be less than " + format_shortest(hi));
    if (i > 0 && !(v > values.back()))
      item.fail("the values must increase strictly, found " + item.raw().dump() + " after " + format_shortest(values.back()));
    values.push_back(v);
  }
  return values;
}

EnvelopeTable parse_table(const JsonNode& t) {
  t.allow_only({"gait", "crab_angles_deg", "curvatures_per_m", "speeds_mps"});
  EnvelopeTable table;
  table.gait = t.one_of("gait", {"wave", "random"});
  table.crab_angles_deg = axis(t.at("crab_angles_deg"), 0.0, 360.0, true);
  const double max_curvature = 1.0 / limits::kMinRadius;
  table.curvatures = axis(t.at("curvatures_per_m"), -max_curvature, max_curvature, false);
  if (table.crab_angles_deg.size() * table.curvatures.size() > limits::kMaxEnvelopeCells)
    t.fail("more than " + std::to_string(limits::kMaxEnvelopeCells) + " table entries");
  const JsonNode rows = t.at("speeds_mps");
  if (rows.array_size() != table.crab_angles_deg.size())
    rows.fail("expected one row per crab angle (" + std::to_string(table.crab_angles_deg.size()) + "), found " +
              std::to_string(rows.array_size()));
  for (std::size_t i = 0; i < table.crab_angles_deg.size(); ++i) {
    const JsonNode row = rows.at(i);
    if (row.array_size() != table.curvatures.size())
      row.fail("expected one speed per curvature (" + std::to_string(table.curvatures.size()) + "), found " +
               std::to_string(row.array_size()));
    std::vector<double> speeds;
    for (std::size_t j = 0; j < table.curvatures.size(); ++j) speeds.push_back(row.at(j).as_number_in(0.0, limits::kMaxSpeed));
    table.speeds.push_back(std::move(speeds));
  }
  return table;
}

}  // namespace

VelocityEnvelope parse_envelope(const nlohmann::json& doc, const std::string& file) {
  const JsonNode root(doc, file, "");
  root.allow_only({"$schema", "source", "quantile", "tables"});
  const std::string schema = root.string("$schema");
  if (schema.size() < 20 || schema.compare(schema.size() - 20, 20, "envelope.schema.json") != 0)
    root.at("$schema").fail(std::string("expected an envelope file (\"") + kEnvelopeSchema + "\"), found \"" + schema + "\"");
  VelocityEnvelope env;
  env.file = file;
  env.source = root.string("source");
  env.quantile = root.number_in("quantile", 0.0, 1.0);
  const JsonNode tables = root.at("tables");
  if (tables.array_size() == 0) tables.fail("expected at least one table");
  for (std::size_t i = 0; i < tables.array_size(); ++i) {
    EnvelopeTable t = parse_table(tables.at(i));
    if (env.table_for(t.gait)) tables.at(i).at("gait").fail("a second table of the " + t.gait + " gait");
    env.tables.push_back(std::move(t));
  }
  return env;
}

VelocityEnvelope load_envelope_file(const std::string& path) {
  return parse_envelope(load_json_file(path, kMaxConfigBytes), path);
}

nlohmann::json envelope_to_json(const VelocityEnvelope& envelope) {
  nlohmann::json tables = nlohmann::json::array();
  for (const EnvelopeTable& t : envelope.tables)
    tables.push_back({{"gait", t.gait}, {"crab_angles_deg", t.crab_angles_deg}, {"curvatures_per_m", t.curvatures},
                      {"speeds_mps", t.speeds}});
  return {{"$schema", kEnvelopeSchema}, {"source", envelope.source}, {"quantile", envelope.quantile}, {"tables", tables}};
}

namespace {

std::string row_text(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + nlohmann::json(values[i]).dump();
  return out + "]";
}

}  // namespace

std::string envelope_text(const VelocityEnvelope& envelope) {
  const nlohmann::json doc = envelope_to_json(envelope);
  std::string out = "{\n  \"$schema\": " + doc["$schema"].dump() + ",\n  \"source\": " + doc["source"].dump() +
                    ",\n  \"quantile\": " + doc["quantile"].dump() + ",\n  \"tables\": [";
  for (std::size_t k = 0; k < envelope.tables.size(); ++k) {
    const EnvelopeTable& t = envelope.tables[k];
    out += std::string(k ? "," : "") + "\n    {\n      \"gait\": " + nlohmann::json(t.gait).dump() +
           ",\n      \"crab_angles_deg\": " + row_text(t.crab_angles_deg) + ",\n      \"curvatures_per_m\": " +
           row_text(t.curvatures) + ",\n      \"speeds_mps\": [";
    for (std::size_t i = 0; i < t.speeds.size(); ++i) out += std::string(i ? "," : "") + "\n        " + row_text(t.speeds[i]);
    out += "\n      ]\n    }";
  }
  return out + "\n  ]\n}\n";
}

}  // namespace crawlsim
