// SPDX-License-Identifier: MIT
#include "crawlsim/report/report.hpp"

#include <array>
#include <filesystem>

#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/report/markdown_html.hpp"
#include "crawlsim/report/report_results.hpp"
#include "crawlsim/report/report_sections.hpp"

namespace crawlsim {

namespace {

constexpr const char* kPageTitle = "# crawlsim reproduction of Dresscher et al. (SIMPAR 2014), Fig. 13 and eq. (5)\n\n";
constexpr const char* kHtmlHead =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crawlsim report</title>\n"
    "<style>body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;max-width:900px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 8px;text-align:left}"
    "th{background:#eee}img{max-width:100%;margin:1em 0;border:1px solid #ddd}"
    "code{background:#f4f4f4;padding:0 3px;border-radius:3px}</style></head><body>\n";
constexpr const char* kHtmlFoot = "</body></html>\n";
constexpr std::array<const char*, 6> kReportFigures{"robot.svg",           "fig13a.svg",  "fig13b.svg", "fig13c.svg",
                                                    "success_forward.svg", "terrain.svg"};

void remove_stale_figures(const std::string& dir, const ReportFiles& written) {
  namespace fs = std::filesystem;
  for (const char* name : kReportFigures) {
    const std::string path = dir + "/" + name;
    std::error_code ec;
    if (!written.count(path) && fs::is_regular_file(fs::symlink_status(path, ec))) fs::remove(path, ec);
  }
}

std::string report_markdown(const ReportData& data, ReportFiles& files) {
  const std::string& dir = data.dir;
  std::string md = kPageTitle;
  md += (data.robot_line.empty() ? std::string("Robot: as given in each sweep's sweep.json.") : data.robot_line) + "\n\n";
  md += robot_section(dir, files);
  md += provenance_section(dir);
  md += results_section(data, files);
  md += starts_section(data, files);
  md += terrain_section(data, files);
  for (const std::string m : {"crab", "turn", "crab-turn"})
    if (const auto p = data.panels.find(m); p != data.panels.end()) md += actuator_section(m, p->second);
  md += "\n" + files_section(dir, files);
  return md;
}

}  // namespace

std::string write_report(const std::string& dir) {
  const ReportData data = load_report_data(dir);
  ReportFiles files;
  const std::string md = report_markdown(data, files);
  files[dir + "/report.md"] = md;
  files[dir + "/report.html"] = kHtmlHead + markdown_to_html(md) + kHtmlFoot;
  write_files_atomic({files.begin(), files.end()});
  remove_stale_figures(dir, files);
  return dir + "/report.html";
}

}  // namespace crawlsim
