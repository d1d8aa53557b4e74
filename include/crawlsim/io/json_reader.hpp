// SPDX-License-Identifier: MIT
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crawlsim/core/file_bounds.hpp"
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
  /// A finite number in [lo, hi] (io/limits.hpp holds the bounds).
  double as_number_in(double lo, double hi) const;
  double number_in(const std::string& key, double lo, double hi) const;
  double number_in_or(const std::string& key, double fallback, double lo, double hi) const;
  /// An integer (a JSON number without fraction) in [lo, hi].
  int as_integer_in(int lo, int hi) const;
  int integer_in_or(const std::string& key, int fallback, int lo, int hi) const;
  /// An angle (number [rad] or "45deg") with |angle| <= limit [rad].
  double angle_in_or(const std::string& key, double fallback, double limit) const;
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

/// Deepest nesting of arrays and objects accepted in a JSON document (configs need 4).
inline constexpr std::size_t kMaxJsonDepth = 64;

/// @brief Parses a JSON document. ConfigError on a syntax error (line and column), a duplicate
/// object key (its JSON pointer) or nesting deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);
/// Reads a whole file (ConfigError: missing, a directory, unreadable or larger than `max_bytes`).
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);
/// ConfigError when `path` exists and is not a regular file (a FIFO, device or folder where
/// crawlsim keeps a file of its own, such as a sweep's checkpoint.jsonl).
void require_regular_or_absent(const std::string& path);
/// Reads and parses a JSON file of at most `max_bytes`.
nlohmann::json load_json_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

}  // namespace crawlsim
