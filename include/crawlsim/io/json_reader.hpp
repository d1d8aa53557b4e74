// SPDX-License-Identifier: MIT
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/leg_id.hpp"

namespace crawlsim {

/// Constraint on a number read from a config.
enum class NumberRule { Any, NonNegative, Positive };

/// @brief A validating view of one JSON value: knows its file and JSON pointer so that every
/// error it raises (ConfigError) says where the bad value is.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string file, std::string pointer);

  const nlohmann::json& raw() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return file_; }

  bool has(const std::string& key) const;
  JsonNode at(const std::string& key) const;  ///< required member of an object
  JsonNode at(std::size_t i) const;           ///< element of an array
  std::size_t array_size() const;             ///< requires an array

  void require_object() const;
  /// Rejects members whose names are not listed (typos must not be ignored silently).
  void allow_only(std::initializer_list<const char*> keys) const;

  double as_number(NumberRule rule = NumberRule::Any) const;
  double number(const std::string& key, NumberRule rule = NumberRule::Any) const;
  double number_or(const std::string& key, double fallback, NumberRule rule = NumberRule::Any) const;
  /// Angle: a number [rad] or a string such as "45deg".
  double angle(const std::string& key) const;
  double angle_or(const std::string& key, double fallback) const;
  std::string as_string() const;
  std::string string(const std::string& key) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;
  std::string one_of(const std::string& key, std::initializer_list<const char*> choices,
                     std::optional<std::string> fallback = std::nullopt) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  Vec2 as_vec2() const;
  Vec2 vec2(const std::string& key) const;

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string pointer_;
};

/// @brief Parses a JSON document; syntax errors become a ConfigError naming line and column.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
/// Reads and parses a file (missing or unreadable file: ConfigError).
nlohmann::json load_json_file(const std::string& path);

}  // namespace crawlsim
