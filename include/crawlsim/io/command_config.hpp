// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Commanded motion files (docs/configs.md, "Commanded motion") read into a
/// CommandSpec: JSON of type "segments" or "path", or a CSV command stream.

#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include "crawlsim/motion/command_spec.hpp"
#include "crawlsim/motion/motion_profile.hpp"

namespace crawlsim {

/// Parses a JSON commanded motion ("type": "segments" or "path"); ConfigError with the JSON pointer.
CommandSpec parse_command(const nlohmann::json& doc, const std::string& file);
/// Parses a CSV command stream (header exactly `t,vx,vy,omega`); ConfigError naming file:line.
CommandSpec parse_command_stream(const std::string& text, const std::string& file);
/// A commanded motion file: `.csv` is a command stream, anything else JSON.
CommandSpec load_command_file(const std::string& path);
/// Any motion file: Fig. 12's types (crab, turn, crab-turn) as MotionSpec, the commanded ones
/// (segments, path, a `.csv` stream) as CommandSpec.
std::variant<MotionSpec, CommandSpec> load_any_motion_file(const std::string& path);
/// What summary.json records of a commanded motion file (config.motion.command), so that the
/// run can be repeated from the summary alone: a segments or path file's JSON document as
/// read, a command stream's CSV text as a string; null for a spec made in code.
nlohmann::json command_document(const CommandSpec& spec);
/// A command stream as CSV text (header `t,vx,vy,omega`, shortest round-trip numbers).
std::string command_stream_to_csv(const StreamCommand& stream);

}  // namespace crawlsim
