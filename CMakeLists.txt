# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(crawlsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CRAWLSIM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(CRAWLSIM_BUILD_BENCH "Build the benchmarks (needs libbenchmark-dev)" OFF)
option(CRAWLSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CRAWLSIM_BUILD_FUZZ "Build the libFuzzer targets (clang; implies coverage instrumentation)" OFF)

if(CRAWLSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CRAWLSIM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CRAWLSIM_BUILD_FUZZ needs clang (libFuzzer): use the sanitize preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# URDF import (Debian liburdfdom-dev; its config pulls urdfdom_headers and console_bridge).
find_package(urdfdom REQUIRED)
# report.html: GitHub-flavoured Markdown (tables) rendered by Debian's cmark-gfm.
pkg_check_modules(CMARK_GFM REQUIRED IMPORTED_TARGET libcmark-gfm)
find_library(CMARK_GFM_EXTENSIONS cmark-gfm-extensions REQUIRED)

# The default robot is embedded in the binary from the shipped config file.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/configs/robots/dresscher2014.json CRAWLSIM_DEFAULT_ROBOT_JSON)
configure_file(src/io/embedded_robot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_robot.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS configs/robots/dresscher2014.json)
configure_file(src/core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp @ONLY)

# The exact geometry (CGAL's kernels): its public headers include CGAL, so it links CGAL
# publicly; the core library's other headers keep CGAL out (docs/architecture.md).
add_library(crawlsim_geometry STATIC
  src/geometry/exact.cpp
  src/geometry/convex_region.cpp
  src/geometry/inscribed_disk.cpp
  src/geometry/support_pattern.cpp
  src/geometry/polygon_measure.cpp
)
target_include_directories(crawlsim_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crawlsim_geometry PUBLIC CGAL::CGAL Eigen3::Eigen)
target_compile_options(crawlsim_geometry PRIVATE -Wall -Wextra)
# Sweeps parallelise with processes, never share CGAL objects between threads: CGAL's
# thread-safe lazy evaluation (std::call_once per exact evaluation) costs ~30 % of a run.
target_compile_definitions(crawlsim_geometry PUBLIC CGAL_HAS_NO_THREADS)

add_library(crawlsim_core STATIC
  src/core/leg_id.cpp
  src/core/angle.cpp
  src/core/direction.cpp
  src/core/counter_random.cpp
  src/core/format.cpp
  src/robot/reachable_area.cpp
  src/robot/leg_kinematics.cpp
  src/robot/three_dof_leg.cpp
  src/robot/joint_chain.cpp
  src/robot/chain_reach.cpp
  src/robot/area_check.cpp
  src/robot/robot_model.cpp
  src/robot/eroded_reach.cpp
  src/robot/crawl_sequence.cpp
  src/motion/motion_profile.cpp
  src/motion/body_state.cpp
  src/motion/motion_source.cpp
  src/motion/arc_prediction.cpp
  src/motion/moving_mass.cpp
  src/motion/impedance_controller.cpp
  src/motion/commanded_motion.cpp
  src/motion/command_spec.cpp
  src/motion/twist_piece.cpp
  src/motion/motion_reference.cpp
  src/motion/joystick_stream.cpp
  src/motion/velocity_envelope.cpp
  src/motion/velocity_limiter.cpp
  src/gait/gait_params.cpp
  src/gait/path_frame.cpp
  src/gait/foothold_areas.cpp
  src/gait/foothold_selector.cpp
  src/gait/gait_generator.cpp
  src/gait/gait_s0.cpp
  src/gait/periodic_gait.cpp
  src/statics/body_wrench.cpp
  src/statics/force_distribution.cpp
  src/statics/step_profile.cpp
  src/statics/leg_joints.cpp
  src/statics/actuator_sampler.cpp
  src/statics/actuator_peaks.cpp
  src/sim/failure.cpp
  src/sim/sim_state.cpp
  src/sim/stability_monitor.cpp
  src/sim/free_gait_policy.cpp
  src/sim/periodic_gait_policy.cpp
  src/sim/run_events.cpp
  src/sim/timeline_record.cpp
  src/sim/recorders.cpp
  src/sim/command_recorder.cpp
  src/sim/motion_guard.cpp
  src/sim/rehearsal.cpp
  src/sim/body_shift.cpp
  src/sim/simulator.cpp
  src/core/errors.cpp
  src/io/json_reader.cpp
  src/io/robot_config.cpp
  src/io/chain_config.cpp
  src/io/urdf_structure.cpp
  src/io/urdf_inertia.cpp
  src/io/urdf_import.cpp
  src/io/moving_mass_config.cpp
  src/io/motion_config.cpp
  src/io/command_config.cpp
  src/io/envelope_config.cpp
  src/io/gait_config.cpp
  src/io/atomic_file.cpp
  src/io/run_writer.cpp
  src/io/limits.cpp
  src/io/line_files.cpp
  src/io/run_reader.cpp
  src/theory/vmax.cpp
  src/theory/directional_vmax.cpp
  src/experiment/grid.cpp
  src/experiment/sweep_spec.cpp
  src/experiment/run_record.cpp
  src/experiment/max_velocity_record.cpp
  src/experiment/sweep_tables.cpp
  src/experiment/sweep.cpp
  src/experiment/checkpoint.cpp
  src/experiment/worker_pool.cpp
  src/experiment/sweep_folder.cpp
  src/experiment/sweep_runner.cpp
  src/experiment/sweep_merge.cpp
  src/experiment/start_stance.cpp
  src/experiment/sweep_envelope.cpp
  src/terrain/terrain.cpp
  src/terrain/forbidden_cut.cpp
  src/io/terrain_config.cpp
  src/report/svg_writer.cpp
  src/report/report_data.cpp
  src/report/report_figures.cpp
  src/report/report_results.cpp
  src/report/report_sections.cpp
  src/report/report.cpp
  src/report/markdown_html.cpp
  src/report/robot_drawing.cpp
  src/report/terrain_drawing.cpp
  src/report/explain.cpp
  src/report/explain_input.cpp
  src/report/explain_svg.cpp
  src/report/label_placer.cpp
  src/report/run_data.cpp
  src/report/run_drawing.cpp
  src/report/actuator_table.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_robot.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp
)
target_include_directories(crawlsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crawlsim_core PUBLIC crawlsim_geometry Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                                    PRIVATE PkgConfig::CMARK_GFM ${CMARK_GFM_EXTENSIONS} urdfdom::urdfdom_model)
target_compile_options(crawlsim_core PRIVATE -Wall -Wextra)

add_executable(crawlsim
  src/cli/main.cpp
  src/cli/cli_common.cpp
  src/cli/cmd_vmax.cpp
  src/cli/cmd_terrain.cpp
  src/cli/cmd_commands.cpp
  src/cli/cmd_envelope.cpp
  src/cli/cmd_simulate.cpp
  src/cli/sweep_options.cpp
  src/cli/cmd_sweep.cpp
  src/cli/cmd_merge.cpp
  src/cli/cmd_reproduce.cpp
  src/cli/cmd_report.cpp
  src/cli/cmd_explain.cpp
  src/cli/run_options.cpp
  src/cli/cmd_actuators.cpp
  src/cli/cmd_robot.cpp
  src/cli/robot_summary.cpp
)
target_link_libraries(crawlsim PRIVATE crawlsim_core Boost::program_options)
target_compile_options(crawlsim PRIVATE -Wall -Wextra)

if(CRAWLSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CRAWLSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CRAWLSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
