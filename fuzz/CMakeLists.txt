# SPDX-License-Identifier: MIT
# libFuzzer targets, one per reader. Built by the sanitize preset; scripts/fuzz.sh runs them.
set(CRAWLSIM_FUZZ_TARGETS fuzz_robot fuzz_motion fuzz_gait fuzz_sweep_spec fuzz_csv fuzz_events fuzz_terrain fuzz_commands fuzz_envelope fuzz_urdf)
foreach(t IN LISTS CRAWLSIM_FUZZ_TARGETS)
  add_executable(${t} ${t}.cpp fuzz_common.cpp)
  target_link_libraries(${t} PRIVATE crawlsim_core)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
