// SPDX-License-Identifier: MIT
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "crawlsim/core/version.hpp"
#include "crawlsim/experiment/sweep_runner.hpp"
#include "crawlsim/io/atomic_file.hpp"
#include "crawlsim/core/errors.hpp"

namespace {

void print_usage() {
  std::cout << "crawlsim " << crawlsim::version()
            << " — free crab gait of a crawling quadruped (Dresscher et al., SIMPAR 2014)\n\n"
               "usage: crawlsim <command> [options]     crawlsim <command> --help\n\n"
               "commands:\n"
               "  vmax       theoretical maximum crawl velocity, paper eqs. (1)-(5)\n"
               "  simulate   one run of the gait generator: timeline, events, summary\n"
               "  sweep      maximum stable speed per crab angle / turn radius (Fig. 13)\n"
               "  merge      join sweep shards into the files of an unsharded sweep\n"
               "  reproduce  the paper's Fig. 13 and eq. (5) (default robot, or --robot R.json), into a report folder\n"
               "  explain    draw one foothold decision: areas O, D, A, B, C and the chosen foothold\n"
               "  draw       draw a simulate folder: run.svg (top view) and gait.svg (gait diagram)\n"
               "  report     render report.html / report.md with SVG figures from sweep results\n"
               "  actuators  one run's actuator requirements: leg forces, joint torques, speeds, power\n"
               "  terrain    write a terrain of random forbidden cells (for --terrain)\n"
               "  commands   write a seeded joystick-like command stream (CSV), or check a commanded motion file\n"
               "  envelope   the highest safe speed per crab angle and curvature from sweeps (simulate --envelope)\n"
               "  robot      import a robot from URDF (--from-urdf), or check a robot config's areas (--check)\n\n"
               "options: --help, --version\n"
            << crawlsim::cli::kExitCodesHelp;
}

int run_command(const std::string& command, const std::vector<std::string>& args) {
  using namespace crawlsim;
  if (command == "help" && args.size() == 1) return run_command(args.front(), {"--help"});
  const bool top_level = command.empty() || command == "--help" || command == "-h" || command == "help" ||
                         command == "--version" || command == "-V";
  if (top_level && !args.empty())
    throw UsageError("crawlsim " + command + ": unexpected argument '" + args.front() + "'");
  if (command.empty() || command == "--help" || command == "-h" || command == "help") {
    print_usage();
    return command.empty() ? cli::kExitBadInput : cli::kExitOk;
  }
  if (command == "--version" || command == "-V") {
    std::cout << "crawlsim " << version() << "\n";
    return cli::kExitOk;
  }
  if (command == "vmax") return cli::cmd_vmax(args);
  if (command == "simulate") return cli::cmd_simulate(args);
  if (command == "sweep") return cli::cmd_sweep(args);
  if (command == "merge") return cli::cmd_merge(args);
  if (command == "reproduce") return cli::cmd_reproduce(args);
  if (command == "report") return cli::cmd_report(args);
  if (command == "explain") return cli::cmd_explain(args);
  if (command == "draw") return cli::cmd_draw(args);
  if (command == "actuators") return cli::cmd_actuators(args);
  if (command == "terrain") return cli::cmd_terrain(args);
  if (command == "commands") return cli::cmd_commands(args);
  if (command == "envelope") return cli::cmd_envelope(args);
  if (command == "robot") return cli::cmd_robot(args);
  std::cerr << "crawlsim: unknown command '" << command << "' (see crawlsim --help)\n";
  return cli::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace crawlsim;
  std::vector<std::string> args(argv + 1, argv + argc);
  const std::string command = args.empty() ? std::string() : args[0];
  if (!args.empty()) args.erase(args.begin());
  try {
    const int rc = run_command(command, args);
    errno = 0;
    std::cout.flush();
    if (!std::cout) throw IoError(std::string("cannot write to standard output") + (errno ? ": " + std::string(std::strerror(errno)) : ""));
    return rc;
  } catch (const SweepInterrupted& e) {
    remove_new_empty_directories();
    std::cerr << "crawlsim: " << e.what() << "\n";
    std::signal(e.signal(), SIG_DFL);
    std::raise(e.signal());
    return 128 + e.signal();
  } catch (const SweepWorkerKilled& e) {
    std::cerr << "crawlsim: error: " << e.what() << "\n";
    return exit_code::kFailed;
  } catch (const std::exception& e) {
    remove_new_empty_directories();
    const ErrorKind kind = classify(e);
    const auto* fs = dynamic_cast<const std::filesystem::filesystem_error*>(&e);
    std::cerr << "crawlsim: " << error_label(kind) << ": "
              << (fs ? "cannot access " + fs->path1().string() + ": " + fs->code().message() : std::string(e.what())) << "\n";
    return exit_code_of(kind);
  } catch (...) {
    remove_new_empty_directories();
    std::cerr << "crawlsim: internal error: unknown exception\n";
    return exit_code::kInternal;
  }
}
