// SPDX-License-Identifier: MIT
#include "crawlsim/io/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/io/config_error.hpp"

namespace crawlsim {

namespace {
std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string type_name(const nlohmann::json& v) { return v.type_name(); }
}  // namespace

JsonNode::JsonNode(const nlohmann::json& value, std::string file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonNode::fail(const std::string& problem) const { throw ConfigError(file_, pointer_, problem); }

void JsonNode::require_object() const {
  if (!value_->is_object()) fail("expected an object, found " + type_name(*value_));
}

bool JsonNode::has(const std::string& key) const {
  require_object();
  return value_->contains(key);
}

JsonNode JsonNode::at(const std::string& key) const {
  require_object();
  auto it = value_->find(key);
  const std::string child = pointer_ + "/" + escape_pointer_token(key);
  if (it == value_->end()) throw ConfigError(file_, child, "missing required field");
  return JsonNode(*it, file_, child);
}

JsonNode JsonNode::at(std::size_t i) const {
  if (!value_->is_array()) fail("expected an array, found " + type_name(*value_));
  if (i >= value_->size()) fail("array has no element " + std::to_string(i));
  return JsonNode((*value_)[i], file_, pointer_ + "/" + std::to_string(i));
}

std::size_t JsonNode::array_size() const {
  if (!value_->is_array()) fail("expected an array, found " + type_name(*value_));
  return value_->size();
}

void JsonNode::allow_only(std::initializer_list<const char*> keys) const {
  require_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) {
      std::string list;
      for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
      throw ConfigError(file_, pointer_ + "/" + escape_pointer_token(it.key()),
                        "unknown field (allowed here: " + list + ")");
    }
  }
}

double JsonNode::as_number(NumberRule rule) const {
  if (!value_->is_number()) fail("expected a number, found " + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  if (rule == NumberRule::NonNegative && v < 0.0) fail("must not be negative, found " + value_->dump());
  if (rule == NumberRule::Positive && !(v > 0.0)) fail("must be positive, found " + value_->dump());
  return v;
}

double JsonNode::number(const std::string& key, NumberRule rule) const { return at(key).as_number(rule); }

double JsonNode::number_or(const std::string& key, double fallback, NumberRule rule) const {
  return has(key) ? number(key, rule) : fallback;
}

double JsonNode::angle(const std::string& key) const {
  JsonNode n = at(key);
  if (n.raw().is_string()) {
    auto a = parse_angle(n.raw().get<std::string>());
    if (!a) n.fail("expected an angle in radians or with a 'deg' suffix, found " + n.raw().dump());
    return *a;
  }
  return n.as_number();
}

double JsonNode::angle_or(const std::string& key, double fallback) const {
  return has(key) ? angle(key) : fallback;
}

std::string JsonNode::as_string() const {
  if (!value_->is_string()) fail("expected a string, found " + type_name(*value_));
  return value_->get<std::string>();
}

std::string JsonNode::string(const std::string& key) const { return at(key).as_string(); }

std::string JsonNode::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string JsonNode::one_of(const std::string& key, std::initializer_list<const char*> choices,
                             std::optional<std::string> fallback) const {
  if (!has(key) && fallback) return *fallback;
  JsonNode n = at(key);
  const std::string s = n.as_string();
  std::string list;
  for (const char* c : choices) {
    if (s == c) return s;
    list += (list.empty() ? "" : ", ") + std::string(c);
  }
  n.fail("expected one of " + list + ", found \"" + s + "\"");
}

bool JsonNode::boolean_or(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  JsonNode n = at(key);
  if (!n.raw().is_boolean()) n.fail("expected true or false, found " + type_name(n.raw()));
  return n.raw().get<bool>();
}

Vec2 JsonNode::as_vec2() const {
  if (!value_->is_array() || value_->size() != 2)
    fail("expected a point [x, y], found " + (value_->is_array() ? "an array of " + std::to_string(value_->size()) : type_name(*value_)));
  return Vec2(at(std::size_t{0}).as_number(), at(std::size_t{1}).as_number());
}

Vec2 JsonNode::vec2(const std::string& key) const { return at(key).as_vec2(); }

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    throw ConfigError(file, "", "malformed JSON at line " + std::to_string(line) + ", column " +
                                    std::to_string(col) + ": " + (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    throw ConfigError(file, "", "malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
}

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_json_text(ss.str(), path);
}

}  // namespace crawlsim
