// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief A sweep's result tables: starts.csv, runs.csv, max_velocity.csv and success_rate.csv texts.

#include <optional>
#include <string>
#include <vector>

#include "crawlsim/experiment/run_record.hpp"
#include "crawlsim/experiment/start_stance.hpp"
#include "crawlsim/experiment/sweep_spec.hpp"

namespace crawlsim {

/// starts.csv: one row per start (index, kind, draws, the four feet in B).
std::string starts_csv(const std::vector<StartStance>& stances);
/// runs.csv text for complete records (sorted by id).
std::string runs_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records);
/// max_velocity.csv: per gait and parameter, the highest successful speed, the highest speed
/// below which every grid speed succeeds, the first failure and the ratio to eq. (4)'s V_max,
/// then (crab sweeps) V_max(α), then the actuator peaks of the fastest successful run (empty
/// without a body mass): a torque column peak_torque_<joint>_Nm per name of `joint_names`
/// (envelope_joint_names of the robot, the order of the records' peak_torque_Nm). `vmax_alpha` holds V_max(α) per crab angle of spec.params (empty for
/// turns; nullopt where the theory does not apply); the ratio is taken to it for crab sweeps.
/// `vmax` (eq. 4) is nullopt when the robot breaks the theory's assumptions: its column and the
/// turn ratio are then empty.
/// With starts (spec.starts.count > 1) these columns describe start 0 and six more follow: the
/// number of starts and the min, quartiles (linear interpolation, quantile()), median and max over
/// starts of each start's highest successful speed. The rows are the record's
/// (experiment/max_velocity_record.hpp), which writes them and reads them back.
std::string max_velocity_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs,
                             const std::vector<RunRecord>& records, const std::vector<std::string>& joint_names,
                             std::optional<double> vmax, const std::vector<std::optional<double>>& vmax_alpha = {});
/// success_rate.csv: per gait, parameter, direction and grid speed, the number of starts run, of
/// those that succeeded, and their ratio.
std::string success_rate_csv(const SweepSpec& spec, const std::vector<RunSpec>& runs, const std::vector<RunRecord>& records);
/// The p-quantile (0 ≤ p ≤ 1) with linear interpolation between order statistics (R's type 7):
/// x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]), h = (n − 1)p. 0 for no values.
double quantile(std::vector<double> values, double p);

}  // namespace crawlsim
