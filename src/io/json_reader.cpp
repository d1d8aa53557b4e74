// SPDX-License-Identifier: MIT
#include "crawlsim/io/json_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <array>
#include <fstream>
#include <sstream>

#include "crawlsim/core/angle.hpp"
#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/limits.hpp"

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

double JsonNode::as_number_in(double lo, double hi) const {
  const double v = as_number();
  if (v < lo || v > hi) fail("must be " + limits::range_text(lo, hi) + ", found " + value_->dump());
  return v;
}

double JsonNode::number_in(const std::string& key, double lo, double hi) const { return at(key).as_number_in(lo, hi); }

double JsonNode::number_in_or(const std::string& key, double fallback, double lo, double hi) const {
  return has(key) ? number_in(key, lo, hi) : fallback;
}

int JsonNode::as_integer_in(int lo, int hi) const {
  const double v = as_number();
  if (v != std::floor(v) || v < lo || v > hi)
    fail("expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " + value_->dump());
  return static_cast<int>(v);
}

int JsonNode::integer_in_or(const std::string& key, int fallback, int lo, int hi) const {
  return has(key) ? at(key).as_integer_in(lo, hi) : fallback;
}

double JsonNode::angle_in_or(const std::string& key, double fallback, double limit) const {
  if (!has(key)) return fallback;
  const double a = angle(key);
  if (std::abs(a) > limit) at(key).fail("angle must be " + limits::range_text(-limit, limit) + " rad");
  return a;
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

namespace {

/// Builds the DOM like nlohmann's own SAX parser, but refuses duplicate keys and deep nesting.
class StrictDomBuilder : public nlohmann::json_sax<nlohmann::json> {
 public:
  using json = nlohmann::json;
  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    if (stack_.back().node->contains(k)) return refuse(pointer() + "/" + escape_pointer_token(k), "duplicate key \"" + k + "\"");
    key_ = std::move(k);
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    syntax_position_ = position;
    syntax_message_ = e.what();
    return false;
  }

  json root;
  std::string error_pointer, error_problem;
  std::size_t syntax_position_ = 0;
  std::string syntax_message_;

 private:
  struct Level {
    json* node;
    std::string token;
  };
  bool refuse(std::string where, std::string problem) {
    error_pointer = std::move(where);
    error_problem = std::move(problem);
    return false;
  }
  std::string pointer() const {
    std::string p;
    for (std::size_t i = 1; i < stack_.size(); ++i) p += "/" + stack_[i].token;
    return p;
  }
  json* place(json&& v, std::string& token) {
    if (stack_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& parent = *stack_.back().node;
    if (parent.is_array()) {
      token = std::to_string(parent.size());
      parent.push_back(std::move(v));
      return &parent.back();
    }
    token = escape_pointer_token(key_);
    return &(parent[key_] = std::move(v));
  }
  bool put(json&& v) {
    std::string token;
    place(std::move(v), token);
    return true;
  }
  bool open(json&& v) {
    if (stack_.size() >= kMaxJsonDepth)
      return refuse(pointer(), "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    std::string token;
    json* node = place(std::move(v), token);
    stack_.push_back({node, token});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::vector<Level> stack_;
  std::string key_;
};

[[noreturn]] void syntax_error(const std::string& text, const std::string& file, std::size_t byte, const std::string& what) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  auto pos = what.find("syntax error");
  if (pos == std::string::npos && what.rfind("[json.exception.", 0) == 0 && what.find("] ") != std::string::npos)
    pos = what.find("] ") + 2;
  throw ConfigError(file, "", "malformed JSON at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " +
                                  (pos == std::string::npos ? what : what.substr(pos)));
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  StrictDomBuilder builder;
  bool ok = false;
  try {
    ok = nlohmann::json::sax_parse(text, &builder);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    throw ConfigError(file, "", "malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
  }
  if (ok) return std::move(builder.root);
  if (!builder.error_problem.empty()) throw ConfigError(file, builder.error_pointer, builder.error_problem);
  syntax_error(text, file, builder.syntax_position_, builder.syntax_message_);
}

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  const std::string too_large = "file is larger than " + std::to_string(max_bytes >> 20) + " MiB";
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ConfigError(path, "", std::string("cannot open file: ") + std::strerror(errno));
  const struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw ConfigError(path, "", std::string("cannot read file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw ConfigError(path, "", "is a directory, expected a file");
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode)) throw ConfigError(path, "", "is not a regular file or a pipe");
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes)
    throw ConfigError(path, "", too_large);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);  // a pipe without a writer reads as empty
  std::string data;
  std::array<char, 1 << 16> buf{};
  for (;;) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw ConfigError(path, "", std::string("cannot read file: ") + std::strerror(errno));
    if (n == 0) break;
    data.append(buf.data(), static_cast<std::size_t>(n));
    if (data.size() > max_bytes) throw ConfigError(path, "", too_large);
  }
  return data;
}

void require_regular_or_absent(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  if (!S_ISREG(st.st_mode)) throw ConfigError(path, "", "is not a regular file");
}

nlohmann::json load_json_file(const std::string& path, std::size_t max_bytes) {
  return parse_json_text(read_input_file(path, max_bytes), path);
}

}  // namespace crawlsim
