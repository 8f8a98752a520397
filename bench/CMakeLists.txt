# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
#
# Benchmark suite (BTCPP_BUILD_BENCHMARKS=ON). One case table, three drivers:
#   canopy_bench         Google Benchmark timings
#   canopy_bench_allocs  the same, with operator new counted
#   canopy_bench_instr   callgrind instruction driver and plain CLI table
# bench/run.py runs them all and prints one Markdown table (see README.md).
find_package(benchmark REQUIRED)

# The workloads: one folder per family, plus what they share.
add_library(canopy_bench_cases STATIC
  common/case_table.cpp
  common/bench_nodes.cpp
  common/mixed_tree.cpp
  common/tree_workload.cpp
  common/xml_text.cpp
  creation/cases.cpp
  large_trees/cases.cpp
  loggers/cases.cpp
  ports/cases.cpp
  scripting/cases.cpp
  tick_loop/cases.cpp
  tick_overhead/cases.cpp
)
target_include_directories(canopy_bench_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(canopy_bench_cases
  PUBLIC BT::behaviortree_cpp
  PRIVATE btcpp_build_flags)
# The optional loggers are benchmarked when the library has them.
target_compile_definitions(canopy_bench_cases PRIVATE
  CANOPY_BENCH_HAVE_SQLITE=$<BOOL:${BTCPP_SQLITE_LOGGING}>
  CANOPY_BENCH_HAVE_GROOT2=$<BOOL:${BTCPP_GROOT_INTERFACE}>)

# -g keeps line information for callgrind_annotate in optimised builds.
set(_canopy_bench_debug_info $<$<CONFIG:Release,RelWithDebInfo>:-g>)
target_compile_options(canopy_bench_cases PRIVATE ${_canopy_bench_debug_info})

function(canopy_bench_driver name main probe)
  add_executable(${name} ${main} common/${probe}.cpp)
  target_link_libraries(${name} PRIVATE canopy_bench_cases btcpp_build_flags ${ARGN})
  target_compile_options(${name} PRIVATE ${_canopy_bench_debug_info})
endfunction()

canopy_bench_driver(canopy_bench drivers/gbench_main.cpp alloc_probe_off benchmark::benchmark)
canopy_bench_driver(canopy_bench_allocs drivers/gbench_main.cpp alloc_probe_counting
                    benchmark::benchmark)
canopy_bench_driver(canopy_bench_instr drivers/instr_main.cpp alloc_probe_off)

# Smoke tests: every case runs a few steps in each driver, and run.py works.
# They exist only in benchmark builds (label "bench").
add_test(NAME bench_smoke_instr COMMAND canopy_bench_instr table 3)
add_test(NAME bench_smoke_gbench
         COMMAND canopy_bench --benchmark_min_time=0.0001 --benchmark_filter=/1$|/10$|/100$)
add_test(NAME bench_smoke_gbench_allocs
         COMMAND canopy_bench_allocs --benchmark_min_time=0.0001
                 --benchmark_filter=port_int/1$|create/100$|logger_file2)
# A case that fails makes the driver exit with 1 (the smoke tests above would
# pass over a broken case otherwise).
add_test(NAME bench_smoke_failing_case_exits_1
         COMMAND canopy_bench --benchmark_min_time=0.0001 sequence/1 no_such_case/1)
set_tests_properties(bench_smoke_failing_case_exits_1 PROPERTIES WILL_FAIL TRUE)
set(_canopy_bench_tests bench_smoke_instr bench_smoke_gbench bench_smoke_gbench_allocs
    bench_smoke_failing_case_exits_1)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME bench_smoke_run_py
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
                   ${CMAKE_CURRENT_BINARY_DIR} --quick --no-callgrind
                   --cases port_int/1 sequence/10 tickloop_manual/100 create/100)
  add_test(NAME bench_smoke_run_py_failing_case_exits_1
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
                   ${CMAKE_CURRENT_BINARY_DIR} --quick --no-callgrind
                   --cases sequence/1 no_such_case/1)
  set_tests_properties(bench_smoke_run_py_failing_case_exits_1 PROPERTIES WILL_FAIL TRUE)
  list(APPEND _canopy_bench_tests bench_smoke_run_py bench_smoke_run_py_failing_case_exits_1)
endif()
set_tests_properties(${_canopy_bench_tests} PROPERTIES LABELS bench TIMEOUT 300)
