# SPDX-License-Identifier: MIT
find_package(Catch2 2.13 REQUIRED)
include(Catch)
add_executable(crawlsim_tests
  test_main.cpp
  test_vmax.cpp
  test_configs.cpp
  test_geometry.cpp
  test_gait.cpp
  test_periodic.cpp
  test_statics.cpp
  test_hardening.cpp
  test_certified.cpp
  test_starts.cpp
  test_terrain.cpp
  test_sim_loop.cpp
  test_moving_mass.cpp
  test_guard.cpp
  test_leg_kinematics.cpp
  test_joint_chain.cpp
  test_urdf_import.cpp
  test_records.cpp
  test_commands.cpp
  test_envelope.cpp
  test_joint_columns.cpp
  test_run_drawing.cpp
  test_urdf_refusals.cpp
  sim_fixture.hpp
  timeline_table.hpp
  chain_fixture.hpp
)
target_link_libraries(crawlsim_tests PRIVATE crawlsim_core Catch2::Catch2)
# Test cases tagged [heavy] derive reachable areas from kinematics: about a minute per robot under
# the sanitizers (Eigen at -O1 with ASan), so the sanitizer build leaves them to the release suite.
if(CRAWLSIM_SANITIZE)
  catch_discover_tests(crawlsim_tests TEST_SPEC "~[heavy]" PROPERTIES LABELS sanitize)
else()
  catch_discover_tests(crawlsim_tests PROPERTIES LABELS sanitize)
endif()
target_compile_definitions(crawlsim_tests PRIVATE CRAWLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME cli.bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.sh $<TARGET_FILE:crawlsim> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(CRAWLSIM_HOSTILE_FLAGS "")
if(CRAWLSIM_SANITIZE)
  set(CRAWLSIM_HOSTILE_FLAGS --no-memory-limit)
endif()
add_test(NAME cli.hostile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hostile.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR} ${CRAWLSIM_HOSTILE_FLAGS})
add_test(NAME cli.urdf COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/urdf.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
# The sanitizer run (ctest --preset sanitize) covers the unit tests and the hostile-input corpus;
# not cli.urdf: an import under ASan takes a minute (its corpus runs there as unit tests [urdf]).
set_tests_properties(cli.bad_inputs cli.hostile PROPERTIES LABELS sanitize)
add_test(NAME cli.basics COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/basics.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.sweeps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweeps.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report.sh $<TARGET_FILE:crawlsim>)
add_test(NAME cli.actuators COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/actuators.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.explain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/explain.sh $<TARGET_FILE:crawlsim>)
add_test(NAME cli.kernels COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/kernels.sh $<TARGET_FILE:crawlsim>)
add_test(NAME cli.starts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/starts.sh $<TARGET_FILE:crawlsim>)
add_test(NAME cli.terrain COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/terrain.sh $<TARGET_FILE:crawlsim>)
add_test(NAME cli.layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.sizes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sizes.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/golden.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.envelope COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/envelope.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.omni COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/omni.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm.sh $<TARGET_FILE:crawlsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)
