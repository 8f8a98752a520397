# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
find_package(GTest REQUIRED)

# One test binary per module (see STYLE.md). Test sources are listed here.
function(btcpp_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE BT::behaviortree_cpp GTest::gtest GTest::gtest_main
                                        btcpp_build_flags)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    CANOPY_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()

btcpp_unit_test(unit_types
  unit/types/any_test.cpp
  unit/types/blackboard_test.cpp
  unit/types/blackboard_remapping_test.cpp
  unit/types/blackboard_type_rules_test.cpp
  unit/types/conversion_test.cpp
  unit/types/demangle_out_of_memory_test.cpp
  unit/types/enum_reflection_test.cpp
  unit/types/expected_test.cpp
  unit/types/name_cache_test.cpp
  unit/types/value_type_requirements_test.cpp)

btcpp_unit_test(unit_script
  unit/script/conformance_test.cpp
  unit/script/script_errors_test.cpp
  unit/script/numeric_fast_path_test.cpp
  unit/script/fast_statement_test.cpp
  unit/script/fast_form_differential_test.cpp)

btcpp_unit_test(unit_async
  unit/async/concurrency_test.cpp
  unit/async/threaded_action_test.cpp
  unit/async/thread_start_failure_test.cpp
  unit/async/timer_queue_test.cpp
  unit/async/wake_up_test.cpp)

btcpp_unit_test(unit_node
  unit/node/coro_action_test.cpp
  unit/node/tree_node_test.cpp
  unit/node/ports_test.cpp
  unit/node/pre_conditions_test.cpp
  unit/node/post_conditions_test.cpp
  unit/node/script_nodes_test.cpp)

btcpp_unit_test(unit_nodes
  unit/nodes/sequence_test.cpp
  unit/nodes/fallback_test.cpp
  unit/nodes/halt_during_tick_test.cpp
  unit/nodes/reactive_test.cpp
  unit/nodes/parallel_test.cpp
  unit/nodes/if_then_else_while_test.cpp
  unit/nodes/switch_try_catch_test.cpp
  unit/nodes/decorators_test.cpp
  unit/nodes/repeat_retry_test.cpp
  unit/nodes/timed_nodes_test.cpp
  unit/nodes/loop_queue_test.cpp
  unit/nodes/leaf_nodes_test.cpp
  unit/nodes/inline_tick_test.cpp)

btcpp_unit_test(unit_xml
  unit/xml/parsing_test.cpp
  unit/xml/errors_test.cpp
  unit/xml/subtree_errors_test.cpp
  unit/xml/creation_warnings_test.cpp
  unit/xml/subtree_test.cpp
  unit/xml/round_trip_test.cpp
  unit/xml/writer_test.cpp
  unit/xml/xsd_test.cpp
  unit/xml/xml_fast_scan_test.cpp)

# Plugins loaded by the factory and tool tests: one as users write them, one
# without the exported registration symbol, one whose registration throws an int.
add_library(canopy_test_plugin MODULE plugins/test_plugin.cpp)
target_compile_definitions(canopy_test_plugin PRIVATE BT_PLUGIN_EXPORT)
add_library(canopy_no_symbol_plugin MODULE plugins/no_symbol_plugin.cpp)
add_library(canopy_throwing_plugin MODULE plugins/throwing_plugin.cpp)
target_compile_definitions(canopy_throwing_plugin PRIVATE BT_PLUGIN_EXPORT)
foreach(plugin canopy_test_plugin canopy_no_symbol_plugin canopy_throwing_plugin)
  target_link_libraries(${plugin} PRIVATE BT::behaviortree_cpp btcpp_build_flags)
endforeach()

btcpp_unit_test(unit_factory
  unit/factory/factory_test.cpp
  unit/factory/manual_clock_test.cpp
  unit/factory/mocking_test.cpp
  unit/factory/node_config_test.cpp
  unit/factory/plugin_test.cpp
  unit/factory/polymorphic_ports_test.cpp
  unit/factory/reentrant_build_test.cpp
  unit/factory/tree_api_test.cpp)
add_dependencies(unit_factory canopy_test_plugin canopy_no_symbol_plugin canopy_throwing_plugin)
target_compile_definitions(unit_factory PRIVATE
  CANOPY_TEST_PLUGIN="$<TARGET_FILE:canopy_test_plugin>"
  CANOPY_NO_SYMBOL_PLUGIN="$<TARGET_FILE:canopy_no_symbol_plugin>"
  CANOPY_THROWING_PLUGIN="$<TARGET_FILE:canopy_throwing_plugin>")

btcpp_unit_test(unit_loggers
  unit/loggers/observer_test.cpp
  unit/loggers/batched_transitions_test.cpp
  unit/loggers/file_logger2_test.cpp
  unit/loggers/minitrace_logger_test.cpp
  unit/loggers/record_queue_test.cpp
  $<$<BOOL:${BTCPP_SQLITE_LOGGING}>:unit/loggers/sqlite_logger_test.cpp>
  $<$<BOOL:${BTCPP_SQLITE_LOGGING}>:unit/loggers/sqlite_out_of_memory_test.cpp>
  unit/loggers/json_export_test.cpp)
target_include_directories(unit_loggers PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(BTCPP_SQLITE_LOGGING)
  target_link_libraries(unit_loggers PRIVATE SQLite::SQLite3)
endif()

if(BTCPP_GROOT_INTERFACE)
  # Plays Groot2 against a live publisher over ZeroMQ.
  btcpp_unit_test(unit_groot2
    unit/groot2/groot2_publisher_test.cpp
    unit/groot2/groot2_bad_input_test.cpp
    unit/groot2/hook_registry_test.cpp
    unit/groot2/groot2_start_failure_test.cpp
    unit/groot2/groot2_out_of_memory_test.cpp
    perf/counting_allocator.cpp)
  target_link_libraries(unit_groot2 PRIVATE cppzmq)
  # groot2_out_of_memory_test fails the publisher's allocations (counting_allocator).
  target_include_directories(unit_groot2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/perf)
  # hook_registry_test drives the registry's internal header directly.
  target_include_directories(unit_groot2 PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()

add_subdirectory(consumers)
add_subdirectory(compat)
add_subdirectory(tools)

# The module layering of src/ (docs/architecture.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME module_layering COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_layers.py)

# Issue 6: steady-state ticks of the benchmark trees allocate nothing; and
# out of memory, what a failed operation leaves behind. Its own binary: it
# replaces the global operator new.
btcpp_unit_test(perf_allocs
  perf/steady_tick_alloc_test.cpp
  perf/allocation_failure_test.cpp
  perf/counting_allocator.cpp)
# allocation_failure_test drives the loggers' queues (src/loggers) directly.
target_include_directories(perf_allocs PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(perf_allocs PRIVATE
  CANOPY_HAS_SQLITE=$<BOOL:${BTCPP_SQLITE_LOGGING}>
  CANOPY_HAS_GROOT2=$<BOOL:${BTCPP_GROOT_INTERFACE}>)
