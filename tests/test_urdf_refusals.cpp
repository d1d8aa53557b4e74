// SPDX-License-Identifier: MIT
// The URDF importer's refusals at the API (import_urdf_text): a ConfigError naming the file and
// the joint or link, never another exception; the imports that pass load and check. The command
// line (exit codes, nothing written) is tests/cli/urdf.sh; the contract under fuzzing is
// fuzz/fuzz_urdf.cpp, whose regression inputs are replayed here.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "crawlsim/core/errors.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/io/limits.hpp"
#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/io/urdf_import.hpp"

using namespace crawlsim;

namespace {

const std::string kSource = CRAWLSIM_SOURCE_DIR;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

UrdfImportOptions at_height(double h) {
  UrdfImportOptions o;
  o.height_m = h;
  return o;
}

/// The ConfigError of importing `xml` (FAIL when it imports or throws anything else).
ConfigError refusal(const std::string& xml, const std::string& file = "t.urdf") {
  try {
    import_urdf_text(xml, file, at_height(0.4));
  } catch (const ConfigError& e) {
    return e;
  }
  FAIL("imported: " << file);
  throw std::logic_error("unreachable");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

const std::string kMinimal = read_text(kSource + "/tests/data/fuzz-seeds/urdf-minimal.urdf");

}  // namespace

TEST_CASE("the bad-URDF corpus is refused with a ConfigError naming the file and the joint or link", "[urdf]") {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/tests/data/urdf/bad")) {
    if (entry.path().extension() != ".urdf") continue;
    ++n;
    const std::string path = entry.path().string();
    std::string expect = read_text(entry.path().parent_path() / (entry.path().stem().string() + ".expect"));
    while (!expect.empty() && expect.back() == '\n') expect.pop_back();
    INFO(path);
    const ConfigError e = refusal(read_text(path), path);
    CHECK(e.file() == path);
    CHECK_THAT(std::string(e.what()), Catch::Contains(expect));
  }
  CHECK(n >= 15);
}

TEST_CASE("the corpus' template imports, and the robot loads", "[urdf][heavy]") {
  const UrdfImport imp = import_urdf_text(kMinimal, "minimal.urdf", at_height(0.4));
  CHECK(parse_robot(parse_json_text(imp.robot.dump(2), "robot.json"), "robot.json").model.legs.size() == 4);
}

TEST_CASE("a refusal of the imported document names the URDF link behind its JSON pointer", "[urdf][heavy]") {
  // four hip links of 9e5 kg each: every mass within bounds, their sum (the body's) is not
  const ConfigError e = refusal(replaced(kMinimal, "<mass value=\"0.6\"/>", "<mass value=\"900000\"/>"));
  CHECK(e.pointer() == "link trunk");
  CHECK_THAT(e.problem(), Catch::Contains("/body/mass"));
}

TEST_CASE("a URDF of more than kMaxUrdfElements links is refused before it is parsed", "[urdf]") {
  std::string xml = "<robot name=\"deep\"><link name=\"l0\"/>";
  for (std::size_t i = 1; i <= limits::kMaxUrdfElements; ++i)
    xml += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) + "\" type=\"fixed\"><parent link=\"l" +
           std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) + "\"/></joint>";
  xml += "</robot>";
  CHECK_THAT(refusal(xml).problem(), Catch::Contains("holds 10001 links, more than 10000"));
}

TEST_CASE("an origin composed from fixed joints beyond 100 m is refused at the leg joint", "[urdf]") {
  // the trunk's fixed child 'mount' 90 m out carries LF's hip 90 m further: each origin is in bounds
  std::string xml = replaced(kMinimal, "<joint name=\"LF_hip_abduct\" type=\"revolute\">\n    <parent link=\"trunk\"/>",
                             "<joint name=\"mount\" type=\"fixed\"><parent link=\"trunk\"/><child link=\"mount\"/>"
                             "<origin xyz=\"90 0 0\"/></joint><link name=\"mount\"/>\n"
                             "  <joint name=\"LF_hip_abduct\" type=\"revolute\">\n    <parent link=\"mount\"/>");
  xml = replaced(xml, "<origin xyz=\"0.3 0.1 0\"", "<origin xyz=\"90 0.1 0\"");
  const ConfigError e = refusal(xml);
  CHECK(e.pointer() == "joint LF_hip_abduct");
  CHECK_THAT(e.problem(), Catch::Contains("lies more than 100 m"));
}
