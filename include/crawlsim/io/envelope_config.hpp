// SPDX-License-Identifier: MIT
#pragma once

/// @file
/// @brief Envelope files (docs/configs.md, "Envelope"; schema configs/schema/envelope.schema.json):
/// the VelocityEnvelope that `crawlsim envelope` writes and `simulate --envelope` reads.

#include <string>

#include <nlohmann/json.hpp>

#include "crawlsim/motion/velocity_envelope.hpp"

namespace crawlsim {

/// The `$schema` an envelope file carries (written, and required on reading).
inline constexpr const char* kEnvelopeSchema = "configs/schema/envelope.schema.json";

/// Parses an envelope document; ConfigError naming the file and JSON pointer (a wrong `$schema`,
/// unknown keys, axes not strictly increasing or out of bounds, a missing or extra table entry,
/// a negative or non-finite speed, a repeated gait).
VelocityEnvelope parse_envelope(const nlohmann::json& doc, const std::string& file);
/// Reads an envelope file (at most kMaxConfigBytes).
VelocityEnvelope load_envelope_file(const std::string& path);
/// The envelope's document (`file` is not part of it).
nlohmann::json envelope_to_json(const VelocityEnvelope& envelope);
/// The envelope file's text: the document, one line per key, per axis and per table row (a
/// crab angle's speeds over the curvatures), a final newline.
std::string envelope_text(const VelocityEnvelope& envelope);

}  // namespace crawlsim
