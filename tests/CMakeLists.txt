# SPDX-License-Identifier: MIT
find_package(Catch2 2.13 REQUIRED)
include(Catch)
add_executable(crawlsim_tests
  test_main.cpp
  test_vmax.cpp
)
target_link_libraries(crawlsim_tests PRIVATE crawlsim_core Catch2::Catch2)
catch_discover_tests(crawlsim_tests)
