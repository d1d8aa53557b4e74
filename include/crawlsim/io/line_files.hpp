// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace crawlsim {

/// @brief A CSV file read whole (RFC 4180 quoting): a header line and rows with exactly as many
/// cells. Every problem is a ConfigError naming `file:line` and the column, so a bad cell in a
/// timeline.csv or max_velocity.csv is bad input (exit 2), never a crash. The records of those
/// files read through it (io/run_reader.hpp, experiment/max_velocity_record.hpp).
class CsvTable {
 public:
  static CsvTable load(const std::string& path);
  static CsvTable parse(const std::string& text, const std::string& file);

  std::size_t rows() const { return lines_.size(); }
  std::size_t columns() const { return header_.size(); }
  bool has_column(const std::string& name) const;
  /// The header's column names, in their order.
  const std::vector<std::string>& header() const { return header_; }
  /// Index of a header column (ConfigError naming line 1 when missing).
  std::size_t column(const std::string& name) const;
  std::string text(std::size_t row, std::size_t col) const;
  /// A finite number (ConfigError otherwise).
  double number(std::size_t row, std::size_t col) const;
  /// A number within [lo, hi] (ConfigError "must be between lo and hi[ unit], found …" otherwise).
  double number_in(std::size_t row, std::size_t col, double lo, double hi, const std::string& unit = "") const;
  /// Empty cell: nothing; otherwise a finite number.
  std::optional<double> number_or_empty(std::size_t row, std::size_t col) const;
  /// Empty cell: nothing; otherwise number_in().
  std::optional<double> number_in_or_empty(std::size_t row, std::size_t col, double lo, double hi,
                                           const std::string& unit = "") const;
  [[noreturn]] void fail(std::size_t row, std::size_t col, const std::string& problem) const;

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::string cells_;                ///< every row's cells, one after the other (a few bytes per cell)
  std::vector<std::uint32_t> ends_;  ///< end of each cell in cells_, row by row
  std::vector<std::size_t> lines_;   ///< file line of each row
};

/// A cell as RFC 4180 writes it: quoted (quotes doubled) when it holds a comma, a quote or a
/// newline, else as it is (CsvTable reads a cell without a newline back as it was).
std::string csv_quoted(const std::string& cell);

/// @brief One line of a JSON Lines file: its 1-based line number and the parsed value.
struct JsonLine {
  std::size_t line = 0;
  nlohmann::json value;
  /// `file:line`, the file name used in messages about this line.
  std::string where(const std::string& file) const { return file + ":" + std::to_string(line); }
};

/// Parses the lines of a JSON Lines text one at a time (blank lines skipped) and hands each to
/// `visit` until it returns false, so that only one parsed line is held at a time; a malformed
/// line is a ConfigError naming `file:line`.
void for_each_jsonl(const std::string& text, const std::string& file, const std::function<bool(const JsonLine&)>& visit);

}  // namespace crawlsim
