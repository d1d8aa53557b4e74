// SPDX-License-Identifier: MIT
#include "crawlsim/experiment/sweep_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/core/tolerances.hpp"
#include "crawlsim/io/json_reader.hpp"

namespace crawlsim {

namespace {

namespace fs = std::filesystem;

/// @brief One sweep cell's speed at its crab angle and curvature.
struct Measurement {
  std::string gait;
  double crab_angle_deg = 0.0, curvature = 0.0, speed = 0.0;
};

std::vector<std::pair<std::string, std::string>> sweep_files(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw ConfigError(dir, "", fs::exists(dir, ec) ? "is not a folder (expected a sweep or reproduce folder)"
                                                   : "no such folder (expected a sweep or reproduce folder)");
  const std::string own = dir + "/max_velocity.csv";
  if (fs::exists(own, ec)) return {{own, ""}};
  std::vector<std::pair<std::string, std::string>> files;
  for (const char* motion : {"crab", "turn", "crab-turn"}) {
    const std::string f = dir + "/" + motion + "/max_velocity.csv";
    if (fs::exists(f, ec)) files.emplace_back(f, motion);
  }
  if (files.empty())
    throw ConfigError(own, "", "no such file: the folder holds no sweep results (a sweep's max_velocity.csv, or a "
                               "reproduce folder's crab/, turn/ and crab-turn/ sweeps)");
  return files;
}

void add_measurements(const std::string& file, const std::string& motion, double q, std::vector<Measurement>& out) {
  const MaxVelocityTable table = parse_max_velocity(read_input_file(file), file, motion);
  if (table.density)
    throw ConfigError(file + ":1", "", "a terrain sweep (column terrain_density): the envelope is built from sweeps on open ground");
  for (const MaxVelocityRow& r : table.rows) {
    if (r.gait == "periodic") continue;
    Measurement m{r.gait, 0.0, 0.0, row_quantile(r, q)};
    if (table.crab) m.crab_angle_deg = normalized_degrees(r.crab_angle_deg);
    else m.curvature = (r.direction == "right" ? -1.0 : 1.0) / r.param;
    out.push_back(m);
  }
}

std::vector<double> nodes(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  std::vector<double> out;
  for (double v : values)
    if (out.empty() || v - out.back() > kGridTolerance) out.push_back(v);
  return out;
}

std::size_t node_of(const std::vector<double>& axis, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i)
    if (std::abs(axis[i] - v) < std::abs(axis[best] - v)) best = i;
  return best;
}

EnvelopeTable table_of(const std::string& gait, const std::vector<Measurement>& all) {
  EnvelopeTable t;
  t.gait = gait;
  std::vector<double> angles, curvatures;
  for (const Measurement& m : all)
    if (m.gait == gait) {
      angles.push_back(m.crab_angle_deg);
      curvatures.push_back(m.curvature);
    }
  t.crab_angles_deg = nodes(angles);
  t.curvatures = nodes(curvatures);
  const std::size_t na = t.crab_angles_deg.size(), nc = t.curvatures.size();
  std::vector<std::vector<std::optional<double>>> measured(na, std::vector<std::optional<double>>(nc));
  for (const Measurement& m : all)
    if (m.gait == gait) {
      auto& cell = measured[node_of(t.crab_angles_deg, m.crab_angle_deg)][node_of(t.curvatures, m.curvature)];
      cell = cell ? std::min(*cell, m.speed) : m.speed;
    }
  t.speeds.assign(na, std::vector<double>(nc, 0.0));
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nc; ++j) {
      if (measured[i][j]) {
        t.speeds[i][j] = *measured[i][j];
        continue;
      }
      std::optional<double> low;
      for (std::size_t k = 0; k < nc; ++k)
        if (measured[i][k]) low = low ? std::min(*low, *measured[i][k]) : *measured[i][k];
      for (std::size_t k = 0; k < na; ++k)
        if (measured[k][j]) low = low ? std::min(*low, *measured[k][j]) : *measured[k][j];
      t.speeds[i][j] = low.value_or(0.0);
    }
  return t;
}

}  // namespace

double row_quantile(const MaxVelocityRow& row, double q) {
  if (!row.spread) return row.max_success;
  const std::array<double, 5>& s = *row.spread;
  const double h = std::clamp(q, 0.0, 1.0) * 4.0;
  const std::size_t k = static_cast<std::size_t>(std::floor(h));
  if (k >= 4) return s[4];
  return s[k] + (h - static_cast<double>(k)) * (s[k + 1] - s[k]);
}

VelocityEnvelope build_envelope(const std::string& dir, const EnvelopeBuildParams& params) {
  std::vector<Measurement> all;
  std::string first_file;
  for (const auto& [file, motion] : sweep_files(dir)) {
    if (first_file.empty()) first_file = file;
    add_measurements(file, motion, params.quantile, all);
  }
  VelocityEnvelope env;
  env.source = dir;
  env.quantile = params.quantile;
  for (const char* gait : {"wave", "random"})
    if (std::any_of(all.begin(), all.end(), [&](const Measurement& m) { return m.gait == gait; }))
      env.tables.push_back(table_of(gait, all));
  if (env.tables.empty())
    throw ConfigError(first_file, "", "no rows of the wave or random gait (the periodic gait cannot run commanded motions)");
  return env;
}

}  // namespace crawlsim
