# SPDX-License-Identifier: MIT
add_executable(crawlsim_bench_s1 bench_s1.cpp)
target_link_libraries(crawlsim_bench_s1 PRIVATE crawlsim_core)
