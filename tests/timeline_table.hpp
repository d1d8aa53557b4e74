// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace crawlsim::test {

/// @brief A timeline.csv read by its header: every cell is addressed by the column's name, so
/// a test does not depend on where a column sits (an empty cell stays empty).
struct TimelineTable {
  std::map<std::string, std::size_t> col;
  std::vector<std::vector<std::string>> rows;

  bool has(const std::string& name) const { return col.count(name) > 0; }
  double at(std::size_t r, const std::string& name) const { return std::stod(rows[r][col.at(name)]); }
  const std::string& text(std::size_t r, const std::string& name) const { return rows[r][col.at(name)]; }
  bool empty(std::size_t r, const std::string& name) const { return text(r, name).empty(); }

  static TimelineTable parse(const std::string& csv) {
    TimelineTable t;
    std::istringstream in(csv);
    std::string line;
    const auto split = [](const std::string& l) {
      std::vector<std::string> f;
      std::string c;
      std::stringstream ss(l);
      while (std::getline(ss, c, ',')) f.push_back(c);
      if (!l.empty() && l.back() == ',') f.emplace_back();
      return f;
    };
    std::getline(in, line);
    const auto head = split(line);
    for (std::size_t i = 0; i < head.size(); ++i) t.col[head[i]] = i;
    while (std::getline(in, line)) {
      auto f = split(line);
      f.resize(head.size());
      t.rows.push_back(f);
    }
    return t;
  }
};

}  // namespace crawlsim::test
