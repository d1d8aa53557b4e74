// SPDX-License-Identifier: MIT
#include "crawlsim/io/run_reader.hpp"

#include <limits>

#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/line_files.hpp"

namespace crawlsim {

namespace {

/// A timeline.csv's cells: the CSV table, with the bounds of docs/configs.md.
class CsvTimelineCells final : public TimelineCells {
 public:
  CsvTimelineCells(const CsvTable& csv, std::string file) : csv_(csv), file_(std::move(file)) {}
  const std::string& file() const override { return file_; }
  std::size_t rows() const override { return csv_.rows(); }
  std::optional<std::size_t> find(const std::string& name) const override {
    if (!csv_.has_column(name)) return std::nullopt;
    return csv_.column(name);
  }
  std::size_t column(const std::string& name) const override { return csv_.column(name); }
  std::string text(std::size_t r, std::size_t c) const override { return csv_.text(r, c); }
  double time(std::size_t r, std::size_t c) const override { return csv_.number_in(r, c, 0.0, limits::kMaxDuration, "s"); }
  double coordinate(std::size_t r, std::size_t c) const override {
    return csv_.number_in(r, c, -limits::kMaxWorldCoordinate, limits::kMaxWorldCoordinate, "m");
  }
  std::optional<double> coordinate_or_empty(std::size_t r, std::size_t c) const override {
    return csv_.number_in_or_empty(r, c, -limits::kMaxWorldCoordinate, limits::kMaxWorldCoordinate, "m");
  }
  double number(std::size_t r, std::size_t c) const override { return csv_.number(r, c); }
  std::optional<double> number_in_or_empty(std::size_t r, std::size_t c, double lo, double hi,
                                           const char* unit) const override {
    return csv_.number_in_or_empty(r, c, lo, hi, unit);
  }

 private:
  void raise(std::size_t r, std::size_t c, const std::string& problem) const override { csv_.fail(r, c, problem); }
  const CsvTable& csv_;
  std::string file_;
};

/// An events.jsonl line's fields: the JSON reader's checked view, with the bounds of docs/configs.md.
class JsonEventFields final : public EventFields {
 public:
  explicit JsonEventFields(JsonNode node) : node_(std::move(node)) {}
  bool has(const char* key) const override { return node_.has(key); }
  bool is_null(const char* key) const override { return node_.at(key).raw().is_null(); }
  std::string text(const char* key) const override { return node_.string(key); }
  bool flag(const char* key) const override {
    const JsonNode n = node_.at(key);
    if (!n.raw().is_boolean()) n.fail("expected true or false, found " + std::string(n.raw().type_name()));
    return n.raw().get<bool>();
  }
  double time(const char* key) const override { return node_.number_in(key, 0.0, limits::kMaxDuration); }
  double number(const char* key) const override { return node_.number(key); }
  int count(const char* key) const override { return node_.at(key).as_integer_in(0, std::numeric_limits<int>::max()); }
  LegId leg(const char* key) const override {
    const JsonNode n = node_.at(key);
    const auto leg = parse_leg(n.as_string());
    if (!leg) n.fail("unknown leg name (expected LF, RF, RR or LR)");
    return *leg;
  }
  Vec2 point(const char* key) const override { return limits::world_point(node_.at(key)); }
  std::unique_ptr<EventFields> object(const char* key) const override {
    const JsonNode n = node_.at(key);
    n.require_object();
    return std::make_unique<JsonEventFields>(n);
  }
  std::vector<std::unique_ptr<EventFields>> objects(const char* key) const override {
    const JsonNode n = node_.at(key);
    std::vector<std::unique_ptr<EventFields>> out;
    for (std::size_t i = 0, size = n.array_size(); i < size; ++i) {
      const JsonNode item = n.at(i);
      item.require_object();
      out.push_back(std::make_unique<JsonEventFields>(item));
    }
    return out;
  }

 private:
  void raise(const char* key, const std::string& problem) const override { node_.at(key).fail(problem); }
  JsonNode node_;
};

}  // namespace

RunTimeline read_timeline(const std::string& text, const std::string& file) {
  const CsvTable csv = CsvTable::parse(text, file);
  return read_timeline(CsvTimelineCells(csv, file));
}

void for_each_event(const std::string& text, const std::string& file,
                    const std::function<bool(const RunEvent&, const std::string&)>& visit) {
  for_each_jsonl(text, file, [&](const JsonLine& l) {
    const std::string where = l.where(file);
    return visit(read_event(JsonEventFields(JsonNode(l.value, where, ""))), where);
  });
}

}  // namespace crawlsim
