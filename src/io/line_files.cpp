// SPDX-License-Identifier: MIT
#include "crawlsim/io/line_files.hpp"

#include <algorithm>
#include <stdexcept>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/json_reader.hpp"

namespace crawlsim {

namespace {

std::vector<std::string> split_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (quoted) throw ConfigError(where, "", "unterminated quoted cell");
  out.push_back(cur);
  return out;
}

std::string strip_cr(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

}  // namespace

CsvTable CsvTable::load(const std::string& path) { return parse(read_input_file(path), path); }

CsvTable CsvTable::parse(const std::string& text, const std::string& file) {
  CsvTable t;
  t.file_ = file;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = strip_cr(line);
    if (line.empty()) continue;
    const std::string where = file + ":" + std::to_string(n);
    auto cells = split_csv_line(line, where);
    if (t.header_.empty()) {
      t.header_ = std::move(cells);
      continue;
    }
    if (cells.size() != t.header_.size())
      throw ConfigError(where, "", "expected " + std::to_string(t.header_.size()) + " cells as in the header, found " +
                                       std::to_string(cells.size()));
    for (const std::string& cell : cells) {
      t.cells_ += cell;
      t.ends_.push_back(static_cast<std::uint32_t>(t.cells_.size()));
    }
    t.lines_.push_back(n);
  }
  if (t.header_.empty()) throw ConfigError(file, "", "empty file (expected a CSV header line)");
  return t;
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) throw ConfigError(file_ + ":1", "", "no column \"" + name + "\" in the header");
  return static_cast<std::size_t>(it - header_.begin());
}

std::string CsvTable::text(std::size_t row, std::size_t col) const {
  if (row >= rows() || col >= header_.size()) throw std::out_of_range("CsvTable::text");
  const std::size_t k = row * header_.size() + col;
  const std::size_t begin = k == 0 ? 0 : ends_[k - 1];
  return cells_.substr(begin, ends_[k] - begin);
}

void CsvTable::fail(std::size_t row, std::size_t col, const std::string& problem) const {
  throw ConfigError(file_ + ":" + std::to_string(lines_.at(row)), "column " + header_.at(col), problem);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string cell = text(row, col);
  const auto v = parse_number(cell);
  if (!v) fail(row, col, "expected a finite number, found \"" + cell + "\"");
  return *v;
}

double CsvTable::number_in(std::size_t row, std::size_t col, double lo, double hi, const std::string& unit) const {
  const double v = number(row, col);
  if (v < lo || v > hi)
    fail(row, col, "must be " + limits::range_text(lo, hi) + (unit.empty() ? "" : " " + unit) + ", found " + text(row, col));
  return v;
}

std::optional<double> CsvTable::number_or_empty(std::size_t row, std::size_t col) const {
  if (text(row, col).empty()) return std::nullopt;
  return number(row, col);
}

std::optional<double> CsvTable::number_in_or_empty(std::size_t row, std::size_t col, double lo, double hi,
                                                   const std::string& unit) const {
  if (text(row, col).empty()) return std::nullopt;
  return number_in(row, col, lo, hi, unit);
}

std::string csv_quoted(const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) return cell;
  std::string out = "\"";
  for (char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void for_each_jsonl(const std::string& text, const std::string& path, const std::function<bool(const JsonLine&)>& visit) {
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    line = strip_cr(line);
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!visit(JsonLine{n, parse_json_text(line, path + ":" + std::to_string(n))})) return;
  }
}

}  // namespace crawlsim
